#pragma once
// Exact distances between segments and triangles, built on closest_points.h.
// Used by collision's narrow phase (thread–jaw, tool–tissue prodding) and by
// anything that needs a separation between two surface pieces.
#include <simcore/math/vec.h>

namespace simcore {

struct ClosestPair {
    Vec3 onA, onB;       // closest points on the first and second argument, mm
    double distance = 0; // mm; 0 when the two intersect (onA == onB is then a common point)
};

// Segment p0-p1 against triangle abc. Exact: a crossing gives 0, otherwise the
// closest pair has a feature on a boundary (an end point against the triangle or
// the segment against an edge).
ClosestPair closestSegmentTriangle(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, const Vec3& c);

// Triangle a0a1a2 against triangle b0b1b2. Exact: an edge of one crossing the
// other gives 0, otherwise the minimum over the 9 edge pairs and 6 vertex–face pairs.
ClosestPair closestTriangleTriangle(const Vec3& a0, const Vec3& a1, const Vec3& a2,
                                    const Vec3& b0, const Vec3& b1, const Vec3& b2);

}  // namespace simcore
