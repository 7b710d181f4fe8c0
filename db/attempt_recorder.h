#pragma once
// Records one running attempt from its own thread, on its own connection, so
// the simulation never waits for the disk. Whatever is handed in is committed,
// with the attempt's heartbeat, at least every commitInterval (default 250 ms,
// never more than 1 s): after a crash the file holds every event older than
// that, and the next open marks the attempt `interrupted`.
//
//   db::AttemptRecorder rec(dbPath, user, start);     // attempt row is `running`
//   rec.addEvent(t, "grasp", "{...}");                // any thread, never blocks on I/O
//   rec.addMetric("time", 84.2, "s");
//   rec.addRecordingChunk(t0, t1, "msrec/1", bytes);
//   rec.finish(result);                                // final commit, state completed
//
// Destroying a recorder that was not finished ends the attempt `aborted`.
#include "attempt_records.h"
#include "database.h"
#include "user.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

namespace db {

class AttemptRepository;

struct RecorderOptions {
    std::chrono::milliseconds commitInterval{250};  // at most 1000
};

class AttemptRecorder {
public:
    // Opens its connection and starts the attempt on the writer thread; throws
    // what AttemptRepository::start throws (AccessDenied, DbError).
    AttemptRecorder(const QString& dbPath, const User& actor, const AttemptStart& start, RecorderOptions options = {});
    ~AttemptRecorder();
    AttemptRecorder(const AttemptRecorder&) = delete;
    AttemptRecorder& operator=(const AttemptRecorder&) = delete;

    qint64 attemptId() const { return attemptId_; }

    // Queue for the next commit. Throw DbError once the attempt is finished.
    void addEvent(double t_s, const QString& type, const QString& payloadJson = QStringLiteral("{}"));
    void addMetric(const QString& name, double value, const QString& unit);
    void addRecordingChunk(double t0_s, double t1_s, const QString& format, const QByteArray& data);

    // Blocks until everything handed in so far is committed; throws DbError
    // when the last commit failed (the data stays queued and is retried).
    void flush();
    // Commits what is queued and ends the attempt with `result`. Throws DbError.
    void finish(const AttemptResult& result);

    // Counts of rows committed so far (for progress displays and tests).
    qint64 committedEvents() const { return committedEvents_.load(); }
    qint64 commits() const { return commits_.load(); }
    // The last commit error, empty when the last commit worked.
    QString lastError() const;

private:
    void run(QString dbPath, User actor, AttemptStart start);
    bool commitPending(AttemptRepository& repo, std::unique_lock<std::mutex>& lock);

    RecorderOptions options_;
    User actor_;
    qint64 attemptId_ = 0;

    mutable std::mutex mutex_;
    std::condition_variable wake_;   // to the writer: work, flush or finish
    std::condition_variable done_;   // to callers: a commit or the start happened
    AttemptBatch pending_;
    quint64 handedIn_ = 0;           // batches handed in (monotonic)
    quint64 committedUpTo_ = 0;      // handedIn_ value covered by the last successful commit
    bool flushRequested_ = false;
    std::optional<AttemptResult> finishRequest_;
    bool finished_ = false;
    bool started_ = false;
    QString startError_;
    QString lastError_;
    bool startDenied_ = false;
    std::atomic<qint64> committedEvents_{0};
    std::atomic<qint64> commits_{0};
    std::thread thread_;
};

}  // namespace db
