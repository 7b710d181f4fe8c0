#pragma once
// Counts the times a thread passes through itself between two observed states:
// a pair of edges, not neighbours, whose closest points lie inside both edges in
// both states, whose separation reverses from one state to the next, and which
// come closer than kInside diameters in one of them. Contact keeps the edges a
// diameter apart, so two edges that swing round each other at that distance are
// not counted; edges that cross each other away from their ends are (their
// separation goes through zero). A crossing at an edge's end node is missed, as is
// one between states the thread moved a diameter or more apart (a 1 ms step moves
// it less).
#include <simcore/math/closest_points.h>
#include <simcore/math/vec.h>

#include <cstdio>
#include <vector>

namespace simcore::test {

class ThreadCrossings {
public:
    explicit ThreadCrossings(double diameter_mm) : diameter_(diameter_mm) {}

    // Counts the crossings from the last state to x (the first call only records x);
    // `t` labels the report of each crossing when verbose.
    int update(const std::vector<Vec3>& x, double t = 0.0, bool verbose = false)
    {
        int found = 0;
        if (prev_.size() == x.size()) {
            const double reach = 2.0 * diameter_;
            for (std::size_t i = 0; i + 1 < x.size(); ++i) {
                const Vec3 lo = x[i].cwiseMin(x[i + 1]).array() - reach, hi = x[i].cwiseMax(x[i + 1]).array() + reach;
                for (std::size_t j = i + 2; j + 1 < x.size(); ++j) {
                    const Vec3 blo = x[j].cwiseMin(x[j + 1]), bhi = x[j].cwiseMax(x[j + 1]);
                    if ((blo.array() > hi.array()).any() || (bhi.array() < lo.array()).any()) continue;
                    const auto now = closestSegmentSegment(x[i], x[i + 1], x[j], x[j + 1]);
                    if (now.distance > reach || !interior(now)) continue;
                    const auto was = closestSegmentSegment(prev_[i], prev_[i + 1], prev_[j], prev_[j + 1]);
                    if (was.distance > reach || !interior(was)) continue;
                    if (std::min(now.distance, was.distance) >= kInside * diameter_) continue;
                    if ((now.onQ - now.onP).dot(was.onQ - was.onP) >= 0.0) continue;
                    ++found;
                    if (verbose)
                        std::printf("  crossing at t=%.3f s: edges %zu and %zu, %.4f -> %.4f mm apart\n", t, i, j, was.distance, now.distance);
                }
            }
        }
        prev_ = x;
        total_ += found;
        return found;
    }
    int total() const { return total_; }

private:
    static constexpr double kInside = 0.75;
    static bool interior(const SegmentSegmentResult& r) { return r.s > 0.0 && r.s < 1.0 && r.t > 0.0 && r.t < 1.0; }
    double diameter_;
    std::vector<Vec3> prev_;
    int total_ = 0;
};

}  // namespace simcore::test
