// `microsim-cli bench suture [--json] [--steps N]`: per-step time of the suture.
//   ftl-100, ftl-200: kinematic follow-the-leader alone (two moving forceps,
//     propagation both ways, averaging, exact length restoration; no gravity,
//     no contact), 100 and 200 edges.
//   full: 200-edge thread with its needle; two hard constraints (needle holder
//     on the needle, forceps on the thread), four soft (through two vessel walls,
//     draped over the forceps jaw and over a vessel), gravity, contact with both
//     vessels' surfaces and the jaw, self-contact, knot recognition on the
//     KnotSchedule (what a real step does: when the thread has moved). Since
//     session 11 the thread is laid along its path first and the jaw sits beside
//     the vessel, so all six constraints hold through the timed steps (before, both
//     drapes let go in the set-up).
//   full-knot-each-step: the same with recognition forced on every step.
#include "bench_registry.h"

#include <simcore/suture/knot.h>
#include <simcore/suture/knot_schedule.h>
#include <simcore/suture/suture.h>
#include <simcore/tissue/vessel_builder.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace microsim::bench {
namespace {

using simcore::Vec3;
using Clock = std::chrono::steady_clock;

struct Row {
    QString name;
    int edges = 0;
    double median = 0, p90 = 0;  // us per step
};

// Median and 90th percentile over blocks of 50 steps.
template <class F>
Row timeSteps(const QString& name, int edges, int steps, F&& step)
{
    std::vector<double> blocks;
    const int block = 50;
    for (int b = 0; b < steps / block; ++b) {
        const auto t0 = Clock::now();
        for (int k = 0; k < block; ++k) step(b * block + k);
        blocks.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / block);
    }
    std::sort(blocks.begin(), blocks.end());
    return {name, edges, blocks[blocks.size() / 2], blocks[std::min(blocks.size() - 1, blocks.size() * 9 / 10)]};
}

Row ftl(int edges, int steps)
{
    simcore::SutureDef def;
    def.length_mm = 20.0;
    def.segmentLength_mm = def.length_mm / edges;
    simcore::Suture s(def);
    s.setGravityEnabled(false);
    s.setSelfContactEnabled(false);
    const double sa = s.swageArc(0), sb = s.pieceLength(0);
    const Vec3 a0 = s.pointAt(0, sa) + Vec3(2, 0, 0), b0 = s.pointAt(0, sb) - Vec3(2, 0, 0);
    const int a = s.grasp(0, sa, a0), b = s.grasp(0, sb, b0);
    for (int k = 0; k < 10; ++k) s.step(1e-3);
    return timeSteps(QStringLiteral("ftl-%1").arg(edges), edges, steps, [&](int k) {
        const double t = k * 1e-3;
        s.moveHard(a, a0 + Vec3(0.5 * std::sin(7 * t), 0.5 * std::cos(5 * t), 0.3 * std::sin(3 * t)));
        s.moveHard(b, b0 + Vec3(0.5 * std::cos(6 * t), 0.4 * std::sin(4 * t), 0.5 * std::sin(9 * t)));
        s.step(1e-3);
    });
}

Row full(int steps, bool knotEveryStep, QString* note)
{
    using namespace simcore;
    VesselDef left = defaultVesselDef();
    VesselDef right = left;
    right.origin = {6.5, 0.0, 0.0};
    right.axis = {-1.0, 0.0, 0.0};
    const BuiltVessel vl = buildVessel(left), vr = buildVessel(right);
    MassSpringState sl = restState(vl.mesh), sr = restState(vr.mesh);

    SutureDef def;
    def.length_mm = 20.0;  // 200 edges of 0.1 mm
    Suture s(def, {-1.0, -0.4, 2.0}, {-1.0, 0.0, 0.0}, {0.0, 0.0, -1.0});
    s.setSurface(0, {&sl.positions, &vl.mesh.triangles, true});
    s.setSurface(1, {&sr.positions, &vr.mesh.triangles, true});
    // The forceps jaw beside the left vessel, a little below its top, across the
    // thread's way: the thread runs over the vessel's top, drops onto the jaw and hangs
    // from it to the forceps below, so both drapes stay loaded (pulled into their
    // surfaces, not away from them).
    const Vec3 jawTop{-3.0, -1.2, 0.30 + 0.12 + 0.01};  // the thread's axis resting on it
    const CapsuleObstacle jaw{{-3.6, -1.2, 0.30}, {-2.4, -1.2, 0.30}, 0.12};
    s.addCapsule(jaw);

    // Pierced faces: outer-wall triangles near the cut ends at the top of each vessel.
    auto topTriangle = [](const BuiltVessel& v, const MassSpringState& st, double x) {
        int best = 0;
        double score = -1e9;
        for (int t = 0; t < int(v.mesh.triangles.size()); ++t) {
            if (v.mesh.triangleTags[t] != SurfaceTag::Outer) continue;
            const auto& tr = v.mesh.triangles[t];
            const Vec3 c = (st.positions[tr[0]] + st.positions[tr[1]] + st.positions[tr[2]]) / 3.0;
            const double sc = c.z() - std::abs(c.x() - x);
            if (sc > score) score = sc, best = t;
        }
        return v.mesh.triangles[best];
    };
    const auto tl = topTriangle(vl, sl, -0.3), tr = topTriangle(vr, sr, 0.8);
    const Vec3 third{1.0 / 3, 1.0 / 3, 1.0 / 3};
    auto centre = [](const MassSpringState& st, const std::array<std::int32_t, 3>& t) {
        return (st.positions[t[0]] + st.positions[t[1]] + st.positions[t[2]]) / 3.0;
    };
    const double sw = s.swageArc(0);
    // Along the thread from the needle: needle holder, wall of the right vessel,
    // wall of the left vessel, over the left vessel, over the forceps jaw, forceps.
    // The thread is laid along that path first, each constraint at the arc where the
    // path reaches its point, so that no constraint starts far from the thread and
    // both drapes start loaded.
    const int holder = s.graspNeedle({Vec3(1.5, -0.4, 3.0), Quat::Identity()});
    s.step(1e-3);  // the needle to the holder
    const int first = s.needleEdgeCount(0);
    const Vec3 pierceR = centre(sr, tr), pierceL = centre(sl, tl);
    const Vec3 overVessel = pierceL + Vec3(-1.5, 0, 0.02);
    const Vec3 forceps0{-3.4, -2.2, -1.6};
    // Slack in every span, so that the hands' motion does not pull the thread taut
    // between them (the stretch rule would lay the spans straight): the path bows
    // out between each pair of constraints.
    const Vec3 holderBow = pierceR + Vec3(0.8, 0.6, 1.2), gapDip = 0.5 * (pierceR + pierceL) + Vec3(0, 0.15, -0.25);
    const Vec3 topBow = 0.5 * (pierceL + overVessel) + Vec3(0, 0.25, 0.15), sag = 0.5 * (overVessel + jawTop) + Vec3(0, 0, -0.35);
    const Vec3 hangBow = 0.5 * (jawTop + forceps0) + Vec3(-0.6, 0.3, 0);
    const std::vector<Vec3> path{holderBow, pierceR, gapDip, pierceL, topBow, overVessel, sag, jawTop, hangBow, forceps0, forceps0 + Vec3(0, 0, -5.0)};
    s.setPositions(0, threadAlongPath(s.positions(0), s.restLengths(0), first, path));
    std::vector<double> at{sw + (path[0] - s.positions(0)[first]).norm()};
    for (std::size_t k = 1; k < path.size(); ++k) at.push_back(at.back() + (path[k] - path[k - 1]).norm());
    s.pierce(0, at[1], {1, tr, third});
    s.pierce(0, at[3], {0, tl, third});
    s.drape(0, at[5], overVessel, {0, 0, 1});
    s.drape(0, at[7], jawTop, {0, 0, 1});
    const int forceps = s.grasp(0, at[9], forceps0);
    for (int k = 0; k < 200; ++k) s.step(1e-3);

    KnotParams kp;
    KnotSchedule schedule(0.25 * kp.contactDistance_mm);
    int knots = 0, recognitions = 0;
    Row r = timeSteps(knotEveryStep ? QStringLiteral("full-knot-each-step") : QStringLiteral("full"), 200, steps, [&](int k) {
        const double t = k * 1e-3;
        s.moveNeedle(holder, {Vec3(1.5 + 0.2 * std::sin(3 * t), -0.4, 3.0 + 0.2 * std::cos(2 * t)),
                              Quat(Eigen::AngleAxisd(0.2 * std::sin(t), Vec3::UnitZ()))});
        s.moveHard(forceps, forceps0 + Vec3(0.2 * std::sin(4 * t), 0.0, 0.1 * std::cos(3 * t)));
        s.step(1e-3);
        if (knotEveryStep || schedule.due(s.positions(0))) {
            const auto res = recogniseKnot(s.positions(0), Vec3(0, 0, 1), kp);
            knots += res.throws;
            ++recognitions;
        }
    });
    int active = 0;
    for (int c = 0; c < s.constraintCount(); ++c) active += s.constraint(c).active;
    *note = QStringLiteral("%1 constraints active at the end, %2 pieces, max edge strain %3, knot throws seen %4, "
                           "recognitions %5 in %6 steps")
                .arg(active)
                .arg(s.pieceCount())
                .arg(s.maxEdgeStrain(), 0, 'g', 3)
                .arg(knots)
                .arg(recognitions)
                .arg(steps);
    return r;
}

int run(const BenchArgs& args)
{
    int steps = 2000;
    const int i = int(args.args.indexOf(QStringLiteral("--steps")));
    if (i >= 0 && i + 1 < args.args.size()) steps = std::max(100, args.args[i + 1].toInt());
    QString note, noteEach;
    std::vector<Row> rows{ftl(100, steps), ftl(200, steps), full(steps, false, &note), full(steps, true, &noteEach)};
    QTextStream out(stdout);
    if (args.json) {
        QJsonArray arr;
        for (const auto& r : rows)
            arr.append(QJsonObject{{"case", r.name}, {"edges", r.edges}, {"us_per_step", r.median}, {"us_per_step_p90", r.p90}});
        QJsonObject doc{{"benchmark", "suture"}, {"steps", steps}, {"rows", arr}, {"full_state", note}};
        out << QJsonDocument(doc).toJson(QJsonDocument::Indented);
    } else {
        out << "case      edges  us/step(median)  us/step(p90)\n";
        for (const auto& r : rows)
            out << QStringLiteral("%1 %2 %3 %4\n").arg(r.name, -9).arg(r.edges, 5).arg(r.median, 16, 'f', 2).arg(r.p90, 13, 'f', 2);
        out << "full: " << note << "\n";
    }
    return 0;
}

const BenchRegistration reg{{"suture", "suture step: follow-the-leader alone and the full anastomosis step", &run}};

}  // namespace
}  // namespace microsim::bench
