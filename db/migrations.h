#pragma once
#include <QSqlDatabase>

namespace db {

// Numbered schema steps. newestSchemaVersion() is what this program writes.
int newestSchemaVersion();
// Reads the version recorded in schema_version (0 for an empty file).
int currentSchemaVersion(QSqlDatabase& db);
// Runs every step after the current one, each in its own transaction.
// Throws DbError for a database newer than the program (never touched then).
void migrate(QSqlDatabase& db, const QString& path);

}  // namespace db
