#pragma once
// Exceptions thrown by the data layer. Every message is meant for a person:
// it names the file, the object and what to do.
#include <QString>
#include <QStringList>

#include <stdexcept>

namespace db {

class DbError : public std::runtime_error {
public:
    explicit DbError(const QString& message) : std::runtime_error(message.toStdString()), message_(message) {}
    const QString& message() const { return message_; }

private:
    QString message_;
};

// The acting user may not do this (wrong role, not their record, inactive).
class AccessDenied : public DbError {
public:
    using DbError::DbError;
};

// The file was written by a newer MicroSim; it was not modified.
class NewerSchemaError : public DbError {
public:
    NewerSchemaError(const QString& message, int fileVersion, int programVersion)
        : DbError(message), fileVersion_(fileVersion), programVersion_(programVersion) {}
    int fileVersion() const { return fileVersion_; }
    int programVersion() const { return programVersion_; }

private:
    int fileVersion_;
    int programVersion_;
};

// PRAGMA integrity_check failed or the file is not a database at all. The
// damaged file is left as it is; offer restoreDatabase() from a backup.
class IntegrityError : public DbError {
public:
    IntegrityError(const QString& message, QStringList problems) : DbError(message), problems_(std::move(problems)) {}
    const QStringList& problems() const { return problems_; }

private:
    QStringList problems_;
};

}  // namespace db
