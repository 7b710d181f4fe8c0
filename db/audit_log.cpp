#include "audit_log.h"

#include "database.h"

#include <QCryptographicHash>
#include <QJsonDocument>

namespace db {

namespace {
const QString kGenesis(64, QLatin1Char('0'));
}

QString auditEntryHash(const AuditEntry& e)
{
    // Unit separators keep field boundaries unambiguous.
    const QString canonical = QStringList{e.prevHash, e.at, e.actor, e.action, e.object, e.details}.join(QChar(0x1f));
    return QString::fromLatin1(QCryptographicHash::hash(canonical.toUtf8(), QCryptographicHash::Sha256).toHex());
}

void appendAudit(Database& db, const Actor& actor, const QString& action, const QString& object, const QJsonObject& details)
{
    AuditEntry e;
    const QVariant last = db.scalar(QStringLiteral("SELECT hash FROM audit_log ORDER BY id DESC LIMIT 1"));
    e.prevHash = last.isValid() ? last.toString() : kGenesis;
    e.at = utcNow();
    e.actor = actor.auditName();
    e.action = action;
    e.object = object;
    e.details = QString::fromUtf8(QJsonDocument(details).toJson(QJsonDocument::Compact));
    e.hash = auditEntryHash(e);
    db.query(QStringLiteral("INSERT INTO audit_log (at, actor, action, object, details, prev_hash, hash) VALUES (?, ?, ?, ?, ?, ?, ?)"),
             {e.at, e.actor, e.action, e.object, e.details, e.prevHash, e.hash});
}

namespace {
std::vector<AuditEntry> readAll(Database& db)
{
    std::vector<AuditEntry> out;
    QSqlQuery q = db.query(QStringLiteral("SELECT id, at, actor, action, object, details, prev_hash, hash FROM audit_log ORDER BY id"));
    while (q.next())
        out.push_back(AuditEntry{q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(), q.value(3).toString(),
                                 q.value(4).toString(), q.value(5).toString(), q.value(6).toString(), q.value(7).toString()});
    return out;
}
}  // namespace

AuditChainReport verifyAuditChain(Database& db)
{
    AuditChainReport r;
    QString expectedPrev = kGenesis;
    for (const AuditEntry& e : readAll(db)) {
        ++r.entries;
        if (e.prevHash != expectedPrev)
            r.breaks.push_back(QStringLiteral("audit entry %1 does not follow the entry before it "
                                              "(an entry was removed, inserted or reordered)")
                                   .arg(e.id));
        if (auditEntryHash(e) != e.hash)
            r.breaks.push_back(QStringLiteral("audit entry %1 was changed after it was written (hash mismatch)").arg(e.id));
        expectedPrev = e.hash;
    }
    r.head = expectedPrev;
    return r;
}

std::vector<AuditEntry> listAudit(Database& db, const User& actor)
{
    requireAdmin(resolveActor(db, actor), QStringLiteral("read the audit log"));
    return readAll(db);
}

}  // namespace db
