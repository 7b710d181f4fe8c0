#pragma once
#include <QString>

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
};

}  // namespace db
