#pragma once
// What the display draws: plain arrays copied out of the simulation at a step
// boundary. The viewport turns it into geometry; simcore never sees the screen.
#include <simcore/scene_def.h>
#include <simcore/tissue/mass_spring.h>

#include <cstdint>
#include <string>
#include <vector>

namespace simcore {

struct RenderSurface {
    SurfaceTag tag = SurfaceTag::Outer;
    std::vector<std::uint32_t> indices;  // triangles into the object's positions
};

struct RenderObject {
    enum class Kind : std::uint8_t { Vessel, Thread, Instrument };
    std::string name;
    Kind kind = Kind::Vessel;
    std::vector<float> positions;          // x, y, z per node, mm
    std::vector<RenderSurface> surfaces;   // topology; unchanged between snapshots of one scene
    std::uint64_t topologyRevision = 0;    // bumped when surfaces change (tearing, cutting)
};

struct RenderSnapshot {
    std::uint64_t id = 0;       // increases with every published snapshot
    double time_s = 0.0;        // simulated time of the step it was taken at
    std::vector<RenderObject> objects;
};

// The drawable object of a mass-spring mesh in the given state, its triangles
// grouped by surface.
RenderObject renderObjectFor(const std::string& name, const MassSpringTemplate& mesh, const MassSpringState& state);

// The scene as built, at rest: what the viewport shows before a simulation runs.
RenderSnapshot restSnapshot(const SceneDef& scene);

}  // namespace simcore
