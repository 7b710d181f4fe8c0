#pragma once
// Exact closest-point and intersection primitives shared by collision, suture and
// tools. Degenerate inputs (zero-length segments, zero-area triangles) are handled,
// never divided by.
#include <simcore/math/vec.h>

namespace simcore {

struct SegmentSegmentResult {
    double s = 0;        // parameter on segment p0-p1, in [0, 1]
    double t = 0;        // parameter on segment q0-q1, in [0, 1]
    Vec3 onP, onQ;       // closest points, mm
    double distance = 0; // mm
};
SegmentSegmentResult closestSegmentSegment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

// Parameter in [0, 1] of the point of segment a-b closest to p.
double closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b);

struct PointTriangleResult {
    Vec3 point;          // closest point on the triangle, mm
    Vec3 barycentric;    // weights of a, b, c (sum 1, each >= 0)
    double distance = 0; // mm
};
PointTriangleResult closestPointTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

struct SegmentTriangleHit {
    bool hit = false;
    double t = 0;        // parameter along p0-p1 of the crossing, in [0, 1]
    Vec3 point;          // mm
    Vec3 barycentric;    // on the triangle (a, b, c)
    bool frontFace = false;  // the segment enters against the triangle's normal (b-a)x(c-a)
};
// Exact crossing of segment p0-p1 with triangle abc (Möller–Trumbore on the
// segment; coplanar segments report no crossing).
SegmentTriangleHit intersectSegmentTriangle(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace simcore
