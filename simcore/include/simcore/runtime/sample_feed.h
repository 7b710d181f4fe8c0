#pragma once
// Where a step's samples come from: live tracker sources (by timestamp) or a
// recording (the exact per-step lists, for replay and re-scoring).
#include <simcore/runtime/recording.h>
#include <simcore/tracker/tracker_source.h>

#include <memory>
#include <vector>

namespace simcore {

class SampleFeed {
public:
    virtual ~SampleFeed() = default;
    // Starts producing; clock gives source time (s) for live sources.
    virtual void start(SourceClock clock) = 0;
    virtual void stop() = 0;
    // Appends the samples of step `step` whose end time is t (s).
    virtual void samplesFor(std::uint64_t step, double t, std::vector<TrackerSample>& out) = 0;
    // Simulated time after which no more input comes (infinity: open-ended), s.
    virtual double end_s() const = 0;
    // True when samples follow the wall clock (the loop must run in real time).
    virtual bool live() const = 0;
};

// Samples from tracker sources. Deterministic sources are waited for (their
// horizon), live ones are taken as they come. Samples of several sources are
// merged by timestamp, ties broken by source order, so the merge is
// reproducible.
class SourceFeed final : public SampleFeed {
public:
    explicit SourceFeed(std::vector<TrackerSource*> sources);  // not owned
    ~SourceFeed() override;
    void start(SourceClock clock) override;
    void stop() override;
    void samplesFor(std::uint64_t step, double t, std::vector<TrackerSample>& out) override;
    double end_s() const override;
    bool live() const override;

private:
    std::vector<TrackerSource*> sources_;
    std::vector<std::vector<TrackerSample>> pending_;
    std::vector<std::size_t> next_;
    bool started_ = false;
};

// The per-step sample lists of a recording, returned exactly.
class ReplayFeed final : public SampleFeed {
public:
    explicit ReplayFeed(const Recording& recording);  // keeps a reference
    void start(SourceClock) override { cursor_ = 0; }
    void stop() override {}
    void samplesFor(std::uint64_t step, double t, std::vector<TrackerSample>& out) override;
    double end_s() const override;
    bool live() const override { return false; }

private:
    const Recording& rec_;
    std::size_t cursor_ = 0;
};

}  // namespace simcore
