#pragma once
// Replays a list of recorded samples (e.g. all samples of a Recording) in time
// order on its own thread. Exact re-scoring does not go through here: the
// runtime feeds a recording's per-step sample lists directly (ReplayFeed).
#include <simcore/tracker/tracker_source.h>

#include <thread>

namespace simcore {

class RecordedSource final : public TrackerSource {
public:
    // Samples must be sorted by time_s (throws DefinitionError otherwise).
    explicit RecordedSource(std::vector<TrackerSample> samples);
    ~RecordedSource() override;
    void start(SourceClock clock) override;
    void stop() override;
    bool deterministic() const override { return true; }
    double end_s() const override;

private:
    std::vector<TrackerSample> samples_;
    std::jthread thread_;
};

}  // namespace simcore
