#include <simcore/tools/tool_geometry.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace simcore {

Vec3 JawFrame::tip() const { return hinge + length_mm * along; }

double jawHalfAngle_rad(const ToolDef& def, double opening)
{
    return 0.5 * std::clamp(opening, 0.0, 1.0) * def.maxOpening_deg * std::numbers::pi / 180.0;
}

JawFrame jawFrame(const ToolDef& def, double opening, bool upper)
{
    const double a = jawHalfAngle_rad(def, opening);
    const double s = upper ? 1.0 : -1.0;
    JawFrame j;
    j.hinge = Vec3(-def.jawLength_mm, 0, 0);
    j.along = Vec3(std::cos(a), 0, s * std::sin(a));
    j.across = Vec3(0, 1, 0);
    j.inward = Vec3(std::sin(a), 0, -s * std::cos(a));
    j.length_mm = def.jawLength_mm;
    j.width_mm = def.jawWidth_mm;
    j.thickness_mm = def.jawThickness_mm;
    return j;
}

namespace {

// A box from an origin and three edge vectors, outward-facing triangles.
ToolPart box(ToolPart::Role role, const Vec3& o, const Vec3& e0, const Vec3& e1, const Vec3& e2)
{
    ToolPart p;
    p.role = role;
    for (int i = 0; i < 8; ++i) p.vertices.push_back(o + ((i & 1) ? e0 : Vec3::Zero()) + ((i & 2) ? e1 : Vec3::Zero()) + ((i & 4) ? e2 : Vec3::Zero()));
    // Faces as quads (a, b, c, d) counter-clockwise for a right-handed (e0, e1, e2).
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    const bool flip = e0.cross(e1).dot(e2) < 0;
    for (const auto& q : quads) {
        if (flip) {
            p.triangles.push_back({q[0], q[2], q[1]});
            p.triangles.push_back({q[0], q[3], q[2]});
        } else {
            p.triangles.push_back({q[0], q[1], q[2]});
            p.triangles.push_back({q[0], q[2], q[3]});
        }
    }
    return p;
}

}  // namespace

std::vector<ToolPart> toolParts(const ToolDef& def, double opening)
{
    std::vector<ToolPart> parts;
    for (bool upper : {true, false}) {
        const JawFrame j = jawFrame(def, opening, upper);
        const Vec3 o = j.hinge - 0.5 * j.width_mm * j.across;
        parts.push_back(box(upper ? ToolPart::Role::UpperJaw : ToolPart::Role::LowerJaw, o, j.length_mm * j.along,
                            j.width_mm * j.across, -j.thickness_mm * j.inward));
    }
    const double hw = 0.5 * def.shaftWidth_mm;
    const Vec3 hinge(-def.jawLength_mm, 0, 0);
    parts.push_back(box(ToolPart::Role::Shaft, hinge + Vec3(-def.shaftLength_mm, -hw, -hw), Vec3(def.shaftLength_mm, 0, 0),
                        Vec3(0, 2 * hw, 0), Vec3(0, 0, 2 * hw)));
    return parts;
}

Vec3 toToolFrame(const Pose& pose, const Vec3& p) { return pose.orientation.conjugate() * (p - pose.position_mm); }
Vec3 toSceneFrame(const Pose& pose, const Vec3& p) { return pose.orientation * p + pose.position_mm; }

std::vector<Vec3> toScene(const ToolPart& part, const Pose& pose)
{
    std::vector<Vec3> out;
    out.reserve(part.vertices.size());
    for (const Vec3& v : part.vertices) out.push_back(toSceneFrame(pose, v));
    return out;
}

}  // namespace simcore
