#include "suture_stage.h"

#include "tissue_stage.h"

#include <simcore/math/closest_points.h>
#include <simcore/runtime/stage_runner.h>
#include <simcore/tools/tool_geometry.h>

#include <simcore/definition_error.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace simcore {

namespace {

double arcAt(const Suture& s, int piece, int segment, double t)
{
    const auto& rest = s.restLengths(piece);
    double arc = 0.0;
    for (int k = 0; k < segment; ++k) arc += rest[k];
    return arc + t * rest[segment];
}

const char* surfaceTagName(SurfaceTag t)
{
    switch (t) {
    case SurfaceTag::Outer: return "outer";
    case SurfaceTag::Lumen: return "lumen";
    case SurfaceTag::CutEnd: return "cut_end";
    case SurfaceTag::ClampedEnd: return "clamped_end";
    }
    return "outer";
}

}  // namespace

SutureStage::SutureStage(const SceneDef& scene, const Hands& hands, const TissueStage* tissue)
    : def_(*scene.suture), hands_(hands), tissue_(tissue), name_(scene.suture->name),
      floorZ_mm_(scene.floorZ_mm)
{
    def_.suture.gravity_mm_per_s2 = scene.gravity_mm_per_s2;
    for (int v = 0; v < static_cast<int>(scene.vessels.size()); ++v)
        if (interacts(scene, name_, scene.vessels[v].name)) vessels_.push_back(v);
    reset();
}

void SutureStage::reset()
{
    suture_ = Suture(def_.suture, def_.swage_mm, def_.direction, def_.needleSide);
    if (!def_.path_mm.empty())
        suture_.setPositions(0, threadAlongPath(suture_.positions(0), suture_.restLengths(0), suture_.needleEdgeCount(0), def_.path_mm));
    for (auto& h : holds_) h = Hold{};
    pierceIds_.clear();
    pierceLog_.clear();
    SutureOutput init;
    for (int p = 0; p < suture_.pieceCount(); ++p) init.pieces.push_back(suture_.positions(p));
    init.needleEdges = suture_.needleEdgeCount(0);
    init.needlePresent = suture_.hasNeedle(0);
    init.needlePose = currentNeedlePose();
    if (!def_.heldBy.empty())
        for (int h = 0; h < kInstrumentCount; ++h) {
            const Hand& hand = hands_[h];
            if (!hand.def || hand.def->name != def_.heldBy) continue;
            // Loaded in the holder's closed jaws at its rest pose; the tracker then
            // carries it along, and opening the jaws lets go.
            Hold& hold = holds_[h];
            hold.latch.update(hand.def->tool, 0.0);
            const Pose& rest = hand.def->restPose;
            const Quat qInv = rest.orientation.conjugate();
            hold.needleInTool.position_mm = qInv * (init.needlePose.position - rest.position_mm);
            hold.needleInTool.orientation = (qInv * init.needlePose.orientation).normalized();
            hold.constraint = suture_.graspNeedle(init.needlePose);
            hold.kind = 1;
            init.holding[h] = 1;
        }
    prePierce();
    init.activePierces = static_cast<int>(pierceIds_.size());
    out_.reset(init);
}

void SutureStage::prePierce()
{
    if (def_.prePierced.empty()) return;
    if (!tissue_) throw DefinitionError("SceneDef.suture.prePierced", "the scene has no vessels to pierce");
    const TissueOutput& t = tissue_->output().previous();  // the settled vessels
    const auto& x = suture_.positions(0);
    for (std::size_t i = 0; i < def_.prePierced.size(); ++i) {
        const PrePierceDef& pp = def_.prePierced[i];
        int v = 0;
        while (v < tissue_->vesselCount() && tissue_->vesselName(v) != pp.vessel) ++v;
        if (v == tissue_->vesselCount())
            throw DefinitionError("SceneDef.suture.prePierced[" + std::to_string(i) + "].vessel", "no vessel named \"" + pp.vessel + "\"");
        // The face nearest the point, by brute force: once per reset.
        const auto& P = t.positions[v];
        const auto& T = tissue_->mesh(v).triangles;
        SurfaceAnchor anchor;
        anchor.surface = v;
        double best = std::numeric_limits<double>::infinity();
        for (const auto& tri : T) {
            const PointTriangleResult r = closestPointTriangle(pp.point_mm, P[tri[0]], P[tri[1]], P[tri[2]]);
            if (r.distance < best) best = r.distance, anchor.nodes = tri, anchor.barycentric = r.barycentric;
        }
        const Vec3 hole = anchor.barycentric[0] * P[anchor.nodes[0]] + anchor.barycentric[1] * P[anchor.nodes[1]]
                          + anchor.barycentric[2] * P[anchor.nodes[2]];
        // Where the straight thread passes closest to the hole (behind the needle).
        double sBest = 0.0, dBest = std::numeric_limits<double>::infinity();
        for (int e = suture_.needleEdgeCount(0); e + 1 < static_cast<int>(x.size()); ++e) {
            const double u = closestOnSegment(hole, x[e], x[e + 1]);
            const double dist = (x[e] + u * (x[e + 1] - x[e]) - hole).norm();
            if (dist < dBest) dBest = dist, sBest = arcAt(suture_, 0, e, u);
        }
        // The surface is registered again every step (updateEnvironment); here it
        // is the settled shape the anchor was found on.
        suture_.setSurface(v, {&t.positions[v], &T, true});
        pierceIds_.push_back(suture_.pierce(0, sBest, anchor));
        pierceLog_.push_back({-1.0, v, true});  // before the run: no crossing event belongs to it
    }
}

NeedlePose SutureStage::currentNeedlePose() const
{
    return suture_.needlePose(0);
}

void SutureStage::updateEnvironment(const StepContext& ctx)
{
    // Surfaces follow the tissue's previous shape: the arrays stay put during this step.
    if (tissue_) {
        const TissueOutput& t = tissue_->output().previous();
        for (int v : vessels_) suture_.setSurface(v, {&t.positions[v], &tissue_->mesh(v).triangles, true});
    }
    suture_.clearObstacles();
    suture_.addPlane({Vec3(0.0, 0.0, floorZ_mm_), Vec3::UnitZ()});
    for (int h = 0; h < kInstrumentCount; ++h) {
        const Hand& hand = hands_[h];
        const InstrumentState& st = ctx.instruments[h];
        if (!hand.def || !hand.touchesSuture || !st.present) continue;
        // Each jaw as a capsule along its inner face: what the thread drapes over.
        for (bool upper : {true, false}) {
            const JawFrame j = jawFrame(hand.def->tool, st.jaw, upper);
            const double r = 0.5 * j.thickness_mm;
            const Vec3 off = -r * j.inward;
            suture_.addCapsule({toSceneFrame(st.pose, j.hinge + off), toSceneFrame(st.pose, j.tip() + off), r});
        }
    }
}

void SutureStage::updateHands(const StepContext& ctx, SutureOutput& out)
{
    const SutureOutput& prev = out_.previous();
    for (int h = 0; h < kInstrumentCount; ++h) {
        const Hand& hand = hands_[h];
        if (!hand.def || !hand.touchesSuture) continue;
        const InstrumentState& st = ctx.instruments[h];
        Hold& hold = holds_[h];
        const GraspLatch::Edge edge = st.valid ? hold.latch.update(hand.def->tool, st.jaw) : GraspLatch::Edge::None;
        if (edge == GraspLatch::Edge::Grasp) {
            const ThreadTarget target = threadTarget(hand, st, prev);

            if (target.target == GraspTarget::Needle) {
                Hold& other = holds_[1 - h];
                if (other.kind == 1) {  // a hand-over: the needle leaves the other hand
                    suture_.release(other.constraint);
                    other.kind = 0;
                    other.constraint = -1;
                }
                const NeedlePose np = currentNeedlePose();
                const Quat qInv = st.pose.orientation.conjugate();
                hold.needleInTool.position_mm = qInv * (np.position - st.pose.position_mm);
                hold.needleInTool.orientation = (qInv * np.orientation).normalized();
                hold.constraint = suture_.graspNeedle(np);
                hold.kind = 1;
                out.events.push_back(SimEvent{ctx.time_s, "grasp", {}}
                                         .with("instrument", hand.def->name)
                                         .with("object", "needle")
                                         .with("point_mm", target.grasp.point));
            } else if (target.target == GraspTarget::Thread) {
                const double s = arcAt(suture_, target.piece, target.grasp.segment, target.grasp.t);
                hold.contact_tool = target.grasp.contact_tool;
                hold.constraint = suture_.grasp(target.piece, s, toSceneFrame(st.pose, hold.contact_tool));
                hold.kind = 2;
                out.events.push_back(SimEvent{ctx.time_s, "grasp", {}}
                                         .with("instrument", hand.def->name)
                                         .with("object", name_)
                                         .with("arc_mm", s)
                                         .with("point_mm", target.grasp.point));
            }
        } else if (edge == GraspLatch::Edge::Release && hold.kind != 0) {
            const bool needle = hold.kind == 1;
            suture_.release(hold.constraint);
            hold.kind = 0;
            hold.constraint = -1;
            out.events.push_back(SimEvent{ctx.time_s, "release", {}}
                                     .with("instrument", hand.def->name)
                                     .with("object", needle ? std::string("needle") : name_));
            if (needle && holds_[1 - h].kind != 1 && prev.activePierces == 0)
                out.events.push_back(SimEvent{ctx.time_s, "needle_drop", {}}.with("instrument", hand.def->name));
        }
        // A hand whose tracker never reported holds at the instrument's rest pose.
        const Pose pose = st.present ? st.pose : hand.def->restPose;
        if (hold.kind == 1) {
            NeedlePose np;
            np.position = pose.position_mm + pose.orientation * hold.needleInTool.position_mm;
            np.orientation = (pose.orientation * hold.needleInTool.orientation).normalized();
            suture_.moveNeedle(hold.constraint, np);
        } else if (hold.kind == 2) {
            suture_.moveHard(hold.constraint, toSceneFrame(pose, hold.contact_tool));
        }
    }
}

void SutureStage::addPierces(const StepContext& ctx, SutureOutput& out)
{
    if (!collision_ || !tissue_ || !suture_.hasNeedle(0)) return;
    // A needle nobody holds does not drive itself through a wall.
    if (holds_[0].kind != 1 && holds_[1].kind != 1) return;
    for (const NeedleCrossing& c : collision_->previous().crossings) {
        const auto& x = suture_.positions(0);
        const double t = closestOnSegment(c.point, x[0], x[1]);
        SurfaceAnchor anchor;
        anchor.surface = c.vessel;
        anchor.nodes = tissue_->mesh(c.vessel).triangles[c.triangle];
        anchor.barycentric = c.barycentric;
        pierceIds_.push_back(suture_.pierce(0, t * suture_.restLengths(0)[0], anchor));
        pierceLog_.push_back({ctx.time_s, c.vessel, c.entering});
        // Perpendicular is ideal; the angle is between the needle's path and the face normal.
        const double cosine = std::min(1.0, std::abs(c.direction.dot(c.normal)));
        const double angle = std::acos(cosine) * 180.0 / 3.14159265358979323846;
        out.events.push_back(SimEvent{ctx.time_s, c.entering ? "needle_entry" : "needle_exit", {}}
                                 .with("object", tissue_->vesselName(c.vessel))
                                 .with("face", std::string(surfaceTagName(tissue_->mesh(c.vessel).triangleTags[c.triangle])))
                                 .with("triangle", double(c.triangle))
                                 .with("barycentric", c.barycentric)
                                 .with("point_mm", c.point)
                                 .with("direction", c.direction)
                                 .with("normal", c.normal)
                                 .with("angle_error_deg", angle));
    }
}

void SutureStage::passHoles()
{
    // A hole on the held needle only records where the needle crosses it. Once
    // the needle's body has left it (turned about its tip in a lumen, say), the
    // needle has in effect gone through: the hole takes the thread behind the
    // swage instead, which is what a surgeon's pull through it leaves.
    if (!suture_.hasNeedle(0)) return;
    constexpr double kOffNeedle_mm = 0.1;  // well above the polygon's 0.02 mm sagitta, below a wall thickness
    const double swage = suture_.swageArc(0);
    const auto& x = suture_.positions(0);
    const int ne = suture_.needleEdgeCount(0);
    for (int& id : pierceIds_) {
        const ConstraintState& c = suture_.constraint(id);
        if (!c.active || c.piece != 0 || c.s >= swage) continue;
        double best = 1e300;
        for (int e = 0; e < ne; ++e) {
            const double t = closestOnSegment(c.point, x[e], x[e + 1]);
            best = std::min(best, (x[e] + t * (x[e + 1] - x[e]) - c.point).norm());
        }
        if (best <= kOffNeedle_mm) continue;
        const SurfaceAnchor anchor = c.anchor;
        suture_.release(id);
        id = suture_.pierce(0, swage + 1e-6, anchor);
    }
}

void SutureStage::fillOutput(const StepContext& ctx, SutureOutput& out)
{
    out.pieces.resize(suture_.pieceCount());
    for (int p = 0; p < suture_.pieceCount(); ++p) out.pieces[p] = suture_.positions(p);
    out.needleEdges = suture_.needleEdgeCount(0);
    out.needlePresent = suture_.hasNeedle(0);
    out.needlePose = currentNeedlePose();
    out.tissueForces = suture_.tissueForces();
    for (int h = 0; h < kInstrumentCount; ++h) out.holding[h] = holds_[h].kind;
    out.activePierces = 0;
    for (int id : pierceIds_) out.activePierces += suture_.constraint(id).active ? 1 : 0;
    for (const SutureEvent& e : suture_.events()) {
        switch (e.kind) {
        case SutureEvent::Kind::Break:
            out.events.push_back(SimEvent{ctx.time_s, "thread_break", {}}
                                     .with("object", name_)
                                     .with("tension_n", e.tension_uN * 1e-6)
                                     .with("point_mm", e.position));
            break;
        case SutureEvent::Kind::SlidOut:
            out.events.push_back(SimEvent{ctx.time_s, "thread_slid_out", {}}.with("object", name_).with("point_mm", e.position));
            break;
        case SutureEvent::Kind::DrapeReleased: break;  // internal bookkeeping of the thread's rest
        }
    }
}

bool SutureStage::finiteState() const
{
    for (int p = 0; p < suture_.pieceCount(); ++p)
        for (const Vec3& x : suture_.positions(p))
            if (!x.allFinite()) return false;
    if (!suture_.hasNeedle(0)) return true;
    const NeedlePose n = suture_.needlePose(0);
    return n.position.allFinite() && n.orientation.coeffs().allFinite();
}

void SutureStage::step(const StepContext& ctx)
{
    SutureOutput& out = out_.current();
    out.events.clear();
    backup_.suture = suture_;
    backup_.holds = holds_;
    backup_.pierceIds = pierceIds_;
    backup_.pierceLog = pierceLog_;
    updateEnvironment(ctx);
    updateHands(ctx, out);
    addPierces(ctx, out);
    passHoles();
    suture_.step(ctx.dt_s);
    if (finiteState()) {
        fillOutput(ctx, out);
        return;
    }
    // Never hand a non-finite thread on (as the tissue stage does with its
    // shape): the step is undone, grasps and pierces included, the last good
    // state is published again without its pull on the tissue, and the attempt
    // is unfit for assessment. The tool that caused it (a non-finite pose, say)
    // meets the same state next step.
    suture_ = backup_.suture;
    holds_ = backup_.holds;
    pierceIds_ = backup_.pierceIds;
    pierceLog_ = backup_.pierceLog;
    out = out_.previous();
    out.events.clear();
    out.tissueForces.clear();
    out.events.push_back(SimEvent{ctx.time_s, "numerical_recovery", {}}.with("object", name_));
}

std::vector<SutureStage::Pierce> SutureStage::pierces() const
{
    std::vector<Pierce> out = pierceLog_;
    for (std::size_t k = 0; k < out.size(); ++k) {
        const ConstraintState& c = suture_.constraint(pierceIds_[k]);
        out[k].active = c.active;
        out[k].piece = c.piece;
        out[k].s = c.s;
    }
    return out;
}

std::uint64_t SutureStage::stateHash() const
{
    std::uint64_t h = hashBytes(nullptr, 0);
    for (int p = 0; p < suture_.pieceCount(); ++p)
        h = hashBytes(suture_.positions(p).data(), suture_.positions(p).size() * sizeof(Vec3), h);
    for (const auto& hold : holds_) h = hashBytes(&hold.kind, sizeof hold.kind, h);
    return h;
}

}  // namespace simcore
