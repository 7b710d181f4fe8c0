#pragma once
// Backup, restore and the checks behind `db check`.
#include "audit_log.h"

#include <chrono>

namespace db {

class Database;

// A consistent copy of the open database (VACUUM INTO), owner-only, written
// while other connections keep working. No access check: internal use
// (migration backups). The target must not exist.
void writeBackup(Database& db, const QString& file);

// Admins only (the admin menu, `db backup FILE`). The audit entry is written
// first, so the copy holds it too. Returns the absolute path written.
QString backupDatabase(Database& db, const User& actor, const QString& file);

struct RestoreResult {
    QString setAside;     // where the file that was replaced now lives; empty if there was none
    int schemaVersion = 0;  // of the restored copy, before any migration
};
// Replaces the database at targetPath with a copy of backupFile after checking
// the backup (integrity check, schema not newer than the program). The current
// file (with its -wal and -shm) is moved aside to <target>.before-restore-<time>,
// never overwritten or deleted, also when it is damaged. Every connection to
// targetPath must be closed (quit the GUI first). The restore is audited in the
// restored file. Throws DbError, IntegrityError, NewerSchemaError.
RestoreResult restoreDatabase(const QString& backupFile, const QString& targetPath);

// The *.sqlite files in `dir` (e.g. Database::backupDirFor(path)), newest first:
// what the GUI offers when the file fails its integrity check.
QStringList listBackups(const QString& dir);

struct CheckReport {
    QString path;
    int schemaVersion = 0;
    QStringList integrity;    // PRAGMA integrity_check problems
    QStringList foreignKeys;  // PRAGMA foreign_key_check rows
    AuditChainReport audit;
    int interruptedNow = 0;   // running attempts marked interrupted by this check
    bool ok() const { return integrity.isEmpty() && foreignKeys.isEmpty() && audit.ok(); }
};
CheckReport checkDatabase(Database& db, std::chrono::milliseconds staleAfter = std::chrono::milliseconds(5000));

}  // namespace db
