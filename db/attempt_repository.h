#pragma once
// Attempts and everything recorded with them. Access (access_control.h): a user
// records and reads their own attempts; supervisors read their cohorts'; admins
// everything. A run records through AttemptRecorder (its own thread), which
// calls start/append/finish here on its own connection.
#include "attempt_records.h"
#include "user.h"

#include <chrono>

namespace db {

class Database;

class AttemptRepository {
public:
    explicit AttemptRepository(Database& db) : db_(db) {}

    // The attempt's user, or an admin. Registers the lesson version, attaches the
    // lesson's current pass threshold, state `running`. Returns the attempt id.
    qint64 start(const User& actor, const AttemptStart& s);
    // Appends in one transaction and moves the heartbeat. Refused unless running.
    void append(const User& actor, qint64 attemptId, const AttemptBatch& batch);
    void heartbeat(const User& actor, qint64 attemptId) { append(actor, attemptId, {}); }
    // Appends `last`, stores the result and ends the attempt, in one transaction.
    void finish(const User& actor, qint64 attemptId, const AttemptResult& result, const AttemptBatch& last = {});

    // Oldest first; only what the actor may read. With userId: that user's
    // attempts (AccessDenied when the actor may not read them).
    std::vector<AttemptSummary> list(const User& actor, std::optional<qint64> userId = std::nullopt);
    std::optional<AttemptSummary> get(const User& actor, qint64 attemptId);  // AccessDenied when not readable
    std::vector<EventRecord> events(const User& actor, qint64 attemptId);
    std::vector<MetricRecord> metrics(const User& actor, qint64 attemptId);
    std::vector<RecordingChunk> recordingChunks(const User& actor, qint64 attemptId);

    // A supervisor of the attempt's user or an admin marks it invalid (kept,
    // never deleted); audited.
    void invalidate(const User& actor, qint64 attemptId, const QString& reason);

private:
    qint64 ownerForWrite(const User& actor, qint64 attemptId);
    qint64 ownerForRead(const User& actor, qint64 attemptId);
    void insertBatch(qint64 attemptId, const AttemptBatch& batch);
    Database& db_;
};

// Marks `running` attempts whose heartbeat is older than staleAfter as
// `interrupted` (ended at their last heartbeat), keeping everything committed.
// Run by every Database open, by `db check` and by `attempts list`. Returns
// how many were marked.
int sweepInterruptedAttempts(Database& db, std::chrono::milliseconds staleAfter = std::chrono::milliseconds(5000));

}  // namespace db
