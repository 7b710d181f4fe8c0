#include <simcore/runtime/stitch_autopilot.h>

#include "hands.h"

#include <simcore/definition_error.h>
#include <simcore/suture/suture.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

namespace simcore {

void validate(const StitchDef& d)
{
    auto positive = [](double v, const char* field) {
        if (!(v > 0.0) || !std::isfinite(v)) throw DefinitionError(std::string("StitchDef.") + field, "must be positive");
    };
    if (d.vesselA.empty()) throw DefinitionError("StitchDef.vesselA", "must name a vessel");
    if (d.vesselB.empty() || d.vesselB == d.vesselA) throw DefinitionError("StitchDef.vesselB", "must name a second vessel");
    if (d.driver == d.catcher) throw DefinitionError("StitchDef.catcher", "must be the other hand than the driver");
    if (d.angles_deg.empty()) throw DefinitionError("StitchDef.angles_deg", "needs at least one stitch");
    for (double a : d.angles_deg)
        if (!(std::abs(a) <= 90.0)) throw DefinitionError("StitchDef.angles_deg", "stitches lie on the upper half, within 90 deg of the top");
    if (!(std::abs(d.entryError_deg) < 60.0)) throw DefinitionError("StitchDef.entryError_deg", "must be within 60 deg");
    for (auto [v, f] : {std::pair{d.biteWalls, "biteWalls"}, {d.lumenDepth_mm, "lumenDepth_mm"},
                        {d.wallClearance_mm, "wallClearance_mm"}, {d.approachArc_mm, "approachArc_mm"},
                        {d.clearance_mm, "clearance_mm"}, {d.emerge_mm, "emerge_mm"}, {d.catchFromTip_mm, "catchFromTip_mm"},
                        {d.catchReach_mm, "catchReach_mm"}, {d.swageClearance_mm, "swageClearance_mm"}, {d.tail_mm, "tail_mm"},
                        {d.maxPull_mm, "maxPull_mm"}, {d.safeRadius_mm, "safeRadius_mm"}, {d.waitOut_mm, "waitOut_mm"}, {d.waitAlong_mm, "waitAlong_mm"},
                        {d.moveSpeed_mm_per_s, "moveSpeed_mm_per_s"},
                        {d.driveSpeed_mm_per_s, "driveSpeed_mm_per_s"}, {d.turnSpeed_deg_per_s, "turnSpeed_deg_per_s"},
                        {d.extractSpeed_mm_per_s, "extractSpeed_mm_per_s"}, {d.pullSpeed_mm_per_s, "pullSpeed_mm_per_s"},
                        {d.breakGrasp_mm, "breakGrasp_mm"}, {d.breakReach_mm, "breakReach_mm"}, {d.breakPull_mm, "breakPull_mm"},
                        {d.jaw_s, "jaw_s"}, {d.readyHold_s, "readyHold_s"}, {d.stitch_s, "stitch_s"},
                        {d.sampleRate_hz, "sampleRate_hz"}})
        positive(v, f);
    if (d.catchFromTip_mm >= d.emerge_mm) throw DefinitionError("StitchDef.catchFromTip_mm", "must be less than emerge_mm (the forceps takes the emerged part)");
}

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kKeyDt = 0.005;  // s between keyframes along curved needle paths

// A vessel end as the state shows it: the cut ring's centre, the axis near the
// cut (clamp to cut), outer and lumen radius there.
struct EndFrame {
    Vec3 cut = Vec3::Zero();
    Vec3 axis = Vec3::UnitX();
    double rOut = 0.5, rIn = 0.375, wall = 0.125;
    // Unit radial direction of a stitch at angle theta from the top (toward +y).
    Vec3 radial(double theta_deg) const
    {
        const double t = theta_deg * kPi / 180.0;
        const Vec3 d(0.0, std::sin(t), std::cos(t));
        return (d - axis * axis.dot(d)).normalized();
    }
};

const std::vector<Vec3>& nodesOf(const std::vector<ObjectNodes>& all, const std::string& name, const char* field)
{
    for (const ObjectNodes& o : all)
        if (o.name == name) return o.positions;
    throw DefinitionError(field, "the simulation has no object named \"" + name + "\"");
}

EndFrame endFrame(const Simulation& sim, const std::vector<ObjectNodes>& nodes, const std::string& name, const char* field)
{
    const VesselObjectDef* v = findVessel(sim.scene(), name);
    if (!v) throw DefinitionError(field, "the scene has no vessel named \"" + name + "\"");
    const std::vector<Vec3>& x = nodesOf(nodes, name, field);
    const int rings = v->vessel.rings, per = v->vessel.nodesPerRing;
    auto node = [&](int hull, int ring, int k) { return x[std::size_t((hull * rings + ring) * per + k)]; };
    auto centre = [&](int ring) {
        Vec3 c = Vec3::Zero();
        for (int hull = 0; hull < 2; ++hull)
            for (int k = 0; k < per; ++k) c += node(hull, ring, k);
        return Vec3(c / (2.0 * per));
    };
    // The axis over the last millimetre: the end may sag or be turned.
    const double spacing = v->vessel.length_mm / std::max(1, rings - 1);
    const int back = std::clamp(int(std::lround(1.0 / spacing)), 1, rings - 1);
    EndFrame f;
    f.cut = centre(rings - 1);
    f.axis = (f.cut - centre(rings - 1 - back)).normalized();
    double ro = 0.0, ri = 0.0;
    for (int k = 0; k < per; ++k) {
        Vec3 a = node(0, rings - 1, k) - f.cut, b = node(1, rings - 1, k) - f.cut;
        ro += (a - f.axis * f.axis.dot(a)).norm();
        ri += (b - f.axis * f.axis.dot(b)).norm();
    }
    f.rOut = ro / per;
    f.rIn = ri / per;
    f.wall = v->vessel.wallThickness_mm;
    return f;
}

Pose compose(const Pose& a, const Pose& b)  // a then b in a's frame
{
    return Pose{a.position_mm + a.orientation * b.position_mm, (a.orientation * b.orientation).normalized()};
}
Pose inverse(const Pose& p)
{
    const Quat qi = p.orientation.conjugate();
    return Pose{-(qi * p.position_mm), qi};
}
Pose asPose(const NeedlePose& n) { return Pose{n.position, n.orientation}; }

// The rotation whose x and y axes are the given orthonormal vectors (z = x × y).
Quat fromAxes(const Vec3& x, const Vec3& y)
{
    Eigen::Matrix3d m;
    m.col(0) = x;
    m.col(1) = y;
    m.col(2) = x.cross(y);
    return Quat(m);
}

// The needle as a pose of its arc centre; helpers from its tip.
struct Needle {
    double R = 1.0;
    Vec3 tip(const Pose& p) const { return p.position_mm + p.orientation * Vec3(R, 0.0, 0.0); }
    Vec3 heading(const Pose& p) const { return p.orientation * Vec3(0.0, -1.0, 0.0); }  // tip travel along the arc
    Vec3 axis(const Pose& p) const { return p.orientation * Vec3::UnitZ(); }
    Pose fromTip(const Vec3& tipPos, const Quat& q) const { return Pose{tipPos - q * Vec3(R, 0.0, 0.0), q}; }
    // Driven forward along its own arc by psi (rad): rotation about the centre.
    Pose advanced(const Pose& p, double psi) const
    {
        const Quat r(Eigen::AngleAxisd(-psi, axis(p)));
        return Pose{p.position_mm, (r * p.orientation).normalized()};
    }
    // The needle whose tip is at `tip`, travelling along `heading`, its arc
    // bending toward `bend` (its centre lies that side of the heading).
    Pose at(const Vec3& tipPos, const Vec3& heading, const Vec3& bend) const
    {
        const Vec3 ey = -heading.normalized();
        const Vec3 toCentre = (bend - heading.normalized() * heading.normalized().dot(bend)).normalized();
        const Vec3 ex = -toCentre;
        return fromTip(tipPos, fromAxes(ex, ey).normalized());
    }
};

double radialDistance(const EndFrame& f, const Vec3& p)
{
    const Vec3 d = p - f.cut;
    return (d - f.axis * f.axis.dot(d)).norm();
}

// Smallest psi in (0, max] at which pred(psi) holds, by marching (1e-3 rad) then bisection.
double firstAngle(const std::function<bool(double)>& pred, double max)
{
    double lo = 0.0;
    for (double psi = 1e-3; psi <= max; psi += 1e-3) {
        if (pred(psi)) {
            double a = lo, b = psi;
            for (int i = 0; i < 40; ++i) {
                const double m = 0.5 * (a + b);
                (pred(m) ? b : a) = m;
            }
            return b;
        }
        lo = psi;
    }
    return max;
}

Quat slerp(const Quat& a, const Quat& b, double s) { return a.slerp(s, b).normalized(); }

}  // namespace

StitchAutopilot::StitchAutopilot(const StitchDef& def) : def_(def)
{
    validate(def_);
    reset();
}

void StitchAutopilot::reset()
{
    for (int h = 0; h < kInstrumentCount; ++h) {
        scripts_[h] = InstrumentScript{};
        scripts_[h].instrument = static_cast<Instrument>(h);
    }
    emitted_ = 0;
    stitch_ = 0;
    phase_ = Phase::Approach;
    phaseEnd_ = 0.0;
    stitchStart_ = 0.0;
    entryA_ = exitB_ = exitBPrev_ = Vec3::Zero();
    started_ = false;
    history_.clear();
}

double StitchAutopilot::end_s() const { return def_.stitch_s * double(def_.angles_deg.size()); }

namespace {

// Keyframe writer over both hands' scripts.
struct Plan {
    std::array<InstrumentScript, kInstrumentCount>& s;
    double t;  // end of what is planned so far, s

    Keyframe last(int h) const { return s[h].keyframes.back(); }
    void put(int h, double time, const Pose& p, double jaw)
    {
        auto& k = s[h].keyframes;
        if (!k.empty() && time <= k.back().time_s + 1e-9) k.back() = Keyframe{k.back().time_s, p, jaw};
        else k.push_back(Keyframe{time, p, jaw});
    }
    // Both hands keep their pose until `time`.
    void holdAll(double time)
    {
        for (int h = 0; h < kInstrumentCount; ++h) {
            const Keyframe k = last(h);
            put(h, time, k.pose, k.jaw);
        }
    }
    // Hand h moves straight to p (position linear, orientation slerp) in `dur`, the other holds.
    void move(int h, const Pose& p, double jaw, double dur)
    {
        holdAll(t);
        t += dur;
        put(h, t, p, jaw);
        holdAll(t);
    }
    void jaw(int h, double jaw, double dur)
    {
        const Keyframe k = last(h);
        move(h, k.pose, jaw, dur);
    }
    // Hand h goes from where it is to p around the vessels: out radially from
    // the axis line (point o, direction a) to rSafe, around the axis at that
    // radius, and in to p, turning on the way; its jaws never sweep the walls.
    void around(int h, const Pose& p, double jaw, const Vec3& o, const Vec3& a, double rSafe, double speed)
    {
        const Pose from = last(h).pose;
        auto radial = [&](const Vec3& x) { const Vec3 d = x - o; return Vec3(d - a * a.dot(d)); };
        auto out = [&](const Vec3& x) {
            const Vec3 r = radial(x);
            const Vec3 dir = r.norm() > 1e-6 ? Vec3(r.normalized()) : Vec3(a.unitOrthogonal());
            return Vec3(x - r + std::max(rSafe, r.norm()) * dir);
        };
        const Vec3 a0 = out(from.position_mm), a1 = out(p.position_mm);
        std::vector<Vec3> pts{from.position_mm, a0};
        const Vec3 r0 = radial(a0), r1 = radial(a1);
        const double ang = std::atan2(r0.cross(r1).dot(a), r0.dot(r1));
        const int n = std::max(1, int(std::ceil(std::abs(ang) / 0.3)));
        for (int i = 1; i <= n; ++i) {
            const double f = double(i) / n;
            const Vec3 r = Eigen::AngleAxisd(f * ang, a) * r0;
            pts.push_back(o + a * (a.dot(a0 - o) + f * a.dot(a1 - a0)) + r.normalized() * ((1 - f) * r0.norm() + f * r1.norm()));
        }
        pts.push_back(p.position_mm);
        double total = 0.0;
        for (std::size_t i = 1; i < pts.size(); ++i) total += (pts[i] - pts[i - 1]).norm();
        holdAll(t);
        double acc = 0.0;
        for (std::size_t i = 1; i < pts.size(); ++i) {
            const double len = (pts[i] - pts[i - 1]).norm();
            if (len < 1e-9) continue;
            acc += len;
            t += std::max(0.05, len / speed);
            // Turn only while going around, out of reach of the walls.
            const double f = i == 1 ? 0.0 : (i + 1 == pts.size() ? 1.0 : std::min(1.0, (acc - (pts[1] - pts[0]).norm()) / std::max(1e-9, total - (pts[1] - pts[0]).norm() - (pts.back() - pts[pts.size() - 2]).norm())));
            put(h, t, Pose{pts[i], slerp(from.orientation, p.orientation, f)}, jaw);
        }
        holdAll(t);
    }
    // Hand h carries the needle (held as needleInTool) along f(s), s in [0, 1].
    void needle(int h, const Pose& needleInTool, const std::function<Pose(double)>& f, double dur)
    {
        holdAll(t);
        const Pose toolFromNeedle = inverse(needleInTool);
        const double jawNow = last(h).jaw;
        const int n = std::max(1, int(std::ceil(dur / kKeyDt)));
        for (int i = 1; i <= n; ++i) put(h, t + dur * i / n, compose(f(double(i) / n), toolFromNeedle), jawNow);
        t += dur;
        holdAll(t);
    }
};

double moveTime(const Vec3& a, const Vec3& b, double speed) { return std::max(0.2, (b - a).norm() / speed); }

NeedlePose needleNow(const Simulation& sim, const std::vector<ObjectNodes>& nodes)
{
    const SutureDef& sd = sim.scene().suture->suture;
    return needlePoseFromPolygon(sd, nodesOf(nodes, sim.scene().suture->name, "StitchDef"), sd.needleEdges);
}

const InstrumentObjectDef& instrumentOn(const SceneDef& scene, Instrument hand, const char* field)
{
    for (const auto& i : scene.instruments)
        if (i.hand == hand) return i;
    throw DefinitionError(field, "the scene has no instrument on that hand");
}

// Arc length along a polyline from the point nearest `p` to index `to` (or to the end).
double arcFrom(const std::vector<Vec3>& x, const Vec3& p, std::size_t to)
{
    double best = std::numeric_limits<double>::infinity(), arcBest = 0.0, arc = 0.0;
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        const Vec3 e = x[i + 1] - x[i];
        const double len = e.norm();
        const double t = len > 0 ? std::clamp((p - x[i]).dot(e) / (len * len), 0.0, 1.0) : 0.0;
        const double d = (x[i] + t * e - p).norm();
        if (d < best) best = d, arcBest = arc + t * len;
        arc += len;
    }
    double total = 0.0;
    for (std::size_t i = 0; i + 1 < std::min(to, x.size()); ++i) total += (x[i + 1] - x[i]).norm();
    return total - arcBest;
}

}  // namespace

void StitchAutopilot::startPhase(double t, const Simulation& sim)
{
    const SceneDef& scene = sim.scene();
    if (!scene.suture) throw DefinitionError("StitchDef", "the scene has no suture");
    const int drv = static_cast<int>(def_.driver), cat = static_cast<int>(def_.catcher);
    const std::vector<ObjectNodes> nodes = sim.objectNodes();
    const Needle nd{needleRadius(scene.suture->suture)};
    Plan plan{scripts_, t};
    if (!started_) {
        for (int h = 0; h < kInstrumentCount; ++h) {
            const InstrumentObjectDef& ins = instrumentOn(scene, static_cast<Instrument>(h), h == drv ? "StitchDef.driver" : "StitchDef.catcher");
            scripts_[h].keyframes = {Keyframe{0.0, ins.restPose, h == drv ? 0.0 : 1.0}};
        }
        needleInTool_[drv] = compose(inverse(instrumentOn(scene, def_.driver, "StitchDef.driver").restPose), asPose(needleNow(sim, nodes)));
        started_ = true;
        phase_ = Phase::Approach;
    } else {
        switch (phase_) {
        case Phase::HandBack: phase_ = Phase::Approach; break;
        case Phase::Approach: phase_ = Phase::Drive; break;
        case Phase::Drive: phase_ = Phase::Catch; break;
        case Phase::Catch: phase_ = Phase::Extract; break;
        case Phase::Extract: phase_ = Phase::Pull; break;
        case Phase::Pull:
            phase_ = def_.breakThread && stitch_ + 1 == int(def_.angles_deg.size()) ? Phase::Break : Phase::Ready;
            break;
        case Phase::Break: phase_ = Phase::Ready; break;
        case Phase::Ready:
            if (stitch_ + 1 < int(def_.angles_deg.size())) ++stitch_, phase_ = Phase::HandBack;
            else phase_ = Phase::Done;
            break;
        case Phase::Done: break;
        }
    }
    history_.push_back({stitch_, phase_, t});
    if (phase_ == Phase::HandBack || (phase_ == Phase::Approach && stitch_ == 0)) stitchStart_ = t;
    const double theta = def_.angles_deg[std::size_t(stitch_)];
    const EndFrame A = endFrame(sim, nodes, def_.vesselA, "StitchDef.vesselA");
    const EndFrame B = endFrame(sim, nodes, def_.vesselB, "StitchDef.vesselB");
    const double bite = def_.biteWalls * A.wall;
    const Vec3 wA = A.radial(theta), wB = B.radial(theta);
    const Vec3 P = A.cut - bite * A.axis + A.rOut * wA;  // entry on A's outer surface
    const Vec3 Q = B.cut - bite * B.axis + B.rOut * wB;  // exit on B's outer surface
    const double err = def_.entryError_deg * kPi / 180.0;
    // Entry: heading into the wall, tilted toward the cut by the entry error; the
    // arc bends toward the gap.
    const Vec3 dEntry = -std::cos(err) * wA + std::sin(err) * A.axis;
    const Pose entry = nd.at(P, dEntry, std::cos(err) * A.axis + std::sin(err) * wA);
    // Exit from B: perpendicular, heading out, the arc bending away from the gap
    // (toward B's clamp). With the entry's arc bending toward the gap, the needle
    // gets from one to the other by turning half a turn about the vessels' axis
    // (the surgeon's pronation), which keeps its body and the holder outside the
    // vessels; the other way round, bending back toward A, would sweep the holder
    // through the wall.
    const Pose exitB = nd.at(Q, wB, -B.axis);
    const Pose driverRest = instrumentOn(scene, def_.driver, "StitchDef.driver").restPose;
    const Pose catcherRest = instrumentOn(scene, def_.catcher, "StitchDef.catcher").restPose;
    // The line the vessels lie along, and where the idle forceps waits: out of
    // the needle holder's way, further out from that line than its rest pose and
    // along it toward B. The holder's shaft leans back over A while it drives
    // (its needle turns about that line, so the shaft never points toward B),
    // and the scene's rest pose points it across the field: waiting back toward
    // A, or beside the cut, put the forceps under it.
    const Vec3 axisO = 0.5 * (A.cut + B.cut), axisD = (A.axis - B.axis).normalized();
    Pose catcherWait = catcherRest;
    {
        Vec3 r = catcherRest.position_mm - axisO;
        r -= axisD * axisD.dot(r);
        catcherWait.position_mm += def_.waitOut_mm * r.normalized() + def_.waitAlong_mm * axisD;
    }

    // Where the free needle holder waits (after the hand-over, and for the
    // hand-back): out from the vessels' line like the forceps, and turned half a
    // turn about the vertical if its rest pose points its shaft across the field.
    // The scene's rest pose is where it was loaded with the needle; going back
    // there put its 20 mm shaft across the forceps holding the needle over B.
    Pose driverPark = driverRest;
    {
        Vec3 r = driverRest.position_mm - axisO;
        r -= axisD * axisD.dot(r);
        const Vec3 out = r.normalized();
        driverPark.position_mm += def_.waitOut_mm * out;
        Vec3 shaft = -(driverRest.orientation * Vec3::UnitX());
        shaft -= axisD * axisD.dot(shaft);
        if (shaft.dot(out) < 0.0) {
            const Quat half(Eigen::AngleAxisd(kPi, Vec3::UnitZ()));
            driverPark.orientation = (half * driverRest.orientation).normalized();
        }
    }

    switch (phase_) {
    case Phase::HandBack: {
        // The forceps brings the needle back to where the holder took it first;
        // the holder closes on it (the forceps lets go as it does) and the forceps withdraws.
        // The forceps holds the needle across its plane, its shaft along the
        // needle's axis; where that points down at the park pose (after the
        // stitch at -60 deg), coming down onto the holder and going back up
        // took the forceps through the holder's jaws. The holder then rolls half
        // a turn about its own axis first (a turn of the needle holder in the
        // fingers; its jaws are symmetric): the needle's axis, and the forceps'
        // shaft with it, turn over and point up.
        const Pose toolFromNeedle = inverse(needleInTool_[cat]);
        const Pose rolled{driverPark.position_mm, (driverPark.orientation * Quat(Eigen::AngleAxisd(kPi, Vec3::UnitX()))).normalized()};
        auto shaftUp = [&](const Pose& holder) {
            const Pose f = compose(compose(holder, needleInTool_[drv]), toolFromNeedle);
            return -(f.orientation * Vec3::UnitX()).z();
        };
        const bool roll = shaftUp(rolled) > shaftUp(driverPark);
        const Pose take = roll ? rolled : driverPark;
        if (roll) {
            // Through a quarter turn: a half-turn slerp has no defined way round.
            const Pose quarter{driverPark.position_mm, (driverPark.orientation * Quat(Eigen::AngleAxisd(0.5 * kPi, Vec3::UnitX()))).normalized()};
            plan.move(drv, quarter, 1.0, 0.25);
            plan.move(drv, rolled, 1.0, 0.25);
        }
        const Pose n0 = compose(take, needleInTool_[drv]);
        const Pose nowN = asPose(needleNow(sim, nodes));
        const Pose high{n0.position_mm + Vec3(0.0, 0.0, 3.0), n0.orientation};
        plan.move(cat, compose(high, toolFromNeedle), 0.0, moveTime(nowN.position_mm, high.position_mm, def_.moveSpeed_mm_per_s));
        plan.move(cat, compose(n0, toolFromNeedle), 0.0, moveTime(high.position_mm, n0.position_mm, def_.moveSpeed_mm_per_s));
        plan.move(drv, take, 1.0, 0.2);
        plan.jaw(drv, 0.0, def_.jaw_s);
        plan.jaw(cat, 1.0, def_.jaw_s);
        const Pose c = plan.last(cat).pose;
        const Pose back{c.position_mm - c.orientation * Vec3(2.0, 0.0, 0.0), c.orientation};
        plan.move(cat, back, 1.0, moveTime(c.position_mm, back.position_mm, def_.moveSpeed_mm_per_s));
        plan.around(cat, catcherWait, 1.0, axisO, axisD, def_.safeRadius_mm, def_.moveSpeed_mm_per_s);
        break;
    }
    case Phase::Approach: {
        // The idle forceps steps out of the way first, over the top: going
        // straight took its jaws through the holder's shaft where it leaves the field.
        if ((plan.last(cat).pose.position_mm - catcherWait.position_mm).norm() > 1e-6) {
            const Vec3 up(0.0, 0.0, 2.0 * def_.clearance_mm);
            const Pose from = plan.last(cat).pose;
            const Pose a{from.position_mm + up, from.orientation}, b{catcherWait.position_mm + up, catcherWait.orientation};
            plan.move(cat, a, 1.0, moveTime(from.position_mm, a.position_mm, def_.moveSpeed_mm_per_s));
            plan.move(cat, b, 1.0, moveTime(a.position_mm, b.position_mm, def_.moveSpeed_mm_per_s));
            plan.move(cat, catcherWait, 1.0, moveTime(b.position_mm, catcherWait.position_mm, def_.moveSpeed_mm_per_s));
        }
        // The holder has the needle: remember how, from the state.
        const Pose nowN = asPose(needleNow(sim, nodes));
        needleInTool_[drv] = compose(inverse(plan.last(drv).pose), nowN);
        const Pose poised = nd.advanced(entry, -def_.approachArc_mm / nd.R);
        const Pose high{poised.position_mm + def_.clearance_mm * wA, poised.orientation};
        const Pose tf = inverse(needleInTool_[drv]);
        // Up first, across above the vessels, then down onto the bite's side:
        // the tip must not cross a wall on the way.
        const double zSafe = std::max(A.cut.z(), B.cut.z()) + A.rOut + def_.clearance_mm + 0.5;
        const Vec3 tipNow = nd.tip(nowN);
        const Pose lift{nowN.position_mm + Vec3(0.0, 0.0, std::max(0.0, zSafe - tipNow.z())), nowN.orientation};
        const Pose over{high.position_mm + Vec3(0.0, 0.0, std::max(0.0, zSafe - nd.tip(high).z())), high.orientation};
        plan.move(drv, compose(lift, tf), 0.0, moveTime(tipNow, nd.tip(lift), def_.moveSpeed_mm_per_s));
        plan.move(drv, compose(over, tf), 0.0, moveTime(nd.tip(lift), nd.tip(over), def_.moveSpeed_mm_per_s));
        plan.move(drv, compose(high, tf), 0.0, moveTime(nd.tip(over), nd.tip(high), def_.moveSpeed_mm_per_s));
        plan.move(drv, compose(poised, tf), 0.0, moveTime(nd.tip(high), nd.tip(poised), 0.5 * def_.moveSpeed_mm_per_s));
        break;
    }
    case Phase::Drive: {
        const Pose& nit = needleInTool_[drv];
        const Pose poised = nd.advanced(entry, -def_.approachArc_mm / nd.R);
        // 1. Along its own arc through A's wall until the tip is lumenDepth inside the lumen face.
        const double psi1 = firstAngle([&](double psi) { return radialDistance(A, nd.tip(nd.advanced(entry, psi))) < A.rIn - def_.lumenDepth_mm; }, 1.0);
        const double arc1 = def_.approachArc_mm + psi1 * nd.R;
        plan.needle(drv, nit, [&](double s) { return nd.advanced(poised, s * arc1 / nd.R); }, arc1 / def_.driveSpeed_mm_per_s);
        const Pose t1 = nd.advanced(entry, psi1);
        // 2. The tip crosses to B's lumen while the needle turns about it to the
        // pose from which its arc leaves B perpendicularly at the bite.
        const double psi2 = firstAngle([&](double psi) { return radialDistance(B, nd.tip(nd.advanced(exitB, -psi))) < B.rIn - def_.lumenDepth_mm; }, 1.0);
        const Pose t2 = nd.advanced(exitB, -psi2);
        const double wMid = 0.5 * std::min(A.rIn, B.rIn);
        std::vector<Vec3> legs{nd.tip(t1)};
        if (def_.backWall) {
            // Driven on, nearly along the entry, through the far wall and out below A.
            const Vec3 down = nd.tip(t1) - (radialDistance(A, nd.tip(t1)) + A.rOut + def_.wallClearance_mm) * wA;
            const Vec3 gapMid = 0.5 * (A.cut + B.cut);
            const Vec3 wMidDir = (wA + wB).normalized();
            legs.push_back(down);
            legs.push_back(gapMid - (A.rOut + def_.wallClearance_mm) * wMidDir);
            legs.push_back(gapMid + wMid * wMidDir);
        } else {
            legs.push_back(A.cut - 0.3 * A.wall * A.axis + wMid * wA);
        }
        legs.push_back(B.cut - 0.3 * B.wall * B.axis + wMid * wB);
        legs.push_back(nd.tip(t2));
        std::vector<double> cum{0.0};
        for (std::size_t i = 1; i < legs.size(); ++i) cum.push_back(cum.back() + (legs[i] - legs[i - 1]).norm());
        const double total = cum.back();
        // The half turn about the axis goes through a via orientation a quarter
        // turn on, on the side that keeps the holder nearer its rest pose.
        const Vec3 turnAxis = (A.axis - B.axis).normalized();
        Quat via = t1.orientation;
        double viaDist = std::numeric_limits<double>::infinity();
        for (double sign : {1.0, -1.0}) {
            const Quat q = (Quat(Eigen::AngleAxisd(sign * 0.5 * kPi, turnAxis)) * t1.orientation).normalized();
            const Pose tool = compose(nd.fromTip(legs[legs.size() / 2], q), inverse(nit));
            const double dist = (tool.position_mm - driverRest.position_mm).norm();
            if (dist < viaDist) viaDist = dist, via = q;
        }
        const double turn = (t1.orientation.angularDistance(via) + via.angularDistance(t2.orientation)) * 180.0 / kPi;
        const double dur2 = std::max(total / def_.driveSpeed_mm_per_s, turn / def_.turnSpeed_deg_per_s);
        // The back-wall novice keeps the entry's orientation until the tip is out below A.
        const double keepUntil = def_.backWall ? cum[1] / total : 0.0;
        plan.needle(drv, nit, [&](double s) {
            const double at = s * total;
            std::size_t i = 1;
            while (i + 1 < legs.size() && cum[i] < at) ++i;
            const double f = cum[i] > cum[i - 1] ? (at - cum[i - 1]) / (cum[i] - cum[i - 1]) : 1.0;
            const Vec3 tip = legs[i - 1] + std::clamp(f, 0.0, 1.0) * (legs[i] - legs[i - 1]);
            const double turnFrac = s <= keepUntil ? 0.0 : (s - keepUntil) / (1.0 - keepUntil);
            const Quat q = turnFrac < 0.5 ? slerp(t1.orientation, via, 2.0 * turnFrac) : slerp(via, t2.orientation, 2.0 * turnFrac - 1.0);
            return nd.fromTip(tip, q);
        }, dur2);
        // 3. Along its arc out through B's wall until emerge_mm of it is outside.
        const double arc3 = psi2 * nd.R + def_.emerge_mm;
        plan.needle(drv, nit, [&](double s) { return nd.advanced(t2, s * arc3 / nd.R); }, arc3 / def_.driveSpeed_mm_per_s);
        break;
    }
    case Phase::Catch: {
        // The forceps comes in from the side, its shaft along the needle's own
        // axis (perpendicular to the needle's plane), slides its half-open jaws
        // over the emerged part catchFromTip_mm behind the tip, closes, and the
        // holder lets go. Drawing the needle out along its arc then turns the
        // forceps about an axis parallel to its shaft, a roll of the wrist: jaws
        // and shaft stay beside the needle's circle. Jaws along the arc's tangent
        // instead (the needle in their length) swung with the needle like a
        // wiper, 3 mm of jaw down into B near its clamp, and tore it (issue 7).
        const Pose n = asPose(needleNow(sim, nodes));
        const double phi = def_.catchFromTip_mm / nd.R;
        const Vec3 g = n.position_mm + n.orientation * Vec3(nd.R * std::cos(phi), nd.R * std::sin(phi), 0.0);
        const Vec3 toTip = (n.orientation * Vec3(std::sin(phi), -std::cos(phi), 0.0)).normalized();
        const Vec3 zN = (n.orientation * Vec3::UnitZ()).normalized();
        // The shaft (tool -x) leaves upward, out of the field, and on a level
        // stitch toward the forceps' own side.
        const Vec3 side = (catcherWait.position_mm - g).normalized();
        auto score = [&](const Vec3& shaft) { return 2.0 * shaft.z() + shaft.dot(side); };
        const Vec3 x = score(-zN) >= score(zN) ? zN : Vec3(-zN);
        // Jaws closing across the needle: the wire runs across their width.
        const Quat q = fromAxes(x, toTip);
        const Pose grasp{g + def_.catchReach_mm * x, q};
        const Pose pre{grasp.position_mm - 1.5 * x, q};
        const Pose high{pre.position_mm + def_.clearance_mm * wB, q};
        // Half open: the jaws open across the vessel's axis near B's wall, and
        // fully open their tips would dip to it.
        constexpr double kCatchOpening = 0.5;
        const Vec3 from = plan.last(cat).pose.position_mm;
        plan.move(cat, high, kCatchOpening, moveTime(from, high.position_mm, def_.moveSpeed_mm_per_s));
        plan.move(cat, pre, kCatchOpening, moveTime(high.position_mm, pre.position_mm, 0.5 * def_.moveSpeed_mm_per_s));
        plan.move(cat, grasp, kCatchOpening, moveTime(pre.position_mm, grasp.position_mm, 0.5 * def_.moveSpeed_mm_per_s));
        plan.jaw(cat, 0.0, def_.jaw_s);
        plan.jaw(drv, 1.0, def_.jaw_s);
        break;
    }
    case Phase::Extract: {
        // The forceps has the needle: draw it out along its arc until the swage
        // is clear of B, while the open holder backs off to its rest pose.
        const Pose n = asPose(needleNow(sim, nodes));
        needleInTool_[cat] = compose(inverse(plan.last(cat).pose), n);
        const Pose h = plan.last(drv).pose;
        const Pose back{h.position_mm - h.orientation * Vec3(2.0, 0.0, 0.0), h.orientation};
        // It waits there until the pull has taken the forceps away: going around
        // now crossed the forceps' shaft, which points out past the stitch.
        plan.move(drv, back, 1.0, moveTime(h.position_mm, back.position_mm, def_.moveSpeed_mm_per_s));
        // How far the needle is out: arc from the tip to the point nearest B's exit hole.
        const double arcOut = needleArcLength(scene.suture->suture) + def_.swageClearance_mm;
        double outNow = 0.0;
        {
            const Vec3 c = n.position_mm, ax = n.orientation * Vec3::UnitZ();
            const Vec3 ex = n.orientation * Vec3::UnitX(), ey = n.orientation * Vec3::UnitY();
            Vec3 r = Q - c;
            r -= ax * ax.dot(r);
            outNow = std::max(0.0, std::atan2(r.dot(ey), r.dot(ex)) * nd.R);
        }
        const double arc = std::max(0.0, arcOut - outNow);
        plan.needle(cat, needleInTool_[cat], [&](double s) { return nd.advanced(n, s * arc / nd.R); }, std::max(0.2, arc / def_.extractSpeed_mm_per_s));
        break;
    }
    case Phase::Pull: {
        // Straight away from the stitch, out of the vessels' plane, until the tail is short.
        const Pose n = asPose(needleNow(sim, nodes));
        const Vec3 wMid = (wA + wB).normalized();
        pullDir_ = (wMid - 0.3 * B.axis).normalized();
        pullStart_ = t;
        const double dur = def_.maxPull_mm / def_.pullSpeed_mm_per_s;
        const Vec3 d = pullDir_ * def_.maxPull_mm;
        plan.needle(cat, needleInTool_[cat], [&](double s) { return Pose{n.position_mm + s * d, n.orientation}; }, dur);
        // Holes the tail is measured from: this stitch's entry into A (the first
        // on its outer face) and the previous stitch's last exit from B.
        exitBPrev_ = exitB_;
        bool haveEntry = false;
        entryA_ = P;
        for (const SimEvent& e : sim.events()) {
            if (e.t < stitchStart_) continue;
            const EventField* p = e.field("point_mm");
            if (!p || !std::holds_alternative<Vec3>(p->value)) continue;
            if (!haveEntry && e.type == "needle_entry" && e.text("object") == def_.vesselA && e.text("face") == "outer")
                entryA_ = std::get<Vec3>(p->value), haveEntry = true;
            if (e.type == "needle_exit" && e.text("object") == def_.vesselB && e.text("face") == "outer") exitB_ = std::get<Vec3>(p->value);
        }
        break;
    }
    case Phase::Break: {
        plan.around(drv, driverPark, 1.0, axisO, axisD, def_.safeRadius_mm, def_.moveSpeed_mm_per_s);
        // The novice's error: the free needle holder takes the thread
        // breakGrasp_mm behind the swage, jaws across it from above, and the two
        // hands move apart along the thread until the span between them breaks.
        const std::vector<Vec3>& x = nodesOf(nodes, scene.suture->name, "StitchDef");
        std::size_t k = std::size_t(scene.suture->suture.needleEdges);
        for (double arc = 0.0; k + 2 < x.size() && arc < def_.breakGrasp_mm; ++k) arc += (x[k + 1] - x[k]).norm();
        const Vec3 g = x[k];
        const Vec3 along = (x[k + 1] - x[k - 1]).normalized();  // away from the needle
        Vec3 down = -Vec3::UnitZ() - along * along.dot(-Vec3::UnitZ());
        down = down.norm() > 0.3 ? Vec3(down.normalized()) : Vec3(along.unitOrthogonal());
        const Quat q = fromAxes(down, along);
        const Pose grasp{g + def_.breakReach_mm * down, q};
        const Pose pre{grasp.position_mm - def_.clearance_mm * down, q};
        const Pose from = plan.last(drv).pose;
        const Pose lift{from.position_mm + Vec3(0.0, 0.0, def_.clearance_mm), from.orientation};
        plan.move(drv, lift, 1.0, moveTime(from.position_mm, lift.position_mm, def_.moveSpeed_mm_per_s));
        plan.move(drv, pre, 1.0, moveTime(lift.position_mm, pre.position_mm, def_.moveSpeed_mm_per_s));
        plan.move(drv, grasp, 1.0, moveTime(pre.position_mm, grasp.position_mm, 0.5 * def_.moveSpeed_mm_per_s));
        plan.jaw(drv, 0.0, def_.jaw_s);
        // Apart: each hand half the way, the holder toward B, the forceps (with the needle) away.
        const Pose h0 = plan.last(drv).pose, c0 = plan.last(cat).pose;
        const Vec3 half = 0.5 * def_.breakPull_mm * along;
        const double dur = def_.breakPull_mm / def_.pullSpeed_mm_per_s;
        const int n = std::max(1, int(std::ceil(dur / kKeyDt)));
        plan.holdAll(plan.t);
        for (int i = 1; i <= n; ++i) {
            const double f = double(i) / n;
            plan.put(drv, plan.t + dur * f, Pose{h0.position_mm + f * half, h0.orientation}, 0.0);
            plan.put(cat, plan.t + dur * f, Pose{c0.position_mm - f * half, c0.orientation}, 0.0);
        }
        plan.t += dur;
        plan.holdAll(plan.t);
        break;
    }
    case Phase::Ready: {
        // The free holder goes around the vessels to its park pose (now the
        // forceps and the needle are out at the end of the pull).
        if ((plan.last(drv).pose.position_mm - driverPark.position_mm).norm() > 1e-6)
            plan.around(drv, driverPark, 1.0, axisO, axisD, def_.safeRadius_mm, def_.moveSpeed_mm_per_s);
        const double until = std::max(plan.t + def_.readyHold_s, def_.stitch_s * (stitch_ + 1));
        plan.holdAll(until);
        plan.t = until;
        break;
    }
    case Phase::Done: break;
    }
    phaseEnd_ = plan.t;
    if (phase_ == Phase::Done) phaseEnd_ = std::numeric_limits<double>::infinity();
}

void StitchAutopilot::checkPull(double t, const Simulation& sim)
{
    // The thread behind A's entry hole: to the tail end for the first stitch,
    // to the previous stitch's exit from B after that (the loop left for the knot).
    const std::vector<ObjectNodes> nodes = sim.objectNodes();
    const std::vector<Vec3>& x = nodesOf(nodes, sim.scene().suture->name, "StitchDef");
    double behind = 0.0;
    if (stitch_ == 0) {
        behind = arcFrom(x, entryA_, x.size());
    } else {
        // Index of the polyline point nearest the previous exit.
        std::size_t best = x.size() - 1;
        double bd = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < x.size(); ++i)
            if ((x[i] - exitBPrev_).norm() < bd) bd = (x[i] - exitBPrev_).norm(), best = i;
        behind = arcFrom(x, entryA_, best + 1) - (entryA_ - exitBPrev_).norm();
    }
    if (behind > def_.tail_mm) return;
    // Stop here: drop the rest of the pull and hold.
    for (auto& s : scripts_) {
        const TrackerSample now = evaluate(s, ScriptDef::Interpolation::Linear, t);
        while (!s.keyframes.empty() && s.keyframes.back().time_s > t) s.keyframes.pop_back();
        if (s.keyframes.empty() || s.keyframes.back().time_s < t) s.keyframes.push_back(Keyframe{t, now.pose, now.jaw});
    }
    phaseEnd_ = t;
}

void StitchAutopilot::samplesFor(double t, const Simulation& sim, std::vector<TrackerSample>& out)
{
    for (;;) {
        const double ts = static_cast<double>(emitted_) / def_.sampleRate_hz;
        if (ts > t + 1e-12) break;
        // Look at the thread every 10 ms of the pull.
        if (phase_ == Phase::Pull && ts > pullStart_ + 0.05 && ts < phaseEnd_ && emitted_ % 10 == 0) checkPull(ts, sim);
        while (!started_ || (phase_ != Phase::Done && ts >= phaseEnd_ - 1e-12)) startPhase(ts, sim);
        if (ts > end_s() + 1e-12) break;
        for (int h = 0; h < kInstrumentCount; ++h) {
            TrackerSample s = evaluate(scripts_[h], ScriptDef::Interpolation::Linear, ts);
            s.time_s = ts;
            s.instrument = static_cast<Instrument>(h);
            out.push_back(s);
        }
        ++emitted_;
    }
}

}  // namespace simcore
