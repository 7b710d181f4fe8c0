#include <simcore/tracker/recorded_source.h>

#include <simcore/definition_error.h>

#include <chrono>

namespace simcore {

namespace {
constexpr double kLookahead_s = 0.5;  // see scripted_source.cpp
}

RecordedSource::RecordedSource(std::vector<TrackerSample> samples) : samples_(std::move(samples))
{
    for (std::size_t i = 1; i < samples_.size(); ++i)
        if (samples_[i].time_s < samples_[i - 1].time_s)
            throw DefinitionError("RecordedSource.samples[" + std::to_string(i) + "].time_s", "samples must be sorted by time");
}

RecordedSource::~RecordedSource() { stop(); }

double RecordedSource::end_s() const { return samples_.empty() ? 0.0 : samples_.back().time_s; }

void RecordedSource::start(SourceClock clock)
{
    clearStopped();
    thread_ = std::jthread([this, clock = std::move(clock)](std::stop_token st) {
        std::size_t i = 0;
        while (!st.stop_requested() && i < samples_.size()) {
            const double t = samples_[i].time_s;
            if (t > clock() + kLookahead_s) {
                std::this_thread::sleep_for(std::chrono::microseconds(500));
                continue;
            }
            // Emit every sample of this timestamp before moving the horizon past it.
            while (i < samples_.size() && samples_[i].time_s == t) publishSample(samples_[i++]);
            advanceHorizon(i < samples_.size() ? std::nextafter(samples_[i].time_s, -1.0) : std::numeric_limits<double>::infinity());
        }
        markStopped();
    });
}

void RecordedSource::stop()
{
    if (thread_.joinable()) {
        thread_.request_stop();
        thread_.join();
    }
    markStopped();
}

}  // namespace simcore
