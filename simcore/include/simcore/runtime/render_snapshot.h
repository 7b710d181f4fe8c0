#pragma once
// What the display draws: plain arrays copied out of the simulation at a step
// boundary. The viewport turns it into geometry; simcore never sees the screen.
// Everything here is in the scene frame (mm, z up) unless a field says otherwise.
#include <simcore/scene_def.h>
#include <simcore/tissue/mass_spring.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace simcore {

struct RenderSurface {
    SurfaceTag tag = SurfaceTag::Outer;
    std::vector<std::uint32_t> indices;  // triangles into the object's positions
};

// Linear RGB, each channel 0..1.
using RenderColour = std::array<float, 3>;

// How a tube's nodes are numbered, so that a display can draw a subset of its rings
// (coarser far from the ends) or only part of its lumen: node(hull, ring, k) =
// (hull * rings + ring) * nodesPerRing + k, hull 0 the outer wall, 1 the lumen side,
// k periodic around the ring. All 0 (empty) for a mesh without this structure.
struct RenderRings {
    int hulls = 0;         // count of wall layers (2 for a built vessel)
    int rings = 0;         // count along the axis, ring 0 at the vessel's start
    int nodesPerRing = 0;  // count around, periodic
    bool empty() const { return hulls <= 0 || rings <= 0 || nodesPerRing <= 0; }
    std::uint32_t node(int hull, int ring, int k) const
    {
        return std::uint32_t((hull * rings + ring) * nodesPerRing + k);
    }
};

struct RenderObject {
    enum class Kind : std::uint8_t { Vessel, Thread, Instrument };
    std::string name;
    Kind kind = Kind::Vessel;
    std::vector<float> positions;          // x, y, z per node, mm
    std::vector<RenderSurface> surfaces;   // topology; unchanged between snapshots of one scene
    std::uint64_t topologyRevision = 0;    // bumped when surfaces change (tearing, cutting)
    std::optional<RenderColour> colour;    // overrides the per-surface default colours
    RenderRings rings;                     // node numbering of a tube; empty for other meshes
};

// A rigid pose: scene point of the local origin and orientation, local -> scene.
struct RenderPose {
    std::array<double, 3> position_mm{0.0, 0.0, 0.0};
    std::array<double, 4> orientation_wxyz{1.0, 0.0, 0.0, 0.0};  // unit quaternion
};

// The curved needle at the head of the suture: an arc of a circle in its local
// x-y plane, centred on the local origin, from angle 0 (the swage, where the
// thread leaves) counter-clockwise over arc_rad to the point.
struct RenderNeedle {
    RenderPose pose;
    double curveRadius_mm = 1.894;   // 3/8 circle with a 3.5 mm chord
    double arc_rad = 2.356194490192345;  // 3/8 of a full turn
    double wireRadius_mm = 0.035;    // 70 µm needle body
};

// The suture as the display sees it: a polyline drawn as a tube.
struct RenderThread {
    std::string name;                 // e.g. "suture"
    std::vector<float> points;        // x, y, z per chain node, mm, from the needle to the tail
    double radius_mm = 0.01;          // 10-0 nylon: 0.02 mm diameter
    std::optional<RenderNeedle> needle;
    std::optional<RenderColour> colour;
};

// One rigid triangulated part of an instrument in the instrument's local frame.
// Jaws turn about a hinge line by ±half the jaw opening.
struct RenderPart {
    enum class Role : std::uint8_t { Body, Jaw };
    std::string name;
    Role role = Role::Body;
    std::vector<float> positions;              // x, y, z per vertex, mm, local frame
    std::vector<std::uint32_t> indices;        // triangles
    std::array<double, 3> hinge_mm{0, 0, 0};   // a point of the hinge line, local frame
    std::array<double, 3> hingeAxis{0, 1, 0};  // unit direction of the hinge line
    double openingSign = 0.0;                  // +1 / -1: which way this jaw opens
};

struct RenderInstrument {
    enum class Kind : std::uint8_t { Forceps, NeedleHolder };
    std::string name;              // e.g. "forceps_left"
    Kind kind = Kind::Forceps;
    RenderPose pose;               // the tip's frame: jaws close at the origin, shaft along +z
    double jawOpening_rad = 0.0;   // full angle between the jaws
    std::vector<RenderPart> parts;
    std::uint64_t partsRevision = 0;  // bumped when parts change (another instrument)
    std::optional<RenderColour> colour;
};

struct RenderSnapshot {
    std::uint64_t id = 0;       // increases with every published snapshot
    double time_s = 0.0;        // simulated time of the step it was taken at
    std::vector<RenderObject> objects;
    std::vector<RenderThread> threads;
    std::vector<RenderInstrument> instruments;
};

// The drawable object of a mass-spring mesh in the given state, its triangles
// grouped by surface.
RenderObject renderObjectFor(const std::string& name, const MassSpringTemplate& mesh, const MassSpringState& state);

// Rigid parts of a microsurgical instrument of that kind (shaft, two jaws),
// tip at the local origin, shaft along local +z, jaws opening in the x-z plane.
std::vector<RenderPart> instrumentParts(RenderInstrument::Kind kind);

// Both instruments at their resting pose beside the anastomosis gap: forceps on
// the left (−y), needle holder on the right (+y), tips 1.5 mm above the vessels,
// shafts leaning outwards towards the surgeon's hands. Their ids: 0 and 1.
std::vector<RenderInstrument> defaultInstruments();

// A suture at rest for a scene without a simulation: the needle held at its
// middle in the jaws of `holder`, the thread trailing from the swage down onto a
// mat at height floor_z (mm), `length_mm` long.
RenderThread restingSuture(const RenderInstrument& holder, double floor_z, double length_mm = 12.0);

// The scene as built, at rest: what the viewport shows before a simulation runs.
// Carries vessels only; add defaultInstruments() for a scene with hands.
RenderSnapshot restSnapshot(const SceneDef& scene);

}  // namespace simcore
