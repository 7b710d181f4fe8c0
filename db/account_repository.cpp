#include "account_repository.h"

#include "database.h"
#include "password_hash.h"

#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>

namespace db {

QString roleName(Role r)
{
    switch (r) {
    case Role::Trainee: return QStringLiteral("trainee");
    case Role::Supervisor: return QStringLiteral("supervisor");
    case Role::Admin: return QStringLiteral("admin");
    }
    return {};
}

bool parseRole(const QString& name, Role* out)
{
    for (Role r : {Role::Trainee, Role::Supervisor, Role::Admin})
        if (name == roleName(r)) {
            *out = r;
            return true;
        }
    return false;
}

int AccountRepository::userCount()
{
    QSqlQuery q(db_.connection());
    if (!q.exec(QStringLiteral("SELECT COUNT(*) FROM users")) || !q.next())
        throw DbError(QStringLiteral("cannot count users: %1").arg(q.lastError().text()));
    return q.value(0).toInt();
}

User AccountRepository::createUser(const QString& name, const QString& displayName, Role role, const QString& password)
{
    if (name.trimmed().isEmpty()) throw DbError(QStringLiteral("a user name must not be empty"));
    if (password.isEmpty()) throw DbError(QStringLiteral("a password must not be empty"));
    QSqlQuery q(db_.connection());
    q.prepare(QStringLiteral("INSERT INTO users (name, display_name, role, password_hash, active, created_at) "
                             "VALUES (?, ?, ?, ?, 1, strftime('%Y-%m-%dT%H:%M:%fZ','now'))"));
    q.addBindValue(name.trimmed());
    q.addBindValue(displayName.isEmpty() ? name.trimmed() : displayName);
    q.addBindValue(roleName(role));
    q.addBindValue(QString::fromLatin1(hashPassword(password)));
    if (!q.exec()) throw DbError(QStringLiteral("cannot create user '%1': %2").arg(name, q.lastError().text()));
    return User{q.lastInsertId().toLongLong(), name.trimmed(), displayName.isEmpty() ? name.trimmed() : displayName, role, true};
}

std::optional<User> AccountRepository::authenticate(const QString& name, const QString& password)
{
    QSqlQuery q(db_.connection());
    q.prepare(QStringLiteral("SELECT id, name, display_name, role, password_hash, active FROM users WHERE name = ?"));
    q.addBindValue(name.trimmed());
    if (!q.exec()) throw DbError(QStringLiteral("cannot read users: %1").arg(q.lastError().text()));
    if (!q.next() || !q.value(5).toBool()) return std::nullopt;
    if (!verifyPassword(q.value(4).toString().toLatin1(), password)) return std::nullopt;
    User u{q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(), Role::Trainee, true};
    parseRole(q.value(3).toString(), &u.role);
    return u;
}

}  // namespace db
