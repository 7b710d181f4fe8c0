// Hard and soft constraints: sliding through a pierced face, tension between
// two hard constraints and breaking, a soft constraint between two hard ones.
#include <simcore/suture/suture.h>

#include "suture_test_util.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace simcore;

class TstSutureConstraints : public QObject {
    Q_OBJECT
private slots:
    void slidingMovesConstrainedPointByPulledLength();
    void slidingRoundACornerKeepsEveryEdge();
    void breaksAtDocumentedTensionNeverBelow();
    void softBetweenHardSlidesInstead();
    void stretchSharedThroughSoftConstraint();
    void releasedPiecesGoOnSimulating();
};

namespace {
// A small triangle centred on p, facing +x, as a one-triangle "tissue surface".
struct Wall {
    std::vector<Vec3> positions;
    std::vector<std::array<std::int32_t, 3>> triangles{{0, 1, 2}};
    explicit Wall(const Vec3& p)
    {
        positions = {p + Vec3(0, -0.05, -0.05), p + Vec3(0, 0.1, 0), p + Vec3(0, -0.05, 0.05)};
    }
};

}  // namespace

void TstSutureConstraints::slidingMovesConstrainedPointByPulledLength()
{
    // Thread along +x; a pierced wall at s0; a forceps holds the thread end and
    // pulls it away in steps smaller than an edge, then in a different direction.
    Suture s;
    s.setGravityEnabled(false);
    s.setSelfContactEnabled(false);
    const double s0 = s.swageArc(0) + 10.03;  // inside an edge, not on a node
    const double L = s.pieceLength(0);
    Wall wall(s.pointAt(0, s0));
    s.setSurface(0, {&wall.positions, &wall.triangles, false});
    const Vec3 hole = s.pointAt(0, s0);
    const int p = s.pierce(0, s0, {0, {0, 1, 2}, {1.0 / 3, 1.0 / 3, 1.0 / 3}});
    QVERIFY((s.constraint(p).point - hole).norm() < 1e-12);
    const int h = s.grasp(0, L - 0.5, s.pointAt(0, L - 0.5));
    Vec3 hand = s.constraint(h).point;
    const double d0 = (hand - hole).norm();
    double pulled = 0;
    for (int k = 0; k < 200; ++k) {
        const Vec3 dir = k < 100 ? Vec3(1, 0, 0) : Vec3(1, 1, 0.5).normalized();
        hand += 0.013 * dir;
        s.moveHard(h, hand);
        s.step(1e-3);
        // The thread between the hole and the hand is straight, so the thread
        // pulled through the hole is the growth of that distance.
        pulled = (hand - hole).norm() - d0;
        QVERIFY2(std::abs((s0 - s.constraint(p).s) - pulled) < 1e-9,
                 qPrintable(QStringLiteral("step %1: slid %2, pulled %3").arg(k).arg(s0 - s.constraint(p).s).arg(pulled)));
        // The thread passes through the hole at its new arc position.
        QVERIFY((s.pointAt(0, s.constraint(p).s) - hole).norm() < 1e-9);
        QVERIFY(test::maxRelativeEdgeError(s) < 1e-6);
        QCOMPARE(s.constraint(p).tensionAfter_uN, 0.0);  // frictionless hole, free tail behind it
    }
    QVERIFY(pulled > 2.0);
    // Sliding is continuous: the arc position changed by less than an edge per step.
}

// Pulled sideways out of the second of two holes: the thread is taut from the
// first hole to the second and from there to the hand, with a right-angle corner
// at the second hole somewhere inside an edge. Every edge keeps its length (the
// corner is cut by less than an edge), and the thread slides through both holes
// by the pulled length.
void TstSutureConstraints::slidingRoundACornerKeepsEveryEdge()
{
    Suture s;
    s.setGravityEnabled(false);
    s.setSelfContactEnabled(false);
    const double s1 = s.swageArc(0) + 10.03, s2 = s.swageArc(0) + 12.07;  // inside edges
    const double L = s.pieceLength(0);
    Wall w1(s.pointAt(0, s1)), w2(s.pointAt(0, s2));
    s.setSurface(0, {&w1.positions, &w1.triangles, false});
    s.setSurface(1, {&w2.positions, &w2.triangles, false});
    const Vec3 hole1 = s.pointAt(0, s1), hole2 = s.pointAt(0, s2);
    const int p1 = s.pierce(0, s1, {0, {0, 1, 2}, {1.0 / 3, 1.0 / 3, 1.0 / 3}});
    const int p2 = s.pierce(0, s2, {1, {0, 1, 2}, {1.0 / 3, 1.0 / 3, 1.0 / 3}});
    const double sh = s2 + 1.0;
    const int h = s.grasp(0, sh, s.pointAt(0, sh));
    QVERIFY(sh < L);
    Vec3 hand = hole2 + Vec3(0.0, 1.0, 0.0);  // straight out of the second hole, across the line of the first
    s.moveHard(h, hand);
    double pulled = 0;
    for (int k = 0; k < 160; ++k) {
        if (k > 0) hand += Vec3(0.0, 0.013, 0.0);
        s.moveHard(h, hand);
        s.step(1e-3);
        pulled = (hand - hole2).norm() - (sh - s2);
        QVERIFY2(test::maxRelativeEdgeError(s) < 1e-6,
                 qPrintable(QStringLiteral("step %1: edge error %2").arg(k).arg(test::maxRelativeEdgeError(s))));
        QVERIFY2(std::abs((s2 - s.constraint(p2).s) - pulled) < 1e-9,
                 qPrintable(QStringLiteral("step %1: slid %2, pulled %3").arg(k).arg(s2 - s.constraint(p2).s).arg(pulled)));
        QVERIFY(std::abs((s1 - s.constraint(p1).s) - pulled) < 1e-9);
        // Within an edge of each hole: the corner edge cuts the corner.
        const auto& x = s.positions(0);
        for (const Vec3& hole : {hole1, hole2}) {
            double best = 1e9;
            for (std::size_t i = 0; i + 1 < x.size(); ++i) {
                const Vec3 a = x[i], b = x[i + 1];
                const double t = std::clamp((hole - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
                best = std::min(best, (a + t * (b - a) - hole).norm());
            }
            QVERIFY2(best < 0.1, qPrintable(QStringLiteral("step %1: hole %2 mm from the thread").arg(k).arg(best)));
        }
    }
    QVERIFY(pulled > 1.0);
}

void TstSutureConstraints::breaksAtDocumentedTensionNeverBelow()
{
    const SutureDef def;
    Suture s(def);
    s.setGravityEnabled(false);
    s.setSelfContactEnabled(false);
    const double sa = s.swageArc(0) + 5.0, sb = sa + 10.0;
    const int a = s.grasp(0, sa, s.pointAt(0, sa));
    const int b = s.grasp(0, sb, s.pointAt(0, sb));
    const Vec3 pa = s.constraint(a).point;
    Vec3 pb = s.constraint(b).point;
    const double delta = 0.004;  // mm per step: tension rises EA * delta / 10 mm = 377 uN per step
    bool broke = false;
    double lastTension = 0;
    for (int k = 0; k < 2000 && !broke; ++k) {
        pb += Vec3(delta, 0, 0);
        s.moveHard(b, pb);
        s.step(1e-3);
        const double demanded = (pb - pa).norm();
        const double expected = def.axialStiffness_uN * (demanded / (sb - sa) - 1.0);
        for (const auto& ev : s.events())
            if (ev.kind == SutureEvent::Kind::Break) {
                broke = true;
                QVERIFY(ev.tension_uN > def.breakingTension_uN);
                QVERIFY(std::abs(ev.tension_uN - expected) < 1e-6 * expected);
                QVERIFY(ev.tension_uN - def.breakingTension_uN <= def.axialStiffness_uN * delta / (sb - sa) + 1e-6);
                QVERIFY(ev.position.x() > pa.x() && ev.position.x() < pb.x());
                QVERIFY(std::abs(ev.time_s - s.time()) < 1e-15);
                QCOMPARE(s.pieceCount(), 2);
            }
        if (broke) break;
        // Not broken: the tension is EA (D / l - 1), below the breaking tension.
        QCOMPARE(s.pieceCount(), 1);
        QVERIFY(expected <= def.breakingTension_uN);
        if (expected > 0) {
            QVERIFY(std::abs(s.constraint(a).tensionAfter_uN - expected) < 1e-6 * expected + 1e-6);
            QVERIFY(std::abs(s.constraint(b).tensionBefore_uN - expected) < 1e-6 * expected + 1e-6);
            // The jaws feel the tension along the thread.
            QVERIFY((s.constraint(a).force_uN - Vec3(expected, 0, 0)).norm() < 1e-6 * expected + 1e-6);
            // The stretched edges carry the strain T / EA.
            QVERIFY(std::abs(s.maxEdgeStrain() - expected / def.axialStiffness_uN) < 1e-9);
        }
        lastTension = expected;
    }
    QVERIFY(broke);
    QVERIFY(lastTension <= def.breakingTension_uN);
    QVERIFY(lastTension > def.breakingTension_uN - def.axialStiffness_uN * delta / 10.0 - 1e-6);
}

void TstSutureConstraints::softBetweenHardSlidesInstead()
{
    // Forceps A at sa, a pierced wall at sw, forceps B at sb: thread taut from A
    // to the wall, slack from the wall to B. Pulling A away from the wall by 4 mm
    // (past the 25 % break strain of the 5 mm stretch) slides the thread through
    // the wall: no tension, no break.
    const SutureDef def;
    Suture s(def);
    s.setGravityEnabled(false);
    s.setSelfContactEnabled(false);
    const double sa = s.swageArc(0) + 3.0, sw = sa + 5.0, sb = sw + 10.0;
    Wall wall(s.pointAt(0, sw));
    s.setSurface(0, {&wall.positions, &wall.triangles, false});
    const int a = s.grasp(0, sa, s.pointAt(0, sa));
    const int w = s.pierce(0, sw, {0, {0, 1, 2}, {1.0 / 3, 1.0 / 3, 1.0 / 3}});
    const int b = s.grasp(0, sb, s.pointAt(0, sw) + Vec3(4.0, 0, 0));  // 6 mm of slack
    Vec3 pa = s.constraint(a).point;
    for (int k = 0; k < 400; ++k) {
        pa += Vec3(-0.01, 0, 0);
        s.moveHard(a, pa);
        s.step(1e-3);
        QCOMPARE(s.pieceCount(), 1);
        QVERIFY(s.events().empty());
        QCOMPARE(s.constraint(a).tensionAfter_uN, 0.0);
        QVERIFY(test::maxRelativeEdgeError(s) < 1e-6);
    }
    // Thread slid through the wall by exactly the pulled 4 mm.
    QVERIFY(std::abs(s.constraint(w).s - (sw + 4.0)) < 1e-9);
    QVERIFY(s.constraint(b).active && s.constraint(w).active);
}

void TstSutureConstraints::stretchSharedThroughSoftConstraint()
{
    // Both sides of the wall taut: the frictionless wall shares the stretch, so
    // the strain is the same on both sides and the tension is EA (D1 + D2) / l - EA.
    const SutureDef def;
    Suture s(def);
    s.setGravityEnabled(false);
    s.setSelfContactEnabled(false);
    const double sa = s.swageArc(0) + 3.0, sw = sa + 4.0, sb = sw + 6.0;
    const Vec3 hole = s.pointAt(0, sw) + Vec3(0, 0, 0.5);
    Wall wall(hole);
    s.setSurface(0, {&wall.positions, &wall.triangles, false});
    const int a = s.grasp(0, sa, hole + Vec3(-4.0, 0, -0.3));
    const int w = s.pierce(0, sw, {0, {0, 1, 2}, {1.0 / 3, 1.0 / 3, 1.0 / 3}});
    const int b = s.grasp(0, sb, hole + Vec3(6.0, 0, 0.4));
    const Vec3 pa = s.constraint(a).point, pb = s.constraint(b).point;
    s.step(1e-3);
    const double d1 = (hole - pa).norm(), d2 = (pb - hole).norm();
    const double l = sb - sa;
    const double lambda = (d1 + d2) / l;
    QVERIFY(lambda > 1.0);
    const double T = def.axialStiffness_uN * (lambda - 1.0);
    QVERIFY(std::abs(s.constraint(w).tensionBefore_uN - T) < 1e-6 * T);
    QVERIFY(std::abs((s.constraint(w).s - sa) * lambda - d1) < 1e-9);
    // The wall is pulled toward both forceps with the thread tension.
    const Vec3 expectF = T * ((pa - hole).normalized() + (pb - hole).normalized());
    QVERIFY((s.constraint(w).force_uN - expectF).norm() < 1e-6 * T);
    // ... and that force goes to the pierced triangle's nodes by barycentric weight.
    Vec3 sum = Vec3::Zero();
    for (const auto& f : s.tissueForces()) {
        QCOMPARE(f.surface, 0);
        QVERIFY((f.force_uN - expectF / 3.0).norm() < 1e-6 * T);
        sum += f.force_uN;
    }
    QCOMPARE(int(s.tissueForces().size()), 3);
    QVERIFY((sum - expectF).norm() < 1e-6 * T);
}

void TstSutureConstraints::releasedPiecesGoOnSimulating()
{
    // Break, then both pieces fall under gravity while their forceps hold them;
    // edges keep their lengths and each piece hangs from its own jaw.
    Suture s;
    const double sa = s.swageArc(0) + 5.0, sb = sa + 10.0;
    const int a = s.grasp(0, sa, s.pointAt(0, sa));
    const int b = s.grasp(0, sb, s.pointAt(0, sb));
    s.moveHard(b, s.constraint(b).point + Vec3(3.0, 0, 0));  // 30 % strain at once: breaks
    s.step(1e-3);
    QCOMPARE(s.pieceCount(), 2);
    const int pb = s.constraint(b).piece;
    QVERIFY(pb == 1 && s.constraint(a).piece == 0);
    for (int k = 0; k < 300; ++k) s.step(1e-3);
    QVERIFY(test::maxRelativeEdgeError(s) < 1e-6);
    QVERIFY((s.pointAt(0, s.constraint(a).s) - s.constraint(a).point).norm() < 1e-9);
    QVERIFY((s.pointAt(1, s.constraint(b).s) - s.constraint(b).point).norm() < 1e-9);
    // Free ends fell below their jaws.
    QVERIFY(s.positions(1).back().z() < s.constraint(b).point.z() - 1.0);
    QVERIFY(s.positions(0).front().z() < s.constraint(a).point.z() - 1.0);
}

QTEST_GUILESS_MAIN(TstSutureConstraints)
#include "tst_suture_constraints.moc"
