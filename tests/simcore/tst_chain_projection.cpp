// The suture's exact edge-length projection between two pinned nodes, in the three
// regimes the thread meets: slack (follow-the-leader sweeps, then Newton), nearly
// taut (a thread pulled almost straight through two holes: laid as a tent), and taut
// beyond reach (no exact answer: straight and evenly stretched); and with nodes locked
// against obstacles' normals (NormalLocks), which slide over them but do not sink;
// and with pair rows (PairRows), which keep two touching strands of the chain apart.
#include "suture/chain_projection.h"

#include <simcore/math/closest_points.h>

#include <Eigen/Dense>
#include <QtTest>

#include <cmath>
#include <random>

using namespace simcore;
using simcore::detail::ChainProjectionWork;
using simcore::detail::NormalLocks;
using simcore::detail::PairRows;
using simcore::detail::projectChainLengths;
using simcore::detail::solveTridiagonal;

namespace {

constexpr int kEdges = 40;
constexpr double kEdge = 0.1;  // mm

struct Chain {
    std::vector<Vec3> x;
    std::vector<double> rest, invMass;
};

// Pins at 0 and dist along x; the free nodes start on a wavy line between them with
// the wrong edge lengths, as after a follow-the-leader average.
Chain chainBetweenPins(double dist)
{
    Chain c;
    c.rest.assign(kEdges, kEdge);
    c.invMass.assign(kEdges + 1, 1.0);
    c.invMass.front() = c.invMass.back() = 0.0;
    for (int i = 0; i <= kEdges; ++i) {
        const double t = double(i) / kEdges;
        c.x.emplace_back(t * dist, 0.02 * std::sin(3.0 * M_PI * t), 0.01 * std::sin(M_PI * t));
    }
    return c;
}

double worstEdgeError(const Chain& c)
{
    double e = 0.0;
    for (std::size_t i = 0; i < c.rest.size(); ++i) e = std::max(e, std::abs((c.x[i + 1] - c.x[i]).norm() / c.rest[i] - 1.0));
    return e;
}

double farthestFromAxis(const Chain& c)
{
    double d = 0.0;
    for (const Vec3& p : c.x) d = std::max(d, std::hypot(p.y(), p.z()));
    return d;
}

}  // namespace

class TstChainProjection : public QObject {
    Q_OBJECT
private slots:
    void slackSpanMeetsEveryLength();
    void nearlyTautSpanMeetsEveryLength_data();
    void nearlyTautSpanMeetsEveryLength();
    void spanBeyondReachIsStraightAndEven();
    void tridiagonalSolveMatchesDense();
    void lockedNodesSlideOverTheirPlane();
    void locksReplaceNearbyNormalsAndAddOthers();
    void pairRowPushesTouchingStrandsBackApart();
    void pairRowThatWouldPullIsLetGo();
};

void TstChainProjection::slackSpanMeetsEveryLength()
{
    Chain c = chainBetweenPins(0.8 * kEdges * kEdge);
    const Vec3 pin = c.x.back();
    ChainProjectionWork w;
    projectChainLengths(c.x, c.rest, c.invMass, 0, kEdges, w);
    QVERIFY2(worstEdgeError(c) < 1e-9, qPrintable(QString::number(worstEdgeError(c))));
    QCOMPARE(c.x.back(), pin);  // the pins stay
}

void TstChainProjection::nearlyTautSpanMeetsEveryLength_data()
{
    QTest::addColumn<double>("slack");  // 1 - pin distance / reach
    QTest::newRow("1e-3") << 1e-3;
    QTest::newRow("1e-5") << 1e-5;
    QTest::newRow("1e-8") << 1e-8;
}

void TstChainProjection::nearlyTautSpanMeetsEveryLength()
{
    QFETCH(double, slack);
    const double reach = kEdges * kEdge;
    Chain c = chainBetweenPins((1.0 - slack) * reach);
    ChainProjectionWork w;
    projectChainLengths(c.x, c.rest, c.invMass, 0, kEdges, w);
    QVERIFY2(worstEdgeError(c) < 1e-9, qPrintable(QString::number(worstEdgeError(c))));
    // No farther from the pins' line than two straight legs of half the reach allow.
    const double height = 0.5 * reach * std::sqrt(1.0 - (1.0 - slack) * (1.0 - slack));
    QVERIFY2(farthestFromAxis(c) <= height * (1.0 + 1e-6) + 1e-12, qPrintable(QString("%1 > %2").arg(farthestFromAxis(c)).arg(height)));
}

void TstChainProjection::spanBeyondReachIsStraightAndEven()
{
    const double reach = kEdges * kEdge;
    Chain c = chainBetweenPins(1.01 * reach);
    ChainProjectionWork w;
    projectChainLengths(c.x, c.rest, c.invMass, 0, kEdges, w);
    QVERIFY(farthestFromAxis(c) < 1e-12);
    // The 1 % shared out, none compressed: the last Newton pass trades a little between
    // edges (no placement is exact), but no edge takes the whole 40 % as the sweeps'
    // limit (every edge exact but one) would.
    for (int i = 0; i < kEdges; ++i) {
        const double stretch = (c.x[i + 1].x() - c.x[i].x()) / kEdge - 1.0;
        QVERIFY2(stretch > 0.005 && stretch < 0.02, qPrintable(QString("edge %1: %2").arg(i).arg(stretch)));
    }
}

// The twisted (both ends toward the middle) elimination against a dense LDLT, on
// random symmetric positive definite systems of every size up to 39 rows, some with a
// decoupled row (an edge between two pins).
void TstChainProjection::tridiagonalSolveMatchesDense()
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst = 0.0;
    for (int m = 1; m < 40; ++m)
        for (int rep = 0; rep < 10; ++rep) {
            std::vector<double> diag(m), off(m, 0.0), rhs(m), cp(m), lambda(m);
            for (int e = 0; e < m; ++e) {
                diag[e] = 2.1 + std::abs(u(rng));
                off[e] = e + 1 < m && !(rep == 3 && e == m / 2) ? u(rng) : 0.0;
                rhs[e] = u(rng);
            }
            Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
            Eigen::VectorXd b(m);
            for (int e = 0; e < m; ++e) {
                a(e, e) = diag[e];
                if (e + 1 < m) a(e, e + 1) = a(e + 1, e) = off[e];
                b[e] = rhs[e];
            }
            const Eigen::VectorXd x = a.ldlt().solve(b);
            solveTridiagonal(diag.data(), off.data(), rhs.data(), cp.data(), lambda.data(), m);
            for (int e = 0; e < m; ++e) worst = std::max(worst, std::abs(lambda[e] - x[e]) / (1.0 + std::abs(x[e])));
        }
    QVERIFY2(worst < 1e-13, qPrintable(QString::number(worst)));
}

// A slack span sagging through a floor z = 0, as after a gravity step, and a contact
// pass that puts the nodes below it back on it, locked along +z. The projection must
// meet every length while those nodes stay exactly on the floor (the next contact pass
// has nothing to undo), and they must still slide along it.
void TstChainProjection::lockedNodesSlideOverTheirPlane()
{
    Chain c = chainBetweenPins(0.8 * kEdges * kEdge);
    for (int i = 0; i <= kEdges; ++i) c.x[i].z() = 0.3 - 0.32 * std::sin(M_PI * i / kEdges);  // pins 0.3 mm up
    ChainProjectionWork w;
    projectChainLengths(c.x, c.rest, c.invMass, 0, kEdges, w);
    NormalLocks locks;
    locks.reset(c.x.size());
    std::vector<int> onFloor;
    for (int i = 1; i < kEdges; ++i)
        if (c.x[i].z() < 0.0) {
            c.x[i].z() = 0.0;
            locks.add(i, Vec3(0, 0, 2.0));  // any length
            onFloor.push_back(i);
        }
    QVERIFY(onFloor.size() >= 8);
    const Chain pushed = c;
    Chain plain = c;
    const double err = projectChainLengths(c.x, c.rest, c.invMass, 0, kEdges, w, 30, 1e-11, &locks);
    QVERIFY2(err < 1e-11 && worstEdgeError(c) < 1e-10, qPrintable(QString::number(worstEdgeError(c))));
    double slid = 0.0, sank = 0.0;
    for (int i : onFloor) {
        sank = std::max(sank, std::abs(c.x[i].z()));
        slid = std::max(slid, (c.x[i] - pushed.x[i]).norm());
    }
    QVERIFY2(sank < 1e-15, qPrintable(QString::number(sank)));
    QVERIFY2(slid > 1e-3, qPrintable(QString::number(slid)));  // they do move, along the floor
    // Without the locks the same projection pulls those nodes back through the floor:
    // the locks are what keeps them on it.
    projectChainLengths(plain.x, plain.rest, plain.invMass, 0, kEdges, w);
    double plainSank = 0.0;
    for (int i : onFloor) plainSank = std::max(plainSank, -plain.x[i].z());
    qInfo("%zu nodes on the floor: locked, furthest off it %.1e mm, furthest slid %.3f mm; unlocked, %.3f mm "
          "through it",
          onFloor.size(), sank, slid, plainSank);
    QVERIFY2(plainSank > 1e-3, qPrintable(QString::number(plainSank)));
}

void TstChainProjection::locksReplaceNearbyNormalsAndAddOthers()
{
    NormalLocks l;
    l.reset(1);
    l.add(0, Vec3(0, 0, 1));
    const Vec3 tilted(std::sin(0.3), 0, std::cos(0.3));  // 17 degrees round the same obstacle
    l.add(0, 3.0 * tilted);
    QCOMPARE(int(l.count[0]), 1);
    QVERIFY((l.dir[0][0] - tilted).norm() < 1e-15);
    QVERIFY(l.free(0, tilted).norm() < 1e-15);
    l.add(0, Vec3(0, 1, 0));  // a second obstacle at right angles: a crease
    QCOMPARE(int(l.count[0]), 2);
    const Vec3 along = tilted.cross(Vec3(0, 1, 0)).normalized();
    QVERIFY((l.free(0, along) - along).norm() < 1e-15);  // free along the crease
    QVERIFY(l.free(0, Vec3(0, 1, 0)).norm() < 1e-15);
    l.add(0, along);
    QCOMPARE(int(l.count[0]), 3);
    QVERIFY(l.free(0, Vec3(0.3, -0.2, 0.9)).norm() < 1e-15);  // held on every side
    l.add(0, Vec3(1, 1, 1));
    QCOMPARE(int(l.count[0]), 3);
}

namespace {

// A hairpin: the chain runs out along x and back 0.02 mm (a diameter) beside itself,
// both ends pinned. Lower edge 4 and upper edge 15 touch; their pair row holds the
// closest points' separation along -y at the diameter.
constexpr double kDiameter = 0.02;  // mm

struct Hairpin {
    Chain c;
    PairRows rows;
};

Hairpin hairpin()
{
    Hairpin h;
    for (int i = 0; i <= 10; ++i) h.c.x.emplace_back(0.1 * i, 0.0, 0.0);
    for (int k = 1; k <= 10; ++k) h.c.x.emplace_back(1.05 - 0.1 * k, kDiameter, 0.0);
    for (std::size_t i = 0; i + 1 < h.c.x.size(); ++i) h.c.rest.push_back((h.c.x[i + 1] - h.c.x[i]).norm());
    h.c.invMass.assign(h.c.x.size(), 1.0);
    h.c.invMass.front() = h.c.invMass.back() = 0.0;
    PairRows::Row row;
    row.node = {4, 5, 15, 16};
    row.w = {0.25, 0.75, -0.25, -0.75};  // x = 0.475 on both edges
    row.n = Vec3(0, -1, 0);              // from the upper edge to the lower
    row.target = kDiameter;
    h.rows.rows.push_back(row);
    return h;
}

double pairDistance(const Chain& c) { return closestSegmentSegment(c.x[4], c.x[5], c.x[15], c.x[16]).distance; }

// What the row holds: the separation along its normal of its material points.
double rowSeparation(const Chain& c, const PairRows::Row& r)
{
    double g = 0.0;
    for (int q = 0; q < 4; ++q) g += r.w[q] * r.n.dot(c.x[r.node[q]]);
    return g;
}

// The upper strand pressed 0.015 mm into the lower one (as a projection that does not
// keep self-contact leaves it), lengths broken at the dent's ends. With the row the
// projection puts it back out to the diameter and meets every length; without it the
// lengths are met with the strands still inside each other.
void pushDent(Chain& c, double dy)
{
    for (int i = 14; i <= 17; ++i) c.x[i].y() += dy;
}

}  // namespace

void TstChainProjection::pairRowPushesTouchingStrandsBackApart()
{
    Hairpin h = hairpin();
    pushDent(h.c, -0.015);
    Chain plain = h.c;
    ChainProjectionWork w;
    const double err = projectChainLengths(h.c.x, h.c.rest, h.c.invMass, 0, int(h.c.x.size()) - 1, w, 30, 1e-11, nullptr, &h.rows);
    projectChainLengths(plain.x, plain.rest, plain.invMass, 0, int(plain.x.size()) - 1, w);
    qInfo("strands %.6f mm apart with the row, %.6f mm without (diameter %.3f)", pairDistance(h.c), pairDistance(plain), kDiameter);
    QVERIFY2(err < 1e-11 && worstEdgeError(h.c) < 1e-10, qPrintable(QString::number(worstEdgeError(h.c))));
    // The row's points are held at the diameter along its normal exactly; the edges'
    // closest points have slid a little since, so their distance is a little less.
    QVERIFY2(std::abs(rowSeparation(h.c, h.rows.rows[0]) - kDiameter) < 1e-12, qPrintable(QString::number(rowSeparation(h.c, h.rows.rows[0]))));
    QVERIFY2(pairDistance(h.c) > 0.99 * kDiameter, qPrintable(QString::number(pairDistance(h.c))));
    QVERIFY2(pairDistance(plain) < 0.75 * kDiameter, qPrintable(QString::number(pairDistance(plain))));
}

// Pulled 0.03 mm away instead, the lengths draw the dent part of the way back: the
// row would have to pull the strands together to hold its diameter, so it is let go
// and the projection is the one without it.
void TstChainProjection::pairRowThatWouldPullIsLetGo()
{
    Hairpin h = hairpin();
    pushDent(h.c, 0.03);
    Chain plain = h.c;
    ChainProjectionWork w;
    projectChainLengths(h.c.x, h.c.rest, h.c.invMass, 0, int(h.c.x.size()) - 1, w, 30, 1e-11, nullptr, &h.rows);
    projectChainLengths(plain.x, plain.rest, plain.invMass, 0, int(plain.x.size()) - 1, w);
    double apart = 0.0;
    for (std::size_t i = 0; i < h.c.x.size(); ++i) apart = std::max(apart, (h.c.x[i] - plain.x[i]).norm());
    qInfo("strands %.4f mm apart; furthest node from the projection without the row %.1e mm", pairDistance(h.c), apart);
    QVERIFY2(pairDistance(h.c) > 1.2 * kDiameter, qPrintable(QString::number(pairDistance(h.c))));
    QVERIFY2(apart < 1e-12, qPrintable(QString::number(apart)));
}

QTEST_GUILESS_MAIN(TstChainProjection)
#include "tst_chain_projection.moc"
