#include "maintenance.h"

#include "attempt_repository.h"
#include "database.h"
#include "migrations.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace db {

void writeBackup(Database& db, const QString& file)
{
    const QString target = QFileInfo(file).absoluteFilePath();
    if (QFileInfo::exists(target)) throw DbError(QStringLiteral("the backup file %1 exists already; choose a new name").arg(target));
    if (!QDir().mkpath(QFileInfo(target).absolutePath()))
        throw DbError(QStringLiteral("cannot create the folder %1").arg(QFileInfo(target).absolutePath()));
    // VACUUM INTO accepts an empty file: made owner-only first, it stays so.
    createOwnerOnlyFile(target);
    try {
        db.query(db.dialect().backupIntoStatement(), {target});
    } catch (...) {
        QFile::remove(target);
        throw;
    }
}

QString backupDatabase(Database& db, const User& actor, const QString& file)
{
    const Actor a = resolveActor(db, actor);
    requireAdmin(a, QStringLiteral("back up the database"));
    const QString target = QFileInfo(file).absoluteFilePath();
    if (QFileInfo::exists(target)) throw DbError(QStringLiteral("the backup file %1 exists already; choose a new name").arg(target));
    {
        WriteTransaction tx(db);
        appendAudit(db, a, QStringLiteral("database.backup"), QStringLiteral("database"),
                    QJsonObject{{"file", QFileInfo(target).fileName()}});
        tx.commit();
    }
    writeBackup(db, target);
    return target;
}

namespace {
bool moveAside(const QString& from, const QString& to)
{
    return !QFileInfo::exists(from) || QFile::rename(from, to);
}
}  // namespace

RestoreResult restoreDatabase(const QString& backupFile, const QString& targetPath)
{
    const QString backup = QFileInfo(backupFile).absoluteFilePath();
    const QString target = QFileInfo(targetPath).absoluteFilePath();
    if (!QFileInfo::exists(backup)) throw DbError(QStringLiteral("there is no backup file %1").arg(backup));
    if (backup == target) throw DbError(QStringLiteral("cannot restore %1 onto itself").arg(target));
    RestoreResult result;
    // Check a private copy, so the backup file itself is never written to.
    const QString stamp = QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMddTHHmmsszzzZ"));
    const QString incoming = target + QStringLiteral(".restoring-") + stamp;
    if (!QDir().mkpath(QFileInfo(target).absolutePath()))
        throw DbError(QStringLiteral("cannot create the folder %1").arg(QFileInfo(target).absolutePath()));
    createOwnerOnlyFile(incoming);
    {
        QFile in(backup), out(incoming);
        if (!in.open(QIODevice::ReadOnly) || !out.open(QIODevice::WriteOnly | QIODevice::Truncate))
            throw DbError(QStringLiteral("cannot copy %1: %2 %3").arg(backup, in.errorString(), out.errorString()));
        while (!in.atEnd()) {
            const QByteArray chunk = in.read(1 << 20);
            if (out.write(chunk) != chunk.size()) throw DbError(QStringLiteral("cannot write %1: %2").arg(incoming, out.errorString()));
        }
        if (!out.flush()) throw DbError(QStringLiteral("cannot write %1").arg(incoming));
    }
    try {
        OpenOptions o;
        o.create = false;
        o.migrate = false;
        o.sweepInterrupted = false;
        Database check(incoming, o);  // integrity and version checks happen here
        result.schemaVersion = check.schemaVersion();
        if (result.schemaVersion == 0) throw DbError(QStringLiteral("%1 is not a MicroSim database").arg(backup));
        check.query(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
    } catch (...) {
        QFile::remove(incoming);
        QFile::remove(incoming + QStringLiteral("-wal"));
        QFile::remove(incoming + QStringLiteral("-shm"));
        throw;
    }
    QFile::remove(incoming + QStringLiteral("-wal"));
    QFile::remove(incoming + QStringLiteral("-shm"));
    if (QFileInfo::exists(target)) {
        result.setAside = target + QStringLiteral(".before-restore-") + stamp;
        if (!moveAside(target, result.setAside) || !moveAside(target + QStringLiteral("-wal"), result.setAside + QStringLiteral("-wal")) ||
            !moveAside(target + QStringLiteral("-shm"), result.setAside + QStringLiteral("-shm")))
            throw DbError(QStringLiteral("cannot move %1 aside to %2; nothing was restored").arg(target, result.setAside));
    }
    if (!QFile::rename(incoming, target)) throw DbError(QStringLiteral("cannot move the restored copy into place at %1").arg(target));
    OpenOptions o;
    o.migrate = false;
    o.checkIntegrity = false;
    Database restored(target, o);
    WriteTransaction tx(restored);
    appendAudit(restored, Actor{0, Role::Admin, true}, QStringLiteral("database.restore"), QStringLiteral("database"),
                QJsonObject{{"file", QFileInfo(backup).fileName()}, {"schema_version", result.schemaVersion}});
    tx.commit();
    return result;
}

QStringList listBackups(const QString& dir)
{
    QStringList out;
    for (const QFileInfo& fi : QDir(dir).entryInfoList({QStringLiteral("*.sqlite")}, QDir::Files, QDir::Time))
        out << fi.absoluteFilePath();
    return out;
}

CheckReport checkDatabase(Database& db, std::chrono::milliseconds staleAfter)
{
    CheckReport r;
    r.path = db.path();
    r.integrity = db.integrityProblems();
    r.schemaVersion = db.schemaVersion();
    QSqlQuery q = db.query(QStringLiteral("PRAGMA foreign_key_check"));
    while (q.next())
        r.foreignKeys << QStringLiteral("%1 row %2 points at a missing %3 row").arg(q.value(0).toString(), q.value(1).toString(), q.value(2).toString());
    q.finish();
    if (r.schemaVersion >= 1) r.audit = verifyAuditChain(db);
    if (r.integrity.isEmpty() && r.schemaVersion >= attemptsSchemaVersion()) r.interruptedNow = sweepInterruptedAttempts(db, staleAfter);
    return r;
}

}  // namespace db
