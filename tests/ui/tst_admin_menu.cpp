// The account and administration menus of the main window, driven through
// their actions and dialogs: password change, backup, restore (only after a
// confirmation), account management and the idle lock time. File dialogs are
// replaced by an injected prompt.
#include "ui_test_util.h"

#include <db/audit_log.h>
#include <db/maintenance.h>
#include <db/settings_repository.h>
#include <ui/accounts_dialog.h>
#include <ui/idle_monitor.h>
#include <ui/main_window.h>
#include <ui/new_account_dialog.h>
#include <ui/password_dialog.h>

#include <QComboBox>
#include <QDir>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>

using namespace std::chrono_literals;
using uitest::child;
using uitest::whenModal;

class TstAdminMenu : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void adminMenuOnlyForAdmins();
    void changeOwnPassword();
    void backupWritesACopyAndNeverOverwrites();
    void restoreAsksFirstAndReopens();
    void failedRestoreKeepsTheSession();
    void deactivateAndResetPassword();
    void createAccount();
    void idleLockTime();

private:
    std::unique_ptr<ui::MainWindow> window(const db::User& user);

    std::unique_ptr<QTemporaryDir> dir_;
    QString path_;
    uitest::Accounts accounts_;
    QList<ui::MainWindow::FileRequest> asked_;
    QString answer_;
};

void TstAdminMenu::init()
{
    dir_ = std::make_unique<QTemporaryDir>();
    path_ = dir_->filePath(QStringLiteral("t.sqlite"));
    accounts_ = uitest::accountsCopy(path_);
    asked_.clear();
    answer_.clear();
}

void TstAdminMenu::cleanup() { dir_.reset(); }

std::unique_ptr<ui::MainWindow> TstAdminMenu::window(const db::User& user)
{
    auto w = std::make_unique<ui::MainWindow>(std::make_unique<db::Database>(path_), user);
    w->setFilePrompt([this](ui::MainWindow::FileRequest r, const QString&) {
        asked_ << r;
        return answer_;
    });
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get())) qWarning("window not exposed");
    return w;
}

void TstAdminMenu::adminMenuOnlyForAdmins()
{
    auto t = window(accounts_.trainee);
    QVERIFY(!child<QMenu>(*t, "adminMenu")->menuAction()->isVisible());
    QVERIFY(child<QAction>(*t, "actionChangePassword")->isVisible());
    answer_ = dir_->filePath(QStringLiteral("b.sqlite"));
    child<QAction>(*t, "actionBackup")->trigger();  // even when reached: nothing happens
    QVERIFY(asked_.isEmpty());
    QVERIFY(!QFileInfo::exists(answer_));
    t.reset();
    auto a = window(accounts_.admin);
    QVERIFY(child<QMenu>(*a, "adminMenu")->menuAction()->isVisible());
}

void TstAdminMenu::changeOwnPassword()
{
    auto w = window(accounts_.trainee);
    const QString fresh = QStringLiteral("a-new-passphrase");
    QString wrongMessage;
    bool accepted = false;
    whenModal<ui::PasswordDialog>([&](ui::PasswordDialog* d) {
        auto fill = [d](const QString& current, const QString& a, const QString& b) {
            QTest::keyClicks(d->findChild<QLineEdit*>(QStringLiteral("passwordCurrent")), current);
            QTest::keyClicks(d->findChild<QLineEdit*>(QStringLiteral("passwordNew")), a);
            QTest::keyClicks(d->findChild<QLineEdit*>(QStringLiteral("passwordRepeat")), b);
            QTest::mouseClick(d->findChild<QPushButton*>(QStringLiteral("passwordOk")), Qt::LeftButton);
        };
        fill(QStringLiteral("not-the-password"), fresh, fresh);
        wrongMessage = d->findChild<QLabel*>(QStringLiteral("passwordMessage"))->text();
        QVERIFY(d->isVisible());
        fill(uitest::kTraineePassword, fresh, QStringLiteral("a-new-passphrasf"));  // repeat differs
        QCOMPARE(d->findChild<QLabel*>(QStringLiteral("passwordMessage"))->text(), QStringLiteral("The two new passwords differ."));
        fill(uitest::kTraineePassword, QStringLiteral("short"), QStringLiteral("short"));
        QVERIFY(d->findChild<QLabel*>(QStringLiteral("passwordMessage"))->text().contains(QStringLiteral("at least")));
        fill(uitest::kTraineePassword, fresh, fresh);
        accepted = d->result() == QDialog::Accepted;
    });
    child<QAction>(*w, "actionChangePassword")->trigger();
    QCOMPARE(wrongMessage, QStringLiteral("The current password is wrong."));
    QVERIFY(accepted);
    db::AccountRepository acc(*w->database());
    QVERIFY(!acc.authenticate(QStringLiteral("resident1"), uitest::kTraineePassword));
    QVERIFY(acc.authenticate(QStringLiteral("resident1"), fresh));
}

void TstAdminMenu::backupWritesACopyAndNeverOverwrites()
{
    auto w = window(accounts_.admin);
    answer_ = dir_->filePath(QStringLiteral("saved/backup-1.sqlite"));
    child<QAction>(*w, "actionBackup")->trigger();
    QCOMPARE(asked_, QList<ui::MainWindow::FileRequest>{ui::MainWindow::FileRequest::BackupTarget});
    QVERIFY(QFileInfo::exists(answer_));
    QCOMPARE(QFileInfo(answer_).permissions() & (QFileDevice::ReadOther | QFileDevice::ReadGroup), QFileDevice::Permissions());
    {
        db::Database copy(answer_);
        QCOMPARE(db::AccountRepository(copy).userCount(), 2);
    }
    bool audited = false;
    for (const db::AuditEntry& e : db::listAudit(*w->database(), accounts_.admin))
        audited = audited || e.action == QLatin1String("database.backup");
    QVERIFY(audited);

    // The same name again: refused with a message, the first copy untouched.
    const QByteArray before = [&] {
        QFile f(answer_);
        f.open(QIODevice::ReadOnly);
        return f.readAll();
    }();
    QString warning;
    whenModal<QMessageBox>([&](QMessageBox* box) {
        warning = box->text();
        box->accept();
    });
    child<QAction>(*w, "actionBackup")->trigger();
    QVERIFY2(warning.contains(QStringLiteral("exists already")), qPrintable(warning));
    QFile f(answer_);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);
}

void TstAdminMenu::restoreAsksFirstAndReopens()
{
    auto w = window(accounts_.admin);
    const QString backup = dir_->filePath(QStringLiteral("b.sqlite"));
    db::backupDatabase(*w->database(), accounts_.admin, backup);
    // A change after the backup, so the restore shows.
    db::AccountRepository(*w->database())
        .createUser(accounts_.admin, QStringLiteral("late"), {}, db::Role::Trainee, QStringLiteral("late-pass-1"));
    answer_ = backup;
    QSignalSpy ending(w.get(), &ui::MainWindow::sessionEnding);
    QSignalSpy reopened(w.get(), &ui::MainWindow::databaseReopened);
    QSignalSpy started(w.get(), &ui::MainWindow::sessionStarted);

    // Cancelled: nothing happens.
    QString question;
    whenModal<QMessageBox>([&](QMessageBox* box) {
        question = box->text();
        QTest::mouseClick(box->findChild<QPushButton*>(QStringLiteral("cancelRestore")), Qt::LeftButton);
    }, "confirmRestoreBox");
    child<QAction>(*w, "actionRestore")->trigger();
    QVERIFY(question.contains(backup));
    QCOMPARE(ending.count(), 0);
    QVERIFY(db::AccountRepository(*w->database()).findUser(accounts_.admin, QStringLiteral("late")));
    QVERIFY(!w->isLocked());

    // Closing the question (Escape) is no confirmation either.
    whenModal<QMessageBox>([&](QMessageBox* box) { QTest::keyClick(box, Qt::Key_Escape); }, "confirmRestoreBox");
    child<QAction>(*w, "actionRestore")->trigger();
    QCOMPARE(ending.count(), 0);

    // Confirmed: the session ends, the file is replaced, the old one kept.
    whenModal<QMessageBox>([&](QMessageBox* box) {
        QTest::mouseClick(box->findChild<QPushButton*>(QStringLiteral("confirmRestore")), Qt::LeftButton);
    }, "confirmRestoreBox");
    child<QAction>(*w, "actionRestore")->trigger();
    QCOMPARE(ending.count(), 1);
    QCOMPARE(reopened.count(), 1);
    QVERIFY(w->database());
    QVERIFY(!db::AccountRepository(*w->database()).findUser(db::User::localAdministrator(), QStringLiteral("late")));
    const QStringList aside = QDir(dir_->path()).entryList({QStringLiteral("t.sqlite.before-restore-*")});
    QVERIFY2(!aside.isEmpty(), qPrintable(QDir(dir_->path()).entryList().join(' ')));
    {
        db::Database old(dir_->filePath(aside.first()), db::OpenOptions{});
        QVERIFY(db::AccountRepository(old).findUser(db::User::localAdministrator(), QStringLiteral("late")));
    }
    // Nobody is signed in now: the lock screen asks for any account of the backup.
    QVERIFY(w->isLocked());
    QVERIFY(!w->isSignedIn());
    QVERIFY(child<QLineEdit>(*w, "lockName")->text().isEmpty());
    QVERIFY(child<QLabel>(*w, "lockNotice")->text().contains(QStringLiteral("restored")));
    QTest::keyClicks(child<QLineEdit>(*w, "lockName"), QStringLiteral("chief"));
    QTest::keyClicks(child<QLineEdit>(*w, "lockPassword"), uitest::kAdminPassword);
    QTest::mouseClick(child<QPushButton>(*w, "lockUnlock"), Qt::LeftButton);
    QVERIFY(!w->isLocked());
    QCOMPARE(started.count(), 1);
    QCOMPARE(ending.count(), 1);  // nobody was signed in to end
    QCOMPARE(w->user().name, QStringLiteral("chief"));
}

void TstAdminMenu::failedRestoreKeepsTheSession()
{
    auto w = window(accounts_.admin);
    answer_ = dir_->filePath(QStringLiteral("not-a-backup.sqlite"));
    {
        QFile f(answer_);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(8192, 'x'));
    }
    QSignalSpy started(w.get(), &ui::MainWindow::sessionStarted);
    QString warning;
    whenModal<QMessageBox>([&](QMessageBox* box) {
        QTest::mouseClick(box->findChild<QPushButton*>(QStringLiteral("confirmRestore")), Qt::LeftButton);
        whenModal<QMessageBox>([&](QMessageBox* failure) {
            warning = failure->text();
            failure->accept();
        });
    }, "confirmRestoreBox");
    child<QAction>(*w, "actionRestore")->trigger();
    QVERIFY2(warning.contains(QStringLiteral("could not be restored")), qPrintable(warning));
    QVERIFY(!w->isLocked());
    QCOMPARE(started.count(), 1);
    QCOMPARE(w->user().id, accounts_.admin.id);
    QCOMPARE(db::AccountRepository(*w->database()).userCount(), 2);
    QVERIFY(QDir(dir_->path()).entryList({QStringLiteral("t.sqlite.before-restore-*")}).isEmpty());
}

void TstAdminMenu::deactivateAndResetPassword()
{
    auto w = window(accounts_.admin);
    const QString fresh = QStringLiteral("reset-passphrase");
    QString afterToggle, ownToggleText;
    bool ownToggleEnabled = true;
    whenModal<ui::AccountsDialog>([&](ui::AccountsDialog* d) {
        auto* table = d->findChild<QTableWidget*>(QStringLiteral("accountTable"));
        QCOMPARE(table->rowCount(), 2);
        auto* toggle = d->findChild<QPushButton*>(QStringLiteral("accountToggleActive"));
        QVERIFY(d->select(QStringLiteral("chief")));
        ownToggleEnabled = toggle->isEnabled();  // an admin cannot lock themself out here
        QVERIFY(d->select(QStringLiteral("resident1")));
        QCOMPARE(toggle->text(), QStringLiteral("Deactivate"));
        QTest::mouseClick(toggle, Qt::LeftButton);
        afterToggle = table->item(table->currentRow(), 4)->text();
        ownToggleText = toggle->text();
        whenModal<ui::PasswordDialog>([&](ui::PasswordDialog* p) {
            QVERIFY(!p->findChild<QLineEdit*>(QStringLiteral("passwordCurrent")));  // an admin needs no old password
            QTest::keyClicks(p->findChild<QLineEdit*>(QStringLiteral("passwordNew")), fresh);
            QTest::keyClicks(p->findChild<QLineEdit*>(QStringLiteral("passwordRepeat")), fresh);
            QTest::mouseClick(p->findChild<QPushButton*>(QStringLiteral("passwordOk")), Qt::LeftButton);
        });
        QTest::mouseClick(d->findChild<QPushButton*>(QStringLiteral("accountResetPassword")), Qt::LeftButton);
        QVERIFY(d->findChild<QLabel*>(QStringLiteral("accountMessage"))->text().contains(QStringLiteral("resident1")));
        d->accept();
    });
    child<QAction>(*w, "actionManageAccounts")->trigger();
    QVERIFY(!ownToggleEnabled);
    QCOMPARE(afterToggle, QStringLiteral("deactivated"));
    QCOMPARE(ownToggleText, QStringLiteral("Reactivate"));
    db::AccountRepository acc(*w->database());
    // The new password is right, but the account is deactivated; its records stay.
    QCOMPARE(acc.login(QStringLiteral("resident1"), fresh).status, db::LoginStatus::Deactivated);
    QCOMPARE(acc.login(QStringLiteral("resident1"), uitest::kTraineePassword).status, db::LoginStatus::BadCredentials);
    QVERIFY(acc.findUser(accounts_.admin, QStringLiteral("resident1")));
}

void TstAdminMenu::createAccount()
{
    auto w = window(accounts_.admin);
    int rows = 0;
    whenModal<ui::AccountsDialog>([&](ui::AccountsDialog* d) {
        whenModal<ui::NewAccountDialog>([&](ui::NewAccountDialog* n) {
            QTest::keyClicks(n->findChild<QLineEdit*>(QStringLiteral("newAccountName")), QStringLiteral("sup1"));
            QTest::keyClicks(n->findChild<QLineEdit*>(QStringLiteral("newAccountDisplayName")), QStringLiteral("Dr. Sup"));
            auto* role = n->findChild<QComboBox*>(QStringLiteral("newAccountRole"));
            role->setCurrentIndex(role->findData(int(db::Role::Supervisor)));
            auto* cohort = n->findChild<QComboBox*>(QStringLiteral("newAccountCohort"));
            QVERIFY(cohort->findText(QStringLiteral("A")) >= 0);  // existing cohorts are offered
            cohort->setCurrentText(QStringLiteral("A"));
            QTest::keyClicks(n->findChild<QLineEdit*>(QStringLiteral("newAccountPassword")), QStringLiteral("sup-pass-12"));
            QTest::keyClicks(n->findChild<QLineEdit*>(QStringLiteral("newAccountRepeat")), QStringLiteral("sup-pass-12"));
            QTest::mouseClick(n->findChild<QPushButton*>(QStringLiteral("newAccountCreate")), Qt::LeftButton);
        });
        QTest::mouseClick(d->findChild<QPushButton*>(QStringLiteral("accountAdd")), Qt::LeftButton);
        rows = d->findChild<QTableWidget*>(QStringLiteral("accountTable"))->rowCount();
        d->accept();
    });
    child<QAction>(*w, "actionManageAccounts")->trigger();
    QCOMPARE(rows, 3);
    db::AccountRepository acc(*w->database());
    const auto u = acc.authenticate(QStringLiteral("sup1"), QStringLiteral("sup-pass-12"));
    QVERIFY(u);
    QCOMPARE(u->role, db::Role::Supervisor);
    QCOMPARE(u->cohorts, QStringList{QStringLiteral("A")});
    // The supervisor now reaches the trainee of cohort A.
    QVERIFY(acc.findUser(*u, QStringLiteral("resident1")));
}

void TstAdminMenu::idleLockTime()
{
    auto w = window(accounts_.admin);
    whenModal<QInputDialog>([](QInputDialog* d) {
        d->setIntValue(3);
        d->accept();
    }, "idleLockDialog");
    child<QAction>(*w, "actionIdleLockTime")->trigger();
    QCOMPARE(db::SettingsRepository(*w->database()).idleLockMinutes(), 3);
    QCOMPARE(w->idleMonitor()->timeout(), std::chrono::milliseconds(3min));
}

QTEST_MAIN(TstAdminMenu)
#include "tst_admin_menu.moc"
