#pragma once
// Continuous (swept) contact of a moving segment with a moving triangle during one
// step. Every vertex moves linearly from its start to its end position over the
// step's normalised time t in [0, 1]; the first time the segment touches the
// triangle is the earliest root of the vertex–face and edge–edge coplanarity
// cubics (Provot 1997) at which the features really meet.
#include <simcore/math/vec.h>

namespace simcore {

struct SweptSegmentTriangleHit {
    bool hit = false;
    double toi = 0;       // time of first contact, fraction of the step in [0, 1]
    double s = 0;         // parameter along the segment (p0 -> p1) of the contact, [0, 1]
    Vec3 point;           // contact point at toi, mm
    Vec3 barycentric;     // of the contact on the triangle (a, b, c) at toi
    // The segment's contact point moves against the triangle's normal (b-a)x(c-a)
    // relative to the triangle: it enters the material behind a face whose normal
    // points out of the material (a vessel's outer wall and lumen both do).
    bool entering = false;
};

// Segment p0-p1 (start positions) -> q0-q1 (end positions) against triangle
// abc -> def. A segment already crossing the triangle at t = 0 reports toi 0.
// Motion that keeps the segment coplanar with the triangle for the whole step
// (an identically zero cubic) is not reported: it has no crossing to enter through.
SweptSegmentTriangleHit sweptSegmentTriangle(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                                             const Vec3& a, const Vec3& b, const Vec3& c,
                                             const Vec3& d, const Vec3& e, const Vec3& f);

}  // namespace simcore
