#pragma once
// A stage: one part of the simulation (tissue, suture, collision) advanced once
// per step. The contract is in threading.h: step() reads the context and the
// other stages' previous outputs and writes only its own current output.
#include <simcore/runtime/instrument_input.h>
#include <simcore/runtime/threading.h>

#include <cstdint>
#include <span>
#include <string_view>

namespace simcore {

struct StepContext {
    std::uint64_t step = 0;          // index of the step being computed (0-based)
    double time_s = 0.0;             // simulated time at the end of the step, s
    double dt_s = 1e-3;              // step length, s
    InstrumentStates instruments{};  // states at time_s
    std::span<const TrackerSample> samples;  // what this step consumed (for stages that want raw input)
};

class Stage {
public:
    virtual ~Stage() = default;
    virtual std::string_view name() const = 0;
    // Called once when added to a runner: attach DoubleBuffered outputs to phase.
    virtual void attach(const StepPhase& phase) { (void)phase; }
    // The stepping phase. Must not read wall-clock time.
    virtual void step(const StepContext& ctx) = 0;
    // The boundary: flip this stage's DoubleBuffered outputs.
    virtual void flip() = 0;
    // Back to the initial state (restart). Called only while the runner is idle.
    virtual void reset() = 0;
    // A hash of the stage's state (at the boundary), for determinism checks.
    virtual std::uint64_t stateHash() const { return 0; }
};

}  // namespace simcore
