#include "tissue_stage.h"

#include <simcore/runtime/stage_runner.h>
#include <simcore/tools/tool_geometry.h>

#include <algorithm>
#include <cmath>

namespace simcore {

namespace {

// Settling the rest shape under gravity once, with the converged reference
// solver, so a scene starts at equilibrium instead of sagging in its first second.
MassSpringState settle(const MassSpringTemplate& mesh, const Vec3& gravity)
{
    MassSpringState s = restState(mesh);
    NewtonSolver newton(mesh, gravity);
    newton.solve(s, 1e-10, 60);
    for (auto& v : s.velocities) v.setZero();
    return s;
}

// Bounding spheres of runs of kChunkNodes consecutive nodes (the builder numbers
// them ring by ring, so a run is a patch of wall): pokes skip every run that no jaw
// can reach.
constexpr std::size_t kChunkNodes = 32;

void boundChunks(const std::vector<Vec3>& x, std::vector<Vec3>& centre, std::vector<double>& radius)
{
    const std::size_t n = (x.size() + kChunkNodes - 1) / kChunkNodes;
    centre.resize(n);
    radius.resize(n);
    for (std::size_t c = 0; c < n; ++c) {
        const std::size_t b = c * kChunkNodes, e = std::min(x.size(), b + kChunkNodes);
        Vec3 lo = x[b], hi = x[b];
        for (std::size_t i = b + 1; i < e; ++i) lo = lo.cwiseMin(x[i]), hi = hi.cwiseMax(x[i]);
        centre[c] = 0.5 * (lo + hi);
        double r2 = 0.0;
        for (std::size_t i = b; i < e; ++i) r2 = std::max(r2, (x[i] - centre[c]).squaredNorm());
        radius[c] = std::sqrt(r2);
    }
}

// The nodes of x that may lie inside either jaw of a tool at `pose`: those within
// the bounding sphere of a jaw box. pokeNodes transforms every node into the tool
// frame and tests both boxes; a node outside both spheres (by far more than the
// rounding of that transform: 1e-6 mm) cannot be inside a box, so testing only the
// candidates gives the same nodes at the same pushed positions, in the same order.
void jawCandidates(const ToolDef& def, const Pose& pose, double opening, const std::vector<Vec3>& x,
                   const std::vector<Vec3>& chunkCentre, const std::vector<double>& chunkRadius,
                   std::vector<std::int32_t>& nodes, std::vector<Vec3>& points)
{
    nodes.clear();
    points.clear();
    Vec3 centre[2];
    for (int k = 0; k < 2; ++k) {
        const JawFrame j = jawFrame(def, opening, k == 0);
        centre[k] = toSceneFrame(pose, j.hinge + 0.5 * j.length_mm * j.along - 0.5 * j.thickness_mm * j.inward);
    }
    const double r = 0.5 * std::sqrt(def.jawLength_mm * def.jawLength_mm + def.jawWidth_mm * def.jawWidth_mm +
                                     def.jawThickness_mm * def.jawThickness_mm) + 1e-6;
    const double r2 = r * r;
    for (std::size_t c = 0; c < chunkCentre.size(); ++c) {
        const double reach = r + chunkRadius[c] + 1e-6;
        if ((chunkCentre[c] - centre[0]).squaredNorm() > reach * reach &&
            (chunkCentre[c] - centre[1]).squaredNorm() > reach * reach)
            continue;
        const std::size_t b = c * kChunkNodes, e = std::min(x.size(), b + kChunkNodes);
        for (std::size_t i = b; i < e; ++i)
            if ((x[i] - centre[0]).squaredNorm() <= r2 || (x[i] - centre[1]).squaredNorm() <= r2) {
                nodes.push_back(static_cast<std::int32_t>(i));
                points.push_back(x[i]);
            }
    }
}

bool finite(const std::vector<Vec3>& x)
{
    for (const Vec3& p : x)
        if (!p.allFinite()) return false;
    return true;
}

}  // namespace

TissueStage::TissueStage(const SceneDef& scene, const Hands& hands)
    : hands_(hands), solverDef_(scene.tissue), gravity_(scene.gravity_mm_per_s2)
{
    for (const auto& vd : scene.vessels) {
        Vessel v;
        v.name = vd.name;
        v.def = vd.vessel;
        v.built = buildVessel(vd.vessel);
        v.settled = settle(v.built.mesh, scene.gravity_mm_per_s2);
        v.state = v.settled;
        vessels_.push_back(std::move(v));
    }
    // Solvers keep a pointer to their mesh: reset() makes them once the vector is final.
    reset();
}

void TissueStage::reset()
{
    TissueOutput init;
    for (auto& v : vessels_) {
        // A fresh solver: warm starts and predictors carry history that a restarted
        // attempt must not inherit.
        v.solver = makeQuasiStaticSolver(solverDef_.solver, v.built.mesh, gravity_);
        v.state = v.settled;
        v.state.externalForces.assign(v.state.positions.size(), Vec3::Zero());
        v.lastForces = v.state.externalForces;
        v.forcesZero = v.lastForcesZero = true;
        v.awake = false;
        v.unchangedSteps = 2;  // out_.reset() fills both buffers
        v.chunksValid = false;
        v.strain = maxStrain(v);
        init.positions.push_back(v.state.positions);
        init.held.push_back(v.state.held);
        init.awake.push_back(0);
    }
    for (auto& g : grips_) g = Grip{};
    out_.reset(init);
}

void TissueStage::applyGrips(const StepContext& ctx, std::vector<std::uint8_t>& touched, TissueOutput& out)
{
    for (int h = 0; h < kInstrumentCount; ++h) {
        const Hand& hand = hands_[h];
        if (!hand.def || hand.vessels.empty()) continue;
        const InstrumentState& st = ctx.instruments[h];
        Grip& grip = grips_[h];
        // An invalid tracker holds still (its last pose) and its jaws stay as they were.
        const GraspLatch::Edge edge = st.valid ? grip.latch.update(hand.def->tool, st.jaw) : GraspLatch::Edge::None;
        if (edge == GraspLatch::Edge::Grasp) {
            static const SutureOutput noSuture;
            const ThreadTarget target = threadTarget(hand, st, suture_ ? suture_->previous() : noSuture);
            if (target.target == GraspTarget::Tissue) {
                for (int v : hand.vessels) {
                    Vessel& ves = vessels_[v];
                    auto picked = selectGraspNodes(hand.def->tool, st.pose, st.jaw, ves.state.positions);
                    int taken = 0;
                    for (auto g : picked) {
                        if (ves.state.constrained(ves.built.mesh, g.node)) continue;
                        // Held where the jaws found it: snapping a bite of wall onto the
                        // jaws' mid-plane in one step would tear it.
                        g.contact_tool = toToolFrame(st.pose, ves.state.positions[g.node]);
                        ves.state.held[g.node] = 1;
                        grip.nodes.emplace_back(v, g);
                        ++taken;
                    }
                    if (taken > 0) {
                        touched[v] = 1;
                        out.events.push_back(SimEvent{ctx.time_s, "grasp", {}}
                                                 .with("instrument", hand.def->name)
                                                 .with("object", ves.name)
                                                 .with("nodes", double(taken))
                                                 .with("point_mm", st.pose.position_mm));
                    }
                }
            }
        } else if (edge == GraspLatch::Edge::Release && !grip.nodes.empty()) {
            std::vector<std::uint8_t> released(vessels_.size(), 0);
            for (const auto& [v, g] : grip.nodes) {
                vessels_[v].state.held[g.node] = 0;
                released[v] = 1;
                touched[v] = 1;
            }
            for (std::size_t v = 0; v < vessels_.size(); ++v)
                if (released[v])
                    out.events.push_back(SimEvent{ctx.time_s, "release", {}}
                                             .with("instrument", hand.def->name)
                                             .with("object", vessels_[v].name));
            grip.nodes.clear();
        }
        for (const auto& [v, g] : grip.nodes) {
            Vec3& x = vessels_[v].state.positions[g.node];
            const Vec3 target = heldPosition(st.pose, g);
            if (target != x) touched[v] = 1, vessels_[v].chunksValid = false;
            x = target;
        }
    }
}

void TissueStage::applyPokes(const StepContext& ctx, std::vector<std::vector<std::int32_t>>& poked,
                             std::vector<std::uint8_t>& touched)
{
    for (int h = 0; h < kInstrumentCount; ++h) {
        const Hand& hand = hands_[h];
        if (!hand.def || hand.vessels.empty() || !ctx.instruments[h].present) continue;
        const InstrumentState& st = ctx.instruments[h];
        for (int v : hand.vessels) {
            Vessel& ves = vessels_[v];
            if (!ves.chunksValid) {
                boundChunks(ves.state.positions, ves.chunkCentre, ves.chunkRadius);
                ves.chunksValid = true;
            }
            jawCandidates(hand.def->tool, st.pose, st.jaw, ves.state.positions, ves.chunkCentre, ves.chunkRadius,
                          pokeCandidates_, pokeCandidatePoints_);
            if (pokeCandidates_.empty()) continue;
            for (const PokedNode& p : pokeNodes(hand.def->tool, st.pose, st.jaw, pokeCandidatePoints_)) {
                const std::int32_t node = pokeCandidates_[p.node];
                if (ves.state.constrained(ves.built.mesh, node)) continue;
                ves.state.positions[node] = p.position;
                ves.state.held[node] = 1;  // for this step's solve only
                poked[v].push_back(node);
                touched[v] = 1;
                ves.chunksValid = false;
            }
        }
    }
}

bool TissueStage::applyForces(int v)
{
    Vessel& ves = vessels_[v];
    auto& f = ves.state.externalForces;
    static const std::vector<TissueForce> none;
    const std::vector<TissueForce>& forces = suture_ ? suture_->previous().tissueForces : none;
    const bool any = std::any_of(forces.begin(), forces.end(), [v](const TissueForce& tf) { return tf.surface == v; });
    // No thread force now, none before and none at the last solve: nothing to clear or compare.
    if (!any && ves.forcesZero && ves.lastForcesZero) return false;
    std::fill(f.begin(), f.end(), Vec3::Zero());
    for (const TissueForce& tf : forces)
        if (tf.surface == v && tf.node >= 0 && tf.node < static_cast<std::int32_t>(f.size())) f[tf.node] += tf.force_uN;
    ves.forcesZero = !any;
    // A thread holding steady still changes its force by rounding: only a change
    // above a nanonewton wakes the vessel.
    bool changed = false;
    for (std::size_t i = 0; i < f.size() && !changed; ++i) changed = (f[i] - ves.lastForces[i]).cwiseAbs().maxCoeff() > 1e-3;
    return changed;
}

double TissueStage::maxStrain(const Vessel& ves) const
{
    const auto& m = ves.built.mesh;
    double worst = 0.0;
    for (std::size_t l = 0; l < m.links.size(); ++l) {
        if (ves.state.broken[l]) continue;
        const double len = (ves.state.positions[m.links[l][0]] - ves.state.positions[m.links[l][1]]).norm();
        worst = std::max(worst, len / m.restLengths[l] - 1.0);
    }
    return worst;
}

void TissueStage::step(const StepContext& ctx)
{
    TissueOutput& out = out_.current();
    out.events.clear();
    out.maxStrain = 0.0;
    std::vector<std::uint8_t> touched(vessels_.size(), 0);
    std::vector<std::vector<std::int32_t>> poked(vessels_.size());
    applyGrips(ctx, touched, out);
    applyPokes(ctx, poked, touched);
    out.positions.resize(vessels_.size());
    out.held.resize(vessels_.size());
    out.awake.assign(vessels_.size(), 0);
    for (int v = 0; v < static_cast<int>(vessels_.size()); ++v) {
        Vessel& ves = vessels_[v];
        if (applyForces(v)) touched[v] = 1;
        if (touched[v] || ves.awake) {
            // The last published shape, before the tools moved held nodes: what a failed
            // solve falls back to (a held node may be where the failure came from).
            const std::vector<Vec3>& before = out_.previous().positions[v];
            ves.solver->step(ves.state, solverDef_.iterationsPerStep);
            ves.chunksValid = false;
            if (!finite(ves.state.positions)) {
                // Never hand a non-finite shape on: keep the last good one and say so;
                // the attempt is then unfit for assessment.
                ves.state.positions = before;
                out.events.push_back(SimEvent{ctx.time_s, "numerical_recovery", {}}.with("object", ves.name));
            }
            double motion = 0.0;
            for (std::size_t i = 0; i < before.size(); ++i) motion = std::max(motion, (ves.state.positions[i] - before[i]).norm());
            ves.awake = touched[v] || motion > solverDef_.sleepMotion_mm;
            ves.lastForces = ves.state.externalForces;
            ves.lastForcesZero = ves.forcesZero;
            for (const TissueEvent& e : ves.solver->events()) {
                if (e.kind == TissueEvent::Kind::OverStrain)
                    out.events.push_back(SimEvent{ctx.time_s, "tissue_over_strain", {}}
                                             .with("object", ves.name)
                                             .with("link", double(e.link))
                                             .with("strain", e.strain));
                else if (e.kind == TissueEvent::Kind::Tear)
                    out.events.push_back(SimEvent{ctx.time_s, "tissue_tear", {}}
                                             .with("object", ves.name)
                                             .with("link", double(e.link))
                                             .with("strain", e.strain));
            }
            out.awake[v] = 1;
        }
        for (std::int32_t n : poked[v]) ves.state.held[n] = 0;
        // A sleeping vessel's shape, and so its strain, is the one last computed.
        if (out.awake[v]) ves.strain = maxStrain(ves);
        out.maxStrain = std::max(out.maxStrain, ves.strain);
        publish(v, out);
    }
}

void TissueStage::publish(int v, TissueOutput& out)
{
    // Nothing moves a vessel or changes its held nodes without touching it or waking
    // it; once that has been so for two steps, both buffers already hold its shape.
    Vessel& ves = vessels_[v];
    ves.unchangedSteps = out.awake[v] ? 0 : ves.unchangedSteps + 1;
    if (ves.unchangedSteps >= 2) return;
    out.positions[v] = ves.state.positions;
    out.held[v] = ves.state.held;
}

std::uint64_t TissueStage::stateHash() const
{
    std::uint64_t h = hashBytes(nullptr, 0);
    for (const auto& v : vessels_) {
        h = hashBytes(v.state.positions.data(), v.state.positions.size() * sizeof(Vec3), h);
        h = hashBytes(v.state.held.data(), v.state.held.size(), h);
        h = hashBytes(v.state.broken.data(), v.state.broken.size(), h);
    }
    return h;
}

}  // namespace simcore
