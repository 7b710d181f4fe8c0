#include "access_control.h"

#include "database.h"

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

User User::localAdministrator()
{
    User u;
    u.id = 0;
    u.name = QStringLiteral("local-admin");
    u.displayName = QStringLiteral("Local administrator");
    u.role = Role::Admin;
    return u;
}

QString Actor::auditName() const
{
    if (system) return QStringLiteral("system");
    return local ? QStringLiteral("local-admin") : QStringLiteral("user:%1").arg(id);
}

Actor resolveActor(Database& db, const User& actor)
{
    if (actor.isLocalAdministrator()) return Actor{0, Role::Admin, true};
    QSqlQuery q = db.query(QStringLiteral("SELECT role, active FROM users WHERE id = ?"), {actor.id});
    if (!q.next()) throw AccessDenied(QStringLiteral("the acting user %1 does not exist").arg(actor.id));
    if (!q.value(1).toBool()) throw AccessDenied(QStringLiteral("the account '%1' is deactivated").arg(actor.name));
    Actor a{actor.id, Role::Trainee, false};
    parseRole(q.value(0).toString(), &a.role);
    return a;
}

void requireAdmin(const Actor& a, const QString& what)
{
    if (a.role != Role::Admin) throw AccessDenied(QStringLiteral("only an administrator may %1").arg(what));
}

bool supervises(Database& db, const Actor& a, qint64 userId)
{
    if (a.role != Role::Supervisor) return false;
    return db.scalar(QStringLiteral("SELECT COUNT(*) FROM cohort_members s JOIN cohort_members t ON s.cohort_id = t.cohort_id "
                                    "WHERE s.user_id = ? AND t.user_id = ?"),
                     {a.id, userId})
               .toInt() > 0;
}

bool canReadUser(Database& db, const Actor& a, qint64 userId)
{
    if (a.role == Role::Admin || a.id == userId) return true;
    return supervises(db, a, userId);
}

void requireReadUser(Database& db, const Actor& a, qint64 userId, const QString& what)
{
    if (!canReadUser(db, a, userId))
        throw AccessDenied(QStringLiteral("%1 may not %2 of user %3").arg(a.auditName(), what).arg(userId));
}

}  // namespace db
