#pragma once
// When the knot recogniser needs to run again. Its answer (type, throws, loop
// length) is a function of the thread's shape alone, so it can only change
// when the thread has moved: recognition is due when some node has moved more
// than a threshold since the last recognition (a quarter of the recogniser's
// contact distance by default, so a throw cannot form, tighten or slip by more
// than that unseen), when the node count changed (a break), and at the latest
// after maxInterval steps. A thread lying still costs one pass over its nodes.
#include <simcore/math/vec.h>

#include <vector>

namespace simcore {

class KnotSchedule {
public:
    // moveThreshold_mm: node motion that makes recognition due (mm);
    // maxInterval: steps after which it is due anyway (>= 1).
    explicit KnotSchedule(double moveThreshold_mm = 0.025, int maxInterval = 100);

    // Call once a step with the thread's nodes; true: run the recogniser now
    // (the schedule then measures motion from these positions).
    bool due(const std::vector<Vec3>& thread);
    // Forget the last recognition: the next due() is true.
    void reset();

private:
    double threshold2_;
    int maxInterval_;
    int sinceLast_ = 0;
    std::vector<Vec3> last_;
};

}  // namespace simcore
