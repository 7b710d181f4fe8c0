#include "attempt_recorder.h"

#include "attempt_repository.h"

#include <algorithm>

namespace db {

AttemptRecorder::AttemptRecorder(const QString& dbPath, const User& actor, const AttemptStart& start, RecorderOptions options)
    : options_(options), actor_(actor)
{
    options_.commitInterval = std::clamp(options_.commitInterval, std::chrono::milliseconds(1), std::chrono::milliseconds(1000));
    thread_ = std::thread(&AttemptRecorder::run, this, dbPath, actor, start);
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return started_ || !startError_.isEmpty(); });
    if (!startError_.isEmpty()) {
        lock.unlock();
        thread_.join();
        if (startDenied_) throw AccessDenied(startError_);
        throw DbError(startError_);
    }
}

AttemptRecorder::~AttemptRecorder()
{
    {
        std::lock_guard lock(mutex_);
        if (!finished_ && !finishRequest_) {
            AttemptResult r;
            r.state = AttemptState::Aborted;
            r.valid = false;
            r.invalidReasons << QStringLiteral("the run ended before the attempt finished");
            finishRequest_ = r;
        }
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
}

void AttemptRecorder::addEvent(double t_s, const QString& type, const QString& payloadJson)
{
    std::lock_guard lock(mutex_);
    if (finished_) throw DbError(QStringLiteral("attempt %1 is finished; nothing more is recorded").arg(attemptId_));
    pending_.events.push_back(EventRecord{0, t_s, type, payloadJson});
    ++handedIn_;
}

void AttemptRecorder::addMetric(const QString& name, double value, const QString& unit)
{
    std::lock_guard lock(mutex_);
    if (finished_) throw DbError(QStringLiteral("attempt %1 is finished; nothing more is recorded").arg(attemptId_));
    pending_.metrics.push_back(MetricRecord{name, value, unit});
    ++handedIn_;
}

void AttemptRecorder::addRecordingChunk(double t0_s, double t1_s, const QString& format, const QByteArray& data)
{
    std::lock_guard lock(mutex_);
    if (finished_) throw DbError(QStringLiteral("attempt %1 is finished; nothing more is recorded").arg(attemptId_));
    pending_.chunks.push_back(RecordingChunk{0, t0_s, t1_s, format, data});
    ++handedIn_;
}

QString AttemptRecorder::lastError() const
{
    std::lock_guard lock(mutex_);
    return lastError_;
}

void AttemptRecorder::flush()
{
    std::unique_lock lock(mutex_);
    if (finished_) return;
    const quint64 target = handedIn_;
    const quint64 commitsBefore = quint64(commits_.load());
    flushRequested_ = true;
    wake_.notify_all();
    // Wait for a commit attempt made after this call; it covers everything handed in.
    done_.wait(lock, [&] { return finished_ || quint64(commits_.load()) > commitsBefore; });
    if (committedUpTo_ < target && !lastError_.isEmpty()) throw DbError(lastError_);
}

void AttemptRecorder::finish(const AttemptResult& result)
{
    std::unique_lock lock(mutex_);
    if (finished_) throw DbError(QStringLiteral("attempt %1 is already finished").arg(attemptId_));
    finishRequest_ = result;
    wake_.notify_all();
    done_.wait(lock, [this] { return finished_; });
    if (!lastError_.isEmpty()) throw DbError(lastError_);
}

bool AttemptRecorder::commitPending(AttemptRepository& repo, std::unique_lock<std::mutex>& lock)
{
    AttemptBatch batch;
    std::swap(batch, pending_);
    const quint64 covers = handedIn_;
    std::optional<AttemptResult> finishing = finishRequest_;
    lock.unlock();
    QString error;
    try {
        if (finishing)
            repo.finish(actor_, attemptId_, *finishing, batch);
        else
            repo.append(actor_, attemptId_, batch);
    } catch (const DbError& e) {
        error = e.message();
    }
    lock.lock();
    commits_.fetch_add(1);
    if (error.isEmpty()) {
        committedEvents_.fetch_add(qint64(batch.events.size()));
        committedUpTo_ = covers;
        lastError_.clear();
        if (finishing) finished_ = true;
    } else {
        // Keep the data for the next try, in order, ahead of what came since.
        batch.events.insert(batch.events.end(), pending_.events.begin(), pending_.events.end());
        batch.metrics.insert(batch.metrics.end(), pending_.metrics.begin(), pending_.metrics.end());
        batch.chunks.insert(batch.chunks.end(), pending_.chunks.begin(), pending_.chunks.end());
        pending_ = std::move(batch);
        lastError_ = error;
        // A finish that cannot be written gives up after reporting: the attempt
        // stays `running` and the next open marks it interrupted, data kept.
        if (finishing) finished_ = true;
    }
    flushRequested_ = false;
    done_.notify_all();
    return error.isEmpty();
}

void AttemptRecorder::run(QString dbPath, User actor, AttemptStart start)
{
    try {
        OpenOptions o;
        o.checkIntegrity = false;   // the program checked at its start
        o.sweepInterrupted = false;
        o.migrate = false;          // never migrate under a running program
        Database database(dbPath, o);
        AttemptRepository repo(database);
        try {
            const qint64 id = repo.start(actor, start);
            std::lock_guard lock(mutex_);
            attemptId_ = id;
            started_ = true;
        } catch (const AccessDenied& e) {
            std::lock_guard lock(mutex_);
            startDenied_ = true;
            startError_ = e.message();
        }
        done_.notify_all();
        std::unique_lock lock(mutex_);
        if (!started_) return;
        while (!finished_) {
            wake_.wait_for(lock, options_.commitInterval, [this] { return flushRequested_ || finishRequest_.has_value(); });
            commitPending(repo, lock);
        }
    } catch (const DbError& e) {
        std::lock_guard lock(mutex_);
        if (!started_) startError_ = e.message();
        lastError_ = e.message();
        finished_ = true;
        done_.notify_all();
        return;
    }
}

}  // namespace db
