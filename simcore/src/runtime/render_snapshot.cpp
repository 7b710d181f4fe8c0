#include <simcore/runtime/render_snapshot.h>

#include <simcore/tissue/vessel_builder.h>

#include <map>

namespace simcore {

RenderObject renderObjectFor(const std::string& name, const MassSpringTemplate& mesh, const MassSpringState& state)
{
    RenderObject o;
    o.name = name;
    o.kind = RenderObject::Kind::Vessel;
    o.positions.reserve(state.positions.size() * 3);
    for (const Vec3& p : state.positions) {
        o.positions.push_back(float(p.x()));
        o.positions.push_back(float(p.y()));
        o.positions.push_back(float(p.z()));
    }
    std::map<SurfaceTag, std::size_t> slot;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const SurfaceTag tag = mesh.triangleTags[t];
        auto [it, inserted] = slot.try_emplace(tag, o.surfaces.size());
        if (inserted) o.surfaces.push_back(RenderSurface{tag, {}});
        auto& idx = o.surfaces[it->second].indices;
        for (auto v : mesh.triangles[t]) idx.push_back(std::uint32_t(v));
    }
    return o;
}

RenderSnapshot restSnapshot(const SceneDef& scene)
{
    RenderSnapshot snap;
    for (const VesselObjectDef& v : scene.vessels) {
        const BuiltVessel built = buildVessel(v.vessel);
        snap.objects.push_back(renderObjectFor(v.name, built.mesh, restState(built.mesh)));
    }
    return snap;
}

}  // namespace simcore
