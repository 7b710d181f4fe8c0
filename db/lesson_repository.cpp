#include "lesson_repository.h"

#include "access_control.h"
#include "audit_log.h"
#include "database.h"

namespace db {

namespace {
qint64 ensureLesson(Database& db, const QString& lessonId, const QString& title)
{
    const QVariant id = db.scalar(QStringLiteral("SELECT id FROM lessons WHERE lesson_key = ?"), {lessonId});
    if (id.isValid()) {
        if (!title.isEmpty()) db.query(QStringLiteral("UPDATE lessons SET title = ? WHERE id = ?"), {title, id});
        return id.toLongLong();
    }
    return db.scalar(QStringLiteral("INSERT INTO lessons (lesson_key, title) VALUES (?, ?) RETURNING id"),
                     {lessonId, title.isEmpty() ? lessonId : title})
        .toLongLong();
}

std::vector<PassThreshold> readThresholds(Database& db, const QString& lessonId, bool newestOnly)
{
    QSqlQuery q = db.query(QStringLiteral("SELECT t.id, t.version, t.min_score, t.source, t.set_by, t.set_at, t.reason "
                                          "FROM pass_thresholds t JOIN lessons l ON l.id = t.lesson_id WHERE l.lesson_key = ? "
                                          "ORDER BY t.version %1")
                               .arg(newestOnly ? QLatin1String("DESC") : QLatin1String("ASC")),
                           {lessonId});
    std::vector<PassThreshold> out;
    while (q.next()) {
        out.push_back(PassThreshold{q.value(0).toLongLong(), lessonId, q.value(1).toInt(), q.value(2).toDouble(),
                                    q.value(3).toString(), q.value(4).toString(), q.value(5).toString(), q.value(6).toString()});
        if (newestOnly) break;
    }
    return out;
}
}  // namespace

qint64 ensureLessonVersion(Database& db, const QString& lessonId, int version, const QString& contentHash, const QString& title)
{
    if (lessonId.isEmpty() || version < 1 || contentHash.isEmpty())
        throw DbError(QStringLiteral("a lesson needs an id, a version >= 1 and a content hash"));
    const qint64 lesson = ensureLesson(db, lessonId, title);
    QSqlQuery q = db.query(QStringLiteral("SELECT id, content_hash FROM lesson_versions WHERE lesson_id = ? AND version = ?"),
                           {lesson, version});
    if (q.next()) {
        if (q.value(1).toString() != contentHash)
            throw DbError(QStringLiteral("lesson %1 version %2 is stored with content hash %3, but now has %4: "
                                         "its content changed without a version bump")
                              .arg(lessonId)
                              .arg(version)
                              .arg(q.value(1).toString(), contentHash));
        return q.value(0).toLongLong();
    }
    q.finish();
    return db.scalar(QStringLiteral("INSERT INTO lesson_versions (lesson_id, version, content_hash, registered_at) "
                                    "VALUES (?, ?, ?, ?) RETURNING id"),
                     {lesson, version, contentHash, utcNow()})
        .toLongLong();
}

std::optional<PassThreshold> loadCurrentThreshold(Database& db, const QString& lessonId)
{
    auto v = readThresholds(db, lessonId, true);
    if (v.empty()) return std::nullopt;
    return v.front();
}

qint64 LessonRepository::registerLessonVersion(const User& actor, const QString& lessonId, int version,
                                               const QString& contentHash, const QString& title)
{
    resolveActor(db_, actor);
    WriteTransaction tx(db_);
    const qint64 id = ensureLessonVersion(db_, lessonId, version, contentHash, title);
    tx.commit();
    return id;
}

PassThreshold LessonRepository::setThreshold(const User& actor, const QString& lessonId, double minScore,
                                             const QString& source, const QString& reason)
{
    const Actor a = resolveActor(db_, actor);
    requireAdmin(a, QStringLiteral("set pass thresholds"));
    if (source.trimmed().isEmpty() || reason.trimmed().isEmpty())
        throw DbError(QStringLiteral("a pass threshold needs its source and the reason for the change"));
    WriteTransaction tx(db_);
    const qint64 lesson = ensureLesson(db_, lessonId, {});
    const int version =
        db_.scalar(QStringLiteral("SELECT COALESCE(MAX(version), 0) FROM pass_thresholds WHERE lesson_id = ?"), {lesson}).toInt() + 1;
    PassThreshold t{0, lessonId, version, minScore, source.trimmed(), a.auditName(), utcNow(), reason.trimmed()};
    t.id = db_.scalar(QStringLiteral("INSERT INTO pass_thresholds (lesson_id, version, min_score, source, set_by, set_at, reason) "
                                     "VALUES (?, ?, ?, ?, ?, ?, ?) RETURNING id"),
                      {lesson, version, minScore, t.source, t.setBy, t.setAt, t.reason})
               .toLongLong();
    appendAudit(db_, a, QStringLiteral("threshold.set"), QStringLiteral("lesson:%1").arg(lessonId),
                QJsonObject{{"version", version}, {"min_score", minScore}, {"source", t.source}, {"reason", t.reason}});
    tx.commit();
    return t;
}

std::optional<PassThreshold> LessonRepository::currentThreshold(const User& actor, const QString& lessonId)
{
    resolveActor(db_, actor);
    return loadCurrentThreshold(db_, lessonId);
}

std::vector<PassThreshold> LessonRepository::thresholdHistory(const User& actor, const QString& lessonId)
{
    resolveActor(db_, actor);
    return readThresholds(db_, lessonId, false);
}

}  // namespace db
