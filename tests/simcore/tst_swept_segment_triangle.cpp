// Swept segment against moving triangles: the primitive against dense time
// sampling, and a needle edge crossing a 0.1 mm vessel wall in a single step.
#include <simcore/collision/queries.h>
#include <simcore/math/closest_points.h>
#include <simcore/math/primitive_distance.h>
#include <simcore/math/swept_segment_triangle.h>
#include <simcore/tissue/vessel_builder.h>

#include <QtTest>

#include <random>

using namespace simcore;

class TstSweptSegmentTriangle : public QObject {
    Q_OBJECT
private slots:
    void matchesTimeSampling();
    void needleCrossesThinWallInOneStep_data();
    void needleCrossesThinWallInOneStep();
};

namespace {
std::mt19937_64 rng(777);
Vec3 randomVec(double s = 1.0)
{
    std::uniform_real_distribution<double> u(-s, s);
    return {u(rng), u(rng), u(rng)};
}
Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return a + t * (b - a); }
}  // namespace

void TstSweptSegmentTriangle::matchesTimeSampling()
{
    int hits = 0, sampledHits = 0;
    for (int c = 0; c < 1500; ++c) {
        const Vec3 p0 = randomVec(), p1 = p0 + randomVec(0.5), q0 = p0 + randomVec(0.8), q1 = q0 + randomVec(0.5);
        const Vec3 a = randomVec(1.5), b = randomVec(1.5), cc = randomVec(1.5);
        const Vec3 d = a + randomVec(0.3), e = b + randomVec(0.3), f = cc + randomVec(0.3);
        const auto h = sweptSegmentTriangle(p0, p1, q0, q1, a, b, cc, d, e, f);
        // First sampled time at which the segment crosses the triangle.
        const int n = 2000;
        double first = -1;
        for (int i = 0; i <= n && first < 0; ++i) {
            const double t = double(i) / n;
            if (intersectSegmentTriangle(lerp(p0, q0, t), lerp(p1, q1, t), lerp(a, d, t), lerp(b, e, t), lerp(cc, f, t)).hit)
                first = t;
        }
        if (first >= 0) {
            ++sampledHits;
            QVERIFY2(h.hit, qPrintable(QString("case %1: crossing at t=%2 missed").arg(c).arg(first)));
            QVERIFY2(h.toi <= first + 1e-12, qPrintable(QString("case %1: toi %2 after %3").arg(c).arg(h.toi).arg(first)));
        }
        if (!h.hit) continue;
        ++hits;
        // At the reported time the features really touch, at the reported point.
        const double t = h.toi;
        const Vec3 A = lerp(a, d, t), B = lerp(b, e, t), C = lerp(cc, f, t);
        const Vec3 P0 = lerp(p0, q0, t), P1 = lerp(p1, q1, t);
        QVERIFY(closestSegmentTriangle(P0, P1, A, B, C).distance < 1e-9);
        QVERIFY((lerp(P0, P1, h.s) - h.point).norm() < 1e-9);
        QVERIFY((h.barycentric.x() * A + h.barycentric.y() * B + h.barycentric.z() * C - h.point).norm() < 1e-9);
        // ... and not a sampled instant earlier.
        for (int i = 0; i < n && double(i) / n < t - 1e-9; i += 7) {
            const double s = double(i) / n;
            QVERIFY(!intersectSegmentTriangle(lerp(p0, q0, s), lerp(p1, q1, s), lerp(a, d, s), lerp(b, e, s), lerp(cc, f, s)).hit);
        }
    }
    QVERIFY(sampledHits > 100);  // 132 of the 1500 cases cross at a sampled instant
    QVERIFY(hits >= sampledHits);  // contacts shorter than a sample are found too
}

void TstSweptSegmentTriangle::needleCrossesThinWallInOneStep_data()
{
    QTest::addColumn<double>("wallSpeed");  // mm/s, +z: the vessel moving up towards the needle
    QTest::addRow("still wall") << 0.0;
    QTest::addRow("wall moving towards the needle") << 20.0;
    QTest::addRow("wall moving away") << -10.0;
}

void TstSweptSegmentTriangle::needleCrossesThinWallInOneStep()
{
    QFETCH(double, wallSpeed);
    VesselDef def;
    def.wallThickness_mm = 0.1;  // the thin end of the 0.1-0.15 mm range
    const BuiltVessel v = buildVessel(def);
    const auto& prev = v.mesh.restPositions;
    const SphereTree tris0(trianglePrimitives(v.mesh.triangles), prev);

    const double dt = 1e-3, speed = 200.0;  // s, mm/s: 0.2 mm in one step, twice the wall
    const Vec3 wallMove{0, 0, wallSpeed * dt};
    std::vector<Vec3> cur = prev;
    for (auto& p : cur) p += wallMove;
    SphereTree tris(trianglePrimitives(v.mesh.triangles), prev);
    tris.update(cur);

    // A 0.05 mm needle edge pointing down (-z), tip 0.02 mm above the top of the vessel.
    const Vec3 tip0{-3.05, 0.013, 0.52}, tail0 = tip0 + Vec3(0, 0, 0.05);
    const Vec3 move{0, 0, -speed * dt};
    const Vec3 tip1 = tip0 + move, tail1 = tail0 + move;

    // A position-only test sees nothing at either end of the step: the needle tunnels.
    std::vector<SegmentHit> stat;
    querySegment(tris0, prev, tail0, tip0, stat);
    querySegment(tris, cur, tail1, tip1, stat);
    QVERIFY(stat.empty());

    // Expected: the faces the tip's path crosses, in the wall's frame (the wall's own
    // motion subtracted), and the fraction of the path at which it crosses them.
    const Vec3 relEnd = tip1 - wallMove;
    int entryFace = -1, exitFace = -1;
    double entryT = 0, exitT = 0;
    for (int i = 0; i < static_cast<int>(v.mesh.triangles.size()); ++i) {
        const auto& t = v.mesh.triangles[i];
        const auto h = intersectSegmentTriangle(tip0, relEnd, prev[t[0]], prev[t[1]], prev[t[2]]);
        if (!h.hit) continue;
        if (v.mesh.triangleTags[i] == SurfaceTag::Outer) {
            QCOMPARE(entryFace, -1);  // one face, not an edge shared by two
            entryFace = i;
            entryT = h.t;
        }
        if (v.mesh.triangleTags[i] == SurfaceTag::Lumen) {
            QCOMPARE(exitFace, -1);
            exitFace = i;
            exitT = h.t;
        }
    }
    QVERIFY(entryFace >= 0 && exitFace >= 0);

    std::vector<SweptHit> hits;
    querySweptSegment(tris, prev, cur, tail0, tip0, tail1, tip1, hits);
    QCOMPARE(hits.size(), std::size_t(2));
    QCOMPARE(hits[0].triangle, entryFace);
    QVERIFY(hits[0].entering);                 // into the wall through the outer face
    QVERIFY(std::abs(hits[0].toi - entryT) < 1e-9);
    QVERIFY(std::abs(hits[0].s - 1.0) < 1e-12);  // the tip leads
    QCOMPARE(hits[1].triangle, exitFace);
    QVERIFY(!hits[1].entering);                // out of the wall through the lumen face
    QVERIFY(std::abs(hits[1].toi - exitT) < 1e-9);
    // Entry and exit times: the wall's thickness over the closing speed, give or take
    // the facets' sag (< 0.004 mm on a 24-node ring).
    const double closing = speed + wallSpeed;
    QVERIFY(std::abs((hits[1].toi - hits[0].toi) * closing * dt - 0.1) < 0.005);
}

QTEST_GUILESS_MAIN(TstSweptSegmentTriangle)
#include "tst_swept_segment_triangle.moc"
