#include <simcore/runtime/knot_tying_autopilot.h>

#include <simcore/definition_error.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace simcore {

void validate(const KnotTyingDef& d)
{
    auto positive = [](double v, const char* field) {
        if (!(v > 0.0) || !std::isfinite(v)) throw DefinitionError(std::string("KnotTyingDef.") + field, "must be positive");
    };
    if (d.suture.empty()) throw DefinitionError("KnotTyingDef.suture", "must name the thread");
    if (d.throws.empty()) throw DefinitionError("KnotTyingDef.throws", "needs at least one throw");
    for (std::size_t k = 0; k < d.throws.size(); ++k) {
        const std::string f = "KnotTyingDef.throws[" + std::to_string(k) + "]";
        if (d.throws[k].wraps < 1 || d.throws[k].wraps > 3) throw DefinitionError(f + ".wraps", "must be 1, 2 or 3");
        if (d.throws[k].winding != 1 && d.throws[k].winding != -1) throw DefinitionError(f + ".winding", "must be +1 or -1");
    }
    for (auto [v, f] : {std::pair{d.longGrasp_mm, "longGrasp_mm"}, {d.shortGrasp_mm, "shortGrasp_mm"},
                        {d.wrapHeight_mm, "wrapHeight_mm"}, {d.wrapBack_mm, "wrapBack_mm"}, {d.wrapRadius_mm, "wrapRadius_mm"},
                        {d.drawBack_mm, "drawBack_mm"}, {d.approachHeight_mm, "approachHeight_mm"}, {d.liftAway_mm, "liftAway_mm"},
                        {d.move_s, "move_s"}, {d.descend_s, "descend_s"}, {d.jaw_s, "jaw_s"}, {d.lift_s, "lift_s"},
                        {d.wrap_s, "wrap_s"}, {d.reach_s, "reach_s"}, {d.draw_s, "draw_s"}, {d.tighten_s, "tighten_s"},
                        {d.away_s, "away_s"}, {d.settle_s, "settle_s"}, {d.sampleRate_hz, "sampleRate_hz"}})
        positive(v, f);
    if (!(d.pitch_deg >= 0.0 && d.pitch_deg < 80.0)) throw DefinitionError("KnotTyingDef.pitch_deg", "must be in [0, 80)");
    if (!(d.reachOpening > 0.3 && d.reachOpening <= 1.0))
        throw DefinitionError("KnotTyingDef.reachOpening", "must be in (0.3, 1] (above the release threshold)");
    if (!(d.slack_mm >= 0.0)) throw DefinitionError("KnotTyingDef.slack_mm", "must not be negative");
    if (!(d.pullHeight_mm >= 0.0)) throw DefinitionError("KnotTyingDef.pullHeight_mm", "must not be negative");
    if (!std::isfinite(d.wrapOffset_mm)) throw DefinitionError("KnotTyingDef.wrapOffset_mm", "must be finite");
}

double throwDuration_s(const KnotTyingDef& d, int wraps)
{
    return d.move_s + d.descend_s + d.jaw_s + d.lift_s + wraps * d.wrap_s + d.reach_s + d.jaw_s + d.draw_s + d.tighten_s
           + d.jaw_s + d.away_s;
}

KnotTyingAutopilot::KnotTyingAutopilot(const KnotTyingDef& def) : def_(def)
{
    validate(def_);
    wrap_.instrument = def_.wrapHand;
    work_.instrument = def_.wrapHand == Instrument::Left ? Instrument::Right : Instrument::Left;
}

double KnotTyingAutopilot::throwStart_s(int k) const
{
    double t = 0.0;
    for (int j = 0; j < k && j < int(def_.throws.size()); ++j) t += throwDuration_s(def_, def_.throws[j].wraps);
    return t;
}

double KnotTyingAutopilot::releasedAt_s(int k) const
{
    return throwStart_s(k + 1) - def_.away_s;
}

double KnotTyingAutopilot::end_s() const { return throwStart_s(int(def_.throws.size())) + def_.settle_s; }

void KnotTyingAutopilot::reset()
{
    wrap_.keyframes.clear();
    work_.keyframes.clear();
    emitted_ = 0;
    nextPlan_ = 0;
    aim_ = Aim{};
}

namespace {

Quat frame(const Vec3& x, const Vec3& y)
{
    Eigen::Matrix3d m;
    const Vec3 xn = x.normalized();
    const Vec3 yn = (y - y.dot(xn) * xn).normalized();
    m.col(0) = xn;
    m.col(1) = yn;
    m.col(2) = xn.cross(yn);
    return Quat(m).normalized();
}

Vec3 horizontal(const Vec3& v, const Vec3& fallback)
{
    const Vec3 h(v.x(), v.y(), 0.0);
    return h.norm() > 1e-9 ? Vec3(h.normalized()) : fallback;
}

const ObjectNodes* findNodes(const std::vector<ObjectNodes>& all, const std::string& name)
{
    for (const auto& o : all)
        if (o.name == name) return &o;
    return nullptr;
}

int nearestNode(const std::vector<Vec3>& x, const Vec3& p, int from)
{
    int best = from;
    double d = std::numeric_limits<double>::infinity();
    for (int i = from; i < int(x.size()); ++i)
        if ((x[i] - p).squaredNorm() < d) d = (x[i] - p).squaredNorm(), best = i;
    return best;
}

// Node reached by walking `length` mm along the thread from node i (dir +1 toward the tail).
int walk(const std::vector<Vec3>& x, int i, double length, int dir, int lo)
{
    double acc = 0.0;
    while (acc < length) {
        const int j = i + dir;
        if (j < lo || j >= int(x.size())) break;
        acc += (x[j] - x[i]).norm();
        i = j;
    }
    return i;
}

}  // namespace

// Drops the keyframes after t0 and pins each script at its pose at t0, so a new
// plan continues from where the hands are.
void KnotTyingAutopilot::cutAt(double t0)
{
    for (InstrumentScript* s : {&wrap_, &work_}) {
        if (s->keyframes.empty()) continue;
        const TrackerSample now = evaluate(*s, ScriptDef::Interpolation::Linear, t0);
        auto& k = s->keyframes;
        k.erase(std::remove_if(k.begin(), k.end(), [&](const Keyframe& f) { return f.time_s >= t0 - 1e-12; }), k.end());
        k.push_back({t0, now.pose, now.jaw});
    }
}

void KnotTyingAutopilot::planThrow(const Simulation& sim, int k, double t0, bool descent)
{
    const SceneDef& scene = sim.scene();
    const auto nodes = sim.objectNodes();
    const ObjectNodes* th = findNodes(nodes, def_.suture);
    if (!th || !scene.suture) throw DefinitionError("KnotTyingDef.suture", "the scene has no thread named \"" + def_.suture + "\"");
    const std::vector<Vec3>& x = th->positions;
    const int first = scene.suture->suture.needleEdges + 1;  // the first thread node behind the swage
    if (int(x.size()) < first + 4) throw DefinitionError("KnotTyingDef.suture", "the thread is too short to tie");

    const Vec3 z = Vec3::UnitZ();
    if (!descent) {
        // Where the two ends leave the tissue: the thread nodes at the stitch's holes.
        int a = (first + int(x.size())) / 2, b = a;
        Vec3 stitch = x[a];
        if (!scene.suture->prePierced.empty()) {
            const auto& pp = scene.suture->prePierced;
            a = nearestNode(x, pp.front().point_mm, first);
            b = nearestNode(x, pp.back().point_mm, first);
            stitch = 0.5 * (x[a] + x[b]);
        }
        const int iLong = std::min(a, b), iShort = std::max(a, b);
        aim_.longExit = x[iLong];
        aim_.shortExit = x[iShort];
        aim_.stitch = stitch;
        aim_.longNode = walk(x, iLong, def_.longGrasp_mm, -1, first);
        // The short end is taken at its end: what follows the jaws back through
        // the turns must be the strand from the stitch, not a free tail.
        aim_.shortNode = std::max(iShort + 1, walk(x, int(x.size()) - 1, def_.shortGrasp_mm, -1, first));
        aim_.u = horizontal(x[aim_.shortNode] - stitch, horizontal(aim_.shortExit - aim_.longExit, Vec3::UnitX()));
        aim_.v = z.cross(aim_.u);
    }

    const Vec3 u = aim_.u, v = aim_.v;
    // The jaws level and across the stitch line while the thread is wound, the
    // turns right above where the long end leaves the tissue: both strands of a
    // turn pull in its plane, nothing drives the turns along the frictionless
    // jaws, and reaching for the short end moves the jaws across their axis,
    // carrying the turns along.
    if (!descent) {
        Vec3 from = Vec3::Zero();
        for (const auto& ins : scene.instruments)
            if (ins.hand == wrap_.instrument) from = ins.restPose.position_mm;
        aim_.side = (from - aim_.stitch).dot(v) > 0 ? Vec3(-v) : v;  // tips away from where the instrument comes from
    }
    const Vec3 f = aim_.side, up = z, across = -u;  // across: toward the long end
    aim_.wrapQ = frame(f, f.cross(across));         // tool z = across: the jaws open along the stitch line
    aim_.wrapCentre = aim_.longExit + def_.wrapHeight_mm * z + def_.wrapOffset_mm * across;
    aim_.wrapCentre.z() = aim_.stitch.z() + def_.wrapHeight_mm;
    const Vec3 tipW = aim_.wrapCentre + def_.wrapBack_mm * f;

    const int w = def_.throws[k].winding, wraps = def_.throws[k].wraps;
    const double R = def_.wrapRadius_mm;
    // Start on the long end's side, level with the jaws; w sets the sense.
    auto orbit = [&](double phi) { return Vec3(aim_.wrapCentre + R * (std::cos(phi) * up + std::sin(phi) * across)); };
    auto orbitQ = [&](double phi) { return frame(-(std::cos(phi) * up + std::sin(phi) * across), f); };

    // The long end where it lies: tips down, the jaws across the thread.
    const Vec3 g = x[aim_.longNode];
    Vec3 tangent = x[std::min(aim_.longNode + 1, int(x.size()) - 1)] - x[std::max(aim_.longNode - 1, first)];
    tangent = horizontal(tangent, u);
    if (tangent.dot(f) < 0) tangent = -tangent;
    const Quat graspQ = frame(-z, tangent);

    cutAt(t0);
    if (!descent && wrap_.keyframes.empty()) {  // the first plan: start from the rest poses
        for (const auto& ins : scene.instruments) {
            if (ins.hand == wrap_.instrument) wrap_.keyframes.push_back({t0, ins.restPose, 1.0});
            if (ins.hand == work_.instrument) work_.keyframes.push_back({t0, ins.restPose, 1.0});
        }
        if (wrap_.keyframes.empty() || work_.keyframes.empty())
            throw DefinitionError("KnotTyingDef.wrapHand", "the scene needs an instrument on each hand");
    }
    // Looked at again from above the long end: the thread may have fallen or
    // been drawn since the throw began; only the rest of the plan changes.
    double t = t0;
    if (!descent) {
        t += def_.move_s;
        wrap_.keyframes.push_back({t, Pose{tipW, aim_.wrapQ}, 0.0});
        work_.keyframes.push_back({t, Pose{g + def_.approachHeight_mm * z, graspQ}, 1.0});
    }
    t += def_.descend_s;
    // Tip a little below the thread, so the thread lies between the jaws.
    const Pose atLong{g - 0.05 * z, graspQ};
    work_.keyframes.push_back({t, atLong, 1.0});
    t += def_.jaw_s;
    work_.keyframes.push_back({t, atLong, 0.0});
    t += def_.lift_s;
    const double phi0 = 0.5 * std::numbers::pi;
    work_.keyframes.push_back({t, Pose{orbit(phi0), orbitQ(phi0)}, 0.0});
    const int steps = 12 * wraps;
    for (int s = 1; s <= steps; ++s) {
        const double phi = phi0 + w * 2.0 * std::numbers::pi * wraps * double(s) / steps;
        work_.keyframes.push_back({t + wraps * def_.wrap_s * double(s) / steps, Pose{orbit(phi), orbitQ(phi)}, 0.0});
    }
    t += wraps * def_.wrap_s;
    wrap_.keyframes.push_back({t, Pose{tipW, aim_.wrapQ}, 0.0});
}

void KnotTyingAutopilot::planReach(const Simulation& sim, int k, double t0)
{
    (void)k;
    const auto nodes = sim.objectNodes();
    const ObjectNodes* th = findNodes(nodes, def_.suture);
    const std::vector<Vec3>& x = th->positions;
    const Vec3 z = Vec3::UnitZ(), u = aim_.u;
    // The short end is taken at its end from the side, the jaws across it and
    // tipped down: what the turns fall onto as they leave the tips is then the
    // strand from the stitch, not the free end.
    const int last = int(x.size()) - 1;
    const Vec3 side = aim_.side;
    Vec3 along = x[last] - x[std::max(last - 5, aim_.shortNode - 5)];
    along = horizontal(along - along.dot(side) * side, u);
    const double p = def_.pitch_deg * std::numbers::pi / 180.0;
    const Vec3 f = std::cos(p) * side - std::sin(p) * z;
    const Quat reachQ = frame(f, along.cross(f));  // tool z = along: the jaws open along the short end
    cutAt(t0);
    const Pose workNow = work_.keyframes.back().pose;
    // Look again where the short end lies now: winding may have drawn it in.
    const Vec3 target = x[aim_.shortNode] + 0.05 * f;
    const Vec3 turns = target - def_.wrapBack_mm * f;  // where the turns ride now
    // The working hand holds the turns up the tipped jaws: the long end's strand
    // from the hole pulls them toward the tips, so the hand's strand leaves them
    // back toward the hinge (and up), and the frictionless turns stay put.
    const Vec3 n = (z - z.dot(f) * f).normalized();
    const Vec3 hold = (-0.8 * f + 0.6 * n).normalized();
    const Pose workFollow{turns + 2.0 * def_.wrapRadius_mm * hold, workNow.orientation};
    double t = t0 + def_.reach_s;
    wrap_.keyframes.push_back({t, Pose{target, reachQ}, def_.reachOpening});
    work_.keyframes.push_back({t, workFollow, 0.0});
    t += def_.jaw_s;
    wrap_.keyframes.push_back({t, Pose{target, reachQ}, 0.0});
    work_.keyframes.push_back({t, workFollow, 0.0});
    // The short end drawn back along the jaws, through the turns, which slide
    // off the tips onto it; the working hand takes up the thread the turns free
    // as they close from the jaws onto the strand, so they close around it
    // instead of falling loose.
    t += def_.draw_s;
    const Vec3 drawn = target - (def_.wrapBack_mm + def_.drawBack_mm) * f;
    wrap_.keyframes.push_back({t, Pose{drawn, reachQ}, 0.0});
    work_.keyframes.push_back({t, Pose{workFollow.position_mm + def_.wrapRadius_mm * hold, workNow.orientation}, 0.0});

    // Tighten: the wound instrument keeps the short end where the draw left it
    // and the working hand draws the long end back over the stitch until the
    // path hand-hole-hole-jaws is the thread between them less the slack. The
    // pierce points let the thread slide freely; pulling the short end too
    // (both hands apart) slid the thread through the holes until the knot was
    // drawn into the far hole and undone there.
    double length = 0.0;
    for (int i = aim_.longNode; i < aim_.shortNode; ++i) length += (x[i + 1] - x[i]).norm();
    const Vec3 c = aim_.stitch + def_.pullHeight_mm * z;
    auto path = [&](double a) {
        const Vec3 hWork = c + a * u;
        return (hWork - aim_.longExit).norm() + (aim_.longExit - aim_.shortExit).norm() + (aim_.shortExit - drawn).norm();
    };
    double lo = 0.0, hi = length;
    for (int it = 0; it < 60; ++it) {
        const double m = 0.5 * (lo + hi);
        (path(m) < length - def_.slack_mm ? lo : hi) = m;
    }
    const Pose wrapEnd{drawn, reachQ};
    const Pose workEnd{c + lo * u, workNow.orientation};
    t += def_.tighten_s;
    wrap_.keyframes.push_back({t, wrapEnd, 0.0});
    work_.keyframes.push_back({t, workEnd, 0.0});
    t += def_.jaw_s;
    wrap_.keyframes.push_back({t, wrapEnd, 1.0});
    work_.keyframes.push_back({t, workEnd, 1.0});
    t += def_.away_s;
    wrap_.keyframes.push_back({t, Pose{wrapEnd.position_mm + def_.liftAway_mm * z, reachQ}, 1.0});
    work_.keyframes.push_back({t, Pose{workEnd.position_mm + def_.liftAway_mm * z, workNow.orientation}, 1.0});
}

void KnotTyingAutopilot::samplesFor(double t, const Simulation& sim, std::vector<TrackerSample>& out)
{
    const int n = int(def_.throws.size());
    for (;;) {
        const double ts = static_cast<double>(emitted_) / def_.sampleRate_hz;
        if (ts > t + 1e-12 || ts > end_s() + 1e-12) break;
        // Plan each throw at its start, look again above the long end, and again
        // before reaching for the short end.
        while (nextPlan_ < 3 * n) {
            const int k = nextPlan_ / 3, part = nextPlan_ % 3;
            const double start = throwStart_s(k);
            const int wraps = def_.throws[k].wraps;
            const double at = part == 0   ? start
                              : part == 1 ? start + def_.move_s
                                          : start + def_.move_s + def_.descend_s + def_.jaw_s + def_.lift_s + wraps * def_.wrap_s;
            if (ts + 1e-12 < at) break;
            if (part < 2) planThrow(sim, k, at, part == 1);
            else planReach(sim, k, at);
            ++nextPlan_;
        }
        for (InstrumentScript* s : {&wrap_, &work_}) {
            TrackerSample smp = evaluate(*s, ScriptDef::Interpolation::Linear, ts);
            smp.time_s = ts;
            smp.instrument = s->instrument;
            out.push_back(smp);
        }
        ++emitted_;
    }
}

}  // namespace simcore
