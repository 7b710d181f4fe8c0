#pragma once
// Who may do what, decided in the data layer. Every repository call takes the
// acting user; the role and the active flag are re-read from the file on each
// call, so a stale or hand-made User object gains nothing.
//
//   accounts, cohorts, settings, thresholds, audit log, deletion: admins only
//   a user's attempts, metrics, events, recordings, export:
//       the user, a supervisor of one of the user's cohorts, an admin
//   recording an attempt: the user it belongs to, or an admin
//   invalidating an attempt: a supervisor of the user's cohort, an admin
#include "user.h"

namespace db {

class Database;

struct Actor {
    qint64 id = 0;
    Role role = Role::Trainee;
    bool local = false;   // the command line's local administrator
    bool system = false;  // the program itself (interrupted sweep)
    QString auditName() const;  // "user:17", "local-admin", "system": no personal data in the audit log
    static Actor systemActor() { return Actor{0, Role::Admin, true, true}; }
};

// Throws AccessDenied when the user is unknown or deactivated.
Actor resolveActor(Database& db, const User& actor);
void requireAdmin(const Actor& a, const QString& what);
// Whether `a` may read the records of user `userId`.
bool canReadUser(Database& db, const Actor& a, qint64 userId);
void requireReadUser(Database& db, const Actor& a, qint64 userId, const QString& what);
// Whether `a` supervises a cohort that user `userId` belongs to.
bool supervises(Database& db, const Actor& a, qint64 userId);

}  // namespace db
