#include "database.h"

#include "migrations.h"

#include <QAtomicInt>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>

namespace db {

namespace {
QString uniqueConnectionName()
{
    static QAtomicInt counter;
    return QStringLiteral("microsim-db-%1").arg(counter.fetchAndAddRelaxed(1));
}

void pragma(QSqlDatabase& db, const QString& sql)
{
    QSqlQuery q(db);
    if (!q.exec(sql)) throw DbError(QStringLiteral("%1 failed: %2").arg(sql, q.lastError().text()));
}
}  // namespace

Database::Database(const QString& path) : path_(path), connectionName_(uniqueConnectionName())
{
    const QFileInfo fi(path);
    if (!fi.absoluteDir().exists() && !QDir().mkpath(fi.absolutePath()))
        throw DbError(QStringLiteral("cannot create the folder %1").arg(fi.absolutePath()));
    const bool created = !fi.exists();
    if (created) {
        // Create the file ourselves first so it is owner-only from its first byte.
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly)) throw DbError(QStringLiteral("cannot create %1: %2").arg(path, f.errorString()));
        f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    }
    db_ = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), connectionName_);
    db_.setDatabaseName(path);
    db_.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=5000"));
    if (!db_.open()) throw DbError(QStringLiteral("cannot open %1: %2").arg(path, db_.lastError().text()));
    pragma(db_, QStringLiteral("PRAGMA journal_mode=WAL"));
    pragma(db_, QStringLiteral("PRAGMA foreign_keys=ON"));
    migrate(db_, path);
}

Database::~Database()
{
    db_.close();
    db_ = QSqlDatabase();
    QSqlDatabase::removeDatabase(connectionName_);
}

int Database::schemaVersion() const { return currentSchemaVersion(const_cast<QSqlDatabase&>(db_)); }

QString Database::defaultPath()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/microsim.sqlite");
}

}  // namespace db
