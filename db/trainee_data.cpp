#include "trainee_data.h"

#include "access_control.h"
#include "account_repository.h"
#include "attempt_repository.h"
#include "audit_log.h"
#include "database.h"

#include <QJsonArray>

namespace db {

QJsonObject exportTraineeData(Database& db, const User& actor, qint64 userId)
{
    const Actor a = resolveActor(db, actor);
    requireReadUser(db, a, userId, QStringLiteral("export the data"));
    // One transaction: the export is a consistent snapshot and its audit entry
    // commits with it.
    WriteTransaction tx(db);
    AccountRepository accounts(db);
    AttemptRepository attempts(db);
    const std::optional<User> u = accounts.userById(actor, userId);
    if (!u) throw DbError(QStringLiteral("there is no user %1").arg(userId));
    QJsonObject doc;
    doc.insert(QStringLiteral("format_version"), 1);
    doc.insert(QStringLiteral("exported_at"), utcNow());
    doc.insert(QStringLiteral("user"), QJsonObject{{"id", u->id},
                                                   {"name", u->name},
                                                   {"display_name", u->displayName},
                                                   {"role", roleName(u->role)},
                                                   {"active", u->active},
                                                   {"created_at", u->createdAt},
                                                   {"cohorts", QJsonArray::fromStringList(u->cohorts)}});
    QJsonArray list;
    for (const AttemptSummary& s : attempts.list(actor, userId)) {
        QJsonObject o{{"id", s.id},
                      {"lesson", s.lessonId.isEmpty() ? QJsonValue() : QJsonValue(s.lessonId)},
                      {"lesson_version", s.lessonVersion},
                      {"lesson_content_hash", s.lessonContentHash},
                      {"scene", s.sceneName.isEmpty() ? QJsonValue() : QJsonValue(s.sceneName)},
                      {"scene_hash", s.sceneHash},
                      {"program_version", s.programVersion},
                      {"simcore_version", s.simcoreVersion},
                      {"started_at", s.startedAt},
                      {"ended_at", s.endedAt},
                      {"state", stateName(s.state)},
                      {"score", s.score ? QJsonValue(*s.score) : QJsonValue()},
                      {"passed", s.passed ? QJsonValue(*s.passed) : QJsonValue()},
                      {"valid", s.valid},
                      {"invalid_reasons", QJsonArray::fromStringList(s.invalidReasons)},
                      {"threshold_min_score", s.thresholdMinScore ? QJsonValue(*s.thresholdMinScore) : QJsonValue()},
                      {"threshold_version", s.thresholdVersion}};
        QJsonArray metrics, events, chunks;
        for (const auto& m : attempts.metrics(actor, s.id))
            metrics.append(QJsonObject{{"name", m.name}, {"value", m.value}, {"unit", m.unit}});
        for (const auto& e : attempts.events(actor, s.id))
            events.append(QJsonObject{{"seq", e.seq}, {"t_s", e.t_s}, {"type", e.type}, {"payload", e.payload}});
        for (const auto& c : attempts.recordingChunks(actor, s.id))
            chunks.append(QJsonObject{{"seq", c.seq},
                                      {"t0_s", c.t0_s},
                                      {"t1_s", c.t1_s},
                                      {"format", c.format},
                                      {"data_base64", QString::fromLatin1(c.data.toBase64())}});
        o.insert(QStringLiteral("metrics"), metrics);
        o.insert(QStringLiteral("events"), events);
        o.insert(QStringLiteral("recording_chunks"), chunks);
        list.append(o);
    }
    doc.insert(QStringLiteral("attempts"), list);
    appendAudit(db, a, QStringLiteral("trainee.export"), QStringLiteral("user:%1").arg(userId),
                QJsonObject{{"attempts", list.size()}});
    tx.commit();
    return doc;
}

DeletionReport deleteTraineeData(Database& db, const User& actor, qint64 userId)
{
    const Actor a = resolveActor(db, actor);
    requireAdmin(a, QStringLiteral("delete a trainee's data"));
    WriteTransaction tx(db);
    const QString role = db.scalar(QStringLiteral("SELECT role FROM users WHERE id = ?"), {userId}).toString();
    if (role.isEmpty()) throw DbError(QStringLiteral("there is no user %1").arg(userId));
    if (role != QLatin1String("trainee"))
        throw DbError(QStringLiteral("user %1 is a %2: only trainees' data is deleted; deactivate other accounts").arg(userId).arg(role));
    DeletionReport r;
    const QString inAttempts = QStringLiteral("attempt_id IN (SELECT id FROM attempts WHERE user_id = ?)");
    r.attempts = db.scalar(QStringLiteral("SELECT COUNT(*) FROM attempts WHERE user_id = ?"), {userId}).toInt();
    r.events = db.scalar(QStringLiteral("SELECT COUNT(*) FROM events WHERE ") + inAttempts, {userId}).toInt();
    r.metrics = db.scalar(QStringLiteral("SELECT COUNT(*) FROM metric_values WHERE ") + inAttempts, {userId}).toInt();
    r.recordingChunks = db.scalar(QStringLiteral("SELECT COUNT(*) FROM recording_chunks WHERE ") + inAttempts, {userId}).toInt();
    // Explicit child deletes: the same statements work where ON DELETE CASCADE is off.
    db.query(QStringLiteral("DELETE FROM events WHERE ") + inAttempts, {userId});
    db.query(QStringLiteral("DELETE FROM metric_values WHERE ") + inAttempts, {userId});
    db.query(QStringLiteral("DELETE FROM recording_chunks WHERE ") + inAttempts, {userId});
    db.query(QStringLiteral("DELETE FROM attempts WHERE user_id = ?"), {userId});
    db.query(QStringLiteral("DELETE FROM cohort_members WHERE user_id = ?"), {userId});
    db.query(QStringLiteral("DELETE FROM users WHERE id = ?"), {userId});
    appendAudit(db, a, QStringLiteral("trainee.delete"), QStringLiteral("user:%1").arg(userId),
                QJsonObject{{"attempts", r.attempts}, {"events", r.events}, {"metrics", r.metrics}, {"recording_chunks", r.recordingChunks}});
    tx.commit();
    return r;
}

}  // namespace db
