#pragma once
#include "user.h"

#include <optional>

namespace db {

class Database;

// User accounts. Passwords are stored only as Argon2id hashes.
class AccountRepository {
public:
    explicit AccountRepository(Database& db) : db_(db) {}

    int userCount();
    // Throws DbError when the name is taken or empty.
    User createUser(const QString& name, const QString& displayName, Role role, const QString& password);
    // The active user with that name and password, or nullopt.
    std::optional<User> authenticate(const QString& name, const QString& password);

private:
    Database& db_;
};

}  // namespace db
