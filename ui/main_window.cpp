#include "main_window.h"

#include "accounts_dialog.h"
#include "idle_monitor.h"
#include "lock_screen.h"
#include "login_dialog.h"
#include "password_dialog.h"
#include "viewport/viewport_widget.h"

#include <curriculum/lesson.h>
#include <db/account_repository.h>
#include <db/database.h>
#include <db/errors.h>
#include <db/maintenance.h>
#include <db/settings_repository.h>
#include <simcore/definition_error.h>

#include <QApplication>
#include <QDateTime>
#include <QDialog>
#include <QDir>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QVBoxLayout>

namespace ui {

MainWindow::MainWindow(std::unique_ptr<db::Database> database, const db::User& user, QWidget* parent)
    : QMainWindow(parent), database_(std::move(database)), user_(user)
{
    buildContent();
    if (database_) {
        lockScreen_ = new LockScreen(this);
        pages_->addWidget(lockScreen_);
        connect(lockScreen_, &LockScreen::signInRequested, this, &MainWindow::signIn);
        idle_ = new IdleMonitor(this);
        int minutes = 10;
        try {
            minutes = db::SettingsRepository(*database_).idleLockMinutes();
        } catch (const db::DbError&) {
            // Unreadable setting: keep the documented default.
        }
        idle_->setTimeout(std::chrono::minutes(minutes));
        connect(idle_, &IdleMonitor::idle, this, &MainWindow::lock);
    }
    buildMenus();
    applyUser();
}

MainWindow::MainWindow(const db::User& user, QWidget* parent) : MainWindow(nullptr, user, parent) {}

MainWindow::~MainWindow() = default;

void MainWindow::buildContent()
{
    setObjectName(QStringLiteral("mainWindow"));
    lessons_ = new QListWidget(this);
    lessons_->setObjectName(QStringLiteral("lessonList"));
    for (const QString& id : curriculum::builtInLessonIds()) {
        QString title = id;
        try {
            title = curriculum::loadLesson(id).title;
        } catch (const curriculum::LoadError&) {
            // Listed by id; opening it reports the reason.
        }
        auto* item = new QListWidgetItem(title, lessons_);
        item->setData(Qt::UserRole, id);
    }
    connect(lessons_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
        if (item) openLesson(item->data(Qt::UserRole).toString());
    });

    lessonTitle_ = new QLabel(this);
    lessonTitle_->setObjectName(QStringLiteral("lessonTitle"));
    viewport_ = new ViewportWidget(this);

    auto* right = new QWidget(this);
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    rightLayout->addWidget(lessonTitle_);
    rightLayout->addWidget(viewport_, 1);

    auto* split = new QSplitter(this);
    split->setObjectName(QStringLiteral("mainContent"));
    split->addWidget(lessons_);
    split->addWidget(right);
    split->setStretchFactor(1, 1);
    // The lock screen is a second page: locking hides the content, it never
    // closes or resets it, so nothing in progress is lost.
    pages_ = new QStackedWidget(this);
    pages_->addWidget(split);
    setCentralWidget(pages_);
    resize(1280, 800);
    if (lessons_->count() > 0) lessons_->setCurrentRow(0);
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    if (database_) {
        QAction* pw = file->addAction(tr("Change &password…"), this, &MainWindow::changePassword);
        pw->setObjectName(QStringLiteral("actionChangePassword"));
        QAction* lockNow = file->addAction(tr("&Lock"), this, &MainWindow::lock);
        lockNow->setObjectName(QStringLiteral("actionLock"));
        lockNow->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
        file->addSeparator();
        accountMenu_ = file;
    }
    QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::quit);
    quit->setObjectName(QStringLiteral("actionQuit"));
    quit->setShortcut(QKeySequence::Quit);
    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* reset = view->addAction(tr("&Reset view"), viewport_, &ViewportWidget::resetView);
    reset->setObjectName(QStringLiteral("actionResetView"));
    if (database_) {
        adminMenu_ = menuBar()->addMenu(tr("&Administration"));
        adminMenu_->setObjectName(QStringLiteral("adminMenu"));
        adminMenu_->addAction(tr("&Back up database…"), this, &MainWindow::backUpDatabase)
            ->setObjectName(QStringLiteral("actionBackup"));
        adminMenu_->addAction(tr("&Restore from backup…"), this, &MainWindow::restoreFromBackup)
            ->setObjectName(QStringLiteral("actionRestore"));
        adminMenu_->addSeparator();
        adminMenu_->addAction(tr("&Accounts…"), this, &MainWindow::manageAccounts)
            ->setObjectName(QStringLiteral("actionManageAccounts"));
        adminMenu_->addAction(tr("&Idle lock time…"), this, &MainWindow::setIdleLockTime)
            ->setObjectName(QStringLiteral("actionIdleLockTime"));
    }
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About MicroSim"), this, [this] {
        QMessageBox::about(this, tr("About MicroSim"),
                           tr("MicroSim %1\nA simulator for training microvascular anastomosis.")
                               .arg(QApplication::applicationVersion()));
    });
}

void MainWindow::applyUser()
{
    setWindowTitle(tr("MicroSim — %1").arg(user_.displayName.isEmpty() ? user_.name : user_.displayName));
    // Shown only to administrators; the data layer refuses everyone else anyway.
    if (adminMenu_) adminMenu_->menuAction()->setVisible(user_.role == db::Role::Admin);
    statusBar()->showMessage(tr("Signed in as %1 (%2)")
                                 .arg(user_.displayName.isEmpty() ? user_.name : user_.displayName,
                                      AccountsDialog::roleLabel(user_.role)));
}

bool MainWindow::isLocked() const { return lockScreen_ && pages_->currentWidget() == lockScreen_; }

void MainWindow::noteActivity()
{
    if (idle_) idle_->noteActivity();
}

void MainWindow::lock()
{
    if (!lockScreen_) return;
    if (!isLocked()) showLock({});
}

void MainWindow::showLock(const QString& notice)
{
    closeDialogs();
    if (signedIn_)
        lockScreen_->prepare(user_.name, user_.displayName, notice);
    else
        lockScreen_->prepare({}, {}, notice);
    const bool wasLocked = isLocked();
    pages_->setCurrentWidget(lockScreen_);
    menuBar()->setEnabled(false);
    for (QMenu* m : menuBar()->findChildren<QMenu*>())
        for (QAction* a : m->actions()) a->setEnabled(false);  // no shortcut acts behind the lock
    menuBar()->hide();
    statusBar()->clearMessage();
    setWindowTitle(tr("MicroSim — Locked"));
    idle_->setArmed(false);
    if (!wasLocked) emit locked();
}

void MainWindow::unlock()
{
    pages_->setCurrentIndex(0);
    menuBar()->setEnabled(true);
    for (QMenu* m : menuBar()->findChildren<QMenu*>())
        for (QAction* a : m->actions()) a->setEnabled(true);
    menuBar()->show();
    applyUser();
    idle_->setArmed(true);
    emit unlocked();
}

void MainWindow::closeDialogs()
{
    // A dialog left open (an account list, a password form) would otherwise stay
    // on top of the lock; what was typed in it is discarded, nothing saved is.
    for (QWidget* w : QApplication::topLevelWidgets()) {
        auto* d = qobject_cast<QDialog*>(w);
        if (d && d->isVisible()) d->reject();
    }
}

void MainWindow::signIn(const QString& name, const QString& password)
{
    if (!database_) return;
    db::LoginResult result;
    try {
        result = db::AccountRepository(*database_).login(name, password);
    } catch (const db::DbError& e) {
        lockScreen_->showMessage(tr("The database could not be read: %1").arg(e.message()));
        return;
    }
    if (result.status != db::LoginStatus::Ok || !result.user) {
        lockScreen_->showMessage(LoginDialog::messageFor(result));
        return;
    }
    if (signedIn_ && result.user->id == user_.id) {
        user_ = *result.user;  // role or display name may have changed meanwhile
        unlock();
        return;
    }
    if (signedIn_) emit sessionEnding();
    user_ = *result.user;
    signedIn_ = true;
    unlock();
    emit sessionStarted(user_);
}

QString MainWindow::askForFile(FileRequest request, const QString& suggestion)
{
    if (filePrompt_) return filePrompt_(request, suggestion);
    const QString filter = tr("MicroSim databases (*.sqlite);;All files (*)");
    if (request == FileRequest::BackupTarget)
        return QFileDialog::getSaveFileName(this, tr("Back up database"), suggestion, filter);
    return QFileDialog::getOpenFileName(this, tr("Restore from backup"), suggestion, filter);
}

void MainWindow::changePassword()
{
    if (!database_ || !signedIn_) return;
    PasswordDialog dlg(PasswordDialog::Mode::Change, user_.displayName.isEmpty() ? user_.name : user_.displayName,
                       [this](const QString& current, const QString& fresh) {
                           db::AccountRepository(*database_).changePassword(user_, current, fresh);
                       },
                       this);
    if (dlg.exec() == QDialog::Accepted) statusBar()->showMessage(tr("Your password was changed."));
}

void MainWindow::backUpDatabase()
{
    if (!database_ || user_.role != db::Role::Admin) return;
    const QString dir = db::Database::backupDirFor(database_->path());
    const QString name = QStringLiteral("microsim-%1.sqlite")
                             .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd-HHmmss")));
    const QString file = askForFile(FileRequest::BackupTarget, QDir(dir).filePath(name));
    if (file.isEmpty()) return;
    try {
        const QString written = db::backupDatabase(*database_, user_, file);
        statusBar()->showMessage(tr("Backup written to %1").arg(written));
    } catch (const db::DbError& e) {
        QMessageBox::warning(this, tr("Back up database"), tr("The backup could not be written: %1").arg(e.message()));
    }
}

void MainWindow::restoreFromBackup()
{
    if (!database_ || user_.role != db::Role::Admin) return;
    const QString path = database_->path();
    const QString file = askForFile(FileRequest::RestoreSource, db::Database::backupDirFor(path));
    if (file.isEmpty()) return;

    QMessageBox confirm(QMessageBox::Warning, tr("Restore from backup"),
                        tr("Replace the database with the backup %1?").arg(file), QMessageBox::NoButton, this);
    confirm.setObjectName(QStringLiteral("confirmRestoreBox"));
    confirm.setInformativeText(tr("The current database is not deleted: it is kept beside it. Your session ends and "
                                  "everyone signs in again with the accounts of the backup."));
    QPushButton* yes = confirm.addButton(tr("Restore"), QMessageBox::DestructiveRole);
    yes->setObjectName(QStringLiteral("confirmRestore"));
    QPushButton* no = confirm.addButton(tr("Cancel"), QMessageBox::RejectRole);
    no->setObjectName(QStringLiteral("cancelRestore"));
    confirm.setDefaultButton(no);
    confirm.exec();
    if (confirm.clickedButton() != yes) return;

    // restoreDatabase() needs every connection to the file closed: end the
    // session first (a running attempt's recorder has its own connection).
    emit sessionEnding();
    database_.reset();
    QString notice, failure;
    try {
        const db::RestoreResult r = db::restoreDatabase(file, path);
        notice = tr("The database was restored from %1; the previous file was kept as %2. Sign in again.")
                     .arg(file, r.setAside);
    } catch (const db::DbError& e) {
        failure = e.message();
    }
    try {
        database_ = std::make_unique<db::Database>(path);
    } catch (const db::DbError& e) {
        QMessageBox::critical(this, tr("Restore from backup"),
                              tr("The database cannot be opened again: %1\nMicroSim quits.").arg(e.message()));
        QCoreApplication::exit(1);
        return;
    }
    emit databaseReopened();
    if (!failure.isEmpty()) {
        QMessageBox::warning(this, tr("Restore from backup"),
                             tr("The backup could not be restored: %1\nThe database was not changed.").arg(failure));
        emit sessionStarted(user_);  // the same user goes on, on the unchanged file
        return;
    }
    try {
        idle_->setTimeout(std::chrono::minutes(db::SettingsRepository(*database_).idleLockMinutes()));
    } catch (const db::DbError&) {
    }
    // The accounts are those of the backup now: nobody is signed in.
    signedIn_ = false;
    user_ = db::User{};
    showLock(notice);
}

void MainWindow::manageAccounts()
{
    if (!database_ || user_.role != db::Role::Admin) return;
    AccountsDialog dlg(*database_, user_, this);
    dlg.exec();
}

void MainWindow::setIdleLockTime()
{
    if (!database_ || user_.role != db::Role::Admin) return;
    db::SettingsRepository settings(*database_);
    QInputDialog dlg(this);
    dlg.setObjectName(QStringLiteral("idleLockDialog"));
    dlg.setWindowTitle(tr("Idle lock time"));
    dlg.setLabelText(tr("Lock the screen after this many minutes without input (0 = never):"));
    dlg.setInputMode(QInputDialog::IntInput);
    dlg.setIntRange(0, 24 * 60);
    dlg.setIntValue(settings.idleLockMinutes());
    if (dlg.exec() != QDialog::Accepted) return;
    try {
        settings.setIdleLockMinutes(user_, dlg.intValue());
        idle_->setTimeout(std::chrono::minutes(dlg.intValue()));
        statusBar()->showMessage(tr("The screen now locks after %n minute(s) without input.", nullptr, dlg.intValue()));
    } catch (const db::DbError& e) {
        QMessageBox::warning(this, tr("Idle lock time"), tr("The setting could not be changed: %1").arg(e.message()));
    }
}

bool MainWindow::openLesson(const QString& lessonId)
{
    try {
        const curriculum::Lesson lesson = curriculum::loadLesson(lessonId);
        const curriculum::LoadedScene scene = curriculum::loadScene(lesson.sceneName);
        viewport_->showSnapshot(simcore::restSnapshot(scene.def));
        viewport_->resetView();
        lessonTitle_->setText(lesson.title);
        return true;
    } catch (const curriculum::LoadError& e) {
        lessonTitle_->setText(tr("This lesson cannot be opened: %1").arg(e.message()));
    } catch (const simcore::DefinitionError& e) {
        lessonTitle_->setText(tr("This lesson's scene is invalid: %1").arg(QString::fromUtf8(e.what())));
    }
    return false;
}

}  // namespace ui
