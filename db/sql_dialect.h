#pragma once
// Every difference between the SQL dialects MicroSim runs on lives here, so the
// schema steps and repositories stay standard SQL. Today only SQLite is wired;
// a PostgreSQL dialect fills the same fields (see docs/db.md).
#include <QString>
#include <QStringList>

namespace db {

struct SqlDialect {
    QString driver;            // Qt SQL driver name, e.g. "QSQLITE"
    QString idPrimaryKey;      // an auto-numbered 64-bit primary key column type
    QString blobType;          // binary column type
    QString beginWrite;        // starts a write transaction that takes the write lock up front
    QStringList sessionSetup;  // statements run on every new connection (before any write)
    QStringList fileSetup;     // statements that may change the file (after the version check)

    // Statements that make `table` append-only (updates and deletes abort).
    QStringList appendOnlyGuard(const QString& table) const;
    // Statement with one bound parameter (the target file) that writes a
    // consistent copy of the open database.
    QString backupIntoStatement() const;
    // Replaces ${ID} and ${BLOB} in a schema statement.
    QString expand(QString sql) const;
};

const SqlDialect& sqliteDialect();

}  // namespace db
