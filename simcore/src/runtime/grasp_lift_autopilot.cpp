#include <simcore/runtime/grasp_lift_autopilot.h>

#include <simcore/definition_error.h>

#include <cmath>
#include <limits>

namespace simcore {

void validate(const GraspLiftDef& d)
{
    auto positive = [](double v, const char* field) {
        if (!(v > 0.0) || !std::isfinite(v)) throw DefinitionError(std::string("GraspLiftDef.") + field, "must be positive");
    };
    if (d.vessel.empty()) throw DefinitionError("GraspLiftDef.vessel", "must name a vessel");
    if (!(d.fromCut_mm >= 0.0)) throw DefinitionError("GraspLiftDef.fromCut_mm", "must not be negative");
    positive(d.bite_mm, "bite_mm");
    positive(d.approachHeight_mm, "approachHeight_mm");
    positive(d.lift_mm, "lift_mm");
    for (auto [v, f] : {std::pair{d.approach_s, "approach_s"}, {d.descend_s, "descend_s"}, {d.jaw_s, "jaw_s"},
                        {d.lift_s, "lift_s"}, {d.hold_s, "hold_s"}, {d.withdraw_s, "withdraw_s"}, {d.sampleRate_hz, "sampleRate_hz"}})
        positive(v, f);
}

GraspLiftAutopilot::GraspLiftAutopilot(const GraspLiftDef& def) : def_(def)
{
    validate(def_);
    script_.instrument = def_.hand;
}

double GraspLiftAutopilot::end_s() const
{
    return def_.approach_s + def_.descend_s + def_.jaw_s + def_.lift_s + def_.hold_s + def_.jaw_s + def_.withdraw_s;
}

void GraspLiftAutopilot::reset()
{
    script_.keyframes.clear();
    emitted_ = 0;
    planned_ = aimed_ = false;
}

namespace {

// The top of the wall at the bite: the highest node of the vessel within half a
// ring spacing of the axial station fromCut back from the cut end.
Vec3 biteTarget(const Simulation& sim, const GraspLiftDef& d)
{
    const VesselObjectDef* v = findVessel(sim.scene(), d.vessel);
    if (!v) throw DefinitionError("GraspLiftDef.vessel", "the scene has no vessel named \"" + d.vessel + "\"");
    const Vec3 axis = v->vessel.axis.normalized();
    const double station = v->vessel.length_mm - d.fromCut_mm;  // along the axis from the first ring
    const double halfRing = 0.5 * v->vessel.length_mm / std::max(1, v->vessel.rings - 1);
    for (const ObjectNodes& o : sim.objectNodes()) {
        if (o.name != d.vessel) continue;
        // The axial station measured on the vessel's current centre line: the
        // clamped first ring's centroid is where the vessel really starts.
        Vec3 start = Vec3::Zero();
        const int perRing = v->vessel.nodesPerRing;
        for (int k = 0; k < perRing; ++k) start += o.positions[k];
        start /= perRing;
        Vec3 best = Vec3::Zero();
        double bestZ = -std::numeric_limits<double>::infinity();
        for (const Vec3& p : o.positions) {
            if (std::abs((p - start).dot(axis) - station) > halfRing * 1.01) continue;
            if (p.z() > bestZ) bestZ = p.z(), best = p;
        }
        if (std::isfinite(bestZ)) return best;
    }
    throw DefinitionError("GraspLiftDef.fromCut_mm", "no node of the vessel lies at that distance from its cut end");
}

}  // namespace

void GraspLiftAutopilot::plan(const Simulation& sim, bool descent)
{
    const InstrumentObjectDef* ins = nullptr;
    for (const auto& i : sim.scene().instruments)
        if (i.hand == def_.hand) ins = &i;
    if (!ins) throw DefinitionError("GraspLiftDef.hand", "the scene has no instrument on that hand");
    const Pose rest = ins->restPose;
    // Tips down, jaws opening along the vessel's axis: they pinch a fold of the wall.
    const Quat down(std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0);
    const Vec3 target = biteTarget(sim, def_);
    const Vec3 bite = target - Vec3(0.0, 0.0, def_.bite_mm);
    const Vec3 above = bite + Vec3(0.0, 0.0, def_.approachHeight_mm);
    double t = 0.0;
    std::vector<Keyframe> k;
    if (!descent) {
        k.push_back({0.0, rest, 1.0});
        t += def_.approach_s;
        k.push_back({t, Pose{above, down}, 1.0});
    } else {
        // Re-aimed at the end of the approach: keep what was emitted, replace the rest.
        k = {script_.keyframes.begin(), script_.keyframes.begin() + 2};
        t = def_.approach_s;
    }
    t += def_.descend_s;
    k.push_back({t, Pose{bite, down}, 1.0});
    t += def_.jaw_s;
    k.push_back({t, Pose{bite, down}, 0.0});
    t += def_.lift_s;
    k.push_back({t, Pose{bite + Vec3(0, 0, def_.lift_mm), down}, 0.0});
    t += def_.hold_s;
    k.push_back({t, Pose{bite + Vec3(0, 0, def_.lift_mm), down}, 0.0});
    t += def_.jaw_s;
    k.push_back({t, Pose{bite + Vec3(0, 0, def_.lift_mm), down}, 1.0});
    t += def_.withdraw_s;
    k.push_back({t, rest, 1.0});
    script_.keyframes = std::move(k);
}

void GraspLiftAutopilot::samplesFor(double t, const Simulation& sim, std::vector<TrackerSample>& out)
{
    if (!planned_) {
        plan(sim, false);
        planned_ = true;
    }
    for (;;) {
        const double ts = static_cast<double>(emitted_) / def_.sampleRate_hz;
        if (ts > t + 1e-12 || ts > end_s() + 1e-12) break;
        // Look again just before going down: the wall may have moved since the start.
        if (!aimed_ && ts >= def_.approach_s) {
            plan(sim, true);
            aimed_ = true;
        }
        TrackerSample s = evaluate(script_, ScriptDef::Interpolation::Linear, ts);
        s.time_s = ts;
        s.instrument = def_.hand;
        out.push_back(s);
        ++emitted_;
    }
}

}  // namespace simcore
