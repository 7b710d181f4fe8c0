// Segment–triangle and triangle–triangle distances against dense sampling.
#include <simcore/math/closest_points.h>
#include <simcore/math/primitive_distance.h>

#include <QtTest>

#include <random>

using namespace simcore;

class TstPrimitiveDistance : public QObject {
    Q_OBJECT
private slots:
    void segmentTriangleMatchesSampling();
    void triangleTriangleMatchesSampling();
    void crossingTrianglesAreAtZero();
};

namespace {
std::mt19937_64 rng(20261213);
Vec3 randomVec(double s = 1.0)
{
    std::uniform_real_distribution<double> u(-s, s);
    return {u(rng), u(rng), u(rng)};
}
double onTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    return closestPointTriangle(p, a, b, c).distance;
}
}  // namespace

void TstPrimitiveDistance::segmentTriangleMatchesSampling()
{
    int crossings = 0;
    for (int c = 0; c < 400; ++c) {
        const Vec3 p0 = randomVec(), p1 = randomVec(), a = randomVec(), b = randomVec(), cc = randomVec();
        const auto r = closestSegmentTriangle(p0, p1, a, b, cc);
        // Sampling the segment with the exact point–triangle distance gives an upper
        // bound that is at most half a step of the segment above the truth.
        const int n = 400;
        double best = 1e9;
        for (int i = 0; i <= n; ++i) best = std::min(best, onTriangle(p0 + (p1 - p0) * (double(i) / n), a, b, cc));
        QVERIFY(r.distance <= best + 1e-12);
        QVERIFY(best - r.distance <= 0.5 / n * (p1 - p0).norm() + 1e-12);
        // The reported points lie on their primitives and are `distance` apart.
        QVERIFY(onTriangle(r.onB, a, b, cc) < 1e-12);
        const double s = closestOnSegment(r.onA, p0, p1);
        QVERIFY((p0 + s * (p1 - p0) - r.onA).norm() < 1e-12);
        QVERIFY(std::abs((r.onA - r.onB).norm() - r.distance) < 1e-12);
        crossings += r.distance == 0.0;
    }
    QVERIFY(crossings > 20);  // random unit-cube inputs cross fairly often
}

void TstPrimitiveDistance::triangleTriangleMatchesSampling()
{
    for (int c = 0; c < 150; ++c) {
        const Vec3 a0 = randomVec(), a1 = randomVec(), a2 = randomVec();
        const Vec3 shift = randomVec(1.5);
        const Vec3 b0 = randomVec() + shift, b1 = randomVec() + shift, b2 = randomVec() + shift;
        const auto r = closestTriangleTriangle(a0, a1, a2, b0, b1, b2);
        // Sample A on a barycentric grid, exact distance to B: an upper bound within
        // the grid's covering radius (longest edge / n) of the truth.
        const int n = 60;
        double best = 1e9;
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                const double u = double(i) / n, v = double(j) / n;
                best = std::min(best, onTriangle(a0 + u * (a1 - a0) + v * (a2 - a0), b0, b1, b2));
            }
        const double edge = std::max({(a1 - a0).norm(), (a2 - a0).norm(), (a2 - a1).norm()});
        QVERIFY(r.distance <= best + 1e-12);
        QVERIFY2(best - r.distance <= edge / n + 1e-12, qPrintable(QString("case %1: %2 vs %3").arg(c).arg(r.distance).arg(best)));
        QVERIFY(onTriangle(r.onA, a0, a1, a2) < 1e-12);
        QVERIFY(onTriangle(r.onB, b0, b1, b2) < 1e-12);
        QVERIFY(std::abs((r.onA - r.onB).norm() - r.distance) < 1e-12);
    }
}

void TstPrimitiveDistance::crossingTrianglesAreAtZero()
{
    // A vertical triangle piercing a horizontal one through its interior: no edge of
    // the big one crosses the small one, only the small one's edges cross the big one.
    const Vec3 a0{-1, -1, 0}, a1{1, -1, 0}, a2{0, 1, 0};
    const Vec3 b0{0, -0.2, -0.1}, b1{0.1, 0.2, -0.1}, b2{0.05, 0, 0.3};
    const auto r = closestTriangleTriangle(a0, a1, a2, b0, b1, b2);
    QCOMPARE(r.distance, 0.0);
    QVERIFY(onTriangle(r.onA, a0, a1, a2) < 1e-15);
    QVERIFY(onTriangle(r.onA, b0, b1, b2) < 1e-15);
    // Coplanar, one inside the other: the vertex–face distance is 0.
    const auto q = closestTriangleTriangle(a0, a1, a2, {0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0});
    QCOMPARE(q.distance, 0.0);
    // Parallel planes 0.25 apart, overlapping in projection.
    const auto p = closestTriangleTriangle(a0, a1, a2, {0, 0, 0.25}, {0.1, 0, 0.25}, {0, 0.1, 0.25});
    QVERIFY(std::abs(p.distance - 0.25) < 1e-15);
}

QTEST_GUILESS_MAIN(TstPrimitiveDistance)
#include "tst_primitive_distance.moc"
