#pragma once
// Brute-force twins of queries.h: every primitive (pair) tested with the same exact
// primitive code, no tree. The reference the tree queries are tested against, and
// the "brute-force" engine of `microsim-cli bench collision`.
#include <simcore/collision/queries.h>

namespace simcore::brute {

void querySphere(const PrimitiveList& prims, std::span<const Vec3> positions, const Sphere& probe,
                 std::vector<PrimitiveHit>& out);
void querySegment(const PrimitiveList& triangles, std::span<const Vec3> positions, const Vec3& p0, const Vec3& p1,
                  std::vector<SegmentHit>& out);
void queryPairs(const PrimitiveList& a, std::span<const Vec3> positionsA, const PrimitiveList& b,
                std::span<const Vec3> positionsB, std::vector<PairHit>& out);
void querySelf(const PrimitiveList& prims, std::span<const Vec3> positions, std::vector<PairHit>& out);
ClosestHit closestPrimitive(const PrimitiveList& prims, std::span<const Vec3> positions, const Vec3& p,
                            double maxDistance = std::numeric_limits<double>::infinity());
void querySweptSegment(const PrimitiveList& triangles, std::span<const Vec3> previous, std::span<const Vec3> positions,
                       const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, std::vector<SweptHit>& out);

}  // namespace simcore::brute
