#include "vessel_lod.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace ui::viewport {

namespace {

Eigen::Vector3f nodeAt(const std::vector<float>& p, std::uint32_t i)
{
    return {p[3 * std::size_t(i)], p[3 * std::size_t(i) + 1], p[3 * std::size_t(i) + 2]};
}

Eigen::Vector3f ringCentre(const std::vector<float>& p, const simcore::RenderRings& g, int hull, int ring)
{
    Eigen::Vector3f c = Eigen::Vector3f::Zero();
    for (int k = 0; k < g.nodesPerRing; ++k) c += nodeAt(p, g.node(hull, ring, k));
    return c / float(g.nodesPerRing);
}

const simcore::RenderSurface* surfaceOf(const simcore::RenderObject& o, simcore::SurfaceTag tag)
{
    const simcore::RenderSurface* found = nullptr;
    for (const auto& s : o.surfaces)
        if (s.tag == tag) {
            if (found) return nullptr;  // more than one: not the builder's layout
            found = &s;
        }
    return found;
}

// Bands of drawn rings from the start (or the end) whose far ring lies at least
// `depth_mm` along the centreline from the opening.
int bandsFor(const std::vector<float>& p, const RingPlan& plan, bool start, float depth_mm)
{
    const int n = int(plan.drawn.size());
    auto ringAt = [&](int i) { return plan.drawn[std::size_t(start ? i : n - 1 - i)]; };
    float s = 0.f;
    Eigen::Vector3f prev = ringCentre(p, plan.rings, 0, ringAt(0));
    for (int i = 1; i < n; ++i) {
        const Eigen::Vector3f c = ringCentre(p, plan.rings, 0, ringAt(i));
        s += (c - prev).norm();
        prev = c;
        if (s >= depth_mm) return i;
    }
    return n - 1;
}

}  // namespace

bool isRingTube(const simcore::RenderObject& o)
{
    const simcore::RenderRings& g = o.rings;
    if (g.empty() || g.hulls != 2 || g.rings < 2 || g.nodesPerRing < 3) return false;
    if (o.positions.size() != 3 * std::size_t(g.hulls) * std::size_t(g.rings) * std::size_t(g.nodesPerRing)) return false;
    const auto* outer = surfaceOf(o, simcore::SurfaceTag::Outer);
    const auto* lumen = surfaceOf(o, simcore::SurfaceTag::Lumen);
    const std::size_t bandIndices = 6 * std::size_t(g.rings - 1) * std::size_t(g.nodesPerRing);
    if (!outer || !lumen || outer->indices.size() != bandIndices || lumen->indices.size() != bandIndices) return false;
    // The builder's first triangle of each hull: the numbering is the one assumed here.
    const std::vector<std::uint32_t> o0{g.node(0, 0, 0), g.node(0, 0, 1), g.node(0, 1, 1)};
    const std::vector<std::uint32_t> l0{g.node(1, 0, 0), g.node(1, 1, 1), g.node(1, 0, 1)};
    return std::equal(o0.begin(), o0.end(), outer->indices.begin()) && std::equal(l0.begin(), l0.end(), lumen->indices.begin());
}

RingPlan planRings(const simcore::RenderObject& o, const RingDetail& detail)
{
    RingPlan plan;
    plan.rings = o.rings;
    const int R = o.rings.rings;
    std::vector<float> s(std::size_t(R), 0.f);  // centreline distance from ring 0
    Eigen::Vector3f prev = ringCentre(o.positions, o.rings, 0, 0);
    for (int r = 1; r < R; ++r) {
        const Eigen::Vector3f c = ringCentre(o.positions, o.rings, 0, r);
        s[std::size_t(r)] = s[std::size_t(r - 1)] + (c - prev).norm();
        prev = c;
    }
    const float length = s.back();
    for (int r = 0; r < R; ++r) {
        const float at = s[std::size_t(r)];
        const bool nearEnd = at <= detail.fullDetailNearEnds_mm || length - at <= detail.fullDetailNearEnds_mm;
        // Skipping r is allowed while the gap it leaves stays within the spacing.
        const bool gapTooWide =
            r + 1 < R && !plan.drawn.empty() && s[std::size_t(r + 1)] - s[std::size_t(plan.drawn.back())] > detail.maxSpacing_mm;
        if (r == 0 || r == R - 1 || nearEnd || gapTooWide) plan.drawn.push_back(r);
    }
    return plan;
}

std::vector<std::uint32_t> hullBands(const RingPlan& plan, int hull, int from, int to)
{
    const simcore::RenderRings& g = plan.rings;
    const int N = g.nodesPerRing;
    std::vector<std::uint32_t> out;
    out.reserve(std::size_t(std::max(0, to - from)) * std::size_t(N) * 6);
    for (int i = from; i < to; ++i) {
        const int a = plan.drawn[std::size_t(i)], b = plan.drawn[std::size_t(i + 1)];
        for (int k = 0; k < N; ++k) {
            const int kn = (k + 1) % N;
            if (hull == 0)
                out.insert(out.end(), {g.node(0, a, k), g.node(0, a, kn), g.node(0, b, kn), g.node(0, a, k), g.node(0, b, kn),
                                       g.node(0, b, k)});
            else
                out.insert(out.end(), {g.node(1, a, k), g.node(1, b, kn), g.node(1, a, kn), g.node(1, a, k), g.node(1, b, k),
                                       g.node(1, b, kn)});
        }
    }
    return out;
}

float visibleLumenDepth(const std::vector<float>& p, const RingPlan& plan, bool start, const Eigen::Vector3f& eye,
                        float marginAngle_rad)
{
    const simcore::RenderRings& g = plan.rings;
    const int end = start ? 0 : g.rings - 1, step = start ? 1 : -1;
    const Eigen::Vector3f c = ringCentre(p, g, 0, end);
    // The axis at the opening: towards a ring about half a millimetre inside.
    Eigen::Vector3f inside = c;
    for (int r = end + step; r >= 0 && r < g.rings; r += step) {
        inside = ringCentre(p, g, 0, r);
        if ((inside - c).norm() >= 0.5f) break;
    }
    const Eigen::Vector3f axis = (inside - c).normalized();
    const Eigen::Vector3f ci = ringCentre(p, g, 1, end);
    float radius = 0.f;
    for (int k = 0; k < g.nodesPerRing; ++k) radius += (nodeAt(p, g.node(1, end, k)) - ci).norm();
    const float diameter = 2.f * radius / float(g.nodesPerRing);
    const float cosTheta = (c - eye).normalized().dot(axis);
    if (!(cosTheta > 0.f)) return 0.f;
    const float theta = std::max(std::acos(std::min(cosTheta, 1.f)) - marginAngle_rad, 1e-3f);
    return diameter / std::tan(theta);
}

LumenCut lumenCut(const std::vector<float>& p, const RingPlan& plan, const std::vector<Eigen::Vector3f>& eyes, float margin_mm,
                  float marginAngle_rad)
{
    LumenCut cut;
    const int bands = int(plan.drawn.size()) - 1;
    for (bool start : {true, false}) {
        float depth = 0.f;
        for (const auto& e : eyes) depth = std::max(depth, visibleLumenDepth(p, plan, start, e, marginAngle_rad));
        (start ? cut.fromStart : cut.fromEnd) = bandsFor(p, plan, start, depth + margin_mm);
    }
    if (cut.fromStart + cut.fromEnd >= bands) cut = LumenCut{bands, 0};
    return cut;
}

std::vector<std::uint32_t> lumenTriangles(const RingPlan& plan, const LumenCut& cut)
{
    const int bands = int(plan.drawn.size()) - 1;
    if (cut.whole(plan)) return hullBands(plan, 1, 0, bands);
    std::vector<std::uint32_t> out = hullBands(plan, 1, 0, cut.fromStart);
    const std::vector<std::uint32_t> tail = hullBands(plan, 1, bands - cut.fromEnd, bands);
    out.insert(out.end(), tail.begin(), tail.end());
    return out;
}

std::vector<std::uint32_t> lumenPlugs(const RingPlan& plan, const LumenCut& cut)
{
    std::vector<std::uint32_t> out;
    if (cut.whole(plan)) return out;
    const simcore::RenderRings& g = plan.rings;
    const int n = int(plan.drawn.size());
    // k runs counter-clockwise about the axis from ring 0 to the last ring: a fan in
    // increasing k faces towards the last ring, the reversed fan towards ring 0.
    const int startRing = plan.drawn[std::size_t(cut.fromStart)];
    const int endRing = plan.drawn[std::size_t(n - 1 - cut.fromEnd)];
    for (int k = 1; k + 1 < g.nodesPerRing; ++k) {
        out.insert(out.end(), {g.node(1, startRing, 0), g.node(1, startRing, k + 1), g.node(1, startRing, k)});
        out.insert(out.end(), {g.node(1, endRing, 0), g.node(1, endRing, k), g.node(1, endRing, k + 1)});
    }
    return out;
}

}  // namespace ui::viewport
