#pragma once
// One SQLite database file seen through one connection. Each thread opens its
// own Database (its own named Qt SQL connection: Qt SQL connections must stay
// on the thread that made them); the object is passed around, never a singleton.
#include "errors.h"
#include "sql_dialect.h"

#include <QDateTime>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QString>
#include <QVariantList>

#include <chrono>

namespace db {

struct OpenOptions {
    bool create = true;          // create a missing file (owner-only); otherwise DbError
    bool migrate = true;         // run the schema steps up to targetVersion
    int targetVersion = -1;      // -1: newest. Tests build old files with this.
    bool checkIntegrity = true;  // PRAGMA integrity_check at open, IntegrityError on failure
    bool sweepInterrupted = true;  // mark stale `running` attempts `interrupted`
    std::chrono::milliseconds staleAfter{5000};  // heartbeat age that counts as a crash
    QString backupDir;           // migration backups; empty: backupDirFor(path)
};

class Database {
public:
    // Opens (creating when missing, readable by its owner only), checks, and
    // migrates. Throws NewerSchemaError for a file written by a newer MicroSim
    // (untouched), IntegrityError for a damaged file (untouched), DbError else.
    explicit Database(const QString& path, const OpenOptions& options = {});
    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    QSqlDatabase& connection() { return db_; }
    const QString& path() const { return path_; }
    const SqlDialect& dialect() const { return *dialect_; }
    int schemaVersion();
    // The copy taken before this open migrated the file; empty when none was needed.
    const QString& migrationBackup() const { return migrationBackup_; }
    // Attempts marked interrupted while opening.
    int sweptAtOpen() const { return sweptAtOpen_; }

    // Prepares, binds in order and executes; throws DbError naming `sql`.
    QSqlQuery query(const QString& sql, const QVariantList& params = {});
    // The first column of the first row (invalid QVariant when no row).
    QVariant scalar(const QString& sql, const QVariantList& params = {});

    // PRAGMA integrity_check; empty when the file is sound.
    QStringList integrityProblems();

    // <AppDataLocation>/microsim.sqlite (the user's data directory).
    static QString defaultPath();
    // <folder of path>/backups
    static QString backupDirFor(const QString& path);

private:
    void openConnection();
    QString path_;
    QString connectionName_;
    QSqlDatabase db_;
    const SqlDialect* dialect_;
    QString migrationBackup_;
    int sweptAtOpen_ = 0;
};

// A write transaction (BEGIN IMMEDIATE on SQLite). Rolls back unless commit()
// ran. Every multi-row change in the data layer runs inside one.
class WriteTransaction {
public:
    explicit WriteTransaction(Database& db);
    ~WriteTransaction();
    WriteTransaction(const WriteTransaction&) = delete;
    WriteTransaction& operator=(const WriteTransaction&) = delete;
    void commit();

private:
    Database& db_;
    bool open_ = true;
};

// ISO 8601 UTC with milliseconds, fixed width ("2026-12-13T00:35:12.123Z"),
// so text order is time order in every dialect.
QString utcText(const QDateTime& t);
QString utcNow();
QDateTime parseUtc(const QString& text);

// A QString bound as text even when null (Qt binds a null QString as SQL NULL).
inline QString text(const QString& s) { return s.isNull() ? QStringLiteral("") : s; }

// Creates an empty file readable and writable by its owner only (0600).
void createOwnerOnlyFile(const QString& path);

}  // namespace db
