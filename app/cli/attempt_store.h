#pragma once
// `run --db PATH --user NAME`: the run recorded as an attempt of that user
// (events, metrics and the recording's bytes, committed as they come), and
// `replay --db PATH --attempt ID`: a stored attempt's recording read back.
#include "run_session.h"

#include <db/attempt_recorder.h>

#include <atomic>
#include <memory>

namespace microsim::cli {

class AttemptStore {
public:
    // Throws db::DbError (also AccessDenied) and std::runtime_error for an unknown user.
    AttemptStore(const QString& dbPath, const QString& userName, const RunTarget& target);
    ~AttemptStore();

    simcore::ChunkSink& chunks();
    // Hands each step's events to the writer thread; never blocks on I/O.
    simcore::Simulation::EventSink eventSink();
    // Numeric metrics and the result; the attempt ends `completed`.
    void finish(const RunOutcome& outcome);
    qint64 attemptId() const { return recorder_->attemptId(); }

private:
    class Chunks;
    std::unique_ptr<db::AttemptRecorder> recorder_;
    std::unique_ptr<Chunks> chunks_;
    std::atomic<double> now_s_{0.0};
};

// The recording of a stored attempt, as the local administrator of the file.
// Throws db::DbError, std::runtime_error (no such attempt, no recording) and
// what simcore::readRecording throws.
simcore::Recording loadStoredRecording(const QString& dbPath, qint64 attemptId);

// Both sinks get every byte: a recording to a file and to the database at once.
class TeeSink final : public simcore::ChunkSink {
public:
    TeeSink(simcore::ChunkSink* a, simcore::ChunkSink* b) : a_(a), b_(b) {}
    void write(std::span<const std::byte> bytes) override
    {
        if (a_) a_->write(bytes);
        if (b_) b_->write(bytes);
    }
    void flush() override
    {
        if (a_) a_->flush();
        if (b_) b_->flush();
    }

private:
    simcore::ChunkSink* a_;
    simcore::ChunkSink* b_;
};

}  // namespace microsim::cli
