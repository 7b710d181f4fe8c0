// Accounts: first-start admin, validation, login outcomes, lockout with
// back-off, password change and reset, deactivation.
#include "db_test_util.h"

#include <db/attempt_repository.h>
#include <db/audit_log.h>

#include <QtTest>

using namespace db;

class TstAccounts : public QObject {
    Q_OBJECT
private slots:
    void firstStartCreatesOnlyTheAdmin();
    void refusesBadAccounts();
    void loginOutcomes();
    void lockoutBacksOff();
    void passwordChangeAndReset();
    void deactivationKeepsRecords();
};


void TstAccounts::firstStartCreatesOnlyTheAdmin()
{
    QTemporaryDir tmp;
    Database d(tmp.filePath(QStringLiteral("a.sqlite")));
    AccountRepository acc(d);
    QCOMPARE(acc.userCount(), 0);
    QVERIFY_THROWS_EXCEPTION(DbError, acc.createUser(QStringLiteral("t"), QString(), Role::Trainee, QStringLiteral("password1")));
    const User admin = acc.createUser(QStringLiteral("admin"), QStringLiteral("The Admin"), Role::Admin, QStringLiteral("password1"));
    QCOMPARE(admin.role, Role::Admin);
    QCOMPARE(acc.userCount(), 1);
    // No second account through the set-up path.
    QVERIFY_THROWS_EXCEPTION(AccessDenied, acc.createUser(QStringLiteral("admin2"), QString(), Role::Admin, QStringLiteral("password2")));
    const User t = acc.createUser(admin, QStringLiteral("t"), QString(), Role::Trainee, QStringLiteral("password3"), QStringLiteral("2026"));
    QCOMPARE(t.displayName, QStringLiteral("t"));
    QCOMPARE(t.cohorts, QStringList{QStringLiteral("2026")});
    QCOMPARE(acc.userCount(), 2);
}

void TstAccounts::refusesBadAccounts()
{
    QTemporaryDir tmp;
    Database d(tmp.filePath(QStringLiteral("a.sqlite")));
    AccountRepository acc(d);
    const User admin = acc.createUser(QStringLiteral("admin"), QString(), Role::Admin, QStringLiteral("password1"));
    QVERIFY_THROWS_EXCEPTION(DbError, acc.createUser(admin, QStringLiteral("admin"), QString(), Role::Trainee, QStringLiteral("password1")));
    QVERIFY_THROWS_EXCEPTION(DbError, acc.createUser(admin, QStringLiteral("short"), QString(), Role::Trainee, QStringLiteral("1234567")));
    QVERIFY_THROWS_EXCEPTION(DbError, acc.createUser(admin, QStringLiteral("has space"), QString(), Role::Trainee, QStringLiteral("password1")));
    QVERIFY_THROWS_EXCEPTION(DbError, acc.createUser(admin, QString(), QString(), Role::Trainee, QStringLiteral("password1")));
    QCOMPARE(acc.userCount(), 1);
}

void TstAccounts::loginOutcomes()
{
    QTemporaryDir tmp;
    Database d(tmp.filePath(QStringLiteral("a.sqlite")));
    AccountRepository acc(d);
    const User admin = acc.createUser(QStringLiteral("admin"), QString(), Role::Admin, QStringLiteral("password1"));
    auto ok = acc.login(QStringLiteral("admin"), QStringLiteral("password1"));
    QCOMPARE(ok.status, LoginStatus::Ok);
    QCOMPARE(ok.user->id, admin.id);
    QCOMPARE(acc.login(QStringLiteral("admin"), QStringLiteral("password2")).status, LoginStatus::BadCredentials);
    QCOMPARE(acc.login(QStringLiteral("nobody"), QStringLiteral("password1")).status, LoginStatus::BadCredentials);
    QVERIFY(!acc.authenticate(QStringLiteral("admin"), QStringLiteral("PASSWORD1")).has_value());
    QVERIFY(acc.authenticate(QStringLiteral(" admin "), QStringLiteral("password1")).has_value());
}

void TstAccounts::lockoutBacksOff()
{
    QTemporaryDir tmp;
    Database d(tmp.filePath(QStringLiteral("a.sqlite")));
    AccountRepository acc(d);
    acc.createUser(QStringLiteral("admin"), QString(), Role::Admin, QStringLiteral("password1"));
    QDateTime now = QDateTime(QDate(2026, 12, 1), QTime(8, 0), Qt::UTC);
    acc.setClock([&] { return now; });
    acc.setLockoutPolicy(LockoutPolicy{3, std::chrono::seconds(30), std::chrono::seconds(100)});
    for (int i = 1; i <= 2; ++i) {
        const auto r = acc.login(QStringLiteral("admin"), QStringLiteral("wrong-pass"));
        QCOMPARE(r.status, LoginStatus::BadCredentials);
        QCOMPARE(r.failedLogins, i);
    }
    // Third failure locks for 30 s.
    auto r = acc.login(QStringLiteral("admin"), QStringLiteral("wrong-pass"));
    QCOMPARE(r.status, LoginStatus::LockedOut);
    QCOMPARE(r.lockedUntil, now.addSecs(30));
    QVERIFY(acc.lockoutState(QStringLiteral("admin")).locked(now));
    // While locked even the right password is turned away, and not counted.
    now = now.addSecs(29);
    r = acc.login(QStringLiteral("admin"), QStringLiteral("password1"));
    QCOMPARE(r.status, LoginStatus::LockedOut);
    QVERIFY(!r.user);
    QCOMPARE(acc.lockoutState(QStringLiteral("admin")).failedLogins, 3);
    // Each further failure doubles the lock: 60 s, then capped at 100 s.
    now = now.addSecs(2);
    r = acc.login(QStringLiteral("admin"), QStringLiteral("wrong-pass"));
    QCOMPARE(r.status, LoginStatus::LockedOut);
    QCOMPARE(r.lockedUntil, now.addSecs(60));
    now = now.addSecs(61);
    r = acc.login(QStringLiteral("admin"), QStringLiteral("wrong-pass"));
    QCOMPARE(r.lockedUntil, now.addSecs(100));
    // After the lock, the right password works and clears the count.
    now = now.addSecs(101);
    r = acc.login(QStringLiteral("admin"), QStringLiteral("password1"));
    QCOMPARE(r.status, LoginStatus::Ok);
    QCOMPARE(acc.lockoutState(QStringLiteral("admin")).failedLogins, 0);
    QVERIFY(!acc.lockoutState(QStringLiteral("admin")).lockedUntil.isValid());
    // Lockout state survives a restart of the program (it lives in the file).
    acc.login(QStringLiteral("admin"), QStringLiteral("wrong-pass"));
    AccountRepository other(d);
    QCOMPARE(other.lockoutState(QStringLiteral("admin")).failedLogins, 1);
}

void TstAccounts::passwordChangeAndReset()
{
    QTemporaryDir tmp;
    const auto p = dbtest::populatedCopy(tmp.filePath(QStringLiteral("a.sqlite")));
    Database d(tmp.filePath(QStringLiteral("a.sqlite")));
    AccountRepository acc(d);
    QVERIFY_THROWS_EXCEPTION(AccessDenied, acc.changePassword(p.trainee, QStringLiteral("not-my-pass"), QStringLiteral("new-pass-22")));
    QVERIFY_THROWS_EXCEPTION(DbError, acc.changePassword(p.trainee, QStringLiteral("tina-pass-1"), QStringLiteral("short")));
    acc.changePassword(p.trainee, QStringLiteral("tina-pass-1"), QStringLiteral("new-pass-22"));
    QVERIFY(!acc.authenticate(QStringLiteral("tina"), QStringLiteral("tina-pass-1")));
    QVERIFY(acc.authenticate(QStringLiteral("tina"), QStringLiteral("new-pass-22")));
    // Only admins reset someone else's password.
    QVERIFY_THROWS_EXCEPTION(AccessDenied, acc.resetPassword(p.supervisor, p.trainee.id, QStringLiteral("sup-chose-1")));
    QVERIFY_THROWS_EXCEPTION(AccessDenied, acc.resetPassword(p.trainee, p.otherTrainee.id, QStringLiteral("tina-chose-1")));
    acc.resetPassword(p.admin, p.trainee.id, QStringLiteral("admin-chose-1"));
    QVERIFY(acc.authenticate(QStringLiteral("tina"), QStringLiteral("admin-chose-1")));
    int changes = 0;
    for (const auto& e : listAudit(d, p.admin))
        if (e.object == QStringLiteral("user:%1").arg(p.trainee.id) && e.action.startsWith(QLatin1String("account.password"))) ++changes;
    QCOMPARE(changes, 2);
}

void TstAccounts::deactivationKeepsRecords()
{
    QTemporaryDir tmp;
    const auto p = dbtest::populatedCopy(tmp.filePath(QStringLiteral("a.sqlite")));
    Database d(tmp.filePath(QStringLiteral("a.sqlite")));
    AccountRepository acc(d);
    AttemptRepository att(d);
    AttemptStart s;
    s.userId = p.trainee.id;
    s.sceneName = QStringLiteral("two-vessels");
    const qint64 id = att.start(p.trainee, s);
    att.finish(p.trainee, id, AttemptResult{});
    QVERIFY_THROWS_EXCEPTION(AccessDenied, acc.setActive(p.supervisor, p.trainee.id, false));
    acc.setActive(p.admin, p.trainee.id, false);
    QCOMPARE(acc.login(QStringLiteral("tina"), QStringLiteral("tina-pass-1")).status, LoginStatus::Deactivated);
    QVERIFY(!acc.authenticate(QStringLiteral("tina"), QStringLiteral("tina-pass-1")));
    // A session object held from before is worthless now.
    QVERIFY_THROWS_EXCEPTION(AccessDenied, att.list(p.trainee));
    // The records are kept and readable by those allowed.
    QCOMPARE(int(att.list(p.admin, p.trainee.id).size()), 1);
    QCOMPARE(int(att.list(p.supervisor).size()), 1);
    QVERIFY(!acc.userById(p.admin, p.trainee.id)->active);
    // The last admin stays.
    QVERIFY_THROWS_EXCEPTION(DbError, acc.setActive(p.admin, p.admin.id, false));
    acc.setActive(p.admin, p.trainee.id, true);
    QVERIFY(acc.authenticate(QStringLiteral("tina"), QStringLiteral("tina-pass-1")));
}



QTEST_GUILESS_MAIN(TstAccounts)
#include "tst_accounts.moc"
