// The articulated chain: definition defaults and checks, needle geometry,
// follow-the-leader and inextensibility under arbitrary constraint motion.
#include <simcore/definition_error.h>
#include <simcore/suture/suture.h>

#include "suture_test_util.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

using namespace simcore;

class TstSutureChain : public QObject {
    Q_OBJECT
private slots:
    void definitionDefaults();
    void definitionRejects();
    void needleIsThreeEighthsCircle();
    void freeEndFollowsTheLeader();
    void inextensibleUnderRandomMotion();
    void needlePoseMatchesPolygon();
    void laysTheThreadAlongAPath();
};

void TstSutureChain::definitionDefaults()
{
    const SutureDef def = defaultSutureDef();
    QVERIFY(def.length_mm >= 20.0);
    QVERIFY(def.segmentLength_mm <= 0.1);
    // EA / breaking: 10-0 nylon breaks near 25 % strain (polyamide: 20-40 %).
    const double breakStrain = def.breakingTension_uN / def.axialStiffness_uN;
    QVERIFY(breakStrain > 0.15 && breakStrain < 0.4);
    QCOMPARE(def.breakingTension_uN, 2.35e5);  // 0.024 kgf = 0.235 N
    Suture s(def);
    QCOMPARE(s.pieceCount(), 1);
    QVERIFY(std::abs(s.pieceLength(0) - s.swageArc(0) - def.length_mm) < 1e-9);
    QVERIFY(test::maxRelativeEdgeError(s) < 1e-12);
}

void TstSutureChain::definitionRejects()
{
    auto expectField = [](SutureDef d, const char* field) {
        try {
            validate(d);
            QFAIL("accepted a bad definition");
        } catch (const DefinitionError& e) {
            QCOMPARE(QString::fromStdString(e.field()), QString::fromLatin1(field));
        }
    };
    SutureDef d;
    d.length_mm = 10;
    expectField(d, "SutureDef.length_mm");
    d = SutureDef{};
    d.segmentLength_mm = 0.6;
    expectField(d, "SutureDef.segmentLength_mm");
    d = SutureDef{};
    d.needleArcFraction = 0.9;
    expectField(d, "SutureDef.needleArcFraction");
    d = SutureDef{};
    d.needleEdges = 0;
    expectField(d, "SutureDef.needleEdges");
}

void TstSutureChain::needleIsThreeEighthsCircle()
{
    const SutureDef def;
    Suture s(def, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    const auto& x = s.positions(0);
    const int nn = s.needleEdgeCount(0);
    QCOMPARE(nn, def.needleEdges);
    // Chord from tip to swage.
    QVERIFY(std::abs((x[0] - x[nn]).norm() - def.needleChord_mm) < 1e-12);
    // All needle nodes on one circle of the stated radius, in one plane.
    const double R = needleRadius(def);
    const Vec3 c = x[nn] + R * Vec3(0, 1, 0);
    for (int k = 0; k <= nn; ++k) QVERIFY(std::abs((x[k] - c).norm() - R) < 1e-12);
    // Arc angle 3/8 of a full turn.
    const double ang = std::acos((x[0] - c).normalized().dot((x[nn] - c).normalized()));
    QVERIFY(std::abs(ang - (2 * std::numbers::pi - 0.75 * std::numbers::pi)) < 1e-9
            || std::abs(ang - 0.75 * std::numbers::pi) < 1e-9);
    // The thread leaves the swage tangentially.
    const Vec3 tangent = (x[nn] - c).cross(Vec3(0, 0, 1)).normalized();
    QVERIFY(std::abs(std::abs(tangent.dot((x[nn + 1] - x[nn]).normalized())) - 1.0) < 1e-9);
}

void TstSutureChain::freeEndFollowsTheLeader()
{
    // Paper: the follower moves to edge length along the line from the leader's
    // new position to its own old position. Without gravity or contacts that is
    // exactly the whole motion of a free tail.
    Suture s;
    s.setGravityEnabled(false);
    s.setSelfContactEnabled(false);
    const double tail = s.pieceLength(0);
    const int g = s.grasp(0, tail, s.pointAt(0, tail));
    const auto before = s.positions(0);
    const Vec3 p = before.back() + Vec3(0.3, 0.4, -0.2);
    s.moveHard(g, p);
    s.step(1e-3);
    const auto& x = s.positions(0);
    const int n = int(x.size());
    const auto& r = s.restLengths(0);
    // The grasped edge is placed through the point; each follower below it
    // lies on the segment from its leader to its old position.
    const int nn = s.needleEdgeCount(0);
    for (int i = n - 3; i >= nn; --i) {
        const Vec3 expect = x[i + 1] + r[i] * (before[i] - x[i + 1]).normalized();
        QVERIFY2((x[i] - expect).norm() < 1e-9, qPrintable(QString::number(i)));
    }
    QVERIFY((x[n - 1] - p).norm() < 1e-12);
    // The needle stays rigid: its polygon keeps its chord and edge lengths.
    QVERIFY(std::abs((x[0] - x[nn]).norm() - (before[0] - before[nn]).norm()) < 1e-9);
}

void TstSutureChain::inextensibleUnderRandomMotion()
{
    // Two hard constraints and a drape wander at random; the thread between them
    // is never pulled taut (kept at under 80 % of the free length), so no stretch
    // and no break: every edge stays at its length to 1e-6 relative (checked every step).
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 4; ++trial) {
        Suture s;
        s.setGravityEnabled(trial % 2 == 0);
        const double sa = s.swageArc(0) + 2.0 + trial, sb = sa + 8.0, sc = sb + 5.0;
        const int a = s.grasp(0, sa, s.pointAt(0, sa));
        const int b = s.grasp(0, sb, s.pointAt(0, sb), trial % 3 == 0 ? Vec3(0, 0, 1) : Vec3::Zero());
        const int c = s.drape(0, sc, s.pointAt(0, sc), {0, 0, 1});
        Vec3 pa = s.constraint(a).point, pb = s.constraint(b).point, pc = s.constraint(c).point;
        for (int k = 0; k < 300; ++k) {
            const Vec3 da(u(rng), u(rng), u(rng)), db(u(rng), u(rng), u(rng)), dc(u(rng), u(rng), u(rng));
            Vec3 na = pa + 0.15 * da, nb = pb + 0.15 * db;
            if ((nb - na).norm() > 0.8 * (sb - sa)) nb = na + (nb - na).normalized() * 0.8 * (sb - sa);
            Vec3 nc = pc + 0.15 * dc;
            if ((nc - nb).norm() > 0.8 * (sc - sb)) nc = nb + (nc - nb).normalized() * 0.8 * (sc - sb);
            pa = na, pb = nb, pc = nc;
            s.moveHard(a, pa);
            s.moveHard(b, pb, trial % 3 == 0 ? Vec3(u(rng), u(rng), 1.0) : Vec3::Zero());
            if (s.constraint(c).active) s.moveDrape(c, pc, {0, 0, 1});
            s.step(1e-3);
            QCOMPARE(s.pieceCount(), 1);
            const double err = test::maxRelativeEdgeError(s);
            QVERIFY2(err < 1e-6, qPrintable(QStringLiteral("trial %1 step %2: %3").arg(trial).arg(k).arg(err)));
            QVERIFY((s.pointAt(0, s.constraint(a).s) - pa).norm() < 1e-9);
            QVERIFY((s.pointAt(0, s.constraint(b).s) - pb).norm() < 1e-9);
        }
    }
}

void TstSutureChain::needlePoseMatchesPolygon()
{
    // The pose maps the needle's local arc (centre at the origin, tip at
    // (R, 0, 0), node k at angle 2 pi arcFraction k / edges) onto the needle
    // nodes: at the start, after falling free (the rigid fit) and while held
    // (the holder's pose itself).
    const SutureDef def;
    Suture s(def, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    const double R = needleRadius(def);
    const double theta = 2.0 * std::numbers::pi * def.needleArcFraction;
    auto worst = [&]() {
        const NeedlePose pose = s.needlePose(0);
        const auto& x = s.positions(0);
        double e = 0.0;
        for (int k = 0; k <= def.needleEdges; ++k) {
            const double phi = theta * k / def.needleEdges;
            const Vec3 local(R * std::cos(phi), R * std::sin(phi), 0.0);
            e = std::max(e, (pose.position + pose.orientation * local - x[k]).norm());
        }
        return e;
    };
    QVERIFY(worst() < 1e-12);
    const double sa = s.swageArc(0) + 6.0;
    s.grasp(0, sa, s.pointAt(0, sa));
    for (int k = 0; k < 100; ++k) s.step(1e-3);  // the needle swings down under gravity
    QVERIFY(s.positions(0)[0].z() < -0.5);
    QVERIFY(worst() < 1e-9);
    // The holder takes the needle where it hangs and turns it a little.
    const NeedlePose now = s.needlePose(0);
    const NeedlePose held{now.position + Vec3(0.05, 0.0, 0.05),
                          Quat(Eigen::AngleAxisd(0.05, Vec3(1, 2, 3).normalized())) * now.orientation};
    s.graspNeedle(held);
    s.step(1e-3);
    QCOMPARE(s.pieceCount(), 1);
    QVERIFY((s.needlePose(0).position - held.position).norm() < 1e-12);
    QVERIFY(s.needlePose(0).orientation.angularDistance(held.orientation) < 1e-12);
    QVERIFY(worst() < 1e-9);
    // A piece without the needle has no needle pose.
    Suture t(def);
    const double ta = t.swageArc(0) + 5.0, tb = ta + 10.0;
    t.grasp(0, ta, t.pointAt(0, ta));
    const int b = t.grasp(0, tb, t.pointAt(0, tb));
    t.moveHard(b, t.constraint(b).point + Vec3(3.0, 0, 0));  // 30 % strain: breaks
    t.step(1e-3);
    QCOMPARE(t.pieceCount(), 2);
    QVERIFY(t.hasNeedle(0) && !t.hasNeedle(1));
    QVERIFY_THROWS_EXCEPTION(DefinitionError, t.needlePose(1));
}

// A thread laid along a polyline (a stitch already under the surface): every
// node behind the swage lies on the path at its rest length from the one
// before, so the chain starts exact; past the path's end it goes on straight.
void TstSutureChain::laysTheThreadAlongAPath()
{
    Suture s(defaultSutureDef(), Vec3(3.0, 0.0, 0.5), Vec3(-1.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0));
    const int first = s.needleEdgeCount(0);
    const std::vector<Vec3> path{Vec3(0.45, 0, 0.5), Vec3(0.3, 0, 0.2), Vec3(-0.3, 0, 0.2), Vec3(-0.45, 0, 0.5), Vec3(-0.6, 0, 0.5)};
    const std::vector<Vec3> x = threadAlongPath(s.positions(0), s.restLengths(0), first, path);
    s.setPositions(0, x);  // refuses any edge off its rest length by 1e-9
    QVERIFY(test::maxRelativeEdgeError(s) < 1e-12);
    for (int i = 0; i <= first; ++i) QCOMPARE(x[i], s.positions(0)[i]);
    // Distance of a point from the polyline swage -> path.
    std::vector<Vec3> poly{x[first]};
    poly.insert(poly.end(), path.begin(), path.end());
    auto offPath = [&](const Vec3& p) {
        double d = 1e9;
        for (std::size_t k = 0; k + 1 < poly.size(); ++k) {
            const Vec3 ab = poly[k + 1] - poly[k];
            const double t = std::clamp((p - poly[k]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
            d = std::min(d, (poly[k] + t * ab - p).norm());
        }
        return d;
    };
    double pathLength = 0;
    for (std::size_t k = 0; k + 1 < poly.size(); ++k) pathLength += (poly[k + 1] - poly[k]).norm();
    int onPath = 0, after = 0;
    double arc = 0;
    for (int i = first + 1; i < int(x.size()); ++i) {
        arc += s.restLengths(0)[i - 1];
        if (arc < pathLength - 0.2) {
            QVERIFY2(offPath(x[i]) < 1e-12, qPrintable(QString("node %1 is %2 mm off the path").arg(i).arg(offPath(x[i]))));
            ++onPath;
        } else if (arc > pathLength + 0.2) {
            // Straight on along the last segment (-x at z = 0.5).
            QVERIFY(std::abs(x[i].y()) < 1e-12 && std::abs(x[i].z() - 0.5) < 1e-12 && x[i].x() < -0.6);
            ++after;
        }
    }
    QVERIFY2(onPath > 30 && after > 100, qPrintable(QString("%1 nodes on the path, %2 after it").arg(onPath).arg(after)));
    // The dip is followed, not cut: a node lies within one segment of each corner.
    for (const Vec3& c : path) {
        double best = 1e9;
        for (const Vec3& p : x) best = std::min(best, (p - c).norm());
        QVERIFY2(best < s.restLengths(0)[first + 1], qPrintable(QString("corner %1 mm from the nearest node").arg(best)));
    }
    QVERIFY_THROWS_EXCEPTION(DefinitionError, threadAlongPath(s.positions(0), s.restLengths(0), first, {Vec3(0, 0, 0), Vec3(0, 0, 0)}));
}

QTEST_GUILESS_MAIN(TstSutureChain)
#include "tst_suture_chain.moc"

