#pragma once
// The fixed-step loop around a StageRunner: takes each step's samples from a
// SampleFeed, computes the instrument states, runs the stages, records what
// was consumed, publishes RenderSnapshots through a triple buffer, follows the
// wall clock in real-time mode (reporting lag) or runs as fast as it can, and
// honours pause / resume / restart / stop from other threads.
#include <simcore/runtime/instrument_input.h>
#include <simcore/runtime/recording.h>
#include <simcore/runtime/render_snapshot.h>
#include <simcore/runtime/sample_feed.h>
#include <simcore/runtime/stage_runner.h>
#include <simcore/runtime/triple_buffer.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace simcore {

struct SimulationLoopDef {
    double dt_s = 1e-3;                 // simulated step, s
    bool realtime = false;              // follow the wall clock (trackers, GUI); otherwise as fast as possible
    double lagThreshold_s = 0.05;       // real-time lag above this raises a Lag event and invalidates the run, s
    double duration_s = 0.0;            // simulated time to run, s; 0: until the feed ends (needs a finite feed)
    std::uint32_t publishEverySteps = 16;  // snapshot every N steps (~60 Hz at 1 ms) and at the end
    // Real-time only: a snapshot also once this much wall time has passed since the
    // last, so a simulation behind the clock still hands the display a fresh state
    // for every frame; s; 0: by steps only. Snapshots never feed back into a step.
    double publishInterval_s = 1.0 / 120.0;
    // Nice increment (POSIX) of the loop's thread and the stage threads it starts:
    // > 0 lets the display's threads go first when the cores are short; 0: unchanged.
    int threadNice = 0;
    InstrumentInputDef input;
};
void validate(const SimulationLoopDef& def);

struct LoopStats {
    std::uint64_t steps = 0;       // completed steps
    double time_s = 0.0;           // simulated time reached, s
    double maxLag_s = 0.0;         // real-time only: worst lag behind the wall clock, s
    std::uint64_t lagSteps = 0;    // steps that started later than lagThreshold_s
    std::uint64_t snapshots = 0;   // snapshots published
    double publishTime_s = 0.0;    // wall time spent filling and publishing them, s
    double maxPublish_s = 0.0;     // the longest one, s
    double wallTime_s = 0.0;       // wall time of the attempt, pauses excluded, s
};

class SimulationLoop {
public:
    // Fills a snapshot from the stages' latest outputs (called at the boundary).
    using SnapshotFn = std::function<void(RenderSnapshot& out, const StepContext& ctx)>;

    // feed and runner are not owned. recorder may be null.
    SimulationLoop(const SimulationLoopDef& def, SampleFeed& feed, StageRunner& runner, RecordingWriter* recorder = nullptr);
    ~SimulationLoop();
    SimulationLoop(const SimulationLoop&) = delete;
    SimulationLoop& operator=(const SimulationLoop&) = delete;

    // Default: one Instrument object per present instrument (its tip position).
    void setSnapshotFn(SnapshotFn fn) { snapshotFn_ = std::move(fn); }
    // Called at every boundary after the step's outputs were flipped (metrics, events).
    using StepHook = std::function<void(const StepContext& ctx)>;
    void setStepHook(StepHook fn) { stepHook_ = std::move(fn); }

    // Runs on the calling thread until the duration / feed end or stop().
    // Writes the recording's end record. Returns the stats.
    LoopStats run();
    // Or on the loop's own thread.
    void start();
    void join();

    // From any thread, honoured at the next step boundary.
    void pause();
    void resume();
    void stop();
    // Back to step 0: stages reset, feed restarted; the run goes on.
    void restart();
    bool paused() const { return paused_.load(); }
    // True while the loop actually waits in a pause (the request was honoured).
    bool holding() const { return holding_.load(); }

    // The display side: wait-free.
    TripleBuffer<RenderSnapshot>& snapshots() { return snapshots_; }

    // After run() / join() (or from the boundary via hooks).
    const std::vector<RuntimeEvent>& events() const { return events_; }
    const LoopStats& stats() const { return stats_; }
    std::uint64_t stateHash() const { return runner_.stateHash(); }
    const InstrumentStates& instruments() const { return input_.states(); }

    // Simulated time of the current step, readable from any thread (for sources' clocks).
    double simulatedTime() const { return simTime_.load(std::memory_order_acquire); }

private:
    bool boundary(StepContext& ctx);
    void prepare(StepContext& ctx);
    void publish(const StepContext& ctx);
    double wallNow() const;
    SourceClock makeClock();

    SimulationLoopDef def_;
    SampleFeed& feed_;
    StageRunner& runner_;
    RecordingWriter* recorder_;
    SnapshotFn snapshotFn_;
    StepHook stepHook_;
    std::uint64_t totalSteps_ = 0;
    std::exception_ptr threadError_;
    InstrumentInput input_;
    std::vector<TrackerSample> stepSamples_;
    std::vector<RuntimeEvent> events_;
    LoopStats stats_;
    TripleBuffer<RenderSnapshot> snapshots_;
    std::uint64_t snapshotId_ = 0;
    std::chrono::steady_clock::time_point lastPublish_;
    double endTime_s_ = 0.0;
    bool inLag_ = false;

    std::atomic<double> simTime_{0.0};
    std::atomic<bool> holding_{false}, paused_{false}, stopRequested_{false}, restartRequested_{false};
    std::mutex pauseMutex_;
    std::condition_variable pauseCv_;
    // Real-time: wall time (steady, s) of simulated time zero, moved on by pauses.
    std::chrono::steady_clock::time_point epoch_;
    std::atomic<std::int64_t> pausedTotalNs_{0};
    std::jthread thread_;
};

}  // namespace simcore
