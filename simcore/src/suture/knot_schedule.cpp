#include <simcore/suture/knot_schedule.h>

#include <algorithm>

namespace simcore {

KnotSchedule::KnotSchedule(double moveThreshold_mm, int maxInterval)
    : threshold2_(moveThreshold_mm * moveThreshold_mm), maxInterval_(std::max(1, maxInterval))
{
}

bool KnotSchedule::due(const std::vector<Vec3>& thread)
{
    bool run = last_.size() != thread.size() || ++sinceLast_ >= maxInterval_;
    for (std::size_t i = 0; i < thread.size() && !run; ++i) run = (thread[i] - last_[i]).squaredNorm() > threshold2_;
    if (run) {
        last_ = thread;
        sinceLast_ = 0;
    }
    return run;
}

void KnotSchedule::reset()
{
    last_.clear();
    sinceLast_ = 0;
}

}  // namespace simcore
