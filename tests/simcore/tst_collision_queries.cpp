// Every tree query against its brute-force twin on randomized deformations of a
// vessel, a suture and forceps (fixed seed): the same hits, bit for bit.
#include "collision_fixtures.h"

#include <simcore/collision/brute_force.h>
#include <simcore/collision/queries.h>
#include <simcore/math/primitive_distance.h>
#include <simcore/tissue/vessel_builder.h>

#include <QtTest>

#include <algorithm>
#include <tuple>

using namespace simcore;
using namespace collision_fixtures;

class TstCollisionQueries : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void sphereMatchesBruteForce();
    void segmentMatchesBruteForce();
    void pairsMatchBruteForce();
    void selfMatchesBruteForce();
    void closestMatchesBruteForce();
    void sweptMatchesBruteForce();
    void narrowPhaseRejectsAreConservative();

private:
    BuiltVessel vessel_;
    Mesh forceps_;
};

namespace {

// Unoptimised (dev preset) builds run Eigen ~20x slower: a fifth of the cases keeps
// them within the test timeout; ci and asan (-O2, -O1) run them all.
#ifdef __OPTIMIZE__
constexpr int kScale = 1;
#else
constexpr int kScale = 5;
#endif
constexpr int kCases = 150 / kScale;  // deformations per query kind; several probes each
const Vec3 kLo{-6.2, -0.8, -0.8}, kHi{0.2, 0.8, 0.8};

bool samePair(const PairHit& x, const PairHit& y)
{
    return x.a == y.a && x.b == y.b && x.onA == y.onA && x.onB == y.onB && x.normal == y.normal
        && x.distance == y.distance && x.depth == y.depth;
}

void sortPairs(std::vector<PairHit>& v)
{
    std::sort(v.begin(), v.end(), [](const PairHit& x, const PairHit& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
}

std::vector<Vec3> placed(const Mesh& m, const Eigen::Isometry3d& pose)
{
    std::vector<Vec3> out;
    for (const auto& p : m.rest) out.push_back(pose * p);
    return out;
}

Eigen::Isometry3d randomPose(std::mt19937_64& rng)
{
    std::normal_distribution<double> n(0, 1);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    // tip somewhere on the vessel's surface region
    T.translation() = randomIn(rng, kLo, kHi);
    return T;
}

}  // namespace

void TstCollisionQueries::initTestCase()
{
    VesselDef d;
    d.rings = 24;
    d.nodesPerRing = 16;
    vessel_ = buildVessel(d);
    forceps_ = forcepsMesh(6, 0.3);
}

void TstCollisionQueries::sphereMatchesBruteForce()
{
    std::mt19937_64 rng(1);
    const auto& rest = vessel_.mesh.restPositions;
    std::vector<std::int32_t> all(rest.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::int32_t>(i);
    SphereTree tris(trianglePrimitives(vessel_.mesh.triangles, 0.01), rest);
    SphereTree pts(pointPrimitives(all, 0.0), rest, SphereTreeDef{1, 1.5});
    std::uniform_real_distribution<double> radius(0.02, 0.4);
    long total = 0;
    for (int c = 0; c < kCases; ++c) {
        const auto pos = deform(rest, randomField(rng, kLo, kHi, 1.0), rng, 0.02);
        tris.update(pos);
        pts.update(pos);
        for (int q = 0; q < 10; ++q) {
            const Sphere probe{randomIn(rng, kLo, kHi), radius(rng)};
            for (const SphereTree* t : {&tris, &pts}) {
                std::vector<PrimitiveHit> a, b;
                querySphere(*t, pos, probe, a);
                brute::querySphere(t->primitives(), pos, probe, b);
                auto byPrim = [](const PrimitiveHit& x, const PrimitiveHit& y) { return x.primitive < y.primitive; };
                std::sort(a.begin(), a.end(), byPrim);
                QCOMPARE(a.size(), b.size());
                for (std::size_t i = 0; i < a.size(); ++i) {
                    QCOMPARE(a[i].primitive, b[i].primitive);
                    QCOMPARE(a[i].point, b[i].point);
                    QCOMPARE(a[i].depth, b[i].depth);
                    QVERIFY(a[i].depth >= 0);
                }
                total += static_cast<long>(a.size());
            }
        }
    }
    QVERIFY2(total > 10000 / kScale, qPrintable(QString::number(total)));  // the probes really hit
}

void TstCollisionQueries::segmentMatchesBruteForce()
{
    std::mt19937_64 rng(2);
    const auto& rest = vessel_.mesh.restPositions;
    SphereTree tris(trianglePrimitives(vessel_.mesh.triangles), rest);
    std::normal_distribution<double> n(0, 1);
    long total = 0;
    for (int c = 0; c < kCases; ++c) {
        const auto pos = deform(rest, randomField(rng, kLo, kHi, 1.0), rng, 0.02);
        tris.update(pos);
        for (int q = 0; q < 20; ++q) {
            const Vec3 p0 = randomIn(rng, kLo, kHi);
            const Vec3 p1 = p0 + 1.5 * Vec3(n(rng), n(rng), n(rng));
            std::vector<SegmentHit> a, b;
            querySegment(tris, pos, p0, p1, a);
            brute::querySegment(tris.primitives(), pos, p0, p1, b);
            QCOMPARE(a.size(), b.size());
            for (std::size_t i = 0; i < a.size(); ++i) {
                QCOMPARE(a[i].triangle, b[i].triangle);
                QCOMPARE(a[i].t, b[i].t);
                QCOMPARE(a[i].point, b[i].point);
                QCOMPARE(a[i].barycentric, b[i].barycentric);
                QCOMPARE(a[i].frontFace, b[i].frontFace);
                if (i > 0) QVERIFY(a[i - 1].t <= a[i].t);
            }
            total += static_cast<long>(a.size());
        }
    }
    QVERIFY2(total > 3000 / kScale, qPrintable(QString::number(total)));
}

void TstCollisionQueries::pairsMatchBruteForce()
{
    std::mt19937_64 rng(3);
    const auto& rest = vessel_.mesh.restPositions;
    SphereTree vessel(trianglePrimitives(vessel_.mesh.triangles), rest);
    std::vector<Vec3> thread = randomSuture(rng, 80, {-3, 0, 0}, 0.1);
    SphereTree suture(polylineCapsules(80, 0.03), thread);
    std::vector<Vec3> tool = forceps_.rest;
    SphereTree jaws(trianglePrimitives(forceps_.triangles, 0.0), tool);
    // One face per leaf (the exact face distance prunes the descent) and a lazily
    // refitted vessel (spheres grown by a margin, kept while they still bound).
    SphereTree jaws1(trianglePrimitives(forceps_.triangles, 0.0), tool, SphereTreeDef{1, 1.5});
    SphereTreeDef lazy;
    lazy.refitMargin_mm = 0.02;
    SphereTree vesselLazy(trianglePrimitives(vessel_.mesh.triangles), rest, lazy);
    std::vector<std::int32_t> all(rest.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::int32_t>(i);
    long counts[5] = {0, 0, 0, 0, 0};
    for (int c = 0; c < 100 / kScale; ++c) {
        const auto pos = deform(rest, randomField(rng, kLo, kHi, 1.0), rng, 0.02);
        const Eigen::Isometry3d pose = randomPose(rng);
        tool = placed(forceps_, pose);
        // the thread starts at the jaws' tip, so it drapes over them as well as the vessel
        thread = randomSuture(rng, 80, pose.translation() + randomIn(rng, {-0.2, -0.2, -0.2}, {0.2, 0.2, 0.2}), 0.1);
        vessel.update(pos);
        suture.update(thread);
        jaws.update(tool);
        jaws1.update(tool);
        vesselLazy.update(pos, all);
        struct Case {
            const SphereTree* a;
            std::span<const Vec3> pa;
            const SphereTree* b;
            std::span<const Vec3> pb;
        };
        // thread–vessel (draping), thread–jaw, jaw–vessel (prodding, triangle–triangle)
        const Case cases[5] = {{&suture, thread, &vessel, pos},
                               {&suture, thread, &jaws, tool},
                               {&jaws, tool, &vessel, pos},
                               {&suture, thread, &jaws1, tool},
                               {&jaws1, tool, &vesselLazy, pos}};
        for (int k = 0; k < 5; ++k) {
            std::vector<PairHit> a, b;
            queryPairs(*cases[k].a, cases[k].pa, *cases[k].b, cases[k].pb, a);
            brute::queryPairs(cases[k].a->primitives(), cases[k].pa, cases[k].b->primitives(), cases[k].pb, b);
            sortPairs(a);
            QCOMPARE(a.size(), b.size());
            for (std::size_t i = 0; i < a.size(); ++i) QVERIFY(samePair(a[i], b[i]));
            counts[k] += static_cast<long>(a.size());
        }
    }
    for (long n : counts) QVERIFY2(n > 500 / kScale, qPrintable(QString::number(n)));
}

void TstCollisionQueries::selfMatchesBruteForce()
{
    std::mt19937_64 rng(4);
    std::vector<Vec3> thread = randomSuture(rng, 150, {0, 0, 0}, 0.05);
    SphereTree suture(polylineCapsules(150, 0.02), thread, SphereTreeDef{1, 1.5});
    // A smaller vessel for the triangle self test: brute force is quadratic in faces.
    VesselDef d;
    d.rings = 12;
    d.nodesPerRing = 12;
    d.length_mm = 3.0;
    d.origin = {-3, 0, 0};
    const BuiltVessel small = buildVessel(d);
    const auto& rest = small.mesh.restPositions;
    SphereTree vessel(trianglePrimitives(small.mesh.triangles, 0.01), rest);
    long total = 0, vesselTotal = 0;
    for (int c = 0; c < kCases * 4; ++c) {
        thread = randomSuture(rng, 150, {0, 0, 0}, 0.05);
        suture.update(thread);
        std::vector<PairHit> a, b;
        querySelf(suture, thread, a);
        brute::querySelf(suture.primitives(), thread, b);
        sortPairs(a);
        QCOMPARE(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            QVERIFY(samePair(a[i], b[i]));
            QVERIFY(a[i].a < a[i].b);
            QVERIFY(a[i].b - a[i].a > 1);  // adjacent segments share a node: never a contact
        }
        total += static_cast<long>(a.size());
        if (c % 10 == 0) {  // a deformed vessel folding onto itself (prodding its own wall)
            const auto pos = deform(rest, randomField(rng, {-3.2, -0.8, -0.8}, {0.2, 0.8, 0.8}, 1.5), rng, 0.05);
            vessel.update(pos);
            std::vector<PairHit> va, vb;
            querySelf(vessel, pos, va);
            brute::querySelf(vessel.primitives(), pos, vb);
            sortPairs(va);
            QCOMPARE(va.size(), vb.size());
            for (std::size_t i = 0; i < va.size(); ++i) QVERIFY(samePair(va[i], vb[i]));
            vesselTotal += static_cast<long>(va.size());
        }
    }
    QVERIFY2(total > 1000 / kScale, qPrintable(QString::number(total)));
    QVERIFY2(vesselTotal > 100 / kScale, qPrintable(QString::number(vesselTotal)));
}

void TstCollisionQueries::closestMatchesBruteForce()
{
    std::mt19937_64 rng(5);
    const auto& rest = vessel_.mesh.restPositions;
    SphereTree vessel(trianglePrimitives(vessel_.mesh.triangles, 0.005), rest);
    std::vector<Vec3> thread = randomSuture(rng, 60, {-3, 0, 0}, 0.1);
    SphereTree suture(polylineCapsules(60, 0.01), thread);
    int limited = 0;
    for (int c = 0; c < kCases; ++c) {
        const auto pos = deform(rest, randomField(rng, kLo, kHi, 1.0), rng, 0.02);
        thread = randomSuture(rng, 60, randomIn(rng, kLo, kHi), 0.1);
        vessel.update(pos);
        suture.update(thread);
        for (int q = 0; q < 20; ++q) {
            const Vec3 p = randomIn(rng, kLo - Vec3(1, 1, 1), kHi + Vec3(1, 1, 1));
            const double maxD = q % 2 ? 0.3 : std::numeric_limits<double>::infinity();
            for (int k = 0; k < 2; ++k) {
                const SphereTree& t = k == 0 ? vessel : suture;
                const std::span<const Vec3> x = k == 0 ? std::span<const Vec3>(pos) : std::span<const Vec3>(thread);
                const ClosestHit a = closestPrimitive(t, x, p, maxD);
                const ClosestHit b = brute::closestPrimitive(t.primitives(), x, p, maxD);
                QCOMPARE(a.found, b.found);
                if (!a.found) {
                    ++limited;
                    continue;
                }
                QCOMPARE(a.primitive, b.primitive);
                QCOMPARE(a.distance, b.distance);
                QCOMPARE(a.point, b.point);
            }
        }
    }
    QVERIFY(limited > 100 / kScale);  // the maxDistance cut-off is exercised
}

void TstCollisionQueries::sweptMatchesBruteForce()
{
    std::mt19937_64 rng(6);
    const auto& rest = vessel_.mesh.restPositions;
    SphereTree vessel(trianglePrimitives(vessel_.mesh.triangles), rest);
    std::normal_distribution<double> n(0, 1);
    long total = 0, entering = 0;
    for (int c = 0; c < kCases; ++c) {
        const Field f = randomField(rng, kLo, kHi, 1.0);
        const auto prev = deform(rest, f, rng, 0.01);
        // the wall moves up to ~0.1 mm during the step
        std::vector<Vec3> cur = prev;
        const Field g = randomField(rng, kLo, kHi, 0.1);
        for (auto& p : cur) p += g(p);
        vessel.update(cur);
        for (int q = 0; q < 10; ++q) {
            const Vec3 p0 = randomIn(rng, kLo, kHi);
            const Vec3 p1 = p0 + 0.3 * Vec3(n(rng), n(rng), n(rng));
            const Vec3 move = 0.5 * Vec3(n(rng), n(rng), n(rng));
            const Eigen::AngleAxisd spin(0.3 * n(rng), Vec3(n(rng), n(rng), n(rng)).normalized());
            const Vec3 q0 = p0 + move, q1 = q0 + spin * (p1 - p0);
            std::vector<SweptHit> a, b;
            querySweptSegment(vessel, prev, cur, p0, p1, q0, q1, a);
            brute::querySweptSegment(vessel.primitives(), prev, cur, p0, p1, q0, q1, b);
            QCOMPARE(a.size(), b.size());
            for (std::size_t i = 0; i < a.size(); ++i) {
                QCOMPARE(a[i].triangle, b[i].triangle);
                QCOMPARE(a[i].toi, b[i].toi);
                QCOMPARE(a[i].point, b[i].point);
                QCOMPARE(a[i].entering, b[i].entering);
                entering += a[i].entering;
            }
            total += static_cast<long>(a.size());
        }
    }
    QVERIFY2(total > 1000 / kScale, qPrintable(QString::number(total)));
    QVERIFY(entering > total / 4 && entering < 3 * total / 4);  // both directions occur
}

// The cheap rejects ahead of the exact distance (boxes, planes, edge x edge axes)
// must never drop a pair the exact distance calls touching. Random triangle and
// segment pairs, many of them crossing each other's planes (only an edge x edge
// axis separates those): each is queried with the reach set just above and just
// below its exact core distance.
void TstCollisionQueries::narrowPhaseRejectsAreConservative()
{
    std::mt19937_64 rng(11);
    const Vec3 lo{-1, -1, -1}, hi{1, 1, 1};
    int touching = 0, apart = 0, straddling = 0;
    auto straddles = [](const Vec3* t, const Vec3* p, int n) {
        const Vec3 nrm = (t[1] - t[0]).cross(t[2] - t[0]);
        double mn = 1e300, mx = -1e300;
        for (int i = 0; i < n; ++i) {
            mn = std::min(mn, nrm.dot(p[i] - t[0]));
            mx = std::max(mx, nrm.dot(p[i] - t[0]));
        }
        return mn < 0 && mx > 0;
    };
    for (int c = 0; c < 20000 / kScale; ++c) {
        const bool capsule = c % 3 == 0;
        std::vector<Vec3> pa(3), pb(3);
        for (auto& x : pa) x = randomIn(rng, lo, hi);
        // b near a: a fifth of the pairs cut through each other (distance 0)
        const Vec3 shift = randomIn(rng, lo, hi) * (c % 5 == 0 ? 0.3 : 1.5);
        for (auto& x : pb) x = randomIn(rng, lo, hi) + shift;
        if (capsule) pa[2] = pa[1];
        const ClosestPair exact = capsule ? closestSegmentTriangle(pa[0], pa[1], pb[0], pb[1], pb[2])
                                          : closestTriangleTriangle(pa[0], pa[1], pa[2], pb[0], pb[1], pb[2]);
        const double d = exact.distance;
        if (!capsule && d > 0 && straddles(pa.data(), pb.data(), 3) && straddles(pb.data(), pa.data(), 3)) ++straddling;
        const double above = d + 1e-12 * (1 + d), below = d - 1e-7;
        for (const double reach : {above, below}) {
            if (reach < 0) continue;
            const PrimitiveList a = capsule ? capsulePrimitives({{0, 1}}, reach) : trianglePrimitives({{0, 1, 2}}, reach);
            const PrimitiveList b = trianglePrimitives({{0, 1, 2}}, 0.0);
            std::vector<PairHit> hits;
            brute::queryPairs(a, pa, b, pb, hits);
            const bool expect = reach == above;
            QVERIFY2(hits.size() == (expect ? 1u : 0u),
                     qPrintable(QStringLiteral("case %1: distance %2, reach %3, %4 hits").arg(c).arg(d, 0, 'g', 17)
                                    .arg(reach, 0, 'g', 17).arg(hits.size())));
            if (expect) {
                QCOMPARE(hits[0].distance, d);
                ++(d > 0 ? apart : touching);
            }
        }
    }
    // All three kinds of case occur in numbers.
    QVERIFY2(touching > 1000 / kScale && apart > 5000 / kScale && straddling > 100 / kScale,
             qPrintable(QStringLiteral("%1 touching, %2 apart, %3 straddling").arg(touching).arg(apart).arg(straddling)));
}

QTEST_GUILESS_MAIN(TstCollisionQueries)
#include "tst_collision_queries.moc"
