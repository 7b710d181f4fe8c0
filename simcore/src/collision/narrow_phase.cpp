#include "narrow_phase.h"

#include <simcore/math/closest_points.h>
#include <simcore/math/swept_segment_triangle.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace simcore::detail {

namespace {

ClosestPair closestByKind(PrimitiveKind ka, const Vec3* va, PrimitiveKind kb, const Vec3* vb)
{
    if (ka > kb) {
        ClosestPair r = closestByKind(kb, vb, ka, va);
        std::swap(r.onA, r.onB);
        return r;
    }
    auto make = [](const Vec3& x, const Vec3& y) { return ClosestPair{x, y, (x - y).norm()}; };
    switch (ka) {
    case PrimitiveKind::Point:
        switch (kb) {
        case PrimitiveKind::Point: return make(va[0], vb[0]);
        case PrimitiveKind::Capsule: {
            const double t = closestOnSegment(va[0], vb[0], vb[1]);
            return make(va[0], vb[0] + t * (vb[1] - vb[0]));
        }
        case PrimitiveKind::Triangle: return make(va[0], closestPointTriangle(va[0], vb[0], vb[1], vb[2]).point);
        }
        break;
    case PrimitiveKind::Capsule:
        if (kb == PrimitiveKind::Capsule) {
            const auto r = closestSegmentSegment(va[0], va[1], vb[0], vb[1]);
            return {r.onP, r.onQ, r.distance};
        }
        return closestSegmentTriangle(va[0], va[1], vb[0], vb[1], vb[2]);
    case PrimitiveKind::Triangle: return closestTriangleTriangle(va[0], va[1], va[2], vb[0], vb[1], vb[2]);
    }
    return {};
}

void gather(const PrimitiveList& p, int i, std::span<const Vec3> pos, Vec3 out[3])
{
    for (int k = 0; k < 3; ++k) out[k] = pos[p.nodes[i][k]];
}

Vec3 triangleNormal(const Vec3 v[3]) { return (v[1] - v[0]).cross(v[2] - v[0]); }

// Unit normal from b towards a; falls back on face normals when the cores meet.
Vec3 contactNormal(const ClosestPair& c, PrimitiveKind ka, const Vec3* va, PrimitiveKind kb, const Vec3* vb)
{
    const Vec3 d = c.onA - c.onB;
    if (c.distance > 1e-12) return d / c.distance;
    if (kb == PrimitiveKind::Triangle) {
        const Vec3 n = triangleNormal(vb);
        if (n.squaredNorm() > 0) return n.normalized();
    }
    if (ka == PrimitiveKind::Triangle) {
        const Vec3 n = -triangleNormal(va);
        if (n.squaredNorm() > 0) return n.normalized();
    }
    if (ka == PrimitiveKind::Capsule && kb == PrimitiveKind::Capsule) {
        const Vec3 n = (va[1] - va[0]).cross(vb[1] - vb[0]);
        if (n.squaredNorm() > 0) return n.normalized();
    }
    return Vec3::UnitZ();
}

}  // namespace

ClosestPair closestCores(const PrimitiveList& a, int ia, std::span<const Vec3> posA, const PrimitiveList& b, int ib,
                         std::span<const Vec3> posB)
{
    Vec3 va[3], vb[3];
    gather(a, ia, posA, va);
    gather(b, ib, posB, vb);
    return closestByKind(a.kind, va, b.kind, vb);
}

ClosestPair closestPointCore(const Vec3& p, const PrimitiveList& a, int ia, std::span<const Vec3> pos)
{
    Vec3 va[3];
    gather(a, ia, pos, va);
    return closestByKind(a.kind, va, PrimitiveKind::Point, &p);
}

bool sphereHit(const PrimitiveList& prims, int i, std::span<const Vec3> pos, const Sphere& probe, PrimitiveHit& hit)
{
    Vec3 v[3];
    gather(prims, i, pos, v);
    const ClosestPair c = closestByKind(prims.kind, v, PrimitiveKind::Point, &probe.center);
    const double reach = probe.radius + prims.radius_mm;
    if (!(c.distance <= reach)) return false;
    hit.primitive = i;
    hit.point = c.onA;
    hit.distance = c.distance;
    hit.depth = reach - c.distance;
    // towards the probe: the normal "from b (the probe) towards a", reversed
    hit.normal = -contactNormal(c, prims.kind, v, PrimitiveKind::Point, &probe.center);
    return true;
}

bool segmentHit(const PrimitiveList& prims, int i, std::span<const Vec3> pos, const Vec3& p0, const Vec3& p1,
                SegmentHit& hit)
{
    if (prims.kind != PrimitiveKind::Triangle) return false;
    Vec3 v[3];
    gather(prims, i, pos, v);
    const auto h = intersectSegmentTriangle(p0, p1, v[0], v[1], v[2]);
    if (!h.hit) return false;
    hit.triangle = i;
    hit.t = h.t;
    hit.point = h.point;
    hit.barycentric = h.barycentric;
    hit.frontFace = h.frontFace;
    return true;
}

bool pairHit(const PrimitiveList& a, int ia, std::span<const Vec3> posA, const PrimitiveList& b, int ib,
             std::span<const Vec3> posB, PairHit& hit)
{
    Vec3 va[3], vb[3];
    gather(a, ia, posA, va);
    gather(b, ib, posB, vb);
    const ClosestPair c = closestByKind(a.kind, va, b.kind, vb);
    const double reach = a.radius_mm + b.radius_mm;
    if (!(c.distance <= reach)) return false;
    hit.a = ia;
    hit.b = ib;
    hit.onA = c.onA;
    hit.onB = c.onB;
    hit.distance = c.distance;
    hit.depth = reach - c.distance;
    hit.normal = contactNormal(c, a.kind, va, b.kind, vb);
    return true;
}

bool sharesNode(const PrimitiveList& prims, int i, int j)
{
    const auto& a = prims.nodes[i];
    const auto& b = prims.nodes[j];
    for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l)
            if (a[k] == b[l]) return true;
    return false;
}

bool sweptHit(const PrimitiveList& prims, int i, std::span<const Vec3> previous, std::span<const Vec3> pos,
              const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, SweptHit& hit)
{
    if (prims.kind != PrimitiveKind::Triangle) return false;
    const auto& n = prims.nodes[i];
    const auto h = sweptSegmentTriangle(p0, p1, q0, q1, previous[n[0]], previous[n[1]], previous[n[2]], pos[n[0]],
                                        pos[n[1]], pos[n[2]]);
    if (!h.hit) return false;
    hit.triangle = i;
    hit.toi = h.toi;
    hit.s = h.s;
    hit.point = h.point;
    hit.barycentric = h.barycentric;
    hit.entering = h.entering;
    return true;
}

void sortSegmentHits(std::vector<SegmentHit>& out, std::size_t from)
{
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(from), out.end(), [](const SegmentHit& x, const SegmentHit& y) {
        return x.t != y.t ? x.t < y.t : x.triangle < y.triangle;
    });
}

void sortSweptHits(std::vector<SweptHit>& out, std::size_t from)
{
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(from), out.end(), [](const SweptHit& x, const SweptHit& y) {
        return x.toi != y.toi ? x.toi < y.toi : x.triangle < y.triangle;
    });
}

}  // namespace simcore::detail
