#pragma once
// An autopilot is a program in the place of a hand: at every step boundary it
// looks at the simulation's published state (as a surgeon looks through the
// microscope) and emits only tracker samples, poses and jaw openings. It never
// touches simulation state, so its run is recorded and replayed like any
// tracker's, and it is deterministic: its samples are a function of the state.
#include <simcore/runtime/sample_feed.h>
#include <simcore/runtime/simulation.h>

#include <memory>

namespace simcore {

class Autopilot {
public:
    virtual ~Autopilot() = default;
    // Appends the samples for simulated times in (previous call's t, t], in
    // time order. sim is readable (the loop is at a boundary).
    virtual void samplesFor(double t, const Simulation& sim, std::vector<TrackerSample>& out) = 0;
    // Simulated time at which the autopilot is done, s (infinity: not yet known).
    virtual double end_s() const = 0;
    virtual void reset() = 0;
};

// The SampleFeed that asks an autopilot. attach() the simulation it drives
// before the run (the simulation is built with this feed, so it comes second).
class AutopilotFeed final : public SampleFeed {
public:
    explicit AutopilotFeed(Autopilot& pilot) : pilot_(pilot) {}
    void attach(const Simulation& sim) { sim_ = &sim; }
    void start(SourceClock) override { pilot_.reset(); }
    void stop() override {}
    void samplesFor(std::uint64_t step, double t, std::vector<TrackerSample>& out) override;
    double end_s() const override { return pilot_.end_s(); }
    bool live() const override { return false; }

private:
    Autopilot& pilot_;
    const Simulation* sim_ = nullptr;
};

}  // namespace simcore
