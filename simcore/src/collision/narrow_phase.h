#pragma once
// Exact per-primitive tests shared by the tree queries and their brute-force
// twins, so that both produce bit-identical hits.
#include <simcore/collision/queries.h>
#include <simcore/math/primitive_distance.h>

namespace simcore::detail {

ClosestPair closestCores(const PrimitiveList& a, int ia, std::span<const Vec3> posA, const PrimitiveList& b, int ib,
                         std::span<const Vec3> posB);
ClosestPair closestPointCore(const Vec3& p, const PrimitiveList& a, int ia, std::span<const Vec3> pos);

bool sphereHit(const PrimitiveList& prims, int i, std::span<const Vec3> pos, const Sphere& probe, PrimitiveHit& hit);
bool segmentHit(const PrimitiveList& prims, int i, std::span<const Vec3> pos, const Vec3& p0, const Vec3& p1,
                SegmentHit& hit);
bool pairHit(const PrimitiveList& a, int ia, std::span<const Vec3> posA, const PrimitiveList& b, int ib,
             std::span<const Vec3> posB, PairHit& hit);
// Box of a primitive's nodes, for the cheap reject ahead of the exact tests.
struct PrimitiveBox {
    Vec3 lo, hi;
};
PrimitiveBox primitiveBox(const PrimitiveList& prims, int i, std::span<const Vec3> pos);
inline bool boxesApart(const PrimitiveBox& a, const PrimitiveBox& b, double reach)
{
    return ((b.lo - a.hi).array() > reach).any() || ((a.lo - b.hi).array() > reach).any();
}

bool sharesNode(const PrimitiveList& prims, int i, int j);
bool sweptHit(const PrimitiveList& prims, int i, std::span<const Vec3> previous, std::span<const Vec3> pos,
              const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, SweptHit& hit);

// Sort the hits appended since `from` into the documented order.
void sortSegmentHits(std::vector<SegmentHit>& out, std::size_t from);
void sortSweptHits(std::vector<SweptHit>& out, std::size_t from);

}  // namespace simcore::detail
