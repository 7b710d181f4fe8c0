#pragma once
// A simulation built from a SceneDef: the tissue, suture and collision stages
// the scene needs, run by a SimulationLoop in fixed steps of simulated time,
// lockstep or threaded with identical results. The events, metrics and final
// state of a run are plain data; the display reads RenderSnapshots from the
// loop's triple buffer.
#include <simcore/metrics/run_metrics.h>
#include <simcore/runtime/sim_event.h>
#include <simcore/runtime/simulation_loop.h>
#include <simcore/scene_def.h>

#include <memory>
#include <string>
#include <vector>

namespace simcore {

class StitchLog;

struct SimulationOptions {
    SimulationLoopDef loop;
    StageMode mode = StageMode::Lockstep;
    RunMetricsDef metrics;
};

// One object's nodes in the scene frame: a vessel's mesh nodes, or the thread
// from the needle tip to the tail (a broken thread's further pieces as
// "<name>_piece_<k>").
struct ObjectNodes {
    std::string name;
    std::vector<Vec3> positions;  // mm
};

class Simulation {
public:
    // Builds every stage (vessels settled under gravity). feed and recorder are not
    // owned; recorder may be null. Throws DefinitionError for a bad scene.
    Simulation(const SceneDef& scene, const SimulationOptions& options, SampleFeed& feed,
               RecordingWriter* recorder = nullptr);
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    // Runs to the end on the calling thread (or use loop().start()/join()).
    LoopStats run();
    SimulationLoop& loop();

    const SceneDef& scene() const;
    // The stages started for this scene, in step order ("tissue", "suture", "collision").
    std::vector<std::string> stageNames() const;

    // While the loop is idle, or from a step hook at the boundary.
    const std::vector<SimEvent>& events() const;
    std::vector<MetricValue> metrics() const;  // RunMetrics' keys, then the StitchLog's
    const StitchLog& stitchLog() const;
    std::string stateHash() const;
    std::vector<ObjectNodes> objectNodes() const;
    // false when lag, a tracker dropout or a numerical recovery makes the attempt
    // unfit for assessment; reasons are stable names ("lag", "tracker_dropout", "numerical_recovery").
    bool valid() const;
    std::vector<std::string> invalidReasons() const;

    // Called at every boundary after the simulation's own bookkeeping, with the
    // events this step added (for db writers, the GUI's heads-up display).
    using EventSink = std::function<void(const StepContext& ctx, std::span<const SimEvent> added)>;
    void setEventSink(EventSink sink);

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

}  // namespace simcore
