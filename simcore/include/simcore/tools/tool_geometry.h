#pragma once
// The jaws of a tool at a given opening, as rigid triangulated parts and as the
// planes and boxes the grasp / poke / cut functions use.
#include <simcore/math/vec.h>
#include <simcore/tools/tool_def.h>
#include <simcore/tracker/tracker_sample.h>

#include <array>
#include <vector>

namespace simcore {

struct ToolPart {
    enum class Role : std::uint8_t { UpperJaw, LowerJaw, Shaft };
    Role role = Role::Shaft;
    std::vector<Vec3> vertices;                  // tool frame, mm
    std::vector<std::array<int, 3>> triangles;   // counter-clockwise seen from outside
};

// One jaw in the tool frame: the box [0, L] x [-w/2, w/2] x [0, h] in the jaw's
// own axes (along, across, away from the other jaw) based at the hinge.
struct JawFrame {
    Vec3 hinge;     // mm
    Vec3 along;     // unit, hinge to tip
    Vec3 across;    // unit, +y
    Vec3 inward;    // unit normal of the inner face, towards the other jaw
    Vec3 tip() const;
    double length_mm = 0, width_mm = 0, thickness_mm = 0;
};

double jawHalfAngle_rad(const ToolDef& def, double opening);
JawFrame jawFrame(const ToolDef& def, double opening, bool upper);

// Upper jaw, lower jaw, shaft; tool frame.
std::vector<ToolPart> toolParts(const ToolDef& def, double opening);
// A part's vertices in the scene frame.
std::vector<Vec3> toScene(const ToolPart& part, const Pose& pose);

// Scene <-> tool frame.
Vec3 toToolFrame(const Pose& pose, const Vec3& scenePoint);
Vec3 toSceneFrame(const Pose& pose, const Vec3& toolPoint);

}  // namespace simcore
