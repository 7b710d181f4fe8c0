#include "account_repository.h"

#include "access_control.h"
#include "audit_log.h"
#include "database.h"
#include "password_hash.h"

#include <QRegularExpression>

#include <algorithm>

namespace db {

namespace {

void validateName(const QString& name)
{
    static const QRegularExpression ok(QStringLiteral("^[A-Za-z0-9._@-]{1,64}$"));
    if (!ok.match(name).hasMatch())
        throw DbError(QStringLiteral("a user name is 1 to 64 letters, digits or . _ @ - (got '%1')").arg(name));
}

void validatePassword(const QString& password)
{
    if (password.size() < kMinPasswordLength)
        throw DbError(QStringLiteral("a password needs at least %1 characters").arg(kMinPasswordLength));
}

const char* kUserColumns = "id, name, display_name, role, active, created_at";

}  // namespace

AccountRepository::AccountRepository(Database& db) : db_(db), clock_([] { return QDateTime::currentDateTimeUtc(); }) {}

int AccountRepository::userCount() { return db_.scalar(QStringLiteral("SELECT COUNT(*) FROM users")).toInt(); }

std::optional<User> AccountRepository::loadUser(const QString& where, const QVariant& key)
{
    QSqlQuery q = db_.query(QStringLiteral("SELECT %1 FROM users WHERE %2 = ?").arg(QLatin1String(kUserColumns), where), {key});
    if (!q.next()) return std::nullopt;
    User u;
    u.id = q.value(0).toLongLong();
    u.name = q.value(1).toString();
    u.displayName = q.value(2).toString();
    parseRole(q.value(3).toString(), &u.role);
    u.active = q.value(4).toBool();
    u.createdAt = q.value(5).toString();
    q.finish();
    QSqlQuery c = db_.query(QStringLiteral("SELECT c.name FROM cohorts c JOIN cohort_members m ON m.cohort_id = c.id "
                                           "WHERE m.user_id = ? ORDER BY c.name"),
                            {u.id});
    while (c.next()) u.cohorts << c.value(0).toString();
    return u;
}

User AccountRepository::createUser(const QString& name, const QString& displayName, Role role, const QString& password)
{
    if (userCount() > 0)
        throw AccessDenied(QStringLiteral("accounts exist already: only an administrator may create accounts"));
    if (role != Role::Admin) throw DbError(QStringLiteral("the first account must be an administrator"));
    return insertUser(Actor::systemActor(), name, displayName, role, password, {});
}

User AccountRepository::createUser(const User& actor, const QString& name, const QString& displayName, Role role,
                                   const QString& password, const QString& cohort)
{
    const Actor a = resolveActor(db_, actor);
    requireAdmin(a, QStringLiteral("create accounts"));
    return insertUser(a, name, displayName, role, password, cohort);
}

User AccountRepository::insertUser(const Actor& a, const QString& rawName, const QString& displayName, Role role,
                                   const QString& password, const QString& cohort)
{
    const QString name = rawName.trimmed();
    validateName(name);
    validatePassword(password);
    const QString hash = QString::fromLatin1(hashPassword(password));  // slow: before taking the write lock
    const QString now = utcNow();
    WriteTransaction tx(db_);
    // Checked again under the write lock: two set-up dialogs racing make one admin.
    if (a.system && db_.scalar(QStringLiteral("SELECT COUNT(*) FROM users")).toInt() > 0)
        throw AccessDenied(QStringLiteral("accounts exist already: only an administrator may create accounts"));
    if (db_.scalar(QStringLiteral("SELECT COUNT(*) FROM users WHERE name = ?"), {name}).toInt() > 0)
        throw DbError(QStringLiteral("the user name '%1' is taken").arg(name));
    QSqlQuery q = db_.query(QStringLiteral("INSERT INTO users (name, display_name, role, password_hash, active, created_at, "
                                           "failed_logins, password_changed_at) VALUES (?, ?, ?, ?, 1, ?, 0, ?) RETURNING id"),
                            {name, displayName.trimmed().isEmpty() ? name : displayName.trimmed(), roleName(role), hash, now, now});
    if (!q.next()) throw DbError(QStringLiteral("cannot create user '%1'").arg(name));
    const qint64 id = q.value(0).toLongLong();
    q.finish();
    appendAudit(db_, a, QStringLiteral("account.create"), QStringLiteral("user:%1").arg(id),
                QJsonObject{{"role", roleName(role)}});
    if (!cohort.isEmpty()) addToCohortInTx(a, id, role, cohort);
    tx.commit();
    return *loadUser(QStringLiteral("id"), id);
}

LockoutState AccountRepository::lockoutState(const QString& name)
{
    QSqlQuery q = db_.query(QStringLiteral("SELECT failed_logins, locked_until FROM users WHERE name = ?"), {name.trimmed()});
    LockoutState s;
    if (!q.next()) return s;
    s.failedLogins = q.value(0).toInt();
    if (!q.value(1).isNull()) s.lockedUntil = parseUtc(q.value(1).toString());
    return s;
}

LoginResult AccountRepository::login(const QString& rawName, const QString& password)
{
    const QString name = rawName.trimmed();
    const QDateTime now = clock_();
    LoginResult r;
    QSqlQuery q = db_.query(QStringLiteral("SELECT id, password_hash, active, failed_logins, locked_until FROM users WHERE name = ?"),
                            {name});
    if (!q.next()) {
        // Spend the same time as a real check so the answer does not tell which names exist.
        static const QByteArray dummy = hashPassword(QStringLiteral("not-a-password"));
        verifyPassword(dummy, password);
        return r;
    }
    const qint64 id = q.value(0).toLongLong();
    const QByteArray stored = q.value(1).toString().toLatin1();
    const bool active = q.value(2).toBool();
    r.failedLogins = q.value(3).toInt();
    const QDateTime lockedUntil = q.value(4).isNull() ? QDateTime() : parseUtc(q.value(4).toString());
    q.finish();
    if (lockedUntil.isValid() && now < lockedUntil) {
        r.status = LoginStatus::LockedOut;
        r.lockedUntil = lockedUntil;
        return r;
    }
    const bool ok = verifyPassword(stored, password);
    WriteTransaction tx(db_);
    if (!ok) {
        const int failures = db_.scalar(QStringLiteral("UPDATE users SET failed_logins = failed_logins + 1 WHERE id = ? "
                                                       "RETURNING failed_logins"),
                                        {id})
                                 .toInt();
        r.failedLogins = failures;
        if (failures >= policy_.freeFailures) {
            const int doublings = std::min(failures - policy_.freeFailures, 30);
            const qint64 secs = std::min<qint64>(qint64(policy_.firstLock.count()) << doublings, policy_.maxLock.count());
            r.lockedUntil = now.addSecs(secs);
            db_.query(QStringLiteral("UPDATE users SET locked_until = ? WHERE id = ?"), {utcText(r.lockedUntil), id});
            r.status = LoginStatus::LockedOut;
        }
        tx.commit();
        return r;
    }
    db_.query(QStringLiteral("UPDATE users SET failed_logins = 0, locked_until = NULL, last_login_at = ? WHERE id = ?"),
              {utcText(now), id});
    tx.commit();
    r.failedLogins = 0;
    if (!active) {
        r.status = LoginStatus::Deactivated;
        return r;
    }
    r.status = LoginStatus::Ok;
    r.user = loadUser(QStringLiteral("id"), id);
    return r;
}

std::optional<User> AccountRepository::authenticate(const QString& name, const QString& password)
{
    return login(name, password).user;
}

void AccountRepository::changePassword(const User& actor, const QString& oldPassword, const QString& newPassword)
{
    const Actor a = resolveActor(db_, actor);
    if (a.local) throw AccessDenied(QStringLiteral("the local administrator has no password; use resetPassword"));
    validatePassword(newPassword);
    const QByteArray stored = db_.scalar(QStringLiteral("SELECT password_hash FROM users WHERE id = ?"), {a.id}).toString().toLatin1();
    if (!verifyPassword(stored, oldPassword)) throw AccessDenied(QStringLiteral("the current password is wrong"));
    const QString hash = QString::fromLatin1(hashPassword(newPassword));
    WriteTransaction tx(db_);
    db_.query(QStringLiteral("UPDATE users SET password_hash = ?, password_changed_at = ? WHERE id = ?"), {hash, utcNow(), a.id});
    appendAudit(db_, a, QStringLiteral("account.password_change"), QStringLiteral("user:%1").arg(a.id));
    tx.commit();
}

void AccountRepository::resetPassword(const User& actor, qint64 userId, const QString& newPassword)
{
    const Actor a = resolveActor(db_, actor);
    requireAdmin(a, QStringLiteral("reset passwords"));
    validatePassword(newPassword);
    const QString hash = QString::fromLatin1(hashPassword(newPassword));
    WriteTransaction tx(db_);
    QSqlQuery q = db_.query(QStringLiteral("UPDATE users SET password_hash = ?, password_changed_at = ?, failed_logins = 0, "
                                           "locked_until = NULL WHERE id = ?"),
                            {hash, utcNow(), userId});
    if (q.numRowsAffected() != 1) throw DbError(QStringLiteral("there is no user %1").arg(userId));
    appendAudit(db_, a, QStringLiteral("account.password_reset"), QStringLiteral("user:%1").arg(userId));
    tx.commit();
}

void AccountRepository::setActive(const User& actor, qint64 userId, bool active)
{
    const Actor a = resolveActor(db_, actor);
    requireAdmin(a, QStringLiteral("activate or deactivate accounts"));
    WriteTransaction tx(db_);
    const QString role = db_.scalar(QStringLiteral("SELECT role FROM users WHERE id = ?"), {userId}).toString();
    if (role.isEmpty()) throw DbError(QStringLiteral("there is no user %1").arg(userId));
    if (!active && role == QLatin1String("admin") &&
        db_.scalar(QStringLiteral("SELECT COUNT(*) FROM users WHERE role = 'admin' AND active = 1 AND id <> ?"), {userId}).toInt() == 0)
        throw DbError(QStringLiteral("the last active administrator cannot be deactivated"));
    db_.query(QStringLiteral("UPDATE users SET active = ? WHERE id = ?"), {active ? 1 : 0, userId});
    appendAudit(db_, a, active ? QStringLiteral("account.activate") : QStringLiteral("account.deactivate"),
                QStringLiteral("user:%1").arg(userId));
    tx.commit();
}

std::vector<User> AccountRepository::listUsers(const User& actor)
{
    const Actor a = resolveActor(db_, actor);
    std::vector<qint64> ids;
    QSqlQuery q = db_.query(QStringLiteral("SELECT id FROM users ORDER BY name"));
    while (q.next()) ids.push_back(q.value(0).toLongLong());
    q.finish();
    std::vector<User> out;
    for (qint64 id : ids)
        if (canReadUser(db_, a, id)) out.push_back(*loadUser(QStringLiteral("id"), id));
    return out;
}

std::optional<User> AccountRepository::findUser(const User& actor, const QString& name)
{
    const Actor a = resolveActor(db_, actor);
    auto u = loadUser(QStringLiteral("name"), name.trimmed());
    if (!u || !canReadUser(db_, a, u->id)) return std::nullopt;
    return u;
}

std::optional<User> AccountRepository::userById(const User& actor, qint64 id)
{
    const Actor a = resolveActor(db_, actor);
    auto u = loadUser(QStringLiteral("id"), id);
    if (!u || !canReadUser(db_, a, u->id)) return std::nullopt;
    return u;
}

void AccountRepository::addToCohortInTx(const Actor& a, qint64 userId, Role role, const QString& rawCohort)
{
    const QString cohort = rawCohort.trimmed();
    if (cohort.isEmpty() || cohort.size() > 100) throw DbError(QStringLiteral("a cohort name is 1 to 100 characters"));
    QVariant cid = db_.scalar(QStringLiteral("SELECT id FROM cohorts WHERE name = ?"), {cohort});
    if (!cid.isValid()) {
        cid = db_.scalar(QStringLiteral("INSERT INTO cohorts (name, created_at) VALUES (?, ?) RETURNING id"), {cohort, utcNow()});
        appendAudit(db_, a, QStringLiteral("cohort.create"), QStringLiteral("cohort:%1").arg(cid.toLongLong()));
    }
    if (role == Role::Trainee) db_.query(QStringLiteral("DELETE FROM cohort_members WHERE user_id = ?"), {userId});
    if (db_.scalar(QStringLiteral("SELECT COUNT(*) FROM cohort_members WHERE cohort_id = ? AND user_id = ?"), {cid, userId}).toInt() == 0)
        db_.query(QStringLiteral("INSERT INTO cohort_members (cohort_id, user_id) VALUES (?, ?)"), {cid, userId});
    appendAudit(db_, a, QStringLiteral("cohort.add_member"), QStringLiteral("user:%1").arg(userId),
                QJsonObject{{"cohort", QStringLiteral("cohort:%1").arg(cid.toLongLong())}});
}

void AccountRepository::addToCohort(const User& actor, qint64 userId, const QString& cohort)
{
    const Actor a = resolveActor(db_, actor);
    requireAdmin(a, QStringLiteral("manage cohorts"));
    WriteTransaction tx(db_);
    Role role = Role::Trainee;
    const QString rn = db_.scalar(QStringLiteral("SELECT role FROM users WHERE id = ?"), {userId}).toString();
    if (!parseRole(rn, &role)) throw DbError(QStringLiteral("there is no user %1").arg(userId));
    addToCohortInTx(a, userId, role, cohort);
    tx.commit();
}

void AccountRepository::removeFromCohort(const User& actor, qint64 userId, const QString& cohort)
{
    const Actor a = resolveActor(db_, actor);
    requireAdmin(a, QStringLiteral("manage cohorts"));
    WriteTransaction tx(db_);
    const QVariant cid = db_.scalar(QStringLiteral("SELECT id FROM cohorts WHERE name = ?"), {cohort.trimmed()});
    if (!cid.isValid()) throw DbError(QStringLiteral("there is no cohort '%1'").arg(cohort));
    db_.query(QStringLiteral("DELETE FROM cohort_members WHERE cohort_id = ? AND user_id = ?"), {cid, userId});
    appendAudit(db_, a, QStringLiteral("cohort.remove_member"), QStringLiteral("user:%1").arg(userId),
                QJsonObject{{"cohort", QStringLiteral("cohort:%1").arg(cid.toLongLong())}});
    tx.commit();
}

QStringList AccountRepository::cohorts(const User& actor)
{
    const Actor a = resolveActor(db_, actor);
    QSqlQuery q = a.role == Role::Admin
                      ? db_.query(QStringLiteral("SELECT name FROM cohorts ORDER BY name"))
                      : db_.query(QStringLiteral("SELECT c.name FROM cohorts c JOIN cohort_members m ON m.cohort_id = c.id "
                                                 "WHERE m.user_id = ? ORDER BY c.name"),
                                  {a.id});
    QStringList out;
    while (q.next()) out << q.value(0).toString();
    return out;
}

}  // namespace db
