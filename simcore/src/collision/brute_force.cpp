#include "narrow_phase.h"

#include <simcore/collision/brute_force.h>

namespace simcore::brute {

void querySphere(const PrimitiveList& prims, std::span<const Vec3> positions, const Sphere& probe,
                 std::vector<PrimitiveHit>& out)
{
    PrimitiveHit hit;
    for (int i = 0; i < static_cast<int>(prims.size()); ++i)
        if (detail::sphereHit(prims, i, positions, probe, hit)) out.push_back(hit);
}

void querySegment(const PrimitiveList& triangles, std::span<const Vec3> positions, const Vec3& p0, const Vec3& p1,
                  std::vector<SegmentHit>& out)
{
    const std::size_t from = out.size();
    SegmentHit hit;
    for (int i = 0; i < static_cast<int>(triangles.size()); ++i)
        if (detail::segmentHit(triangles, i, positions, p0, p1, hit)) out.push_back(hit);
    detail::sortSegmentHits(out, from);
}

void queryPairs(const PrimitiveList& a, std::span<const Vec3> positionsA, const PrimitiveList& b,
                std::span<const Vec3> positionsB, std::vector<PairHit>& out)
{
    PairHit hit;
    for (int i = 0; i < static_cast<int>(a.size()); ++i)
        for (int j = 0; j < static_cast<int>(b.size()); ++j)
            if (detail::pairHit(a, i, positionsA, b, j, positionsB, hit)) out.push_back(hit);
}

void querySelf(const PrimitiveList& prims, std::span<const Vec3> positions, std::vector<PairHit>& out)
{
    PairHit hit;
    for (int i = 0; i < static_cast<int>(prims.size()); ++i)
        for (int j = i + 1; j < static_cast<int>(prims.size()); ++j)
            if (!detail::sharesNode(prims, i, j) && detail::pairHit(prims, i, positions, prims, j, positions, hit))
                out.push_back(hit);
}

ClosestHit closestPrimitive(const PrimitiveList& prims, std::span<const Vec3> positions, const Vec3& p,
                            double maxDistance)
{
    ClosestHit best;
    for (int i = 0; i < static_cast<int>(prims.size()); ++i) {
        const ClosestPair c = detail::closestPointCore(p, prims, i, positions);
        const double d = c.distance - prims.radius_mm;
        if (d > maxDistance) continue;
        if (!best.found || d < best.distance) best = {true, i, c.onA, d};
    }
    return best;
}

void querySweptSegment(const PrimitiveList& triangles, std::span<const Vec3> previous, std::span<const Vec3> positions,
                       const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, std::vector<SweptHit>& out)
{
    const std::size_t from = out.size();
    SweptHit hit;
    for (int i = 0; i < static_cast<int>(triangles.size()); ++i)
        if (detail::sweptHit(triangles, i, previous, positions, p0, p1, q0, q1, hit)) out.push_back(hit);
    detail::sortSweptHits(out, from);
}

}  // namespace simcore::brute
