#pragma once
// Shared helpers for the db tests: accounts made quickly, files read raw.
#include <db/account_repository.h>
#include <db/database.h>

#include <QFile>
#include <QTemporaryDir>

namespace dbtest {

inline QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Everything SQLite may hold for `path`: the file, its WAL and shared memory.
inline QByteArray readWithSidecars(const QString& path)
{
    return readAll(path) + readAll(path + QStringLiteral("-wal")) + readAll(path + QStringLiteral("-shm"));
}

struct Population {
    db::User admin, trainee, otherTrainee, supervisor, otherSupervisor;
};

// admin; cohort "A": trainee, supervisor; cohort "B": otherTrainee, otherSupervisor.
inline Population populate(db::Database& d)
{
    db::AccountRepository acc(d);
    Population p;
    p.admin = acc.createUser(QStringLiteral("root"), QStringLiteral("Root Admin"), db::Role::Admin, QStringLiteral("admin-pass-1"));
    p.trainee = acc.createUser(p.admin, QStringLiteral("tina"), QStringLiteral("Tina Trainee"), db::Role::Trainee,
                               QStringLiteral("tina-pass-1"), QStringLiteral("A"));
    p.otherTrainee = acc.createUser(p.admin, QStringLiteral("otto"), QStringLiteral("Otto Other"), db::Role::Trainee,
                                    QStringLiteral("otto-pass-1"), QStringLiteral("B"));
    p.supervisor = acc.createUser(p.admin, QStringLiteral("sam"), QStringLiteral("Sam Supervisor"), db::Role::Supervisor,
                                  QStringLiteral("sam-pass-1"), QStringLiteral("A"));
    p.otherSupervisor = acc.createUser(p.admin, QStringLiteral("sue"), QStringLiteral("Sue Elsewhere"), db::Role::Supervisor,
                                       QStringLiteral("sue-pass-1"), QStringLiteral("B"));
    return p;
}

// Writes a populated database to `path` (which must not exist), copied from one
// built once per test process: the Argon2id hashes cost ~0.1-0.5 s each.
inline Population populatedCopy(const QString& path)
{
    static QTemporaryDir dir;
    static QString golden;
    static Population p;
    if (golden.isEmpty()) {
        golden = dir.filePath(QStringLiteral("golden.sqlite"));
        db::Database d(golden);
        p = populate(d);
    }  // closing the last connection folds the WAL into the file
    QFile::copy(golden, path);
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    return p;
}

}  // namespace dbtest
