#include <simcore/tools/tool_actions.h>

#include <simcore/math/closest_points.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace simcore {

bool betweenJaws(const ToolDef& def, double opening, const Vec3& p)
{
    const JawFrame up = jawFrame(def, opening, true);
    const JawFrame lo = jawFrame(def, opening, false);
    const Vec3 q = p - up.hinge;
    const double m = def.graspMargin_mm;
    return q.dot(up.inward) >= -m && q.dot(lo.inward) >= -m && std::abs(q.y()) <= 0.5 * def.jawWidth_mm && q.x() >= 0.0 &&
           q.x() <= def.jawLength_mm * up.along.x();
}

std::vector<GraspedNode> selectGraspNodes(const ToolDef& def, const Pose& pose, double opening, std::span<const Vec3> positions)
{
    std::vector<GraspedNode> out;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const Vec3 p = toToolFrame(pose, positions[i]);
        // The jaws close onto their mid-plane: that is where the node ends up held.
        if (betweenJaws(def, opening, p)) out.push_back({static_cast<std::int32_t>(i), Vec3(p.x(), p.y(), 0.0)});
    }
    return out;
}

Vec3 heldPosition(const Pose& pose, const GraspedNode& g) { return toSceneFrame(pose, g.contact_tool); }

std::optional<ThreadGrasp> selectThreadPoint(const ToolDef& def, const Pose& pose, double opening, std::span<const Vec3> polyline)
{
    const JawFrame up = jawFrame(def, opening, true);
    const JawFrame lo = jawFrame(def, opening, false);
    const double m = def.graspMargin_mm, hw = 0.5 * def.jawWidth_mm;
    // The region between the jaws is convex: five half-spaces n.q >= c (q from the hinge).
    const Vec3 ns[5] = {up.inward, lo.inward, Vec3(0, -1, 0), Vec3(0, 1, 0), Vec3(1, 0, 0)};
    const double cs[5] = {-m, -m, -hw, -hw, 0.0};
    const double xmax = def.jawLength_mm * up.along.x();
    std::optional<ThreadGrasp> best;
    double bestDist = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
        const Vec3 a = toToolFrame(pose, polyline[i]) - up.hinge;
        const Vec3 b = toToolFrame(pose, polyline[i + 1]) - up.hinge;
        double t0 = 0, t1 = 1;
        auto clip = [&](const Vec3& n, double c) {  // keep n.(a + t (b - a)) >= c
            const double fa = n.dot(a) - c, fb = n.dot(b) - c;
            if (fa < 0 && fb < 0) return false;
            if (fa < 0) t0 = std::max(t0, fa / (fa - fb));
            else if (fb < 0) t1 = std::min(t1, fa / (fa - fb));
            return t0 <= t1;
        };
        bool inside = true;
        for (int k = 0; k < 5 && inside; ++k) inside = clip(ns[k], cs[k]);
        if (inside) inside = clip(Vec3(-1, 0, 0), -xmax);
        if (!inside) continue;
        // Nearest to the tool tip (tool-frame origin = hinge + (L, 0, 0)) within the clipped part.
        const Vec3 tip(def.jawLength_mm, 0, 0);
        const double t = std::clamp(closestOnSegment(tip, a, b), t0, t1);
        const Vec3 q = a + t * (b - a);
        const double d = (q - tip).norm();
        if (d < bestDist) {
            bestDist = d;
            ThreadGrasp g;
            g.segment = static_cast<std::int32_t>(i);
            g.t = t;
            g.point = polyline[i] + t * (polyline[i + 1] - polyline[i]);
            const Vec3 pt = q + up.hinge;
            g.contact_tool = Vec3(pt.x(), pt.y(), 0.0);
            best = g;
        }
    }
    return best;
}

GraspLatch::Edge GraspLatch::update(const ToolDef& def, double opening)
{
    if (!closed_ && opening < def.graspClosure) {
        closed_ = true;
        return Edge::Grasp;
    }
    if (closed_ && opening >= def.graspClosure) {
        closed_ = false;
        return Edge::Release;
    }
    return Edge::None;
}

double jawPenetration(const JawFrame& j, const Vec3& p)
{
    const Vec3 q = p - j.hinge;
    const double u = q.dot(j.along), v = q.dot(j.across), w = -q.dot(j.inward);
    return std::min({u, j.length_mm - u, 0.5 * j.width_mm - std::abs(v), w, j.thickness_mm - w});
}

std::vector<PokedNode> pokeNodes(const ToolDef& def, const Pose& pose, double opening, std::span<const Vec3> positions)
{
    std::vector<PokedNode> out;
    const JawFrame jaws[2] = {jawFrame(def, opening, true), jawFrame(def, opening, false)};
    for (std::size_t i = 0; i < positions.size(); ++i) {
        Vec3 p = toToolFrame(pose, positions[i]);
        bool moved = false;
        // Closed jaws touch along their inner faces: pushing out of one jaw
        // can land in the other, so push until clear (at most once per jaw and again).
        for (int pass = 0; pass < 3; ++pass) {
            bool any = false;
            for (const JawFrame& j : jaws) {
                if (jawPenetration(j, p) <= 0) continue;
                const Vec3 q = p - j.hinge;
                const double u = q.dot(j.along), v = q.dot(j.across), w = -q.dot(j.inward);
                const double d[6] = {u, j.length_mm - u, 0.5 * j.width_mm + v, 0.5 * j.width_mm - v, w, j.thickness_mm - w};
                const Vec3 dir[6] = {-j.along, j.along, -j.across, j.across, j.inward, -j.inward};
                const int k = static_cast<int>(std::min_element(d, d + 6) - d);
                p += d[k] * dir[k];
                moved = any = true;
            }
            if (!any) break;
        }
        if (moved) out.push_back({static_cast<std::int32_t>(i), toSceneFrame(pose, p)});
    }
    return out;
}

bool inShearRegion(const ToolDef& def, double before, double after, const Vec3& p)
{
    const Vec3 q = p - Vec3(-def.jawLength_mm, 0, 0);
    if (q.x() <= 0) return false;
    if (Vec2(q.x(), q.z()).norm() > def.jawLength_mm) return false;
    const double phi = std::atan2(std::abs(q.z()), q.x());
    const double lo = jawHalfAngle_rad(def, std::min(before, after)), hi = jawHalfAngle_rad(def, std::max(before, after));
    return phi >= lo && phi <= hi;
}

std::vector<std::int32_t> cutSegments(const ToolDef& def, const Pose& pose, double before, double after,
                                      std::span<const Vec3> positions, std::span<const std::array<std::int32_t, 2>> segments)
{
    std::vector<std::int32_t> out;
    if (after >= before) return out;  // only closing blades cut
    for (std::size_t s = 0; s < segments.size(); ++s) {
        const Vec3 a = toToolFrame(pose, positions[static_cast<std::size_t>(segments[s][0])]);
        const Vec3 b = toToolFrame(pose, positions[static_cast<std::size_t>(segments[s][1])]);
        // The shear plane is y = 0; a segment crosses it where y changes sign.
        if ((a.y() > 0) == (b.y() > 0) || a.y() == b.y()) continue;
        const double t = a.y() / (a.y() - b.y());
        Vec3 x = a + t * (b - a);
        x.y() = 0;
        if (inShearRegion(def, before, after, x)) out.push_back(static_cast<std::int32_t>(s));
    }
    return out;
}

std::vector<std::int32_t> cutPolyline(const ToolDef& def, const Pose& pose, double before, double after, std::span<const Vec3> polyline)
{
    std::vector<std::array<std::int32_t, 2>> segs;
    for (std::size_t i = 0; i + 1 < polyline.size(); ++i) segs.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(i + 1)});
    return cutSegments(def, pose, before, after, polyline, segs);
}

}  // namespace simcore
