#include "migrations.h"

#include "database.h"

#include <QSqlError>
#include <QSqlQuery>
#include <QStringList>
#include <QVariant>

#include <functional>
#include <vector>

namespace db {

namespace {

void exec(QSqlDatabase& db, const QString& sql)
{
    QSqlQuery q(db);
    if (!q.exec(sql)) throw DbError(QStringLiteral("schema step failed: %1 (%2)").arg(q.lastError().text(), sql.left(80)));
}

// Step 1: version bookkeeping and user accounts.
void migrateTo1(QSqlDatabase& db)
{
    exec(db, QStringLiteral("CREATE TABLE schema_version (version INTEGER NOT NULL, applied_at TEXT NOT NULL)"));
    exec(db, QStringLiteral(
        "CREATE TABLE users ("
        " id INTEGER PRIMARY KEY,"
        " name TEXT NOT NULL UNIQUE,"
        " display_name TEXT NOT NULL,"
        " role TEXT NOT NULL CHECK (role IN ('trainee','supervisor','admin')),"
        " password_hash TEXT NOT NULL,"
        " active INTEGER NOT NULL DEFAULT 1,"
        " created_at TEXT NOT NULL)"));
}

const std::vector<std::function<void(QSqlDatabase&)>>& steps()
{
    static const std::vector<std::function<void(QSqlDatabase&)>> s{migrateTo1};
    return s;
}

}  // namespace

int newestSchemaVersion() { return int(steps().size()); }

int currentSchemaVersion(QSqlDatabase& db)
{
    if (!db.tables().contains(QStringLiteral("schema_version"))) return 0;
    QSqlQuery q(db);
    if (!q.exec(QStringLiteral("SELECT MAX(version) FROM schema_version")) || !q.next())
        throw DbError(QStringLiteral("cannot read schema_version: %1").arg(q.lastError().text()));
    return q.value(0).toInt();
}

void migrate(QSqlDatabase& db, const QString& path)
{
    const int current = currentSchemaVersion(db);
    const int newest = newestSchemaVersion();
    if (current > newest)
        throw DbError(QStringLiteral("%1 has schema version %2, newer than this MicroSim understands (%3); "
                                     "it was left untouched. Use a newer MicroSim.")
                          .arg(path).arg(current).arg(newest));
    for (int v = current + 1; v <= newest; ++v) {
        if (!db.transaction()) throw DbError(QStringLiteral("cannot begin migration %1: %2").arg(v).arg(db.lastError().text()));
        try {
            steps()[std::size_t(v - 1)](db);
            QSqlQuery q(db);
            q.prepare(QStringLiteral("INSERT INTO schema_version (version, applied_at) VALUES (?, strftime('%Y-%m-%dT%H:%M:%fZ','now'))"));
            q.addBindValue(v);
            if (!q.exec()) throw DbError(q.lastError().text());
        } catch (...) {
            db.rollback();
            throw;
        }
        if (!db.commit()) throw DbError(QStringLiteral("cannot commit migration %1: %2").arg(v).arg(db.lastError().text()));
    }
}

}  // namespace db
