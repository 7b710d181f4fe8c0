#include "collision_stage.h"

#include "suture_stage.h"
#include "tissue_stage.h"

#include <simcore/math/closest_points.h>
#include <simcore/runtime/stage_runner.h>
#include <simcore/tools/tool_geometry.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace simcore {

namespace {

// The surface's normal at a point of a face, interpolated from the nodes' area-
// weighted normals, as the smooth wall the mesh approximates would have it.
// Only evaluated where the needle crosses, so the scan over all faces is rare.
Vec3 smoothNormal(const std::vector<std::array<std::int32_t, 3>>& tris, const std::vector<Vec3>& x,
                  const std::array<std::int32_t, 3>& face, const Vec3& bc)
{
    Vec3 n[3] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    for (const auto& t : tris) {
        const Vec3 fn = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j)
                if (t[j] == face[k]) n[k] += fn;
    }
    const Vec3 sum = bc[0] * n[0].normalized() + bc[1] * n[1].normalized() + bc[2] * n[2].normalized();
    return sum.normalized();
}

// All parts of an instrument as one triangle soup in the tool frame.
void instrumentSoup(const ToolDef& def, double opening, std::vector<Vec3>& vertices,
                    std::vector<std::array<std::int32_t, 3>>* triangles)
{
    vertices.clear();
    for (const ToolPart& part : toolParts(def, opening)) {
        const auto base = static_cast<std::int32_t>(vertices.size());
        vertices.insert(vertices.end(), part.vertices.begin(), part.vertices.end());
        if (triangles)
            for (const auto& t : part.triangles) triangles->push_back({base + t[0], base + t[1], base + t[2]});
    }
}

}  // namespace

bool CollisionStage::needed(const SceneDef& scene)
{
    for (const auto& r : scene.interactions) {
        const bool instA = findInstrument(scene, r.a) != nullptr, instB = findInstrument(scene, r.b) != nullptr;
        if (instA && instB) return true;
        const bool sutA = scene.suture && scene.suture->name == r.a, sutB = scene.suture && scene.suture->name == r.b;
        if ((sutA && findVessel(scene, r.b)) || (sutB && findVessel(scene, r.a))) return true;
    }
    return false;
}

CollisionStage::CollisionStage(const SceneDef& scene, const Hands& hands, const TissueStage* tissue, const SutureStage* suture)
    : scene_(scene), hands_(hands), tissue_(tissue), suture_(suture)
{
    reset();
}

void CollisionStage::build()
{
    world_ = std::make_unique<CollisionWorld>();
    vesselObject_.assign(scene_.vessels.size(), -1);
    vesselSeen_.assign(scene_.vessels.size(), {});
    vesselMoved_.assign(scene_.vessels.size(), {});
    needleObject_ = -1;
    instrumentObject_ = {-1, -1};
    const bool pierceable = suture_ && tissue_;
    if (pierceable) {
        const SutureOutput& s = suture_->output().previous();
        needleTip_ = {s.pieces[0][0], s.pieces[0][1]};
        prevTip_ = needleTip_[0];
        CollisionObjectDef nd;
        nd.name = "needle_tip";
        nd.primitives = polylineCapsules(2, 0.0);
        needleObject_ = world_->addObject(nd, needleTip_);
    }
    if (tissue_)
        for (int v = 0; v < tissue_->vesselCount(); ++v) {
            if (!(pierceable && interacts(scene_, suture_->def().name, tissue_->vesselName(v)))) continue;
            CollisionObjectDef od;
            od.name = tissue_->vesselName(v);
            od.primitives = trianglePrimitives(tissue_->mesh(v).triangles);
            vesselObject_[v] = world_->addObject(od, tissue_->output().previous().positions[v]);
            vesselSeen_[v] = tissue_->output().previous().positions[v];
            world_->addInteraction({"needle_tip", od.name, true});
        }
    for (int h = 0; h < kInstrumentCount; ++h) {
        const Hand& hand = hands_[h];
        if (!hand.def) continue;
        bool touchesOther = hands_[1 - h].def && interacts(scene_, hand.def->name, hands_[1 - h].def->name);
        if (!touchesOther) continue;
        CollisionObjectDef od;
        od.name = hand.def->name;
        std::vector<std::array<std::int32_t, 3>> tris;
        std::vector<Vec3> local;
        instrumentSoup(hand.def->tool, 1.0, local, &tris);
        instrumentVertices_[h].clear();
        for (const Vec3& p : local) instrumentVertices_[h].push_back(toSceneFrame(hand.def->restPose, p));
        od.primitives = trianglePrimitives(tris);
        instrumentObject_[h] = world_->addObject(od, instrumentVertices_[h]);
    }
    if (instrumentObject_[0] >= 0 && instrumentObject_[1] >= 0)
        world_->addInteraction({hands_[0].def->name, hands_[1].def->name, false});
}

void CollisionStage::reset()
{
    instrumentsTouching_ = false;
    out_.reset(CollisionOutput{});
    build();
}

void CollisionStage::placeInstruments(const StepContext& ctx)
{
    std::vector<Vec3> local;
    for (int h = 0; h < kInstrumentCount; ++h) {
        if (instrumentObject_[h] < 0) continue;
        const InstrumentState& st = ctx.instruments[h];
        const Pose pose = st.present ? st.pose : hands_[h].def->restPose;
        instrumentSoup(hands_[h].def->tool, st.present ? st.jaw : 1.0, local, nullptr);
        auto& w = instrumentVertices_[h];
        for (std::size_t i = 0; i < local.size(); ++i) w[i] = toSceneFrame(pose, local[i]);
        world_->setPositions(instrumentObject_[h], w);
    }
}

void CollisionStage::setVesselPositions(int v, const std::vector<Vec3>& x)
{
    // A sleeping vessel keeps its shape and a poke moves a few nodes: naming the nodes
    // whose bits changed lets the tree refit only what they touch. The spheres equal a
    // full refit's bit for bit (docs/collision.md), so the contacts do too.
    std::vector<Vec3>& seen = vesselSeen_[v];
    std::vector<std::int32_t>& moved = vesselMoved_[v];
    moved.clear();
    if (std::memcmp(x.data(), seen.data(), x.size() * sizeof(Vec3)) != 0)
        for (std::size_t i = 0; i < x.size(); ++i)
            if (std::memcmp(&x[i], &seen[i], sizeof(Vec3)) != 0) {
                moved.push_back(static_cast<std::int32_t>(i));
                seen[i] = x[i];
            }
    world_->setPositions(vesselObject_[v], x, moved);
}

void CollisionStage::step(const StepContext& ctx)
{
    CollisionOutput& out = out_.current();
    out.crossings.clear();
    out.instrumentContacts = 0;
    if (needleObject_ >= 0) {
        const SutureOutput& s = suture_->output().previous();
        needleTip_[0] = s.pieces[0][0];
        needleTip_[1] = s.pieces[0][1];
        world_->setPositions(needleObject_, needleTip_);
        const TissueOutput& t = tissue_->output().previous();
        for (std::size_t v = 0; v < vesselObject_.size(); ++v)
            if (vesselObject_[v] >= 0) setVesselPositions(static_cast<int>(v), t.positions[v]);
    }
    placeInstruments(ctx);
    const Contacts& c = world_->step();
    out.contacts = c.size();
    // The needle's own direction at its tip (the arc's tangent, tip leading), not
    // the chord of its first edge: that is what an entry angle is measured from.
    const Vec3 dir = needleObject_ >= 0 ? Vec3(suture_->output().previous().needlePose.orientation * Vec3(0.0, -1.0, 0.0))
                                        : Vec3::Zero();
    std::uint64_t h = hashBytes(nullptr, 0);
    for (std::size_t k = 0; k < c.size(); ++k) {
        const CollisionPair& pair = world_->pairs()[c.pair[k]];
        h = hashBytes(&c.point[k], sizeof(Vec3), h);
        if (pair.a == needleObject_ && pair.continuous) {
            int v = -1;
            for (std::size_t i = 0; i < vesselObject_.size(); ++i)
                if (vesselObject_[i] == pair.b) v = static_cast<int>(i);
            if (v < 0) continue;
            // The edge is reported for as long as it straddles the wall; a hole is
            // made only where the tip itself passes the face's plane this step.
            const auto& tri = tissue_->mesh(v).triangles[c.primitiveB[k]];
            const auto& x = tissue_->output().previous().positions[v];
            const Vec3 normal = (x[tri[1]] - x[tri[0]]).cross(x[tri[2]] - x[tri[0]]).normalized();
            const double before = normal.dot(prevTip_ - x[tri[0]]), after = normal.dot(needleTip_[0] - x[tri[0]]);
            if (!((before > 0.0 && after <= 0.0) || (before < 0.0 && after >= 0.0))) continue;
            const Vec3 p = prevTip_ + (before / (before - after)) * (needleTip_[0] - prevTip_);
            const PointTriangleResult onFace = closestPointTriangle(p, x[tri[0]], x[tri[1]], x[tri[2]]);
            if (onFace.distance > 1e-9 * (1.0 + p.norm())) continue;
            const Vec3& bc = onFace.barycentric;
            bool duplicate = false;  // a tip through an edge touches both faces
            for (const NeedleCrossing& o : out.crossings) duplicate = duplicate || (o.vessel == v && (o.point - p).norm() < 1e-9);
            if (duplicate) continue;
            NeedleCrossing nc;
            nc.vessel = v;
            nc.triangle = c.primitiveB[k];
            nc.point = p;
            nc.barycentric = bc;
            nc.normal = smoothNormal(tissue_->mesh(v).triangles, x, tri, bc);
            nc.direction = dir;
            nc.entering = before > 0.0;
            nc.toi = c.timeOfImpact[k];
            out.crossings.push_back(nc);
        } else if (instrumentObject_[0] >= 0 && ((pair.a == instrumentObject_[0] && pair.b == instrumentObject_[1]) ||
                                                 (pair.a == instrumentObject_[1] && pair.b == instrumentObject_[0]))) {
            ++out.instrumentContacts;
        }
    }
    std::stable_sort(out.crossings.begin(), out.crossings.end(),
                     [](const NeedleCrossing& a, const NeedleCrossing& b) { return a.toi < b.toi; });
    out.contactHash = h;
    if (needleObject_ >= 0) prevTip_ = needleTip_[0];
    const bool touching = out.instrumentContacts > 0;
    out.events.clear();
    if (touching && !instrumentsTouching_)
        out.events.push_back(SimEvent{ctx.time_s, "instrument_collision", {}}
                                 .with("a", hands_[0].def->name)
                                 .with("b", hands_[1].def->name));
    instrumentsTouching_ = touching;
}

std::uint64_t CollisionStage::stateHash() const { return out_.previous().contactHash; }

}  // namespace simcore
