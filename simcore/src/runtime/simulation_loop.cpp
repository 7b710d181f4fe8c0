#include <simcore/runtime/simulation_loop.h>

#include <simcore/definition_error.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <limits>
#include <utility>

#if defined(__linux__)
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace simcore {

namespace {

// Lowers the calling thread's priority only (Linux: a thread id is a process id for
// setpriority); threads it starts afterwards inherit it.
void lowerThreadPriority([[maybe_unused]] int increment)
{
#if defined(__linux__)
    if (increment <= 0) return;
    const pid_t tid = gettid();
    errno = 0;
    const int current = getpriority(PRIO_PROCESS, static_cast<id_t>(tid));
    if (errno == 0) setpriority(PRIO_PROCESS, static_cast<id_t>(tid), std::min(19, current + increment));
#endif
}

}  // namespace

void validate(const SimulationLoopDef& def)
{
    if (!(def.dt_s > 0 && def.dt_s <= 0.1)) throw DefinitionError("SimulationLoopDef.dt_s", "must be in (0, 0.1] s");
    if (def.duration_s < 0 || !std::isfinite(def.duration_s))
        throw DefinitionError("SimulationLoopDef.duration_s", "must be finite and not negative");
    if (!(def.lagThreshold_s > 0)) throw DefinitionError("SimulationLoopDef.lagThreshold_s", "must be positive");
    if (def.publishEverySteps == 0) throw DefinitionError("SimulationLoopDef.publishEverySteps", "must be at least 1");
    if (!(def.publishInterval_s >= 0 && std::isfinite(def.publishInterval_s)))
        throw DefinitionError("SimulationLoopDef.publishInterval_s", "must be finite and not negative");
    if (def.threadNice < 0 || def.threadNice > 19) throw DefinitionError("SimulationLoopDef.threadNice", "must be in [0, 19]");
}

SimulationLoop::SimulationLoop(const SimulationLoopDef& def, SampleFeed& feed, StageRunner& runner, RecordingWriter* recorder)
    : def_(def), feed_(feed), runner_(runner), recorder_(recorder), input_(def.input)
{
    validate(def_);
}

SimulationLoop::~SimulationLoop()
{
    stop();
    if (thread_.joinable()) thread_.join();
}

double SimulationLoop::wallNow() const
{
    const auto now = std::chrono::steady_clock::now() - epoch_;
    return std::chrono::duration<double>(now).count() - static_cast<double>(pausedTotalNs_.load()) * 1e-9;
}

SourceClock SimulationLoop::makeClock()
{
    // Live sources stamp with the wall clock (minus pauses); deterministic ones
    // only use the clock to pace how far they run ahead.
    if (def_.realtime || feed_.live()) return [this] { return wallNow(); };
    return [this] { return simulatedTime(); };
}

LoopStats SimulationLoop::run()
{
    double end = def_.duration_s > 0 ? def_.duration_s : feed_.end_s();
    if (!std::isfinite(end))
        throw DefinitionError("SimulationLoopDef.duration_s", "an open-ended input (a live tracker) needs a duration");
    totalSteps_ = static_cast<std::uint64_t>(std::llround(end / def_.dt_s));
    const bool realtime = def_.realtime || feed_.live();
    def_.realtime = realtime;
    for (;;) {
        runner_.reset();
        input_.reset();
        events_.clear();
        stats_ = LoopStats{};
        inLag_ = false;
        epoch_ = std::chrono::steady_clock::now();
        lastPublish_ = epoch_;
        pausedTotalNs_ = 0;
        simTime_ = 0.0;
        feed_.start(makeClock());
        if (totalSteps_ > 0 && !stopRequested_) {
            StepContext ctx;
            ctx.dt_s = def_.dt_s;
            ctx.step = 0;
            prepare(ctx);
            try {
                runner_.run(ctx, [this](StepContext& c) { return boundary(c); });
            } catch (...) {
                feed_.stop();
                throw;
            }
        }
        feed_.stop();
        if (restartRequested_.exchange(false) && !stopRequested_) {
            // A restart starts a new attempt: the recording ends with the old one.
            if (recorder_) {
                recorder_->finish(stats_.steps, hashHex(runner_.stateHash()));
                recorder_ = nullptr;
            }
            continue;
        }
        break;
    }
    if (recorder_) recorder_->finish(stats_.steps, hashHex(runner_.stateHash()));
    return stats_;
}

void SimulationLoop::start()
{
    stopRequested_ = false;
    thread_ = std::jthread([this] {
        // Before run(): the stage threads it starts inherit the priority.
        lowerThreadPriority(def_.threadNice);
        try {
            run();
        } catch (...) {
            threadError_ = std::current_exception();
        }
    });
}

void SimulationLoop::join()
{
    if (thread_.joinable()) thread_.join();
    if (threadError_) std::rethrow_exception(std::exchange(threadError_, nullptr));
}

void SimulationLoop::pause() { paused_ = true; }

void SimulationLoop::resume()
{
    {
        std::lock_guard lock(pauseMutex_);
        paused_ = false;
    }
    pauseCv_.notify_all();
}

void SimulationLoop::stop()
{
    {
        std::lock_guard lock(pauseMutex_);
        stopRequested_ = true;
    }
    pauseCv_.notify_all();
}

void SimulationLoop::restart()
{
    {
        std::lock_guard lock(pauseMutex_);
        restartRequested_ = true;
        paused_ = false;
    }
    pauseCv_.notify_all();
}

void SimulationLoop::prepare(StepContext& ctx)
{
    const double t = static_cast<double>(ctx.step + 1) * def_.dt_s;
    ctx.time_s = t;
    simTime_.store(t, std::memory_order_release);
    if (def_.realtime) {
        // Follow the wall clock: a step starts once its end time has come, so its
        // samples exist. Late steps are run at once (catching up) and counted.
        const double now = wallNow();
        if (now < t) {
            std::this_thread::sleep_for(std::chrono::duration<double>(t - now));
        } else {
            const double lag = now - t;
            stats_.maxLag_s = std::max(stats_.maxLag_s, lag);
            if (lag > def_.lagThreshold_s) {
                ++stats_.lagSteps;
                if (!inLag_) events_.push_back({t, RuntimeEvent::Type::Lag, Instrument::Left, lag});
                inLag_ = true;
            } else {
                inLag_ = false;
            }
        }
    }
    stepSamples_.clear();
    feed_.samplesFor(ctx.step, t, stepSamples_);
    input_.consume(t, stepSamples_, events_);
    ctx.instruments = input_.states();
    ctx.samples = stepSamples_;
}

void SimulationLoop::publish(const StepContext& ctx)
{
    const auto t0 = std::chrono::steady_clock::now();
    lastPublish_ = t0;
    RenderSnapshot& s = snapshots_.back();
    s.id = ++snapshotId_;
    s.time_s = ctx.time_s;
    if (snapshotFn_) {
        snapshotFn_(s, ctx);
    } else {
        s.objects.resize(0);
        for (const InstrumentState& st : ctx.instruments) {
            if (!st.present) continue;
            RenderObject o;
            o.name = std::string("instrument_") + std::string(instrumentName(st.instrument));
            o.kind = RenderObject::Kind::Instrument;
            o.positions = {static_cast<float>(st.pose.position_mm.x()), static_cast<float>(st.pose.position_mm.y()),
                           static_cast<float>(st.pose.position_mm.z())};
            s.objects.push_back(std::move(o));
        }
    }
    snapshots_.publish();
    ++stats_.snapshots;
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats_.publishTime_s += took;
    stats_.maxPublish_s = std::max(stats_.maxPublish_s, took);
}

bool SimulationLoop::boundary(StepContext& ctx)
{
    if (recorder_) recorder_->writeStep(ctx.step, stepSamples_);
    if (stepHook_) stepHook_(ctx);
    stats_.steps = ctx.step + 1;
    stats_.time_s = ctx.time_s;
    const bool last = stats_.steps >= totalSteps_ || stopRequested_.load() || restartRequested_.load();
    bool due = last || stats_.steps % def_.publishEverySteps == 0;
    if (!due && def_.realtime && def_.publishInterval_s > 0)
        due = std::chrono::duration<double>(std::chrono::steady_clock::now() - lastPublish_).count() >= def_.publishInterval_s;
    if (due) publish(ctx);
    if (last) {
        stats_.wallTime_s = wallNow();
        return false;
    }
    if (paused_.load()) {
        const auto t0 = std::chrono::steady_clock::now();
        std::unique_lock lock(pauseMutex_);
        holding_ = true;
        pauseCv_.wait(lock, [&] { return !paused_.load() || stopRequested_.load() || restartRequested_.load(); });
        holding_ = false;
        const auto paused = std::chrono::steady_clock::now() - t0;
        pausedTotalNs_ += std::chrono::duration_cast<std::chrono::nanoseconds>(paused).count();
        if (stopRequested_.load() || restartRequested_.load()) return false;
    }
    ++ctx.step;
    prepare(ctx);
    return true;
}

}  // namespace simcore
