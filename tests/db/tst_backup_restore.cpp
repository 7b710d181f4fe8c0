// Backup (VACUUM INTO), restore (the current file set aside, never overwritten)
// and the integrity check at open that reports a damaged file and leaves it be.
#include "db_test_util.h"

#include <db/attempt_repository.h>
#include <db/audit_log.h>
#include <db/maintenance.h>
#include <db/migrations.h>

#include <QCryptographicHash>
#include <QtTest>

using namespace db;

class TstBackupRestore : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void backupAndRestoreRoundTrip();
    void damagedFileIsReportedAndKept_data();
    void damagedFileIsReportedAndKept();
    void refusesBadBackups();
    void backupNeverOverwrites();

private:
    QTemporaryDir tmp_;
    QString golden_;  // a populated, closed database file
    dbtest::Population p_;
};

void TstBackupRestore::initTestCase()
{
    golden_ = tmp_.filePath(QStringLiteral("golden.sqlite"));
    Database d(golden_);
    p_ = dbtest::populate(d);
    AttemptStart s;
    s.userId = p_.trainee.id;
    s.sceneName = QStringLiteral("two-vessels");
    AttemptRepository att(d);
    const qint64 id = att.start(p_.trainee, s);
    AttemptBatch b;
    for (int i = 0; i < 200; ++i) b.events.push_back(EventRecord{0, 0.1 * i, QStringLiteral("step"), QStringLiteral("{\"pad\":\"%1\"}").arg(QString(200, QLatin1Char('p')))});
    att.finish(p_.trainee, id, AttemptResult{}, b);
}

static QString copyOf(const QString& from, const QString& to)
{
    QFile::remove(to);
    QFile::copy(from, to);
    QFile::setPermissions(to, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    return to;
}

static QByteArray sha(const QString& path)
{
    return QCryptographicHash::hash(dbtest::readAll(path), QCryptographicHash::Sha256);
}

void TstBackupRestore::backupAndRestoreRoundTrip()
{
    const QString path = copyOf(golden_, tmp_.filePath(QStringLiteral("live.sqlite")));
    const QString backup = tmp_.filePath(QStringLiteral("saved/backup-1.sqlite"));
    {
        Database d(path);
        QCOMPARE(backupDatabase(d, p_.admin, backup), backup);
        QCOMPARE(listBackups(tmp_.filePath(QStringLiteral("saved"))), QStringList{backup});
        // Later work that the restore will roll back.
        AccountRepository(d).createUser(p_.admin, QStringLiteral("late"), QString(), Role::Trainee, QStringLiteral("late-pass-1"));
        QCOMPARE(AccountRepository(d).userCount(), 6);
    }
    {
        OpenOptions o;
        o.migrate = false;
        Database b(backup, o);
        QVERIFY(b.integrityProblems().isEmpty());
        QCOMPARE(AccountRepository(b).userCount(), 5);
        QCOMPARE(AttemptRepository(b).list(p_.admin).front().eventCount, 200);
        QCOMPARE(listAudit(b, p_.admin).back().action, QStringLiteral("database.backup"));  // the copy holds its own entry
    }
    const QByteArray liveBytes = sha(path);
    const RestoreResult r = restoreDatabase(backup, path);
    QCOMPARE(r.schemaVersion, newestSchemaVersion());
    QVERIFY(QFileInfo::exists(r.setAside));
    QCOMPARE(sha(r.setAside), liveBytes);  // the replaced file, byte for byte
    Database d(path);
    QCOMPARE(AccountRepository(d).userCount(), 5);
    QCOMPARE(listAudit(d, p_.admin).back().action, QStringLiteral("database.restore"));
    QVERIFY(checkDatabase(d).ok());
}

void TstBackupRestore::damagedFileIsReportedAndKept_data()
{
    QTest::addColumn<bool>("wholeFile");
    QTest::newRow("damaged pages") << false;
    QTest::newRow("not a database") << true;
}

void TstBackupRestore::damagedFileIsReportedAndKept()
{
    QFETCH(bool, wholeFile);
    const QString path = copyOf(golden_, tmp_.filePath(QStringLiteral("damaged.sqlite")));
    const QString backup = tmp_.filePath(QStringLiteral("before-damage-%1.sqlite").arg(wholeFile));
    QFile::remove(backup);
    {
        Database d(path);
        backupDatabase(d, p_.admin, backup);
    }
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadWrite));
        QByteArray bytes = f.readAll();
        QVERIFY(bytes.size() > 8 * 4096);
        if (wholeFile) {
            bytes.fill('\x5a');
        } else {
            // Scribble over the b-tree headers of every page after the first.
            for (qsizetype page = 1; page * 4096 < bytes.size(); ++page)
                for (int i = 0; i < 64; ++i) bytes[page * 4096 + i] = char(0xA5);
        }
        f.seek(0);
        f.write(bytes);
    }
    const QByteArray damaged = sha(path);
    try {
        Database d(path);
        QFAIL("a damaged database opened without complaint");
    } catch (const IntegrityError& e) {
        QVERIFY2(e.message().contains(QLatin1String("damaged")), qPrintable(e.message()));
        QVERIFY(e.message().contains(QLatin1String("restore")));
        QVERIFY(!e.problems().isEmpty());
    }
    QCOMPARE(sha(path), damaged);  // never modified
    const RestoreResult r = restoreDatabase(backup, path);
    QCOMPARE(sha(r.setAside), damaged);  // kept for the forensics, not overwritten
    Database d(path);
    QCOMPARE(AccountRepository(d).userCount(), 5);
    QVERIFY(checkDatabase(d).ok());
}

void TstBackupRestore::refusesBadBackups()
{
    const QString path = copyOf(golden_, tmp_.filePath(QStringLiteral("target.sqlite")));
    const QByteArray before = sha(path);
    const QString garbage = tmp_.filePath(QStringLiteral("garbage.sqlite"));
    {
        QFile g(garbage);
        QVERIFY(g.open(QIODevice::WriteOnly));
        g.write(QByteArray(64 * 1024, 'g'));
    }
    QVERIFY_THROWS_EXCEPTION(IntegrityError, restoreDatabase(garbage, path));
    const QString future = copyOf(golden_, tmp_.filePath(QStringLiteral("future.sqlite")));
    {
        Database f(future);
        f.query(QStringLiteral("INSERT INTO schema_version (version, applied_at) VALUES (?, ?)"), {newestSchemaVersion() + 1, utcNow()});
    }
    QVERIFY_THROWS_EXCEPTION(NewerSchemaError, restoreDatabase(future, path));
    QVERIFY_THROWS_EXCEPTION(DbError, restoreDatabase(tmp_.filePath(QStringLiteral("missing.sqlite")), path));
    QCOMPARE(sha(path), before);
    // Nothing half-restored was left next to the target.
    for (const QString& f : QDir(tmp_.path()).entryList(QDir::Files)) QVERIFY2(!f.contains(QLatin1String(".restoring-")), qPrintable(f));
}

void TstBackupRestore::backupNeverOverwrites()
{
    const QString path = copyOf(golden_, tmp_.filePath(QStringLiteral("b.sqlite")));
    Database d(path);
    const QString target = tmp_.filePath(QStringLiteral("precious.txt"));
    {
        QFile f(target);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("keep me");
    }
    QVERIFY_THROWS_EXCEPTION(DbError, backupDatabase(d, p_.admin, target));
    QCOMPARE(dbtest::readAll(target), QByteArray("keep me"));
}

QTEST_GUILESS_MAIN(TstBackupRestore)
#include "tst_backup_restore.moc"
