#pragma once
// A stage's output, kept twice: the stage writes current() during step k while
// every other stage reads previous() (its step k-1 value). flip() at the step
// boundary makes current the new previous. See threading.h.
#include <simcore/runtime/threading.h>

#include <utility>

namespace simcore {

template <class T>
class DoubleBuffered {
public:
    explicit DoubleBuffered(const StepPhase* phase = nullptr, T initial = T{})
        : phase_(phase), buf_{initial, initial} {}

    void attach(const StepPhase* phase) { phase_ = phase; }

    // During a step, for every stage (and outside a step, for anyone).
    const T& previous() const { return buf_[front_]; }
    // During a step, for the owning stage only.
    T& current()
    {
        SIMCORE_CONTRACT(!phase_ || phase_->stepping(), "a stage output is written outside its stage's step");
        return buf_[1 - front_];
    }
    // At the boundary only (the runner).
    void flip()
    {
        SIMCORE_CONTRACT(!phase_ || !phase_->stepping(), "stage outputs flipped during a step");
        front_ = 1 - front_;
    }
    // Outside a step: the latest completed output (same as previous()).
    const T& latest() const
    {
        SIMCORE_CONTRACT(!phase_ || !phase_->stepping(), "simulation state read from outside during a step");
        return buf_[front_];
    }
    // Outside a step: set both copies (reset, restart).
    void reset(const T& value)
    {
        SIMCORE_CONTRACT(!phase_ || !phase_->stepping(), "stage output reset during a step");
        buf_[0] = value;
        buf_[1] = value;
    }

private:
    const StepPhase* phase_;
    T buf_[2];
    int front_ = 0;
};

}  // namespace simcore
