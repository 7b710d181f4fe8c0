#pragma once
// What a tool does to the points of other objects, as pure functions over
// position arrays (scene frame, mm). The runtime applies the results to the
// tissue and suture state at step boundaries.
#include <simcore/tools/tool_geometry.h>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace simcore {

// ---- Grasp -----------------------------------------------------------------

// True when a tool-frame point lies between the jaws at this opening: within
// the jaws' length and width, on the inner side of both inner faces (with
// graspMargin_mm).
bool betweenJaws(const ToolDef& def, double opening, const Vec3& toolPoint);

struct GraspedNode {
    std::int32_t node = 0;
    Vec3 contact_tool = Vec3::Zero();  // where the node is held, tool frame, mm (on the jaws' mid-plane)
};

// Nodes between the jaws (pose = tool tip, opening = current opening).
std::vector<GraspedNode> selectGraspNodes(const ToolDef& def, const Pose& pose, double opening, std::span<const Vec3> positions);

// Where a grasped node must be for the current tool pose (scene frame, mm).
Vec3 heldPosition(const Pose& pose, const GraspedNode& g);

struct ThreadGrasp {
    std::int32_t segment = 0;  // segment i joins points i and i+1
    double t = 0;              // parameter along the segment, [0, 1]
    Vec3 point = Vec3::Zero(); // the grasped thread point, scene frame, mm
    Vec3 contact_tool = Vec3::Zero();  // where it is held, tool frame, mm
};

// The point of a polyline (thread, needle) between the jaws nearest the tip,
// if any part of it is between them.
std::optional<ThreadGrasp> selectThreadPoint(const ToolDef& def, const Pose& pose, double opening, std::span<const Vec3> polyline);

// Grasp / release edges of the jaw opening (hysteresis at graspClosure).
class GraspLatch {
public:
    enum class Edge : std::uint8_t { None, Grasp, Release };
    Edge update(const ToolDef& def, double opening);
    bool closed() const { return closed_; }

private:
    bool closed_ = false;
};

// ---- Poke ------------------------------------------------------------------

struct PokedNode {
    std::int32_t node = 0;
    Vec3 position = Vec3::Zero();  // pushed position, scene frame, mm
};

// Nodes inside a jaw's volume, each moved to the nearest face of that jaw (the
// shortest way out). Nodes outside both jaws are not returned.
std::vector<PokedNode> pokeNodes(const ToolDef& def, const Pose& pose, double opening, std::span<const Vec3> positions);

// Signed depth of a tool-frame point inside a jaw box (> 0 inside), mm.
double jawPenetration(const JawFrame& jaw, const Vec3& toolPoint);

// ---- Cut -------------------------------------------------------------------

// The blades closing from openingBefore to openingAfter shear the region of the
// tool's x-z plane (y = 0) within bladeLength of the hinge whose angle from the
// tool axis lies between the two half-angles (either side). Returns the indices
// of the segments (links, thread segments) crossing that region, increasing.
std::vector<std::int32_t> cutSegments(const ToolDef& def, const Pose& pose, double openingBefore, double openingAfter,
                                      std::span<const Vec3> positions, std::span<const std::array<std::int32_t, 2>> segments);

// Same for a polyline (segment i = points i, i+1).
std::vector<std::int32_t> cutPolyline(const ToolDef& def, const Pose& pose, double openingBefore, double openingAfter,
                                      std::span<const Vec3> polyline);

// True when the tool-frame point on the shear plane (y = 0) is in the sheared region.
bool inShearRegion(const ToolDef& def, double openingBefore, double openingAfter, const Vec3& toolPoint);

}  // namespace simcore
