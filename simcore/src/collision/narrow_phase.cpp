#include "narrow_phase.h"

#include <simcore/math/closest_points.h>
#include <simcore/math/swept_segment_triangle.h>

#include <algorithm>
#include <cmath>
#include <limits>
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

// Boxes of the two primitives' nodes more than `reach` apart along an axis: the
// cores are too, so the exact (and far dearer) distance is not needed.
bool boxesApart(const Vec3 va[3], const Vec3 vb[3], double reach)
{
    const Vec3 loA = va[0].cwiseMin(va[1]).cwiseMin(va[2]), hiA = va[0].cwiseMax(va[1]).cwiseMax(va[2]);
    const Vec3 loB = vb[0].cwiseMin(vb[1]).cwiseMin(vb[2]), hiB = vb[0].cwiseMax(vb[1]).cwiseMax(vb[2]);
    return ((loB - hiA).array() > reach).any() || ((loA - hiB).array() > reach).any();
}

Vec3 triangleNormal(const Vec3 v[3]) { return (v[1] - v[0]).cross(v[2] - v[0]); }

// All of `pts` on one side of triangle t's plane, farther than reach: apart.
bool beyondPlane(const Vec3 t[3], const Vec3* pts, int n, double reach)
{
    const Vec3 nrm = triangleNormal(t);
    const double limit = reach * nrm.norm();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i < n; ++i) {
        const double d = nrm.dot(pts[i] - t[0]);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
    return lo > limit || hi < -limit;
}

// Separating axes between the edges of a and of b (edge x edge: the axes the two
// planes' tests leave out). Projections of the cores more than `reach` apart along
// any axis bound the core distance from below, so the pair cannot touch. The gap
// must beat reach by 1e-9 mm: rounding in the projections (~1e-15 of the
// coordinates) then cannot turn a touching pair into a rejected one.
bool edgeAxesApart(const Vec3* va, int na, const Vec3* vb, int nb, double reach)
{
    const int ea = na == 3 ? 3 : 1, eb = nb == 3 ? 3 : 1;
    const double lim = reach + 1e-9;
    for (int i = 0; i < ea; ++i) {
        const Vec3 da = va[(i + 1) % na] - va[i];
        for (int j = 0; j < eb; ++j) {
            const Vec3 axis = da.cross(vb[(j + 1) % nb] - vb[j]);
            const double len2 = axis.squaredNorm();
            if (!(len2 > 0)) continue;  // parallel edges: the axis is undefined
            double loA = axis.dot(va[0]), hiA = loA, loB = axis.dot(vb[0]), hiB = loB;
            for (int k = 1; k < na; ++k) {
                const double d = axis.dot(va[k]);
                loA = std::min(loA, d);
                hiA = std::max(hiA, d);
            }
            for (int k = 1; k < nb; ++k) {
                const double d = axis.dot(vb[k]);
                loB = std::min(loB, d);
                hiB = std::max(hiB, d);
            }
            const double gap = std::max(loB - hiA, loA - hiB);
            if (gap > 0 && gap * gap > lim * lim * len2) return true;
        }
    }
    return false;
}

int usedNodes(PrimitiveKind k) { return k == PrimitiveKind::Point ? 1 : k == PrimitiveKind::Capsule ? 2 : 3; }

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
    const double reach = probe.radius + prims.radius_mm;
    const Vec3 centre[3] = {probe.center, probe.center, probe.center};
    if (boxesApart(v, centre, reach)) return false;
    const ClosestPair c = closestByKind(prims.kind, v, PrimitiveKind::Point, &probe.center);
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
    const double reach = a.radius_mm + b.radius_mm;
    if (boxesApart(va, vb, reach)) return false;
    if (b.kind == PrimitiveKind::Triangle && beyondPlane(vb, va, usedNodes(a.kind), reach)) return false;
    if (a.kind == PrimitiveKind::Triangle && beyondPlane(va, vb, usedNodes(b.kind), reach)) return false;
    if (a.kind != PrimitiveKind::Point && b.kind != PrimitiveKind::Point
        && (a.kind == PrimitiveKind::Triangle || b.kind == PrimitiveKind::Triangle)
        && edgeAxesApart(va, usedNodes(a.kind), vb, usedNodes(b.kind), reach))
        return false;
    const ClosestPair c = closestByKind(a.kind, va, b.kind, vb);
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

PrimitiveBox primitiveBox(const PrimitiveList& prims, int i, std::span<const Vec3> pos)
{
    const auto& n = prims.nodes[i];
    const Vec3 &x0 = pos[n[0]], &x1 = pos[n[1]], &x2 = pos[n[2]];
    return {x0.cwiseMin(x1).cwiseMin(x2), x0.cwiseMax(x1).cwiseMax(x2)};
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
    // Boxes over the whole step: the segment stays in the box of its four end
    // positions, the triangle in the box of its six.
    const Vec3 loS = p0.cwiseMin(p1).cwiseMin(q0).cwiseMin(q1), hiS = p0.cwiseMax(p1).cwiseMax(q0).cwiseMax(q1);
    Vec3 loT = previous[n[0]], hiT = loT;
    for (int k = 0; k < 3; ++k) {
        loT = loT.cwiseMin(previous[n[k]]).cwiseMin(pos[n[k]]);
        hiT = hiT.cwiseMax(previous[n[k]]).cwiseMax(pos[n[k]]);
    }
    if ((loT.array() > hiS.array()).any() || (loS.array() > hiT.array()).any()) return false;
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
