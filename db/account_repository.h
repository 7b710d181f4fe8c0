#pragma once
// User accounts and cohorts. Passwords are stored only as Argon2id hashes
// (password_hash.h); no plaintext is ever written, logged or kept in an error.
#include "user.h"

#include <QDateTime>

#include <chrono>
#include <functional>
#include <optional>
#include <vector>

namespace db {

class Database;
struct Actor;

// Back-off after repeated failed logins: after `freeFailures` consecutive
// failures the account is locked for `firstLock`, each further failure doubles
// the lock, up to `maxLock`. A successful login resets the count.
struct LockoutPolicy {
    int freeFailures = 5;
    std::chrono::seconds firstLock{30};
    std::chrono::seconds maxLock{15 * 60};
};

enum class LoginStatus {
    Ok,
    BadCredentials,  // unknown name or wrong password (not told apart)
    LockedOut,       // too many failures; try again after lockedUntil (password not checked)
    Deactivated,     // right password, but an admin deactivated the account
};

struct LoginResult {
    LoginStatus status = LoginStatus::BadCredentials;
    std::optional<User> user;  // set when status == Ok
    QDateTime lockedUntil;     // UTC; valid when locked (also right after the failure that locked it)
    int failedLogins = 0;      // consecutive failures so far
};

struct LockoutState {
    int failedLogins = 0;
    QDateTime lockedUntil;  // UTC, invalid when not locked
    bool locked(const QDateTime& now) const { return lockedUntil.isValid() && now < lockedUntil; }
};

constexpr int kMinPasswordLength = 8;

class AccountRepository {
public:
    explicit AccountRepository(Database& db);

    int userCount();

    // First-start set-up: creates the first account, which must be an admin.
    // Refused (AccessDenied) once any account exists: then pass the acting admin.
    User createUser(const QString& name, const QString& displayName, Role role, const QString& password);
    // Admins only. `cohort` (created when new) is the trainee's cohort or one of
    // the supervisor's cohorts. Throws DbError when the name is taken or invalid,
    // or the password shorter than kMinPasswordLength.
    User createUser(const User& actor, const QString& name, const QString& displayName, Role role,
                    const QString& password, const QString& cohort = {});

    // The active user with that name and password, or nullopt (also when locked).
    std::optional<User> authenticate(const QString& name, const QString& password);
    // The same with the reason, for the login window (lockout countdown).
    LoginResult login(const QString& name, const QString& password);
    LockoutState lockoutState(const QString& name);

    // The user themself, with their current password.
    void changePassword(const User& actor, const QString& oldPassword, const QString& newPassword);
    // Admins only: sets another user's password and clears their lockout.
    void resetPassword(const User& actor, qint64 userId, const QString& newPassword);
    // Admins only; records are kept. The last active admin cannot be deactivated.
    void setActive(const User& actor, qint64 userId, bool active);

    // Admins: everyone; supervisors: themselves and the members of their
    // cohorts; trainees: themselves. Ordered by name.
    std::vector<User> listUsers(const User& actor);
    // nullopt when absent or not visible to the actor.
    std::optional<User> findUser(const User& actor, const QString& name);
    std::optional<User> userById(const User& actor, qint64 id);

    // Admins only. Creates the cohort when new. A trainee is in one cohort: adding
    // them to another moves them.
    void addToCohort(const User& actor, qint64 userId, const QString& cohort);
    void removeFromCohort(const User& actor, qint64 userId, const QString& cohort);
    // Admins: all cohorts; others: their own.
    QStringList cohorts(const User& actor);

    void setLockoutPolicy(const LockoutPolicy& p) { policy_ = p; }
    // Tests move time forward through this; defaults to the system clock (UTC).
    void setClock(std::function<QDateTime()> clock) { clock_ = std::move(clock); }

private:
    User insertUser(const Actor& actor, const QString& name, const QString& displayName, Role role,
                    const QString& password, const QString& cohort);
    void addToCohortInTx(const Actor& actor, qint64 userId, Role role, const QString& cohort);
    std::optional<User> loadUser(const QString& where, const QVariant& key);
    Database& db_;
    LockoutPolicy policy_;
    std::function<QDateTime()> clock_;
};

}  // namespace db
