// Closest-point primitives against dense brute-force sampling on random inputs.
#include <simcore/math/closest_points.h>

#include <QtTest>

#include <random>

using namespace simcore;

class TstClosestPoints : public QObject {
    Q_OBJECT
private slots:
    void segmentSegmentMatchesSampling();
    void segmentSegmentParallelAndDegenerate();
    void pointTriangleMatchesSampling();
    void segmentTriangleCrossing();
};

namespace {
std::mt19937_64 rng(20261213);
Vec3 randomVec(double s = 1.0)
{
    std::uniform_real_distribution<double> u(-s, s);
    return {u(rng), u(rng), u(rng)};
}
}  // namespace

void TstClosestPoints::segmentSegmentMatchesSampling()
{
    for (int c = 0; c < 120; ++c) {
        const Vec3 p0 = randomVec(), p1 = randomVec(), q0 = randomVec(), q1 = randomVec();
        const auto r = closestSegmentSegment(p0, p1, q0, q1);
        double best = 1e9;
        const int n = 120;
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j)
                best = std::min(best, ((p0 + (p1 - p0) * (double(i) / n)) - (q0 + (q1 - q0) * (double(j) / n))).norm());
        // The exact distance is never above the sampled one, and sampling on a
        // 1/200 grid can overshoot by at most half a grid step of both segments.
        QVERIFY(r.distance <= best + 1e-12);
        QVERIFY(best - r.distance <= 0.5 / n * ((p1 - p0).norm() + (q1 - q0).norm()) + 1e-12);
        QVERIFY(std::abs((r.onP - r.onQ).norm() - r.distance) < 1e-12);
    }
}

void TstClosestPoints::segmentSegmentParallelAndDegenerate()
{
    // Parallel overlapping segments 0.1 mm apart.
    auto r = closestSegmentSegment({0, 0, 0}, {1, 0, 0}, {0.5, 0.1, 0}, {2, 0.1, 0});
    QCOMPARE(r.distance, 0.1);
    // A point against a segment.
    r = closestSegmentSegment({0.3, 0.2, 0}, {0.3, 0.2, 0}, {0, 0, 0}, {1, 0, 0});
    QVERIFY(std::abs(r.distance - 0.2) < 1e-15);
    QVERIFY(std::abs(r.t - 0.3) < 1e-15);
}

void TstClosestPoints::pointTriangleMatchesSampling()
{
    for (int c = 0; c < 120; ++c) {
        const Vec3 a = randomVec(), b = randomVec(), cc = randomVec(), p = randomVec(2.0);
        const auto r = closestPointTriangle(p, a, b, cc);
        QVERIFY(r.barycentric.minCoeff() >= -1e-12);
        QVERIFY(std::abs(r.barycentric.sum() - 1.0) < 1e-12);
        double best = 1e9;
        const int n = 100;
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                const double u = double(i) / n, v = double(j) / n;
                best = std::min(best, (p - (a + u * (b - a) + v * (cc - a))).norm());
            }
        QVERIFY(r.distance <= best + 1e-12);
        QVERIFY(best - r.distance <= 1.0 / n * ((b - a).norm() + (cc - a).norm()) + 1e-12);
    }
}

void TstClosestPoints::segmentTriangleCrossing()
{
    const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};  // normal +z
    auto h = intersectSegmentTriangle({0.2, 0.3, 1}, {0.2, 0.3, -1}, a, b, c);
    QVERIFY(h.hit);
    QVERIFY(h.frontFace);  // moving down, against +z
    QVERIFY(std::abs(h.t - 0.5) < 1e-15);
    QVERIFY((h.barycentric - Vec3(0.5, 0.2, 0.3)).norm() < 1e-15);
    h = intersectSegmentTriangle({0.2, 0.3, -1}, {0.2, 0.3, 1}, a, b, c);
    QVERIFY(h.hit && !h.frontFace);
    QVERIFY(!intersectSegmentTriangle({0.6, 0.6, 1}, {0.6, 0.6, -1}, a, b, c).hit);  // outside u+v>1
    QVERIFY(!intersectSegmentTriangle({0.2, 0.3, 1}, {0.2, 0.3, 0.1}, a, b, c).hit);  // stops short
    QVERIFY(!intersectSegmentTriangle({0, 0.5, 0}, {1, 0.5, 0}, a, b, c).hit);       // coplanar
}

QTEST_GUILESS_MAIN(TstClosestPoints)
#include "tst_closest_points.moc"
