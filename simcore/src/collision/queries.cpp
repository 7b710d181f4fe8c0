#include "narrow_phase.h"

#include <simcore/collision/queries.h>
#include <simcore/math/closest_points.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace simcore {

namespace {

// Median splits keep trees balanced (depth <= log2(n) + 1), so a fixed stack is
// ample: 64 levels would hold 2^63 primitives.
constexpr int kStack = 128;

bool overlaps(const Sphere& s, const Vec3& c, double r)
{
    const double reach = s.radius + r;
    return (s.center - c).squaredNorm() <= reach * reach;
}

Sphere boundingSphere(const Vec3* pts, int n)
{
    Vec3 lo = pts[0], hi = pts[0];
    for (int i = 1; i < n; ++i) lo = lo.cwiseMin(pts[i]), hi = hi.cwiseMax(pts[i]);
    const Vec3 c = 0.5 * (lo + hi);
    double r2 = 0;
    for (int i = 0; i < n; ++i) r2 = std::max(r2, (pts[i] - c).squaredNorm());
    return {c, std::sqrt(r2) * (1 + 1e-12) + 1e-12};
}

// False when `node` is a leaf of at most two capsules or triangles none of whose
// inflated cores reaches sphere s; true otherwise (the caller then tests on). A
// leaf's sphere is loose around a slender capsule or a long tool face, the
// primitive's own distance to the other sphere is not.
bool leafReaches(const SphereTree& t, int node, std::span<const Vec3> pos, const Sphere& s)
{
    const PrimitiveList& prims = t.primitives();
    if (prims.kind == PrimitiveKind::Point) return true;
    const auto leaf = t.leafPrimitives(node);
    if (leaf.size() > 2) return true;
    const double reach = s.radius + prims.radius_mm;
    const double limit = reach * reach * (1 + 1e-12) + 1e-24;
    for (const auto p : leaf) {
        const auto& n = prims.nodes[p];
        const Vec3 &p0 = pos[n[0]], &p1 = pos[n[1]];
        Vec3 q;
        if (prims.kind == PrimitiveKind::Capsule) q = p0 + closestOnSegment(s.center, p0, p1) * (p1 - p0);
        else {
            // The plane first: a cross and a dot product prune most spheres off a big face.
            const Vec3& p2 = pos[n[2]];
            const Vec3 nrm = (p1 - p0).cross(p2 - p0);
            const double h = nrm.dot(s.center - p0);
            if (h * h > limit * nrm.squaredNorm()) continue;
            q = closestPointTriangle(s.center, p0, p1, p2).point;
        }
        if ((q - s.center).squaredNorm() <= limit) return true;
    }
    return false;
}

// Visit every leaf whose sphere passes `test`, calling `leaf(primitive)` for each primitive.
template <class Test, class Leaf>
void descend(const SphereTree& tree, Test&& test, Leaf&& leaf)
{
    if (tree.nodeCount() == 0) return;
    int stack[kStack];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const int n = stack[--top];
        if (!test(tree.sphere(n))) continue;
        if (tree.isLeaf(n)) {
            for (const auto p : tree.leafPrimitives(n)) leaf(p);
        } else {
            stack[top++] = tree.firstChild(n);
            stack[top++] = tree.firstChild(n) + 1;
        }
    }
}

}  // namespace

void querySphere(const SphereTree& tree, std::span<const Vec3> positions, const Sphere& probe,
                 std::vector<PrimitiveHit>& out)
{
    PrimitiveHit hit;
    descend(
        tree, [&](const Sphere& s) { return overlaps(s, probe.center, probe.radius); },
        [&](int p) {
            if (detail::sphereHit(tree.primitives(), p, positions, probe, hit)) out.push_back(hit);
        });
}

void querySegment(const SphereTree& triangles, std::span<const Vec3> positions, const Vec3& p0, const Vec3& p1,
                  std::vector<SegmentHit>& out)
{
    if (triangles.primitives().kind != PrimitiveKind::Triangle) return;
    const std::size_t from = out.size();
    SegmentHit hit;
    descend(
        triangles,
        [&](const Sphere& s) {
            const Vec3 q = p0 + closestOnSegment(s.center, p0, p1) * (p1 - p0);
            return (q - s.center).squaredNorm() <= s.radius * s.radius;
        },
        [&](int p) {
            if (detail::segmentHit(triangles.primitives(), p, positions, p0, p1, hit)) out.push_back(hit);
        });
    detail::sortSegmentHits(out, from);
}

void queryPairs(const SphereTree& a, std::span<const Vec3> positionsA, const SphereTree& b,
                std::span<const Vec3> positionsB, std::vector<PairHit>& out)
{
    if (a.nodeCount() == 0 || b.nodeCount() == 0) return;
    struct P {
        int i, j;
    };
    P stack[2 * kStack];
    int top = 0;
    stack[top++] = {0, 0};
    PairHit hit;
    const double reach = a.primitives().radius_mm + b.primitives().radius_mm;
    while (top > 0) {
        const P q = stack[--top];
        const Sphere& sa = a.sphere(q.i);
        const Sphere& sb = b.sphere(q.j);
        if (!overlaps(sa, sb.center, sb.radius)) continue;
        const bool la = a.isLeaf(q.i), lb = b.isLeaf(q.j);
        if (la && !leafReaches(a, q.i, positionsA, sb)) continue;
        if (lb && !leafReaches(b, q.j, positionsB, sa)) continue;
        if (la && lb) {
            // Boxes once per leaf primitive, not once per pair.
            const auto ap = a.leafPrimitives(q.i);
            const auto bp = b.leafPrimitives(q.j);
            detail::PrimitiveBox boxA[8];
            for (std::size_t x = 0; x < ap.size(); ++x) boxA[x] = detail::primitiveBox(a.primitives(), ap[x], positionsA);
            for (const auto pb : bp) {
                const detail::PrimitiveBox boxB = detail::primitiveBox(b.primitives(), pb, positionsB);
                for (std::size_t x = 0; x < ap.size(); ++x)
                    if (!detail::boxesApart(boxA[x], boxB, reach)
                        && detail::pairHit(a.primitives(), ap[x], positionsA, b.primitives(), pb, positionsB, hit))
                        out.push_back(hit);
            }
        } else if (lb || (!la && sa.radius >= sb.radius)) {
            stack[top++] = {a.firstChild(q.i), q.j};
            stack[top++] = {a.firstChild(q.i) + 1, q.j};
        } else {
            stack[top++] = {q.i, b.firstChild(q.j)};
            stack[top++] = {q.i, b.firstChild(q.j) + 1};
        }
    }
}

void querySelf(const SphereTree& tree, std::span<const Vec3> positions, std::vector<PairHit>& out)
{
    if (tree.nodeCount() == 0) return;
    const PrimitiveList& prims = tree.primitives();
    struct P {
        int i, j;
    };
    P stack[3 * kStack];
    int top = 0;
    stack[top++] = {0, 0};
    PairHit hit;
    auto test = [&](int pa, int pb) {
        if (pa > pb) std::swap(pa, pb);
        if (detail::sharesNode(prims, pa, pb)) return;
        if (detail::pairHit(prims, pa, positions, prims, pb, positions, hit)) out.push_back(hit);
    };
    while (top > 0) {
        const P q = stack[--top];
        if (q.i == q.j) {
            if (tree.isLeaf(q.i)) {
                const auto ps = tree.leafPrimitives(q.i);
                for (std::size_t x = 0; x < ps.size(); ++x)
                    for (std::size_t y = x + 1; y < ps.size(); ++y) test(ps[x], ps[y]);
            } else {
                const int l = tree.firstChild(q.i);
                stack[top++] = {l, l};
                stack[top++] = {l + 1, l + 1};
                stack[top++] = {l, l + 1};
            }
            continue;
        }
        const Sphere& sa = tree.sphere(q.i);
        const Sphere& sb = tree.sphere(q.j);
        if (!overlaps(sa, sb.center, sb.radius)) continue;
        const bool la = tree.isLeaf(q.i), lb = tree.isLeaf(q.j);
        if (la && lb) {
            for (const auto pa : tree.leafPrimitives(q.i))
                for (const auto pb : tree.leafPrimitives(q.j)) test(pa, pb);
        } else if (lb || (!la && sa.radius >= sb.radius)) {
            stack[top++] = {tree.firstChild(q.i), q.j};
            stack[top++] = {tree.firstChild(q.i) + 1, q.j};
        } else {
            stack[top++] = {q.i, tree.firstChild(q.j)};
            stack[top++] = {q.i, tree.firstChild(q.j) + 1};
        }
    }
}

ClosestHit closestPrimitive(const SphereTree& tree, std::span<const Vec3> positions, const Vec3& p, double maxDistance)
{
    ClosestHit best;
    if (tree.nodeCount() == 0) return best;
    const PrimitiveList& prims = tree.primitives();
    double bound = maxDistance;
    struct E {
        int node;
        double lower;
    };
    E stack[kStack];
    int top = 0;
    auto lower = [&](int n) { return (tree.sphere(n).center - p).norm() - tree.sphere(n).radius; };
    stack[top++] = {0, lower(0)};
    while (top > 0) {
        const E e = stack[--top];
        if (e.lower > bound) continue;
        if (tree.isLeaf(e.node)) {
            for (const auto prim : tree.leafPrimitives(e.node)) {
                const ClosestPair c = detail::closestPointCore(p, prims, prim, positions);
                const double d = c.distance - prims.radius_mm;
                if (d > maxDistance) continue;
                if (!best.found || d < best.distance || (d == best.distance && prim < best.primitive)) {
                    best = {true, prim, c.onA, d};
                    bound = std::min(bound, d);
                }
            }
            continue;
        }
        const int l = tree.firstChild(e.node);
        E a{l, lower(l)}, b{l + 1, lower(l + 1)};
        if (a.lower < b.lower) std::swap(a, b);  // nearer child on top of the stack
        stack[top++] = a;
        stack[top++] = b;
    }
    return best;
}

double maxDisplacement(std::span<const Vec3> previous, std::span<const Vec3> positions)
{
    if (previous.size() != positions.size())
        throw std::invalid_argument("maxDisplacement: previous and current position arrays differ in size");
    double m2 = 0;
    for (std::size_t i = 0; i < positions.size(); ++i) m2 = std::max(m2, (positions[i] - previous[i]).squaredNorm());
    return std::sqrt(m2);
}

double maxDisplacement(std::span<const Vec3> previous, std::span<const Vec3> positions,
                       std::span<const std::int32_t> movedNodes)
{
    if (previous.size() != positions.size())
        throw std::invalid_argument("maxDisplacement: previous and current position arrays differ in size");
    double m2 = 0;
    for (const auto i : movedNodes) m2 = std::max(m2, (positions[i] - previous[i]).squaredNorm());
    return std::sqrt(m2);
}

void querySweptSegment(const SphereTree& triangles, std::span<const Vec3> previous, std::span<const Vec3> positions,
                       const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, std::vector<SweptHit>& out)
{
    if (triangles.primitives().kind != PrimitiveKind::Triangle) return;
    querySweptSegment(triangles, previous, positions, maxDisplacement(previous, positions), p0, p1, q0, q1, out);
}

void querySweptSegment(const SphereTree& triangles, std::span<const Vec3> previous, std::span<const Vec3> positions,
                       double maxMotion, const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                       std::vector<SweptHit>& out)
{
    if (triangles.primitives().kind != PrimitiveKind::Triangle) return;
    const std::size_t from = out.size();
    // The tree bounds the triangles at the end of the step; every node moved at
    // most `inflate` during it, and the segment stays in the hull of its four end points.
    const double inflate = maxMotion * (1 + 1e-12) + 1e-12;
    const Vec3 pts[4] = {p0, p1, q0, q1};
    const Sphere probe = boundingSphere(pts, 4);
    SweptHit hit;
    descend(
        triangles, [&](const Sphere& s) { return overlaps(s, probe.center, probe.radius + inflate); },
        [&](int p) {
            if (detail::sweptHit(triangles.primitives(), p, previous, positions, p0, p1, q0, q1, hit))
                out.push_back(hit);
        });
    detail::sortSweptHits(out, from);
}

}  // namespace simcore
