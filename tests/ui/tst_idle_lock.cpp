// The idle lock of the main window: it locks after ui.idle_lock_minutes without
// input, input postpones it, and the lock screen takes the same user's password
// (with the login lockout) or lets another user sign in. Time is an injected
// clock; one case runs the real timer with a short test-only timeout.
#include "ui_test_util.h"

#include <db/settings_repository.h>
#include <ui/idle_monitor.h>
#include <ui/lock_screen.h>
#include <ui/main_window.h>
#include <ui/password_dialog.h>
#include <ui/viewport/viewport_widget.h>

#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSplitter>
#include <QtTest>

using namespace std::chrono_literals;
using uitest::child;

class TstIdleLock : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void timeoutComesFromTheSetting();
    void locksAfterIdleTime();
    void inputPostponesTheLock();
    void realTimerLocks();
    void wrongPasswordRefusedRightPasswordUnlocks();
    void lockoutIsRespected();
    void anotherUserEndsTheSession();
    void openDialogsCloseWhenLocking();

private:
    std::unique_ptr<ui::MainWindow> window(const db::User& user);
    void typeAndSubmit(ui::MainWindow& w, const QString& password);

    std::unique_ptr<QTemporaryDir> dir_;
    QString path_;
    uitest::Accounts accounts_;
    std::chrono::milliseconds now_{0};
};

void TstIdleLock::init()
{
    dir_ = std::make_unique<QTemporaryDir>();
    path_ = dir_->filePath(QStringLiteral("t.sqlite"));
    accounts_ = uitest::accountsCopy(path_);
    now_ = 0ms;
}

void TstIdleLock::cleanup() { dir_.reset(); }

std::unique_ptr<ui::MainWindow> TstIdleLock::window(const db::User& user)
{
    auto w = std::make_unique<ui::MainWindow>(std::make_unique<db::Database>(path_), user);
    w->idleMonitor()->setClock([this] { return now_; });
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get())) qWarning("window not exposed");
    return w;
}

void TstIdleLock::typeAndSubmit(ui::MainWindow& w, const QString& password)
{
    auto* field = child<QLineEdit>(w, "lockPassword");
    QTest::keyClicks(field, password);
    QTest::mouseClick(child<QPushButton>(w, "lockUnlock"), Qt::LeftButton);
}

void TstIdleLock::timeoutComesFromTheSetting()
{
    {
        db::Database d(path_);
        QCOMPARE(db::SettingsRepository(d).idleLockMinutes(), 10);  // the documented default
        db::SettingsRepository(d).setIdleLockMinutes(accounts_.admin, 3);
    }
    auto w = window(accounts_.trainee);
    QCOMPARE(w->idleMonitor()->timeout(), std::chrono::milliseconds(3min));
}

void TstIdleLock::locksAfterIdleTime()
{
    auto w = window(accounts_.trainee);
    QSignalSpy locked(w.get(), &ui::MainWindow::locked);
    now_ = 10min - 1s;
    w->idleMonitor()->poll();
    QVERIFY(!w->isLocked());
    QVERIFY(child<QSplitter>(*w, "mainContent")->isVisible());
    now_ = 10min;
    w->idleMonitor()->poll();
    QVERIFY(w->isLocked());
    QCOMPARE(locked.count(), 1);
    QVERIFY(child<ui::LockScreen>(*w, "lockScreen")->isVisible());
    QVERIFY(!child<QSplitter>(*w, "mainContent")->isVisible());  // the content is hidden, not shown around the lock
    QVERIFY(!w->menuBar()->isVisible());
    QVERIFY(!child<QAction>(*w, "actionChangePassword")->isEnabled());  // no menu shortcut works behind it
    QCOMPARE(child<QLineEdit>(*w, "lockName")->text(), QStringLiteral("resident1"));
    now_ = 30min;
    w->idleMonitor()->poll();
    QCOMPARE(locked.count(), 1);
}

void TstIdleLock::inputPostponesTheLock()
{
    auto w = window(accounts_.trainee);
    auto* list = child<QListWidget>(*w, "lessonList");
    now_ = 8min;
    QTest::keyClick(list, Qt::Key_Down);  // a key press
    now_ = 17min;
    w->idleMonitor()->poll();
    QVERIFY(!w->isLocked());  // 9 min since the key

    QTest::mouseMove(list, QPoint(5, 5));
    QTest::mouseMove(list, QPoint(20, 30));  // a mouse move
    now_ = 26min;
    w->idleMonitor()->poll();
    QVERIFY(!w->isLocked());

    w->noteActivity();  // the tracker of a running simulation
    now_ = 35min;
    w->idleMonitor()->poll();
    QVERIFY(!w->isLocked());

    // An event the program sends itself is not a person at the keyboard.
    QKeyEvent synthetic(QEvent::KeyPress, Qt::Key_Up, Qt::NoModifier);
    QCoreApplication::sendEvent(list, &synthetic);
    now_ = 36min;
    w->idleMonitor()->poll();
    QVERIFY(w->isLocked());
}

void TstIdleLock::realTimerLocks()
{
    auto w = window(accounts_.trainee);
    w->idleMonitor()->setClock({});              // the real clock
    w->idleMonitor()->setTimeout(300ms);         // test-only override of the minutes
    QVERIFY(!w->isLocked());
    QTRY_VERIFY_WITH_TIMEOUT(w->isLocked(), 10000);
}

void TstIdleLock::wrongPasswordRefusedRightPasswordUnlocks()
{
    auto w = window(accounts_.trainee);
    auto* list = child<QListWidget>(*w, "lessonList");
    auto* split = child<QSplitter>(*w, "mainContent");
    split->setSizes({333, 900});  // something the user arranged
    const QList<int> sizes = split->sizes();
    const int row = list->currentRow();
    const QString title = child<QLabel>(*w, "lessonTitle")->text();
    ui::ViewportWidget* view = w->viewport();
    QSignalSpy ending(w.get(), &ui::MainWindow::sessionEnding);
    QSignalSpy unlocked(w.get(), &ui::MainWindow::unlocked);
    w->lock();
    QVERIFY(w->isLocked());

    typeAndSubmit(*w, QStringLiteral("not-my-password"));
    QVERIFY(w->isLocked());
    QCOMPARE(child<QLabel>(*w, "lockMessage")->text(), QStringLiteral("Unknown user name or wrong password."));
    QVERIFY(child<QLineEdit>(*w, "lockPassword")->text().isEmpty());

    typeAndSubmit(*w, uitest::kTraineePassword);
    QVERIFY(!w->isLocked());
    QCOMPARE(unlocked.count(), 1);
    QCOMPARE(ending.count(), 0);
    QVERIFY(child<QSplitter>(*w, "mainContent")->isVisible());
    QVERIFY(w->menuBar()->isVisible());
    QVERIFY(child<QAction>(*w, "actionChangePassword")->isEnabled());
    // Nothing was lost: the same lesson, the same view.
    QCOMPARE(list->currentRow(), row);
    QCOMPARE(child<QLabel>(*w, "lessonTitle")->text(), title);
    QCOMPARE(split->sizes(), sizes);
    QCOMPARE(w->viewport(), view);
    QVERIFY(view->isVisible());
    QCOMPARE(w->user().id, accounts_.trainee.id);
    // Armed again: idle time locks once more.
    now_ += 10min;
    w->idleMonitor()->poll();
    QVERIFY(w->isLocked());
}

void TstIdleLock::lockoutIsRespected()
{
    auto w = window(accounts_.trainee);
    w->lock();
    const db::LockoutPolicy policy;  // what the window's repository uses
    for (int i = 0; i < policy.freeFailures; ++i) typeAndSubmit(*w, QStringLiteral("guess-%1").arg(i));
    QVERIFY(child<QLabel>(*w, "lockMessage")->text().startsWith(QStringLiteral("Too many failed attempts")));
    // Now even the right password is refused until the lock runs out.
    typeAndSubmit(*w, uitest::kTraineePassword);
    QVERIFY(w->isLocked());
    QVERIFY2(child<QLabel>(*w, "lockMessage")->text().startsWith(QStringLiteral("Too many failed attempts")),
             qPrintable(child<QLabel>(*w, "lockMessage")->text()));
    const db::LockoutState state = db::AccountRepository(*w->database()).lockoutState(QStringLiteral("resident1"));
    QVERIFY(state.locked(QDateTime::currentDateTimeUtc()));
    QCOMPARE(state.failedLogins, policy.freeFailures);
}

void TstIdleLock::anotherUserEndsTheSession()
{
    auto w = window(accounts_.trainee);
    QVERIFY(!w->findChild<QMenu*>(QStringLiteral("adminMenu"))->menuAction()->isVisible());
    QStringList order;
    connect(w.get(), &ui::MainWindow::sessionEnding, this, [&] { order << QStringLiteral("ending:") + w->user().name; });
    connect(w.get(), &ui::MainWindow::sessionStarted, this,
            [&](const db::User& u) { order << QStringLiteral("started:") + u.name; });
    w->lock();
    QTest::mouseClick(child<QPushButton>(*w, "lockOtherUser"), Qt::LeftButton);
    auto* name = child<QLineEdit>(*w, "lockName");
    QVERIFY(!name->isReadOnly());
    QVERIFY(name->text().isEmpty());
    QTest::keyClicks(name, QStringLiteral("chief"));
    typeAndSubmit(*w, QStringLiteral("wrong-admin-pass"));
    QVERIFY(w->isLocked());
    QVERIFY(order.isEmpty());  // a failed sign-in ends nothing
    typeAndSubmit(*w, uitest::kAdminPassword);
    QVERIFY(!w->isLocked());
    QCOMPARE(order, (QStringList{QStringLiteral("ending:resident1"), QStringLiteral("started:chief")}));
    QCOMPARE(w->user().id, accounts_.admin.id);
    QVERIFY(w->findChild<QMenu*>(QStringLiteral("adminMenu"))->menuAction()->isVisible());
    QVERIFY(w->windowTitle().contains(QStringLiteral("Dr. Chief")));
}

void TstIdleLock::openDialogsCloseWhenLocking()
{
    auto w = window(accounts_.trainee);
    bool seen = false;
    uitest::whenModal<ui::PasswordDialog>([&](ui::PasswordDialog* d) {
        seen = true;
        QTest::keyClicks(d->findChild<QLineEdit*>(QStringLiteral("passwordCurrent")), uitest::kTraineePassword);
        now_ = 11min;
        w->idleMonitor()->poll();  // the timer fires while the dialog is open
    });
    child<QAction>(*w, "actionChangePassword")->trigger();  // returns once the lock closed the dialog
    QVERIFY(seen);
    QVERIFY(w->isLocked());
    QVERIFY(!QApplication::activeModalWidget());
}

QTEST_MAIN(TstIdleLock)
#include "tst_idle_lock.moc"
