#include "database.h"

#include "attempt_repository.h"
#include "migrations.h"

#include <QAtomicInt>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QStandardPaths>

namespace db {

namespace {
QString uniqueConnectionName()
{
    static QAtomicInt counter;
    return QStringLiteral("microsim-db-%1").arg(counter.fetchAndAddRelaxed(1));
}

bool looksDamaged(const QSqlError& e)
{
    // SQLITE_CORRUPT (11) and SQLITE_NOTADB (26), as the driver reports them.
    const QString code = e.nativeErrorCode();
    return code == QLatin1String("11") || code == QLatin1String("26") ||
           e.databaseText().contains(QLatin1String("malformed")) ||
           e.databaseText().contains(QLatin1String("not a database"));
}
}  // namespace

QString utcText(const QDateTime& t) { return t.toUTC().toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzzZ")); }
QString utcNow() { return utcText(QDateTime::currentDateTimeUtc()); }
QDateTime parseUtc(const QString& text)
{
    QDateTime t = QDateTime::fromString(text, Qt::ISODateWithMs);
    t.setTimeSpec(Qt::UTC);
    return t;
}

void createOwnerOnlyFile(const QString& path)
{
    QFile f(path);
    // Created with mode 0600 (not chmod-ed afterwards), so no byte of the file is
    // ever readable by others; SQLite gives -wal and -shm the same mode.
    if (!f.open(QIODevice::WriteOnly | QIODevice::NewOnly, QFileDevice::ReadOwner | QFileDevice::WriteOwner))
        throw DbError(QStringLiteral("cannot create %1: %2").arg(path, f.errorString()));
    if (!f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner))  // in case the umask took more
        throw DbError(QStringLiteral("cannot make %1 owner-only: %2").arg(path, f.errorString()));
}

Database::Database(const QString& path, const OpenOptions& options)
    : path_(QFileInfo(path).absoluteFilePath()), connectionName_(uniqueConnectionName()), dialect_(&sqliteDialect())
{
    const QFileInfo fi(path_);
    if (!fi.absoluteDir().exists()) {
        if (!options.create) throw DbError(QStringLiteral("there is no database at %1").arg(path_));
        if (!QDir().mkpath(fi.absolutePath()))
            throw DbError(QStringLiteral("cannot create the folder %1").arg(fi.absolutePath()));
        QFile::setPermissions(fi.absolutePath(), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    }
    if (!fi.exists()) {
        if (!options.create) throw DbError(QStringLiteral("there is no database at %1").arg(path_));
        createOwnerOnlyFile(path_);
    }
    openConnection();
    try {
        for (const QString& s : dialect_->sessionSetup) query(s);
        if (options.checkIntegrity) {
            const QStringList problems = integrityProblems();
            if (!problems.isEmpty())
                throw IntegrityError(QStringLiteral("%1 is damaged (integrity check: %2). It was left untouched; "
                                                    "restore it from a backup.")
                                         .arg(path_, problems.first()),
                                     problems);
        }
        // Read the version before anything may write: a newer file stays untouched.
        const int current = currentSchemaVersion(*this);
        if (current > newestSchemaVersion())
            throw NewerSchemaError(QStringLiteral("%1 has schema version %2, newer than this MicroSim understands (%3); "
                                                  "it was left untouched. Use a newer MicroSim.")
                                       .arg(path_)
                                       .arg(current)
                                       .arg(newestSchemaVersion()),
                                   current, newestSchemaVersion());
        for (const QString& s : dialect_->fileSetup) query(s);
        if (options.migrate)
            migrationBackup_ = migrate(*this, options.targetVersion < 0 ? newestSchemaVersion() : options.targetVersion,
                                       options.backupDir.isEmpty() ? backupDirFor(path_) : options.backupDir);
        if (options.sweepInterrupted && schemaVersion() >= attemptsSchemaVersion())
            sweptAtOpen_ = sweepInterruptedAttempts(*this, options.staleAfter);
    } catch (...) {
        db_.close();
        db_ = QSqlDatabase();
        QSqlDatabase::removeDatabase(connectionName_);
        throw;
    }
}

void Database::openConnection()
{
    db_ = QSqlDatabase::addDatabase(dialect_->driver, connectionName_);
    db_.setDatabaseName(path_);
    db_.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=10000"));
    if (!db_.open()) {
        const QString err = db_.lastError().text();
        db_ = QSqlDatabase();
        QSqlDatabase::removeDatabase(connectionName_);
        throw DbError(QStringLiteral("cannot open %1: %2").arg(path_, err));
    }
}

Database::~Database()
{
    db_.close();
    db_ = QSqlDatabase();
    QSqlDatabase::removeDatabase(connectionName_);
}

int Database::schemaVersion() { return currentSchemaVersion(*this); }

QSqlQuery Database::query(const QString& sql, const QVariantList& params)
{
    QSqlQuery q(db_);
    if (!q.prepare(sql)) {
        if (looksDamaged(q.lastError()))
            throw IntegrityError(QStringLiteral("%1 is damaged or not a MicroSim database (%2). It was left untouched; "
                                                "restore it from a backup.")
                                     .arg(path_, q.lastError().text()),
                                 {q.lastError().text()});
        throw DbError(QStringLiteral("cannot prepare \"%1\": %2").arg(sql.left(120), q.lastError().text()));
    }
    for (const QVariant& p : params) q.addBindValue(p);
    if (!q.exec()) {
        if (looksDamaged(q.lastError()))
            throw IntegrityError(QStringLiteral("%1 is damaged (%2). It was left untouched; restore it from a backup.")
                                     .arg(path_, q.lastError().text()),
                                 {q.lastError().text()});
        throw DbError(QStringLiteral("\"%1\" failed: %2").arg(sql.left(120), q.lastError().text()));
    }
    return q;
}

QVariant Database::scalar(const QString& sql, const QVariantList& params)
{
    QSqlQuery q = query(sql, params);
    return q.next() ? q.value(0) : QVariant();
}

QStringList Database::integrityProblems()
{
    QSqlQuery q(db_);
    if (!q.prepare(QStringLiteral("PRAGMA integrity_check")) || !q.exec()) return {q.lastError().text()};
    QStringList problems;
    while (q.next()) {
        const QString row = q.value(0).toString();
        if (row != QLatin1String("ok")) problems << row;
    }
    if (q.lastError().isValid()) problems << q.lastError().text();
    return problems;
}

QString Database::defaultPath()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/microsim.sqlite");
}

QString Database::backupDirFor(const QString& path) { return QFileInfo(path).absolutePath() + QStringLiteral("/backups"); }

WriteTransaction::WriteTransaction(Database& db) : db_(db) { db_.query(db_.dialect().beginWrite); }

WriteTransaction::~WriteTransaction()
{
    if (!open_) return;
    QSqlQuery q(db_.connection());
    q.exec(QStringLiteral("ROLLBACK"));
}

void WriteTransaction::commit()
{
    db_.query(QStringLiteral("COMMIT"));
    open_ = false;
}

}  // namespace db
