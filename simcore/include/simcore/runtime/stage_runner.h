#pragma once
// Runs stages step after step, either all on the calling thread in the order
// they were added (lockstep) or each on its own thread meeting at a
// std::barrier at every step boundary (threaded). Stages read each other's
// previous outputs only, so both modes give bit-identical results.
#include <simcore/runtime/stage.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace simcore {

enum class StageMode : std::uint8_t { Lockstep, Threaded };

class StageRunner {
public:
    explicit StageRunner(StageMode mode = StageMode::Lockstep) : mode_(mode) {}
    StageRunner(const StageRunner&) = delete;
    StageRunner& operator=(const StageRunner&) = delete;

    // Not owned. Add only the stages the scene has objects for: only added
    // stages are run, and in threaded mode each gets one thread.
    void add(Stage& stage);

    // The boundary callback runs on one thread with every stage stopped, after
    // each step's outputs were flipped; it prepares ctx for the next step and
    // returns false to end the run. ctx must be prepared for the first step.
    using Boundary = std::function<bool(StepContext& ctx)>;
    // Runs until boundary returns false. Exceptions from stages or the boundary
    // end the run (all threads joined) and are rethrown.
    void run(StepContext& ctx, const Boundary& boundary);

    void reset();  // every stage's reset(), while idle
    std::uint64_t stateHash() const;  // combined, while idle or at the boundary
    StageMode mode() const { return mode_; }
    void setMode(StageMode m) { mode_ = m; }  // while idle
    const StepPhase& phase() const { return phase_; }
    std::size_t stageCount() const { return stages_.size(); }
    // Stage threads started by the last run (0 in lockstep).
    std::size_t threadsStarted() const { return threadsStarted_; }

private:
    void runLockstep(StepContext& ctx, const Boundary& boundary);
    void runThreaded(StepContext& ctx, const Boundary& boundary);
    StageMode mode_;
    std::vector<Stage*> stages_;
    StepPhase phase_;
    std::size_t threadsStarted_ = 0;
};

// FNV-1a, for state hashes built from raw bytes (bit-exact comparison).
std::uint64_t hashBytes(const void* data, std::size_t n, std::uint64_t seed = 0xcbf29ce484222325ULL);
std::string hashHex(std::uint64_t h);

}  // namespace simcore
