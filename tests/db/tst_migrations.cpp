// Schema steps: every earlier version migrates to the newest with its data, a
// backup is taken before the first step, a newer file is refused untouched.
#include "db_test_util.h"

#include <db/account_repository.h>
#include <db/attempt_repository.h>
#include <db/audit_log.h>
#include <db/migrations.h>
#include <db/password_hash.h>

#include <QCryptographicHash>
#include <QDir>
#include <QtTest>

using namespace db;

class TstMigrations : public QObject {
    Q_OBJECT
private slots:
    void atLeastTwoVersions();
    void fromEveryVersion_data();
    void fromEveryVersion();
    void refusesNewerDatabase();
    void freshFileHasNoBackup();

private:
    static QStringList schemaOf(Database& d);
};

QStringList TstMigrations::schemaOf(Database& d)
{
    QStringList out;
    QSqlQuery q = d.query(QStringLiteral("SELECT type, name, sql FROM sqlite_master WHERE name NOT LIKE 'sqlite_%' ORDER BY type, name"));
    while (q.next()) out << q.value(0).toString() + QLatin1Char(' ') + q.value(1).toString() + QLatin1Char(' ') + q.value(2).toString();
    return out;
}

void TstMigrations::atLeastTwoVersions()
{
    QVERIFY(newestSchemaVersion() >= 2);
    for (int v = 1; v <= newestSchemaVersion(); ++v) QVERIFY(!schemaStepTitle(v).isEmpty());
}

void TstMigrations::fromEveryVersion_data()
{
    QTest::addColumn<int>("from");
    for (int v = 0; v < newestSchemaVersion(); ++v) QTest::newRow(qPrintable(QStringLiteral("v%1").arg(v))) << v;
}

void TstMigrations::fromEveryVersion()
{
    QFETCH(int, from);
    QTemporaryDir tmp;
    const QString path = tmp.filePath(QStringLiteral("old.sqlite"));
    const QString hash = QString::fromLatin1(hashPassword(QStringLiteral("correct horse")));
    {
        OpenOptions o;
        o.targetVersion = from;
        Database d(path, o);
        QCOMPARE(d.schemaVersion(), from);
        // Data as a program of that version wrote it, with plain SQL of that schema.
        if (from >= 1) {
            d.query(QStringLiteral("INSERT INTO users (name, display_name, role, password_hash, active, created_at) "
                                   "VALUES ('ada', 'Ada L', 'trainee', ?, 1, '2025-01-02T03:04:05.000Z')"),
                    {hash});
            d.query(QStringLiteral("INSERT INTO users (name, display_name, role, password_hash, active, created_at) "
                                   "VALUES ('boss', 'Boss', 'admin', ?, 1, '2025-01-02T03:04:05.000Z')"),
                    {hash});
            d.query(QStringLiteral("INSERT INTO cohorts (name, created_at) VALUES ('2025', '2025-01-02T03:04:05.000Z')"));
            d.query(QStringLiteral("INSERT INTO cohort_members (cohort_id, user_id) VALUES (1, 1)"));
            WriteTransaction tx(d);
            appendAudit(d, Actor{0, Role::Admin, true}, QStringLiteral("account.create"), QStringLiteral("user:1"));
            tx.commit();
        }
        if (from >= 2) {
            d.query(QStringLiteral("INSERT INTO lessons (lesson_key, title) VALUES ('handling-basics', 'Handling')"));
            d.query(QStringLiteral("INSERT INTO lesson_versions (lesson_id, version, content_hash, registered_at) "
                                   "VALUES (1, 1, 'abc', '2025-01-02T03:04:05.000Z')"));
            d.query(QStringLiteral("INSERT INTO attempts (user_id, lesson_version_id, program_version, simcore_version, started_at, "
                                   "ended_at, heartbeat_at, state, score, passed) VALUES (1, 1, '0.0.9', '0.0.9', "
                                   "'2025-01-02T04:00:00.000Z', '2025-01-02T04:10:00.000Z', '2025-01-02T04:10:00.000Z', "
                                   "'completed', 71.5, 1)"));
            for (int i = 0; i < 3; ++i)
                d.query(QStringLiteral("INSERT INTO events (attempt_id, seq, t_s, type, payload) VALUES (1, ?, ?, 'grasp', '{}')"),
                        {i, 0.5 * i});
        }
    }
    Database d(path);
    QCOMPARE(d.schemaVersion(), newestSchemaVersion());
    // One schema_version row per step, in order.
    QSqlQuery q = d.query(QStringLiteral("SELECT version FROM schema_version ORDER BY version"));
    for (int v = 1; v <= newestSchemaVersion(); ++v) {
        QVERIFY(q.next());
        QCOMPARE(q.value(0).toInt(), v);
    }
    q.finish();
    // A backup of the old version exists exactly when there was something to lose.
    if (from == 0) {
        QVERIFY(d.migrationBackup().isEmpty());
    } else {
        QVERIFY(QFileInfo::exists(d.migrationBackup()));
        OpenOptions ro;
        ro.migrate = false;
        Database b(d.migrationBackup(), ro);
        QCOMPARE(b.schemaVersion(), from);
        QCOMPARE(b.scalar(QStringLiteral("SELECT COUNT(*) FROM users")).toInt(), 2);
    }
    // The migrated schema is the one a fresh file gets.
    Database fresh(tmp.filePath(QStringLiteral("fresh.sqlite")));
    QCOMPARE(schemaOf(d), schemaOf(fresh));
    if (from >= 1) {
        AccountRepository acc(d);
        QCOMPARE(acc.userCount(), 2);
        const auto u = acc.authenticate(QStringLiteral("ada"), QStringLiteral("correct horse"));
        QVERIFY(u.has_value());
        QCOMPARE(u->cohorts, QStringList{QStringLiteral("2025")});
        QCOMPARE(d.scalar(QStringLiteral("SELECT password_changed_at FROM users WHERE name = 'boss'")).toString(),
                 QStringLiteral("2025-01-02T03:04:05.000Z"));
        QCOMPARE(acc.lockoutState(QStringLiteral("boss")).failedLogins, 0);
        QVERIFY(verifyAuditChain(d).ok());
        QCOMPARE(verifyAuditChain(d).entries, 1);
    }
    if (from >= 2) {
        AttemptRepository att(d);
        const auto list = att.list(User::localAdministrator());
        QCOMPARE(int(list.size()), 1);
        QCOMPARE(list[0].lessonId, QStringLiteral("handling-basics"));
        QCOMPARE(list[0].eventCount, 3);
        QCOMPARE(*list[0].score, 71.5);
        QCOMPARE(list[0].state, AttemptState::Completed);
    }
    // Opening again is a no-op: no second backup, no new step.
    Database again(path);
    QVERIFY(again.migrationBackup().isEmpty());
    QCOMPARE(again.scalar(QStringLiteral("SELECT COUNT(*) FROM schema_version")).toInt(), newestSchemaVersion());
}

void TstMigrations::refusesNewerDatabase()
{
    QTemporaryDir tmp;
    const QString path = tmp.filePath(QStringLiteral("future.sqlite"));
    {
        Database d(path);
        d.query(QStringLiteral("INSERT INTO schema_version (version, applied_at) VALUES (?, ?)"), {newestSchemaVersion() + 1, utcNow()});
        d.query(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
    }
    const QByteArray before = QCryptographicHash::hash(dbtest::readAll(path), QCryptographicHash::Sha256);
    const QStringList filesBefore = QDir(tmp.path()).entryList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot);
    try {
        Database d(path);
        QFAIL("a newer database was opened");
    } catch (const NewerSchemaError& e) {
        QVERIFY2(e.message().contains(QLatin1String("newer than this MicroSim")), qPrintable(e.message()));
        QVERIFY(e.message().contains(QLatin1String("left untouched")));
        QCOMPARE(e.fileVersion(), newestSchemaVersion() + 1);
        QCOMPARE(e.programVersion(), newestSchemaVersion());
    }
    QCOMPARE(QCryptographicHash::hash(dbtest::readAll(path), QCryptographicHash::Sha256), before);
    QCOMPARE(QDir(tmp.path()).entryList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot), filesBefore);  // no backup either
}

void TstMigrations::freshFileHasNoBackup()
{
    QTemporaryDir tmp;
    Database d(tmp.filePath(QStringLiteral("new.sqlite")));
    QVERIFY(d.migrationBackup().isEmpty());
    QVERIFY(!QFileInfo::exists(tmp.filePath(QStringLiteral("backups"))));
    QCOMPARE(d.schemaVersion(), newestSchemaVersion());
}

QTEST_GUILESS_MAIN(TstMigrations)
#include "tst_migrations.moc"
