#pragma once
// ============================================================================
// The threading contract of the simulation runtime
// ============================================================================
//
// Threads
//   - Tracker threads: one per TrackerSource. They read hardware, sockets or
//     scripts and append samples to their own queue (TrackerSource::emit).
//     They never touch simulation state.
//   - Stage threads: in threaded mode one per enabled Stage; in lockstep mode
//     all stages run on the loop thread in the order they were added.
//   - The loop thread (SimulationLoop's own thread, or the caller of
//     SimulationLoop::runSteps): owns the step boundary.
//   - Display / GUI threads: read published snapshots, push mouse/keyboard
//     input and call pause()/resume()/restart()/stop().
//
// A step k (simulated time t_k = k * dt) has two phases:
//   1. Stepping. Every stage runs Stage::step(ctx) concurrently (threaded) or
//      in fixed order (lockstep). A stage reads ctx (the instrument states of
//      step k) and the *previous* outputs of every stage, i.e. those of step
//      k-1 (DoubleBuffered::previous()), and writes only its own current output
//      (DoubleBuffered::current()). Nothing else is read or written. Because no
//      stage reads what another stage writes in the same step, the order and
//      the thread a stage runs on do not matter: lockstep and threaded give
//      bit-identical results.
//   2. Boundary. All stages have arrived at the barrier; exactly one thread
//      (the barrier's completion, or the loop thread in lockstep) flips every
//      stage's double buffer, records the samples step k consumed, publishes a
//      snapshot through the TripleBuffer, takes the samples of step k+1 from
//      the sources and computes the instrument states for step k+1. Stage
//      outputs may only be read from outside the stages in this phase or
//      while the loop is not running.
//
// Time: no wall-clock time enters a step. time_s is simulated time; a step's
// inputs are the samples it consumed, so a recording of those samples
// reproduces the run exactly. No loop inside a step is bounded by time.
//
// Hand-offs that never block the simulation:
//   - to the display: TripleBuffer<RenderSnapshot> (wait-free both sides);
//   - from the GUI: MouseKeyboardSource (a mutex held for a few copies).
// Pause, resume, restart and stop are requests (atomics + condition variable)
// honoured at the next step boundary.
//
// Enforcement: in builds with assertions (NDEBUG not defined) a StepPhase flag
// is set while stages step; DoubleBuffered accessors check it
// (current() only while stepping, flip() and outside reads only at the
// boundary) and abort with a message naming the violated rule.
// ============================================================================
#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace simcore {

#ifndef NDEBUG
#define SIMCORE_CONTRACT(cond, rule)                                                        \
    do {                                                                                    \
        if (!(cond)) {                                                                      \
            std::fprintf(stderr, "simcore threading contract violated: %s (%s:%d)\n", rule, \
                         __FILE__, __LINE__);                                               \
            std::abort();                                                                   \
        }                                                                                   \
    } while (false)
#else
#define SIMCORE_CONTRACT(cond, rule) \
    do {                             \
    } while (false)
#endif

// The locked flag: set by the StageRunner for the stepping phase of a step.
class StepPhase {
public:
    void beginStep() { stepping_.store(true, std::memory_order_release); }
    void endStep() { stepping_.store(false, std::memory_order_release); }
    bool stepping() const { return stepping_.load(std::memory_order_acquire); }

private:
    std::atomic<bool> stepping_{false};
};

}  // namespace simcore
