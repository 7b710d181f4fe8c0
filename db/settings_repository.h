#pragma once
// Workstation settings stored in the database (not personal data). Reading is
// open to the program before anyone logs in; changing is for admins, audited.
#include "user.h"

namespace db {

class Database;

class SettingsRepository {
public:
    explicit SettingsRepository(Database& db) : db_(db) {}

    QString value(const QString& key, const QString& fallback = {});
    void setValue(const User& actor, const QString& key, const QString& value);

    // The GUI locks itself after this many minutes without input (shared
    // workstations). Key "ui.idle_lock_minutes", default 10, 0 = never.
    int idleLockMinutes();
    void setIdleLockMinutes(const User& actor, int minutes);

private:
    Database& db_;
};

}  // namespace db
