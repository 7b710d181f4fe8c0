#pragma once
// One SQLite database file. Each thread opens its own Database (its own named
// Qt SQL connection); the object is passed around, never a singleton.
#include <QSqlDatabase>
#include <QString>

#include <stdexcept>

namespace db {

class DbError : public std::runtime_error {
public:
    explicit DbError(const QString& message) : std::runtime_error(message.toStdString()), message_(message) {}
    const QString& message() const { return message_; }

private:
    QString message_;
};

class Database {
public:
    // Opens (creating when missing, readable by its owner only) and migrates to
    // the newest schema. Throws DbError with a clear message, e.g. when the file
    // was written by a newer MicroSim.
    explicit Database(const QString& path);
    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    QSqlDatabase& connection() { return db_; }
    const QString& path() const { return path_; }
    int schemaVersion() const;

    // The default file: <AppDataLocation>/microsim.sqlite
    static QString defaultPath();

private:
    QString path_;
    QString connectionName_;
    QSqlDatabase db_;
};

}  // namespace db
