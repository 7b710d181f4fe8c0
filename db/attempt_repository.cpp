#include "attempt_repository.h"

#include "access_control.h"
#include "audit_log.h"
#include "database.h"
#include "lesson_repository.h"

#include <QSqlRecord>

namespace db {

QString stateName(AttemptState s)
{
    switch (s) {
    case AttemptState::Running: return QStringLiteral("running");
    case AttemptState::Completed: return QStringLiteral("completed");
    case AttemptState::Aborted: return QStringLiteral("aborted");
    case AttemptState::Interrupted: return QStringLiteral("interrupted");
    }
    return {};
}

bool parseState(const QString& name, AttemptState* out)
{
    for (AttemptState s : {AttemptState::Running, AttemptState::Completed, AttemptState::Aborted, AttemptState::Interrupted})
        if (name == stateName(s)) {
            *out = s;
            return true;
        }
    return false;
}

namespace {

const QString kSummarySelect = QStringLiteral(
    "SELECT a.id, a.user_id, u.name, l.lesson_key, lv.version, lv.content_hash, a.scene_name, a.scene_hash,"
    " a.program_version, a.simcore_version, a.started_at, a.ended_at, a.heartbeat_at, a.state, a.score, a.passed,"
    " a.valid, a.invalid_reasons, (SELECT COUNT(*) FROM events e WHERE e.attempt_id = a.id), t.min_score, t.version "
    "FROM attempts a JOIN users u ON u.id = a.user_id"
    " LEFT JOIN lesson_versions lv ON lv.id = a.lesson_version_id"
    " LEFT JOIN lessons l ON l.id = lv.lesson_id"
    " LEFT JOIN pass_thresholds t ON t.id = a.threshold_id ");

AttemptSummary readSummary(const QSqlQuery& q)
{
    AttemptSummary s;
    s.id = q.value(0).toLongLong();
    s.userId = q.value(1).toLongLong();
    s.userName = q.value(2).toString();
    s.lessonId = q.value(3).toString();
    s.lessonVersion = q.value(4).toInt();
    s.lessonContentHash = q.value(5).toString();
    s.sceneName = q.value(6).toString();
    s.sceneHash = q.value(7).toString();
    s.programVersion = q.value(8).toString();
    s.simcoreVersion = q.value(9).toString();
    s.startedAt = q.value(10).toString();
    s.endedAt = q.value(11).toString();
    s.heartbeatAt = q.value(12).toString();
    parseState(q.value(13).toString(), &s.state);
    if (!q.value(14).isNull()) s.score = q.value(14).toDouble();
    if (!q.value(15).isNull()) s.passed = q.value(15).toBool();
    s.valid = q.value(16).toBool();
    const QString reasons = q.value(17).toString();
    if (!reasons.isEmpty()) s.invalidReasons = reasons.split(QLatin1Char('\n'));
    s.eventCount = q.value(18).toInt();
    if (!q.value(19).isNull()) s.thresholdMinScore = q.value(19).toDouble();
    s.thresholdVersion = q.value(20).toInt();
    return s;
}

}  // namespace

qint64 AttemptRepository::start(const User& actor, const AttemptStart& s)
{
    const Actor a = resolveActor(db_, actor);
    if (a.role != Role::Admin && a.id != s.userId)
        throw AccessDenied(QStringLiteral("%1 may not record an attempt for user %2").arg(a.auditName()).arg(s.userId));
    if (s.lessonId.isEmpty() && s.sceneName.isEmpty())
        throw DbError(QStringLiteral("an attempt names a lesson or, for free practice, a scene"));
    WriteTransaction tx(db_);
    const QVariant active = db_.scalar(QStringLiteral("SELECT active FROM users WHERE id = ?"), {s.userId});
    if (!active.isValid()) throw DbError(QStringLiteral("there is no user %1").arg(s.userId));
    if (!active.toBool()) throw AccessDenied(QStringLiteral("user %1 is deactivated").arg(s.userId));
    QVariant lessonVersion(QMetaType::fromType<qint64>());
    QVariant threshold(QMetaType::fromType<qint64>());
    if (!s.lessonId.isEmpty()) {
        lessonVersion = ensureLessonVersion(db_, s.lessonId, s.lessonVersion, s.lessonContentHash, s.lessonTitle);
        if (auto t = loadCurrentThreshold(db_, s.lessonId)) threshold = t->id;
    }
    const QString now = utcNow();
    const qint64 id =
        db_.scalar(QStringLiteral("INSERT INTO attempts (user_id, lesson_version_id, scene_name, scene_hash, threshold_id,"
                                  " program_version, simcore_version, started_at, heartbeat_at, state, valid, invalid_reasons) "
                                  "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, 'running', 1, '') RETURNING id"),
                   {s.userId, lessonVersion, s.sceneName.isEmpty() ? QVariant(QMetaType::fromType<QString>()) : QVariant(s.sceneName),
                    s.sceneHash.isEmpty() ? QVariant(QMetaType::fromType<QString>()) : QVariant(s.sceneHash), threshold,
                    text(s.programVersion), text(s.simcoreVersion), now, now})
            .toLongLong();
    tx.commit();
    return id;
}

qint64 AttemptRepository::ownerForWrite(const User& actor, qint64 attemptId)
{
    const Actor a = resolveActor(db_, actor);
    QSqlQuery q = db_.query(QStringLiteral("SELECT user_id, state FROM attempts WHERE id = ?"), {attemptId});
    if (!q.next()) throw DbError(QStringLiteral("there is no attempt %1").arg(attemptId));
    const qint64 owner = q.value(0).toLongLong();
    if (a.role != Role::Admin && a.id != owner)
        throw AccessDenied(QStringLiteral("%1 may not record into attempt %2").arg(a.auditName()).arg(attemptId));
    if (q.value(1).toString() != QLatin1String("running"))
        throw DbError(QStringLiteral("attempt %1 is %2, no longer running").arg(attemptId).arg(q.value(1).toString()));
    return owner;
}

qint64 AttemptRepository::ownerForRead(const User& actor, qint64 attemptId)
{
    const Actor a = resolveActor(db_, actor);
    const QVariant owner = db_.scalar(QStringLiteral("SELECT user_id FROM attempts WHERE id = ?"), {attemptId});
    if (!owner.isValid()) throw DbError(QStringLiteral("there is no attempt %1").arg(attemptId));
    requireReadUser(db_, a, owner.toLongLong(), QStringLiteral("read the attempts"));
    return owner.toLongLong();
}

void AttemptRepository::insertBatch(qint64 attemptId, const AttemptBatch& b)
{
    if (!b.events.empty()) {
        qint64 seq = db_.scalar(QStringLiteral("SELECT COALESCE(MAX(seq), -1) FROM events WHERE attempt_id = ?"), {attemptId})
                         .toLongLong();
        for (const EventRecord& e : b.events)
            db_.query(QStringLiteral("INSERT INTO events (attempt_id, seq, t_s, type, payload) VALUES (?, ?, ?, ?, ?)"),
                      {attemptId, ++seq, e.t_s, text(e.type), e.payload.isEmpty() ? QStringLiteral("{}") : e.payload});
    }
    for (const MetricRecord& m : b.metrics)
        db_.query(QStringLiteral("INSERT INTO metric_values (attempt_id, name, value, unit) VALUES (?, ?, ?, ?)"),
                  {attemptId, text(m.name), m.value, text(m.unit)});
    if (!b.chunks.empty()) {
        qint64 seq =
            db_.scalar(QStringLiteral("SELECT COALESCE(MAX(seq), -1) FROM recording_chunks WHERE attempt_id = ?"), {attemptId})
                .toLongLong();
        for (const RecordingChunk& c : b.chunks)
            db_.query(QStringLiteral("INSERT INTO recording_chunks (attempt_id, seq, t0_s, t1_s, format, data) VALUES (?, ?, ?, ?, ?, ?)"),
                      {attemptId, ++seq, c.t0_s, c.t1_s, text(c.format), c.data.isNull() ? QByteArray("") : c.data});
    }
}

void AttemptRepository::append(const User& actor, qint64 attemptId, const AttemptBatch& batch)
{
    WriteTransaction tx(db_);
    ownerForWrite(actor, attemptId);
    insertBatch(attemptId, batch);
    db_.query(QStringLiteral("UPDATE attempts SET heartbeat_at = ? WHERE id = ?"), {utcNow(), attemptId});
    tx.commit();
}

void AttemptRepository::finish(const User& actor, qint64 attemptId, const AttemptResult& r, const AttemptBatch& last)
{
    if (r.state != AttemptState::Completed && r.state != AttemptState::Aborted)
        throw DbError(QStringLiteral("an attempt finishes completed or aborted"));
    WriteTransaction tx(db_);
    ownerForWrite(actor, attemptId);
    insertBatch(attemptId, last);
    std::optional<bool> passed = r.passed;
    if (!passed && r.score && r.state == AttemptState::Completed) {
        const QVariant min = db_.scalar(QStringLiteral("SELECT t.min_score FROM attempts a JOIN pass_thresholds t ON t.id = a.threshold_id "
                                                       "WHERE a.id = ?"),
                                        {attemptId});
        if (min.isValid() && !min.isNull()) passed = *r.score >= min.toDouble();
    }
    const QString now = utcNow();
    db_.query(QStringLiteral("UPDATE attempts SET state = ?, ended_at = ?, heartbeat_at = ?, score = ?, passed = ?, valid = ?, "
                             "invalid_reasons = ? WHERE id = ?"),
              {stateName(r.state), now, now, r.score ? QVariant(*r.score) : QVariant(QMetaType::fromType<double>()),
               passed ? QVariant(*passed ? 1 : 0) : QVariant(QMetaType::fromType<int>()), r.valid ? 1 : 0,
               text(r.invalidReasons.join(QLatin1Char('\n'))), attemptId});
    tx.commit();
}

std::vector<AttemptSummary> AttemptRepository::list(const User& actor, std::optional<qint64> userId)
{
    const Actor a = resolveActor(db_, actor);
    QString where;
    QVariantList params;
    if (userId) {
        requireReadUser(db_, a, *userId, QStringLiteral("list the attempts"));
        where = QStringLiteral("WHERE a.user_id = ? ");
        params << *userId;
    } else if (a.role == Role::Supervisor) {
        where = QStringLiteral("WHERE (a.user_id = ? OR a.user_id IN (SELECT t.user_id FROM cohort_members s JOIN cohort_members t"
                               " ON s.cohort_id = t.cohort_id WHERE s.user_id = ?)) ");
        params << a.id << a.id;
    } else if (a.role == Role::Trainee) {
        where = QStringLiteral("WHERE a.user_id = ? ");
        params << a.id;
    }
    QSqlQuery q = db_.query(kSummarySelect + where + QStringLiteral("ORDER BY a.started_at, a.id"), params);
    std::vector<AttemptSummary> out;
    while (q.next()) out.push_back(readSummary(q));
    return out;
}

std::optional<AttemptSummary> AttemptRepository::get(const User& actor, qint64 attemptId)
{
    ownerForRead(actor, attemptId);
    QSqlQuery q = db_.query(kSummarySelect + QStringLiteral("WHERE a.id = ?"), {attemptId});
    if (!q.next()) return std::nullopt;
    return readSummary(q);
}

std::vector<EventRecord> AttemptRepository::events(const User& actor, qint64 attemptId)
{
    ownerForRead(actor, attemptId);
    QSqlQuery q = db_.query(QStringLiteral("SELECT seq, t_s, type, payload FROM events WHERE attempt_id = ? ORDER BY seq"), {attemptId});
    std::vector<EventRecord> out;
    while (q.next()) out.push_back(EventRecord{q.value(0).toLongLong(), q.value(1).toDouble(), q.value(2).toString(), q.value(3).toString()});
    return out;
}

std::vector<MetricRecord> AttemptRepository::metrics(const User& actor, qint64 attemptId)
{
    ownerForRead(actor, attemptId);
    QSqlQuery q = db_.query(QStringLiteral("SELECT name, value, unit FROM metric_values WHERE attempt_id = ? ORDER BY id"), {attemptId});
    std::vector<MetricRecord> out;
    while (q.next()) out.push_back(MetricRecord{q.value(0).toString(), q.value(1).toDouble(), q.value(2).toString()});
    return out;
}

std::vector<RecordingChunk> AttemptRepository::recordingChunks(const User& actor, qint64 attemptId)
{
    ownerForRead(actor, attemptId);
    QSqlQuery q = db_.query(QStringLiteral("SELECT seq, t0_s, t1_s, format, data FROM recording_chunks WHERE attempt_id = ? ORDER BY seq"),
                            {attemptId});
    std::vector<RecordingChunk> out;
    while (q.next())
        out.push_back(RecordingChunk{q.value(0).toLongLong(), q.value(1).toDouble(), q.value(2).toDouble(), q.value(3).toString(),
                                     q.value(4).toByteArray()});
    return out;
}

void AttemptRepository::invalidate(const User& actor, qint64 attemptId, const QString& reason)
{
    const Actor a = resolveActor(db_, actor);
    if (reason.trimmed().isEmpty()) throw DbError(QStringLiteral("invalidating an attempt needs a reason"));
    WriteTransaction tx(db_);
    const QVariant owner = db_.scalar(QStringLiteral("SELECT user_id FROM attempts WHERE id = ?"), {attemptId});
    if (!owner.isValid()) throw DbError(QStringLiteral("there is no attempt %1").arg(attemptId));
    if (a.role != Role::Admin && !supervises(db_, a, owner.toLongLong()))
        throw AccessDenied(QStringLiteral("only a supervisor of the trainee's cohort or an admin may invalidate attempt %1").arg(attemptId));
    const QString old = db_.scalar(QStringLiteral("SELECT invalid_reasons FROM attempts WHERE id = ?"), {attemptId}).toString();
    db_.query(QStringLiteral("UPDATE attempts SET valid = 0, invalid_reasons = ? WHERE id = ?"),
              {old.isEmpty() ? reason.trimmed() : old + QLatin1Char('\n') + reason.trimmed(), attemptId});
    appendAudit(db_, a, QStringLiteral("attempt.invalidate"), QStringLiteral("attempt:%1").arg(attemptId),
                QJsonObject{{"reason", reason.trimmed()}});
    tx.commit();
}

int sweepInterruptedAttempts(Database& db, std::chrono::milliseconds staleAfter)
{
    const QString cutoff = utcText(QDateTime::currentDateTimeUtc().addMSecs(-staleAfter.count()));
    // Cheap read first: most opens find nothing and should not take the write lock.
    if (db.scalar(QStringLiteral("SELECT COUNT(*) FROM attempts WHERE state = 'running' AND heartbeat_at < ?"), {cutoff}).toInt() == 0)
        return 0;
    WriteTransaction tx(db);
    std::vector<qint64> ids;
    QSqlQuery q = db.query(QStringLiteral("SELECT id FROM attempts WHERE state = 'running' AND heartbeat_at < ? ORDER BY id"), {cutoff});
    while (q.next()) ids.push_back(q.value(0).toLongLong());
    q.finish();
    for (qint64 id : ids) {
        db.query(QStringLiteral("UPDATE attempts SET state = 'interrupted', ended_at = heartbeat_at WHERE id = ?"), {id});
        appendAudit(db, Actor::systemActor(), QStringLiteral("attempt.interrupted"), QStringLiteral("attempt:%1").arg(id));
    }
    tx.commit();
    return int(ids.size());
}

}  // namespace db
