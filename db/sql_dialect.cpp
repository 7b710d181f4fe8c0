#include "sql_dialect.h"

namespace db {

QStringList SqlDialect::appendOnlyGuard(const QString& table) const
{
    // SQLite form. PostgreSQL: a plpgsql function raising an exception and
    // BEFORE UPDATE OR DELETE ... FOR EACH ROW EXECUTE FUNCTION, or REVOKE.
    return {QStringLiteral("CREATE TRIGGER %1_no_update BEFORE UPDATE ON %1 "
                           "BEGIN SELECT RAISE(ABORT, '%1 is append-only'); END")
                .arg(table),
            QStringLiteral("CREATE TRIGGER %1_no_delete BEFORE DELETE ON %1 "
                           "BEGIN SELECT RAISE(ABORT, '%1 is append-only'); END")
                .arg(table)};
}

QString SqlDialect::backupIntoStatement() const { return QStringLiteral("VACUUM INTO ?"); }

QString SqlDialect::expand(QString sql) const
{
    sql.replace(QLatin1String("${ID}"), idPrimaryKey);
    sql.replace(QLatin1String("${BLOB}"), blobType);
    return sql;
}

const SqlDialect& sqliteDialect()
{
    static const SqlDialect d{
        QStringLiteral("QSQLITE"),
        // AUTOINCREMENT: ids of deleted rows are never reused, so an audit entry
        // naming user:17 never points at a later account.
        QStringLiteral("INTEGER PRIMARY KEY AUTOINCREMENT"),
        QStringLiteral("BLOB"),
        // IMMEDIATE takes the write lock at BEGIN, so two writers wait on the busy
        // timeout instead of deadlocking on a read-to-write upgrade.
        QStringLiteral("BEGIN IMMEDIATE"),
        // FULL syncs the WAL on every commit: what was committed survives a power
        // cut. secure_delete overwrites deleted rows, so a deleted trainee's data
        // does not linger in free pages of the file.
        {QStringLiteral("PRAGMA foreign_keys=ON"), QStringLiteral("PRAGMA busy_timeout=10000"),
         QStringLiteral("PRAGMA synchronous=FULL"), QStringLiteral("PRAGMA secure_delete=ON")},
        {QStringLiteral("PRAGMA journal_mode=WAL")},
    };
    return d;
}

}  // namespace db
