// Gravity and contact: the hanging thread is a catenary, free stretches settle
// on forceps and vessels without penetrating, and the thread does not pass
// through itself.
#include <simcore/definition_error.h>
#include <simcore/suture/suture.h>
#include <simcore/tissue/vessel_builder.h>

#include <simcore/math/closest_points.h>

#include "suture_test_util.h"

#include <QtTest>

#include <array>
#include <cmath>
#include <string>
#include <vector>

using namespace simcore;

class TstSutureGravity : public QObject {
    Q_OBJECT
private slots:
    void hangingThreadIsCatenary();
    void settlesOnForcepsWithoutPenetrating();
    void settlesOnVesselWithoutPenetrating();
    void selfContactHoldsCrossing();
    void sinksAtItsSpeedInALiquid();
};

void TstSutureGravity::hangingThreadIsCatenary()
{
    // Inextensible uniform chain held at two points at equal height, span D,
    // length l: y(x) = a cosh(x/a) - a cosh(D/2a), with l = 2 a sinh(D / 2a).
    Suture s;
    s.setSelfContactEnabled(false);
    const double l = 10.0, D = 8.0;
    const double sb = s.pieceLength(0), sa = sb - l;  // the far end of the thread: no tail beyond b
    const Vec3 A(0, 0, 0), B(D, 0, 0);
    const int a = s.grasp(0, sa, A);
    const int b = s.grasp(0, sb, B);
    for (int k = 0; k < 3000; ++k) s.step(1e-3);
    QVERIFY(test::maxRelativeEdgeError(s) < 1e-6);
    double lo = 0.1, hi = 100.0;  // bisection on a
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (2 * mid * std::sinh(D / (2 * mid)) > l ? lo : hi) = mid;
    }
    const double ca = 0.5 * (lo + hi);
    const double sag = ca * (std::cosh(D / (2 * ca)) - 1.0);
    const auto& x = s.positions(0);
    double worst = 0, lowest = 0;
    const int ea = int((sa - s.swageArc(0)) / 0.1) + s.needleEdgeCount(0);
    for (int i = ea + 1; i < int(x.size()) - 1; ++i) {
        const double u = x[i].x() - 0.5 * D;
        const double expect = ca * std::cosh(u / ca) - ca * std::cosh(D / (2 * ca));
        worst = std::max(worst, std::abs(x[i].z() - expect));
        lowest = std::min(lowest, x[i].z());
        QVERIFY(std::abs(x[i].y()) < 0.02 * sag);
    }
    qInfo("catenary a = %.4f mm, sag %.4f mm, simulated lowest %.4f mm, max deviation %.4f mm", ca, sag, -lowest, worst);
    // Measured (ci): sag within 1.2 %, shape within 6.5 % of the sag (the jaw edges
    // turn with their neighbours' chord, and the settling is not complete).
    QVERIFY(std::abs(-lowest - sag) < 0.02 * sag);
    QVERIFY(worst < 0.08 * sag);
    QVERIFY(s.constraint(a).active && s.constraint(b).active);
}

void TstSutureGravity::settlesOnForcepsWithoutPenetrating()
{
    // Forceps jaw below the thread (capsule of 0.15 mm radius along y); the thread
    // is held at one point to the side and falls over the jaw.
    Suture s;
    s.setSelfContactEnabled(false);
    const CapsuleObstacle jaw{{7.0, -3.0, -1.0}, {7.0, 3.0, -1.0}, 0.15};
    s.addCapsule(jaw);
    const double sa = s.swageArc(0) + 5.0;
    const int a = s.grasp(0, sa, s.pointAt(0, sa));
    Q_UNUSED(a);
    const double r = 0.5 * s.def().diameter_mm;
    double minClear = 1e9;
    for (int k = 0; k < 1500; ++k) {
        s.step(1e-3);
        QVERIFY(test::maxRelativeEdgeError(s) < 1e-6);
    }
    const auto& x = s.positions(0);
    int resting = 0;
    for (const auto& p : x) {
        const Vec3 q = jaw.a + closestOnSegment(p, jaw.a, jaw.b) * (jaw.b - jaw.a);
        const double clear = (p - q).norm() - jaw.radius - r;
        minClear = std::min(minClear, clear);
        resting += clear < 0.01;
    }
    qInfo("forceps: min clearance %.2e mm, %d nodes resting on the jaw", minClear, resting);
    // Not into the jaw by more than a thousandth of the thread radius (10 nm). Measured
    // +1.2e-7 mm since the projection keeps contacts (NormalLocks, session 12); the
    // thread sat 0.51 um (0.05 radii) inside before.
    QVERIFY(minClear > -1e-3 * r);
    QVERIFY(resting >= 3);         // it does lie on the jaw
    // The part past the jaw hangs down on the far side.
    QVERIFY(x.back().z() < -2.0 && x.back().x() > 7.0);
}

void TstSutureGravity::settlesOnVesselWithoutPenetrating()
{
    VesselDef vd = defaultVesselDef();
    vd.rings = 12;
    vd.nodesPerRing = 16;
    const BuiltVessel v = buildVessel(vd);
    const MassSpringState st = restState(v.mesh);
    Suture s;
    s.setSelfContactEnabled(false);
    s.setSurface(0, {&st.positions, &v.mesh.triangles, true});
    // Thread held at two points 1.5 mm above the vessel on either side: 4 mm of thread
    // over a 3 mm span, so it sags onto the vessel (axis along x at y = z = 0).
    const double sa = s.swageArc(0) + 8.0, sb = sa + 4.0;
    s.grasp(0, sa, {-3.0, -1.5, 1.0});
    s.grasp(0, sb, {-3.0, 1.5, 1.0});
    for (int k = 0; k < 1500; ++k) s.step(1e-3);
    QVERIFY(test::maxRelativeEdgeError(s) < 1e-6);
    const double r = 0.5 * s.def().diameter_mm;
    const double facet = vd.outerRadius_mm * std::cos(3.14159265358979 / vd.nodesPerRing);
    const auto& x = s.positions(0);
    double minClear = 1e9, minRadial = 1e9;
    int resting = 0;
    for (const auto& p : x) {
        if (p.x() < vd.origin.x() || p.x() > vd.origin.x() + vd.length_mm) continue;
        // distance to the triangle mesh, signed by the outward normal
        double best = 1e9;
        for (const auto& t : v.mesh.triangles) {
            const auto h = closestPointTriangle(p, st.positions[t[0]], st.positions[t[1]], st.positions[t[2]]);
            if (h.distance < std::abs(best)) {
                const Vec3 n = (st.positions[t[1]] - st.positions[t[0]]).cross(st.positions[t[2]] - st.positions[t[0]]);
                best = (p - h.point).dot(n) >= 0 ? h.distance : -h.distance;
            }
        }
        minClear = std::min(minClear, best - r);
        resting += best - r < 0.01;
        minRadial = std::min(minRadial, std::hypot(p.y(), p.z()) - facet);
    }
    qInfo("vessel: min clearance %.2e mm, %d nodes resting on the vessel, deepest below the facet plane %.2e mm", minClear, resting, -minRadial);
    QVERIFY(minRadial > -r);  // the thread's centre line never goes through the wall
    // Measured -7e-17 mm since session 12's contact locks; -6.5e-5 mm before.
    QVERIFY(minClear > -1e-3 * r);
    QVERIFY(resting >= 5);
}

void TstSutureGravity::selfContactHoldsCrossing()
{
    // One stretch of the thread held straight along x at z = 0; a later stretch
    // of 6 mm first hangs across it along y from forceps 5.9 mm apart and 1 mm
    // higher (sag 0.33 mm), then the forceps close in to 5 mm apart, so it falls
    // with 1 mm of slack (a sag of 1.5 mm). It reaches the lower stretch at several thread diameters per step
    // and must come to rest on it, not pass through it.
    for (bool contact : {true, false}) {
        Suture s;
        s.setSelfContactEnabled(contact);
        const double s1 = s.swageArc(0) + 1.0, s2 = s1 + 6.0, s3 = s2 + 5.0, s4 = s3 + 6.0;
        const double h = 1.0;
        // The forceps take the thread where it lies and carry it to the set-up
        // in 200 steps (the chain follows a moving leader, it is not teleported).
        const std::array<double, 4> at{s1, s2, s3, s4};
        const std::array<Vec3, 4> goal{Vec3(0, 0, 0), Vec3(6, 0, 0), Vec3(3, -2.95, h), Vec3(3, 2.95, h)};
        std::array<Vec3, 4> from;
        std::array<int, 4> c;
        for (int j = 0; j < 4; ++j) from[j] = s.pointAt(0, at[j]), c[j] = s.grasp(0, at[j], from[j]);
        const int e1 = s.needleEdgeCount(0) + 10, e2 = e1 + 60, e3 = e2 + 50, e4 = e3 + 60;
        const int mid = (e3 + e4) / 2;
        double fastest = 0;  // mm per step of the upper stretch's middle before it lands
        for (int k = 0; k < 1500; ++k) {
            if (k < 200)
                for (int j = 0; j < 4; ++j) s.moveHard(c[j], from[j] + (goal[j] - from[j]) * ((k + 1) / 200.0));
            if (k >= 300 && k < 320) {
                const double y = 2.95 - 0.45 * (k - 299) / 20.0;
                s.moveHard(c[2], {3, -y, h});
                s.moveHard(c[3], {3, y, h});
            }
            const Vec3 before = s.positions(0)[mid];
            s.step(1e-3);
            QVERIFY(test::maxRelativeEdgeError(s) < 1e-6);
            if (k >= 300 && s.positions(0)[mid].z() > 0.05) fastest = std::max(fastest, (s.positions(0)[mid] - before).norm());
        }
        const auto& x = s.positions(0);
        double minDist = 1e9, zAtCrossing = 0;
        for (int i = e1; i < e2; ++i)
            for (int j = e3; j < e4; ++j) {
                const auto r = closestSegmentSegment(x[i], x[i + 1], x[j], x[j + 1]);
                if (r.distance < minDist) minDist = r.distance, zAtCrossing = r.onQ.z() - r.onP.z();
            }
        qInfo("self-contact %d: fastest fall %.4f mm/step, closest approach %.4f mm, upper minus lower at it %.4f mm",
              int(contact), fastest, minDist, zAtCrossing);
        // The fall is fast enough to tunnel through a discrete test.
        QVERIFY(fastest > 2.0 * s.def().diameter_mm);
        if (contact) {
            // Touching, at the thread diameter, with the upper stretch on top (the
            // contact normal leans by the angle the 0.1 mm edges make as they
            // fold over a 0.02 mm thread).
            QVERIFY(minDist > 0.95 * s.def().diameter_mm);
            QVERIFY(minDist < 1.05 * s.def().diameter_mm);
            QVERIFY(zAtCrossing > 0.5 * s.def().diameter_mm);
        } else {
            // Control: without self-contact the upper stretch falls through.
            QVERIFY(zAtCrossing < -10.0 * s.def().diameter_mm);
        }
    }
}

QTEST_GUILESS_MAIN(TstSutureGravity)
#include "tst_suture_gravity.moc"

void TstSutureGravity::sinksAtItsSpeedInALiquid()
{
    // Overdamped in a liquid: a free thread sinks at sinkSpeed_mm_per_s along
    // gravity from the first step on (no momentum builds up, none is kept),
    // whatever the time step; in air it accelerates toward its terminal speed.
    SutureDef liquid;
    liquid.sinkSpeed_mm_per_s = 0.24;
    for (const double dt : {1e-3, 0.5e-3}) {
        Suture s(liquid);
        s.setSelfContactEnabled(false);
        const std::vector<Vec3> x0 = s.positions(0);
        const int steps = int(std::lround(0.2 / dt));
        for (int k = 0; k < steps; ++k) s.step(dt);
        double worst = 0;
        for (std::size_t i = 0; i < x0.size(); ++i) worst = std::max(worst, (s.positions(0)[i] - x0[i] - Vec3(0, 0, -0.24 * 0.2)).norm());
        QVERIFY2(worst < 1e-9, qPrintable(QString("dt %1: a node is %2 mm off 0.048 mm straight down").arg(dt).arg(worst)));
        QVERIFY(test::maxRelativeEdgeError(s) < 1e-9);
    }
    Suture air;
    air.setSelfContactEnabled(false);
    const double z0 = air.positions(0)[50].z();
    for (int k = 0; k < 200; ++k) air.step(1e-3);
    const double fell = z0 - air.positions(0)[50].z();
    qInfo("in 0.2 s: air %.2f mm, saline 0.048 mm", fell);
    QVERIFY(fell > 10.0);  // measured 18.7 mm: the inertial model nears its 90 mm/s terminal speed within 0.1 s

    SutureDef bad;
    bad.sinkSpeed_mm_per_s = -1.0;
    try {
        validate(bad);
        QFAIL("a negative sink speed was accepted");
    } catch (const DefinitionError& e) {
        QVERIFY(std::string(e.what()).find("sinkSpeed_mm_per_s") != std::string::npos);
    }
}
