#include <simcore/runtime/render_snapshot.h>

#include <simcore/tissue/vessel_builder.h>

#include <cmath>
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
    if (!mesh.grid.empty() && mesh.grid.nodeCount() == state.positions.size())
        o.rings = RenderRings{mesh.grid.layers, mesh.grid.rings, mesh.grid.around};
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

namespace {

// A closed prism between two parallel polygons of equal corner count: a frustum
// of the instrument (a shaft piece or a tapering jaw). Corners given at z0 and z1.
struct Section {
    double z;
    double cx, cy;  // centre, mm
    double hx, hy;  // half extents, mm
};

void addPrism(RenderPart& part, const Section& a, const Section& b, int corners)
{
    const auto base = std::uint32_t(part.positions.size() / 3);
    for (const Section* s : {&a, &b}) {
        for (int k = 0; k < corners; ++k) {
            const double phi = 2.0 * M_PI * (k + 0.5) / corners;
            part.positions.push_back(float(s->cx + s->hx * std::cos(phi)));
            part.positions.push_back(float(s->cy + s->hy * std::sin(phi)));
            part.positions.push_back(float(s->z));
        }
    }
    const auto n = std::uint32_t(corners);
    for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t k1 = (k + 1) % n;
        part.indices.insert(part.indices.end(), {base + k, base + k1, base + n + k1, base + k, base + n + k1, base + n + k});
    }
    for (std::uint32_t k = 1; k + 1 < n; ++k) {  // caps
        part.indices.insert(part.indices.end(), {base, base + k + 1, base + k});
        part.indices.insert(part.indices.end(), {base + n, base + n + k, base + n + k + 1});
    }
}

struct InstrumentShape {
    double jawLength_mm, jawWidthHinge_mm, jawWidthTip_mm, jawThickness_mm;
    double shaftRadius_mm, shaftLength_mm;
};

}  // namespace

std::vector<RenderPart> instrumentParts(RenderInstrument::Kind kind)
{
    // Jeweller's-type microforceps: fine 4 mm tips; a needle holder: shorter, broader jaws.
    const InstrumentShape s = kind == RenderInstrument::Kind::Forceps
                                  ? InstrumentShape{4.0, 0.35, 0.10, 0.12, 0.35, 40.0}
                                  : InstrumentShape{2.5, 0.50, 0.25, 0.16, 0.45, 40.0};
    std::vector<RenderPart> parts;
    RenderPart shaft;
    shaft.name = "shaft";
    addPrism(shaft, {s.jawLength_mm, 0, 0, s.shaftRadius_mm * 0.6, s.shaftRadius_mm * 0.6},
             {s.jawLength_mm + 2.0, 0, 0, s.shaftRadius_mm, s.shaftRadius_mm}, 8);
    addPrism(shaft, {s.jawLength_mm + 2.0, 0, 0, s.shaftRadius_mm, s.shaftRadius_mm},
             {s.jawLength_mm + s.shaftLength_mm, 0, 0, s.shaftRadius_mm, s.shaftRadius_mm}, 8);
    parts.push_back(std::move(shaft));
    for (double side : {+1.0, -1.0}) {
        RenderPart jaw;
        jaw.name = side > 0 ? "jaw_upper" : "jaw_lower";
        jaw.role = RenderPart::Role::Jaw;
        const double t = s.jawThickness_mm;
        addPrism(jaw, {0.0, side * 0.5 * t * 0.5, 0, 0.5 * t * 0.5, 0.5 * s.jawWidthTip_mm},
                 {s.jawLength_mm, side * 0.5 * t, 0, 0.5 * t, 0.5 * s.jawWidthHinge_mm}, 4);
        jaw.hinge_mm = {0.0, 0.0, s.jawLength_mm};
        jaw.hingeAxis = {0.0, -1.0, 0.0};  // a positive turn about it moves the tip towards +x
        jaw.openingSign = side;
        parts.push_back(std::move(jaw));
    }
    return parts;
}

std::vector<RenderInstrument> defaultInstruments()
{
    constexpr double lean = 50.0 * M_PI / 180.0;  // shaft from vertical, towards the hand
    std::vector<RenderInstrument> out(2);
    out[0].name = "forceps";
    out[0].kind = RenderInstrument::Kind::Forceps;
    out[0].pose.position_mm = {-2.0, -1.2, 1.5};
    out[0].pose.orientation_wxyz = {std::cos(lean / 2), std::sin(lean / 2), 0.0, 0.0};  // +z leans to −y
    out[0].jawOpening_rad = 0.25;
    out[1].name = "needle_holder";
    out[1].kind = RenderInstrument::Kind::NeedleHolder;
    out[1].pose.position_mm = {1.0, 1.2, 1.5};
    out[1].pose.orientation_wxyz = {std::cos(lean / 2), -std::sin(lean / 2), 0.0, 0.0};  // +z leans to +y
    out[1].jawOpening_rad = 0.0;
    for (RenderInstrument& i : out) {
        i.parts = instrumentParts(i.kind);
        i.colour = RenderColour{0.72f, 0.74f, 0.78f};  // brushed titanium
    }
    return out;
}

RenderThread restingSuture(const RenderInstrument& holder, double floor_z, double length_mm)
{
    RenderThread t;
    t.name = "suture";
    RenderNeedle n;
    const Vec3 tip(holder.pose.position_mm[0], holder.pose.position_mm[1], holder.pose.position_mm[2]);
    const double half = 0.5 * n.arc_rad;
    const Vec3 centre = tip - n.curveRadius_mm * Vec3(std::cos(half), std::sin(half), 0.0);
    n.pose.position_mm = {centre.x(), centre.y(), centre.z()};
    const Vec3 swage = centre + Vec3(n.curveRadius_mm, 0.0, 0.0);
    t.needle = n;
    // The thread leaves the swage along the needle's tangent (−y there), sags
    // onto the mat within its first third and lies there in a gentle curve.
    constexpr int kNodes = 60;
    const double step = length_mm / kNodes;
    const double rest_z = floor_z + t.radius_mm;
    Vec3 p = swage;
    for (int i = 0; i <= kNodes; ++i) {
        const double s = double(i) / kNodes;
        const double sag = std::max(0.0, 1.0 - s / 0.33);
        p.z() = rest_z + (swage.z() - rest_z) * sag * sag;
        t.points.push_back(float(p.x()));
        t.points.push_back(float(p.y()));
        t.points.push_back(float(p.z()));
        const double heading = -M_PI / 2 + 1.6 * s;  // turns from −y towards +x
        p += step * Vec3(std::cos(heading), std::sin(heading), 0.0);
    }
    return t;
}

RenderSnapshot restSnapshot(const SceneDef& scene)
{
    RenderSnapshot snap;
    snap.id = 1;
    for (const VesselObjectDef& v : scene.vessels) {
        const BuiltVessel built = buildVessel(v.vessel);
        snap.objects.push_back(renderObjectFor(v.name, built.mesh, restState(built.mesh)));
    }
    return snap;
}

}  // namespace simcore
