#pragma once
// The append-only audit log. Each entry's hash is SHA-256 over the previous
// entry's hash and this entry's fields, so removing, editing or reordering any
// entry breaks the chain, and verifyAuditChain() (run by `db check`) says where.
// Entries name people only by id ("user:17"), never by name: deleting a trainee's
// data leaves no personal data behind in the log.
#include "access_control.h"

#include <QJsonObject>

#include <vector>

namespace db {

class Database;

struct AuditEntry {
    qint64 id = 0;
    QString at;       // ISO 8601 UTC
    QString actor;    // "user:17" or "local-admin"
    QString action;   // e.g. "account.create", "threshold.set", "trainee.delete"
    QString object;   // e.g. "user:23", "lesson:handling-basics", "attempt:5"
    QString details;  // compact JSON, no personal data
    QString prevHash;
    QString hash;
};

// Appends inside the caller's open write transaction (same commit as the change).
void appendAudit(Database& db, const Actor& actor, const QString& action, const QString& object,
                 const QJsonObject& details = {});

struct AuditChainReport {
    int entries = 0;
    QString head;  // hash of the newest entry: write it down elsewhere to detect a cut-off tail
    std::vector<QString> breaks;  // one line per broken link, naming the entry id
    bool ok() const { return breaks.empty(); }
};
AuditChainReport verifyAuditChain(Database& db);

// Admins only; oldest first.
std::vector<AuditEntry> listAudit(Database& db, const User& actor);

QString auditEntryHash(const AuditEntry& e);

}  // namespace db
