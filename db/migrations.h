#pragma once
// Numbered schema steps, recorded in schema_version. Step N moves a file from
// version N-1 to N inside one transaction. Steps are append-only: once released,
// a step is never edited; a change is a new step.
#include <QString>

namespace db {

class Database;

// What this program writes.
int newestSchemaVersion();
// The first version that has the attempts tables (the interrupted sweep needs them).
int attemptsSchemaVersion();
// The version recorded in schema_version (0 for an empty file).
int currentSchemaVersion(Database& db);
// One line per step, for docs and `db check`.
QString schemaStepTitle(int version);
// Runs every step after the current one up to `target`. Before the first step
// on a file that already holds data, writes a copy to backupDir and returns its
// path (empty when no backup was needed). The caller has refused newer files.
QString migrate(Database& db, int target, const QString& backupDir);

}  // namespace db
