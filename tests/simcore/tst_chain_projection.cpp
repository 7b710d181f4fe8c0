// The suture's exact edge-length projection between two pinned nodes, in the three
// regimes the thread meets: slack (follow-the-leader sweeps, then Newton), nearly
// taut (a thread pulled almost straight through two holes: laid as a tent), and taut
// beyond reach (no exact answer: straight and evenly stretched).
#include "suture/chain_projection.h"

#include <QtTest>

#include <cmath>

using namespace simcore;
using simcore::detail::ChainProjectionWork;
using simcore::detail::projectChainLengths;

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
    for (int i = 0; i < kEdges; ++i) e = std::max(e, std::abs((c.x[i + 1] - c.x[i]).norm() / c.rest[i] - 1.0));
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

QTEST_GUILESS_MAIN(TstChainProjection)
#include "tst_chain_projection.moc"
