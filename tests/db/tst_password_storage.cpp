// Password storage: Argon2id hashes, owner-only files, and no plaintext
// password anywhere (database, WAL, shared memory, backup, log file).
#include "db_test_util.h"

#include <db/log_file.h>
#include <db/maintenance.h>
#include <db/password_hash.h>

#include <QtTest>

using namespace db;

class TstPasswordStorage : public QObject {
    Q_OBJECT
private slots:
    void hashesAreArgon2id();
    void filesAreOwnerOnly();
    void noPlaintextPasswordAnywhere();
};

void TstPasswordStorage::hashesAreArgon2id()
{
    const QByteArray a = hashPassword(QStringLiteral("Tr0ub4dor&3"));
    const QByteArray b = hashPassword(QStringLiteral("Tr0ub4dor&3"));
    QVERIFY2(a.startsWith("$argon2id$"), a.constData());
    QVERIFY(a != b);  // salted
    QVERIFY(verifyPassword(a, QStringLiteral("Tr0ub4dor&3")));
    QVERIFY(verifyPassword(b, QStringLiteral("Tr0ub4dor&3")));
    QVERIFY(!verifyPassword(a, QStringLiteral("Tr0ub4dor&4")));
    QVERIFY(!verifyPassword(a, QString()));
    QVERIFY(!verifyPassword(QByteArray("garbage"), QStringLiteral("Tr0ub4dor&3")));
}

void TstPasswordStorage::filesAreOwnerOnly()
{
    QTemporaryDir tmp;
    const QString path = tmp.filePath(QStringLiteral("sub/dir/o.sqlite"));
    Database d(path);
    const User admin = AccountRepository(d).createUser(QStringLiteral("root"), QString(), Role::Admin, QStringLiteral("admin-pass-1"));
    const auto ownerOnly = QFileDevice::ReadOwner | QFileDevice::WriteOwner;
    const auto others = QFileDevice::ReadGroup | QFileDevice::WriteGroup | QFileDevice::ReadOther | QFileDevice::WriteOther |
                        QFileDevice::ExeGroup | QFileDevice::ExeOther;
    for (const QString& f : {path, path + QStringLiteral("-wal"), path + QStringLiteral("-shm")}) {
        QVERIFY2(QFileInfo::exists(f), qPrintable(f));
        QVERIFY2((QFileInfo(f).permissions() & others) == 0, qPrintable(f));
        QVERIFY((QFileInfo(f).permissions() & ownerOnly) == ownerOnly);
    }
    QVERIFY((QFileInfo(QFileInfo(path).absolutePath()).permissions() & others) == 0);
    const QString backup = backupDatabase(d, admin, tmp.filePath(QStringLiteral("b.sqlite")));
    QVERIFY((QFileInfo(backup).permissions() & others) == 0);
}

void TstPasswordStorage::noPlaintextPasswordAnywhere()
{
    QTemporaryDir tmp;
    const QString path = tmp.filePath(QStringLiteral("p.sqlite"));
    const QString log = tmp.filePath(QStringLiteral("microsim.log"));
    installLogFile(log);
    const QStringList secrets{QStringLiteral("Zebra-Quartz-9041"), QStringLiteral("Wrong-Guess-7733"), QStringLiteral("Next-Secret-5512"),
                              QStringLiteral("Pässwört-Ünïcode-1")};
    {
        Database d(path);
        AccountRepository acc(d);
        const User admin = acc.createUser(QStringLiteral("admin"), QString(), Role::Admin, secrets[0]);
        acc.createUser(admin, QStringLiteral("uni"), QString(), Role::Trainee, secrets[3]);
        QVERIFY(!acc.authenticate(QStringLiteral("admin"), secrets[1]));
        QVERIFY(acc.authenticate(QStringLiteral("admin"), secrets[0]));
        QVERIFY(acc.authenticate(QStringLiteral("uni"), secrets[3]));
        acc.changePassword(admin, secrets[0], secrets[2]);
        // A failing call whose message reaches the log.
        try {
            acc.changePassword(admin, secrets[1], secrets[0]);
        } catch (const DbError& e) {
            qWarning("%s", qPrintable(e.message()));
        }
        backupDatabase(d, admin, tmp.filePath(QStringLiteral("backup.sqlite")));
        // Read the files while the WAL still holds the recent pages...
        const QByteArray live = dbtest::readWithSidecars(path);
        for (const QString& s : secrets) {
            QVERIFY2(!live.contains(s.toUtf8()), qPrintable(s));
            QVERIFY2(!live.contains(QByteArray(reinterpret_cast<const char*>(s.utf16()), s.size() * 2)), qPrintable(s));
        }
        QVERIFY(live.contains("$argon2id$"));  // the hashes are there, so the grep looks at the right bytes
    }
    uninstallLogFile();
    // ...and after the WAL was folded into the file.
    QVERIFY(QFileInfo::exists(log));
    QVERIFY(dbtest::readAll(log).contains("current password is wrong"));
    for (const QString& f : {path, tmp.filePath(QStringLiteral("backup.sqlite")), log}) {
        const QByteArray bytes = dbtest::readWithSidecars(f);
        QVERIFY(!bytes.isEmpty());
        for (const QString& s : secrets) {
            QVERIFY2(!bytes.contains(s.toUtf8()), qPrintable(f + QLatin1Char(' ') + s));
            QVERIFY2(!bytes.contains(QByteArray(reinterpret_cast<const char*>(s.utf16()), s.size() * 2)), qPrintable(f));
        }
    }
}

QTEST_GUILESS_MAIN(TstPasswordStorage)
#include "tst_password_storage.moc"
