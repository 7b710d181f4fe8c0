#pragma once
#include <QString>
#include <QStringList>

namespace db {

enum class Role { Trainee, Supervisor, Admin };
QString roleName(Role r);                    // "trainee", "supervisor", "admin"
bool parseRole(const QString& name, Role* out);

struct User {
    qint64 id = 0;
    QString name;         // login name, unique
    QString displayName;
    Role role = Role::Trainee;
    bool active = true;
    QStringList cohorts;  // a trainee's cohort (at most one), a supervisor's cohorts
    QString createdAt;    // ISO 8601 UTC

    // The acting user of the command line: the local administrator of a file
    // it can open, as the sqlite3 shell would be (id 0, role admin, no row).
    static User localAdministrator();
    bool isLocalAdministrator() const { return id == 0 && role == Role::Admin; }
};

}  // namespace db
