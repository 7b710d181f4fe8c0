#pragma once
// Lessons as the database knows them (id, version, content hash) and their
// pass thresholds, versioned with who set them, when and why.
#include "user.h"

#include <optional>
#include <vector>

namespace db {

class Database;

struct PassThreshold {
    qint64 id = 0;
    QString lessonId;
    int version = 0;        // 1, 2, ... per lesson; the newest applies
    double minScore = 0.0;  // on the lesson rubric's score scale
    QString source;         // e.g. "rubric default", "programme committee 2026-03"
    QString setBy;          // "user:17", "local-admin"
    QString setAt;          // ISO 8601 UTC
    QString reason;
};

class LessonRepository {
public:
    explicit LessonRepository(Database& db) : db_(db) {}

    // Any active user. Idempotent; returns the lesson_versions id. Throws
    // DbError when the same (lesson, version) was stored with another content
    // hash: the lesson changed without a version bump.
    qint64 registerLessonVersion(const User& actor, const QString& lessonId, int version, const QString& contentHash,
                                 const QString& title = {});
    // Admins only; audited in the same transaction. Returns the new version.
    PassThreshold setThreshold(const User& actor, const QString& lessonId, double minScore, const QString& source,
                               const QString& reason);
    // Any active user.
    std::optional<PassThreshold> currentThreshold(const User& actor, const QString& lessonId);
    std::vector<PassThreshold> thresholdHistory(const User& actor, const QString& lessonId);

private:
    Database& db_;
};

// Inside an open write transaction, no access check (callers did it).
qint64 ensureLessonVersion(Database& db, const QString& lessonId, int version, const QString& contentHash, const QString& title);
std::optional<PassThreshold> loadCurrentThreshold(Database& db, const QString& lessonId);

}  // namespace db
