#include "frame_stats.h"

#include <algorithm>

namespace ui {

void FrameStats::frame(double time_s, bool newSnapshot)
{
    if (first_s_ < 0.0) first_s_ = time_s;
    last_s_ = time_s;
    ++displayed_;
    recentAll_.push_back(time_s);
    while (!recentAll_.empty() && recentAll_.front() < time_s - 1.0) recentAll_.pop_front();
    if (newSnapshot) {
        newTimes_.push_back(time_s);
        recentNew_.push_back(time_s);
    }
    while (!recentNew_.empty() && recentNew_.front() < time_s - 1.0) recentNew_.pop_front();
}

FpsReport FrameStats::report() const
{
    FpsReport r;
    r.frames = int(newTimes_.size());
    r.displayedFrames = displayed_;
    const double span = last_s_ - first_s_;
    if (span > 0.0) r.fps_mean = double(r.frames) / span;
    std::vector<double> rates;
    for (std::size_t i = 1; i < newTimes_.size(); ++i) {
        const double dt = newTimes_[i] - newTimes_[i - 1];
        if (dt > 0.0) rates.push_back(1.0 / dt);
    }
    if (!rates.empty()) {
        std::sort(rates.begin(), rates.end());
        r.fps_p5 = rates[std::size_t(0.05 * double(rates.size() - 1))];
    }
    return r;
}

double FrameStats::displayFps() const { return double(recentAll_.size()); }
double FrameStats::snapshotFps() const { return double(recentNew_.size()); }

void FrameStats::reset() { *this = FrameStats(); }

}  // namespace ui
