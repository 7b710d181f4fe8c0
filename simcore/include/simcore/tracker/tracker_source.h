#pragma once
// A tracker source produces timestamped samples on its own thread. The runtime
// drains them at step boundaries; the source never touches simulation state.
//
// Determinism: a step consumes the samples with time_s up to the step's end
// time. A source therefore publishes a horizon: every sample with time_s at or
// below horizon_s() has already been emitted. Scripted and recorded sources run
// ahead of the simulation (the runtime waits for their horizon, bounded by
// their end); live sources (OpenIGTLink, mouse) stamp samples with the wall
// clock and their horizon is "now".
#include <simcore/tracker/sample_processing.h>
#include <simcore/tracker/tracker_sample.h>

#include <atomic>
#include <condition_variable>
#include <functional>
#include <limits>
#include <mutex>
#include <vector>

namespace simcore {

// Seconds since the run started, excluding paused time. The runtime provides it
// so live samples and simulated time share one time line.
using SourceClock = std::function<double()>;

// A steady clock starting at zero when made.
SourceClock steadySourceClock();

class TrackerSource {
public:
    virtual ~TrackerSource() = default;
    TrackerSource() = default;
    TrackerSource(const TrackerSource&) = delete;
    TrackerSource& operator=(const TrackerSource&) = delete;

    // Starts the source's thread. Calling start() on a started source is an error.
    virtual void start(SourceClock clock) = 0;
    // Stops and joins the thread; idempotent. Pending samples stay drainable.
    virtual void stop() = 0;
    // True for sources whose samples are a function of time only (scripted,
    // recorded): the runtime waits for their horizon instead of the wall clock.
    virtual bool deterministic() const { return false; }
    // Time after which the source emits nothing more, s (infinity: never ends).
    virtual double end_s() const { return std::numeric_limits<double>::infinity(); }

    // Moves the samples emitted so far into out, in emission order. Thread-safe.
    void drain(std::vector<TrackerSample>& out);
    // Every sample with time_s <= horizon_s() has been emitted.
    double horizon_s() const { return horizon_.load(std::memory_order_acquire); }
    // Blocks until horizon_s() >= t or the source has stopped; returns the horizon.
    double waitForHorizon(double t);

    // Calibration, scaling and filtering applied to every sample before it is
    // emitted (so recordings hold what the simulation saw). Set before start().
    void setProcessing(const SampleProcessingDef& def) { processor_ = SampleProcessor(def); }

protected:
    // For the source's thread.
    void publishSample(TrackerSample s);
    void advanceHorizon(double t);
    void markStopped();
    // Called by start(): not stopped, nothing pending, horizon back to -infinity.
    void clearStopped();

private:
    mutable std::mutex mutex_;
    std::condition_variable cv_;
    std::vector<TrackerSample> pending_;
    std::atomic<double> horizon_{-std::numeric_limits<double>::infinity()};
    bool stopped_ = false;
    SampleProcessor processor_{SampleProcessingDef{}};
};

}  // namespace simcore
