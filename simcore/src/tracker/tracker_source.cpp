#include <simcore/tracker/tracker_source.h>

#include <chrono>

namespace simcore {

TrackerSample interpolate(const TrackerSample& a, const TrackerSample& b, double u)
{
    TrackerSample s = u < 0.5 ? a : b;
    s.time_s = a.time_s + u * (b.time_s - a.time_s);
    s.pose.position_mm = a.pose.position_mm + u * (b.pose.position_mm - a.pose.position_mm);
    s.pose.orientation = a.pose.orientation.slerp(u, b.pose.orientation).normalized();
    s.jaw = a.jaw + u * (b.jaw - a.jaw);
    return s;
}

SourceClock steadySourceClock()
{
    const auto t0 = std::chrono::steady_clock::now();
    return [t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
}

void TrackerSource::drain(std::vector<TrackerSample>& out)
{
    std::lock_guard lock(mutex_);
    out.insert(out.end(), pending_.begin(), pending_.end());
    pending_.clear();
}

double TrackerSource::waitForHorizon(double t)
{
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [&] { return stopped_ || horizon_.load(std::memory_order_acquire) >= t; });
    return horizon_.load(std::memory_order_acquire);
}

void TrackerSource::publishSample(TrackerSample s)
{
    TrackerSample p = processor_.process(s);
    std::lock_guard lock(mutex_);
    pending_.push_back(p);
}

void TrackerSource::advanceHorizon(double t)
{
    {
        std::lock_guard lock(mutex_);
        horizon_.store(t, std::memory_order_release);
    }
    cv_.notify_all();
}

void TrackerSource::markStopped()
{
    {
        std::lock_guard lock(mutex_);
        stopped_ = true;
    }
    cv_.notify_all();
}

void TrackerSource::clearStopped()
{
    // A (re)started source begins a new stream: samples emitted ahead for the last
    // run and its horizon must not leak into the next (restart replays from zero).
    std::lock_guard lock(mutex_);
    stopped_ = false;
    pending_.clear();
    horizon_.store(-std::numeric_limits<double>::infinity(), std::memory_order_release);
}

}  // namespace simcore
