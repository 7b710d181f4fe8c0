#pragma once
#include <db/user.h>

#include <QMainWindow>

#include <functional>
#include <memory>

class QAction;
class QLabel;
class QListWidget;
class QMenu;
class QStackedWidget;

namespace db {
class Database;
}

namespace ui {

class IdleMonitor;
class LockScreen;
class ViewportWidget;

// The shell after sign-in: the lesson list and the microscope view, the
// account menu (change password, lock) and, for administrators, the
// administration menu (backup, restore, accounts, idle lock time).
//
// With a database the window locks itself after `ui.idle_lock_minutes` without
// input (IdleMonitor): the content is hidden, not closed, behind a LockScreen
// that asks for the same user's password or lets another user sign in (which
// ends the first session: sessionEnding(), then sessionStarted()).
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // What the file prompt is asked for; tests inject the answer.
    enum class FileRequest { BackupTarget, RestoreSource };
    // Returns the chosen path, empty when cancelled. `suggestion` is a folder or file.
    using FilePrompt = std::function<QString(FileRequest request, const QString& suggestion)>;

    // Takes the open database (the window may close and re-open it for a
    // restore). `user` is the signed-in user.
    MainWindow(std::unique_ptr<db::Database> database, const db::User& user, QWidget* parent = nullptr);
    // Without a database (demonstrations, tests of the view): no lock, no
    // account or administration menu.
    explicit MainWindow(const db::User& user, QWidget* parent = nullptr);
    ~MainWindow() override;

    ViewportWidget* viewport() const { return viewport_; }
    // Loads the lesson's scene into the view; false (with the reason shown) when
    // the lesson or its scene cannot be loaded.
    bool openLesson(const QString& lessonId);

    // The window's connection (null without one). It changes after a restore:
    // databaseReopened() says when.
    db::Database* database() const { return database_.get(); }
    // The signed-in user (the one who locked the window while locked).
    const db::User& user() const { return user_; }
    bool isLocked() const;
    bool isSignedIn() const { return signedIn_; }
    IdleMonitor* idleMonitor() const { return idle_; }
    void setFilePrompt(FilePrompt prompt) { filePrompt_ = std::move(prompt); }

public slots:
    // Input that does not pass through Qt's event queue (the instrument tracker
    // of a running simulation) counts as activity too.
    void noteActivity();
    // Hides the content behind the lock screen now (File ▸ Lock).
    void lock();
    void changePassword();
    void backUpDatabase();
    void restoreFromBackup();
    void manageAccounts();
    void setIdleLockTime();

signals:
    // The signed-in user's session ends: another user signs in at the lock
    // screen, or a restore replaces the database. Emitted before anything
    // changes; a receiver ends what it runs for that user (a running attempt)
    // before returning.
    void sessionEnding();
    // A user signed in at the lock screen (another user, or anyone after a restore).
    void sessionStarted(const db::User& user);
    void locked();
    void unlocked();
    // The database was closed and opened again (restore); database() is the new one.
    void databaseReopened();

private:
    void buildContent();
    void buildMenus();
    void applyUser();
    void signIn(const QString& name, const QString& password);
    void showLock(const QString& notice);
    void unlock();
    void closeDialogs();
    QString askForFile(FileRequest request, const QString& suggestion);

    std::unique_ptr<db::Database> database_;
    db::User user_;
    bool signedIn_ = true;
    QStackedWidget* pages_ = nullptr;
    LockScreen* lockScreen_ = nullptr;
    IdleMonitor* idle_ = nullptr;
    QListWidget* lessons_ = nullptr;
    ViewportWidget* viewport_ = nullptr;
    QLabel* lessonTitle_ = nullptr;
    QMenu* accountMenu_ = nullptr;
    QMenu* adminMenu_ = nullptr;
    FilePrompt filePrompt_;
};

}  // namespace ui
