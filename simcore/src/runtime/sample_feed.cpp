#include <simcore/runtime/sample_feed.h>

#include <algorithm>
#include <limits>

namespace simcore {

SourceFeed::SourceFeed(std::vector<TrackerSource*> sources)
    : sources_(std::move(sources)), pending_(sources_.size()), next_(sources_.size(), 0)
{
}

SourceFeed::~SourceFeed() { stop(); }

void SourceFeed::start(SourceClock clock)
{
    stop();
    for (auto& p : pending_) p.clear();
    std::fill(next_.begin(), next_.end(), 0);
    for (TrackerSource* s : sources_) s->start(clock);
    started_ = true;
}

void SourceFeed::stop()
{
    if (!started_) return;
    for (TrackerSource* s : sources_) s->stop();
    started_ = false;
}

void SourceFeed::samplesFor(std::uint64_t, double t, std::vector<TrackerSample>& out)
{
    const std::size_t first = out.size();
    for (std::size_t i = 0; i < sources_.size(); ++i) {
        TrackerSource* s = sources_[i];
        // Deterministic sources: wait until everything up to t exists, so the
        // step's input never depends on how fast the source thread ran.
        if (s->deterministic()) s->waitForHorizon(std::min(t, s->end_s()));
        auto& p = pending_[i];
        if (next_[i] > 0 && next_[i] * 2 > p.size()) {
            p.erase(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(next_[i]));
            next_[i] = 0;
        }
        s->drain(p);
        // A source emits in time order; take its prefix up to t.
        while (next_[i] < p.size() && p[next_[i]].time_s <= t) out.push_back(p[next_[i]++]);
    }
    if (sources_.size() > 1)
        std::stable_sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
                         [](const TrackerSample& a, const TrackerSample& b) { return a.time_s < b.time_s; });
}

double SourceFeed::end_s() const
{
    double e = 0;
    for (const TrackerSource* s : sources_) e = std::max(e, s->end_s());
    return sources_.empty() ? 0.0 : e;
}

bool SourceFeed::live() const
{
    return std::any_of(sources_.begin(), sources_.end(), [](const TrackerSource* s) { return !s->deterministic(); });
}

ReplayFeed::ReplayFeed(const Recording& recording) : rec_(recording) {}

void ReplayFeed::samplesFor(std::uint64_t step, double, std::vector<TrackerSample>& out)
{
    while (cursor_ < rec_.steps.size() && rec_.steps[cursor_].step < step) ++cursor_;
    if (cursor_ < rec_.steps.size() && rec_.steps[cursor_].step == step)
        out.insert(out.end(), rec_.steps[cursor_].samples.begin(), rec_.steps[cursor_].samples.end());
}

double ReplayFeed::end_s() const
{
    if (rec_.finished) return static_cast<double>(rec_.totalSteps) * rec_.header.dt_s;
    return rec_.steps.empty() ? 0.0 : static_cast<double>(rec_.steps.back().step + 1) * rec_.header.dt_s;
}

}  // namespace simcore
