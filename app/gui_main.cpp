// microsim: the Qt Widgets shell. Wiring only: open the database, sign in, show
// the main window.
#include <db/account_repository.h>
#include <db/database.h>
#include <db/errors.h>
#include <db/log_file.h>
#include <ui/damaged_database_dialog.h>
#include <ui/login_dialog.h>
#include <ui/main_window.h>
#include <ui/setup_dialog.h>
#include <ui/translations.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("MicroSim"));
    QApplication::setOrganizationName(QStringLiteral("MicroSim"));
    QApplication::setApplicationVersion(QStringLiteral(MICROSIM_VERSION_STRING));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("MicroSim microvascular anastomosis simulator"));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption dbOption(QStringLiteral("db"), QStringLiteral("Database file (default: the user's data directory)."),
                                      QStringLiteral("PATH"));
    const QCommandLineOption langOption(QStringLiteral("lang"), QStringLiteral("User interface language (en, de, es)."),
                                        QStringLiteral("LANG"));
    parser.addOption(dbOption);
    parser.addOption(langOption);
    parser.process(app);
    ui::installTranslations(app, parser.value(langOption));
    db::installLogFile();

    const QString path = parser.isSet(dbOption) ? parser.value(dbOption) : db::Database::defaultPath();
    std::unique_ptr<db::Database> database;
    for (int attempt = 0; !database; ++attempt) {
        try {
            database = std::make_unique<db::Database>(path);
        } catch (const db::IntegrityError& e) {
            if (attempt > 0 || !ui::offerRestoreFromBackup(path, e.problems())) return 1;
        } catch (const db::DbError& e) {
            QMessageBox::critical(nullptr, QApplication::translate("main", "MicroSim"),
                                  QApplication::translate("main", "The database cannot be opened:\n%1").arg(e.message()));
            return 1;
        }
    }
    db::AccountRepository accounts(*database);
    if (accounts.userCount() == 0) {
        ui::SetupDialog setup(accounts);
        if (setup.exec() != QDialog::Accepted) return 0;
    }
    ui::LoginDialog login(accounts);
    if (login.exec() != QDialog::Accepted || !login.user()) return 0;

    ui::MainWindow window(*login.user());
    window.show();
    return QApplication::exec();
}
