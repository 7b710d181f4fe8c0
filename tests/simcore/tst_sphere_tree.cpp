// Sphere tree: structure after build, validity after large deformations (every
// sphere contains its children and its primitives), the degradation measure and
// the rebuild it triggers.
#include "collision_fixtures.h"

#include <simcore/collision/sphere_tree.h>
#include <simcore/definition_error.h>
#include <simcore/tissue/vessel_builder.h>

#include <QtTest>

#include <algorithm>
#include <stdexcept>

using namespace simcore;
using namespace collision_fixtures;

class TstSphereTree : public QObject {
    Q_OBJECT
private slots:
    void buildCoversEveryPrimitiveOnce_data();
    void buildCoversEveryPrimitiveOnce();
    void refitStaysValidUnderLargeDeformation();
    void partialRefitEqualsFullRefit();
    void partialUpdateChecksAndRebuilds();
    void lazyRefitStaysValid();
    void rigidMotionAndScalingDoNotDegrade();
    void reopeningACollapsedVesselTriggersRebuild();
    void straighteningAHairpinThreadTriggersRebuild();
    void badDefinitionsAreRefused();
};

namespace {

BuiltVessel smallVessel()
{
    VesselDef d;
    d.rings = 20;
    d.nodesPerRing = 16;
    return buildVessel(d);
}

// Returns the worst violation (mm) of "contains": parent sphere vs children, leaf
// sphere vs its primitives' nodes inflated by the radius. <= 0 means valid.
double worstContainment(const SphereTree& t, std::span<const Vec3> pos)
{
    double worst = -1e300;
    for (int n = 0; n < t.nodeCount(); ++n) {
        const Sphere& s = t.sphere(n);
        if (t.isLeaf(n)) {
            for (const auto p : t.leafPrimitives(n))
                for (int k = 0; k < 3; ++k) {
                    const Vec3& x = pos[t.primitives().nodes[p][k]];
                    worst = std::max(worst, (x - s.center).norm() + t.primitives().radius_mm - s.radius);
                }
        } else {
            for (int c = 0; c < 2; ++c) {
                const Sphere& k = t.sphere(t.firstChild(n) + c);
                worst = std::max(worst, (k.center - s.center).norm() + k.radius - s.radius);
            }
        }
    }
    return worst;
}

}  // namespace

void TstSphereTree::buildCoversEveryPrimitiveOnce_data()
{
    QTest::addColumn<int>("leafSize");
    QTest::addColumn<int>("kind");
    for (int leaf : {1, 2, 4, 8})
        for (int kind = 0; kind < 3; ++kind)
            QTest::addRow("leaf%d-kind%d", leaf, kind) << leaf << kind;
}

void TstSphereTree::buildCoversEveryPrimitiveOnce()
{
    QFETCH(int, leafSize);
    QFETCH(int, kind);
    const auto v = smallVessel();
    const auto& pos = v.mesh.restPositions;
    PrimitiveList prims;
    if (kind == 0) {
        std::vector<std::int32_t> all(pos.size());
        for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::int32_t>(i);
        prims = pointPrimitives(all, 0.01);
    } else if (kind == 1) {
        prims = capsulePrimitives(v.mesh.links, 0.02);
    } else {
        prims = trianglePrimitives(v.mesh.triangles);
    }
    const SphereTree t(prims, pos, SphereTreeDef{leafSize, 1.5});
    std::vector<int> seen(prims.size(), 0);
    int leaves = 0, maxDepth = 0;
    std::vector<int> depth(t.nodeCount(), 0);
    for (int n = 0; n < t.nodeCount(); ++n) {
        if (t.isLeaf(n)) {
            ++leaves;
            QVERIFY(static_cast<int>(t.leafPrimitives(n).size()) <= leafSize);
            for (auto p : t.leafPrimitives(n)) ++seen[p];
        } else {
            // children after their parent: what makes the refit one reverse sweep
            QVERIFY(t.firstChild(n) > n);
            depth[t.firstChild(n)] = depth[t.firstChild(n) + 1] = depth[n] + 1;
        }
        maxDepth = std::max(maxDepth, depth[n]);
    }
    for (int s : seen) QCOMPARE(s, 1);
    QCOMPARE(t.nodeCount(), 2 * leaves - 1);
    // Median splits: balanced to within one level of log2(leaves).
    QVERIFY(maxDepth <= static_cast<int>(std::ceil(std::log2(double(leaves)))) + 1);
    QVERIFY(worstContainment(t, pos) <= 0.0);
    QCOMPARE(t.degradation(), 1.0);
}

void TstSphereTree::refitStaysValidUnderLargeDeformation()
{
    std::mt19937_64 rng(5001);
    const auto v = smallVessel();
    const auto& rest = v.mesh.restPositions;
    // Huge for a 1 mm vessel: grabs of up to 3 mm and per-node noise of 0.2 mm.
    SphereTreeDef def;
    def.rebuildDegradation = 1e9;  // never rebuild: validity must come from the refit alone
    SphereTree tris(trianglePrimitives(v.mesh.triangles, 0.005), rest, def);
    SphereTree caps(capsulePrimitives(v.mesh.links, 0.01), rest, def);
    for (int c = 0; c < 200; ++c) {
        const Field f = randomField(rng, {-6, -0.5, -0.5}, {0, 0.5, 0.5}, 3.0);
        const auto pos = deform(rest, f, rng, 0.2);
        tris.refit(pos);
        caps.refit(pos);
        QVERIFY2(worstContainment(tris, pos) <= 0.0, qPrintable(QString("case %1").arg(c)));
        QVERIFY2(worstContainment(caps, pos) <= 0.0, qPrintable(QString("case %1").arg(c)));
    }
    QCOMPARE(tris.rebuildCount(), 1);  // the initial build only
}

namespace {

// A local grab: nodes within `radius` (rest distance) of `centre` shift by up to
// `shift`, with a weight that is exactly 0 outside, as a relaxation solver's
// region cut-off leaves them. Appends the nodes whose positions changed.
void localGrab(std::vector<Vec3>& pos, const std::vector<Vec3>& rest, const Vec3& centre, double radius,
               const Vec3& shift, std::vector<std::int32_t>& moved)
{
    for (std::size_t i = 0; i < pos.size(); ++i) {
        const double q = (rest[i] - centre).squaredNorm() / (radius * radius);
        if (q >= 1) continue;
        const Vec3 before = pos[i];
        pos[i] += (1 - q) * (1 - q) * shift;
        if (pos[i] != before) moved.push_back(static_cast<std::int32_t>(i));
    }
}

bool sameSpheres(const SphereTree& a, const SphereTree& b)
{
    if (a.nodeCount() != b.nodeCount()) return false;
    for (int n = 0; n < a.nodeCount(); ++n)
        if (a.sphere(n).center != b.sphere(n).center || a.sphere(n).radius != b.sphere(n).radius) return false;
    return true;
}

}  // namespace

void TstSphereTree::partialRefitEqualsFullRefit()
{
    // 300 steps of one to three local grabs accumulating on a vessel: refitting only
    // the moved nodes' leaves and their ancestors gives the full refit's spheres bit
    // for bit, for faces, links as capsules and nodes as points, at every leaf size.
    std::mt19937_64 rng(5002);
    std::uniform_real_distribution<double> u(0, 1), sgn(-1, 1);
    const auto v = smallVessel();
    const auto& rest = v.mesh.restPositions;
    std::vector<std::int32_t> all(rest.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::int32_t>(i);
    SphereTreeDef def;
    def.rebuildDegradation = 1e9;
    std::vector<SphereTree> partial, full;
    for (int leaf : {1, 4, 8}) {
        def.leafSize = leaf;
        for (const auto& prims : {trianglePrimitives(v.mesh.triangles, 0.005), capsulePrimitives(v.mesh.links, 0.01),
                                  pointPrimitives(all, 0.02)}) {
            partial.emplace_back(prims, rest, def);
            full.emplace_back(prims, rest, def);
        }
    }
    std::vector<Vec3> pos = rest;
    long refitted = 0, total = 0, movedTotal = 0;
    std::vector<std::int32_t> moved;
    for (int step = 0; step < 300; ++step) {
        moved.clear();
        const int grabs = 1 + static_cast<int>(u(rng) * 3);
        for (int g = 0; g < grabs; ++g)
            localGrab(pos, rest, rest[static_cast<std::size_t>(u(rng) * rest.size())], 0.2 + 1.0 * u(rng),
                      0.3 * Vec3(sgn(rng), sgn(rng), sgn(rng)), moved);
        movedTotal += static_cast<long>(moved.size());
        // Repeats and any order are allowed (two grabs overlapping list a node twice).
        std::shuffle(moved.begin(), moved.end(), rng);
        for (std::size_t t = 0; t < partial.size(); ++t) {
            partial[t].refit(pos, moved);
            full[t].refit(pos);
            QVERIFY2(sameSpheres(partial[t], full[t]), qPrintable(QString("step %1 tree %2").arg(step).arg(t)));
            refitted += partial[t].lastRefitCount();
            total += full[t].nodeCount();
            QCOMPARE(full[t].lastRefitCount(), full[t].nodeCount());
        }
        QVERIFY(worstContainment(partial[1], pos) <= 0.0);
    }
    QVERIFY(movedTotal > 300);
    // Local grabs touch a part of the tree: measured 0.17 of the spheres on this run.
    QVERIFY2(refitted < total / 3, qPrintable(QString::number(double(refitted) / total)));
    // Most nodes moving (a lifted wall): the list is long enough that the tree
    // sweeps all spheres instead of marking; still the full refit's spheres, for a
    // random 80 % of the nodes moved and listed (with repeats) and for all of them.
    for (int step = 0; step < 20; ++step) {
        moved.clear();
        const Vec3 shift = 0.05 * Vec3(sgn(rng), sgn(rng), sgn(rng));
        for (std::size_t i = 0; i < pos.size(); ++i)
            if (step % 2 == 0 || u(rng) < 0.8) {
                pos[i] += shift * (1 + rest[i].x());
                moved.push_back(static_cast<std::int32_t>(i));
                if (u(rng) < 0.1) moved.push_back(static_cast<std::int32_t>(i));
            }
        QVERIFY(4 * moved.size() >= 3 * pos.size());
        std::shuffle(moved.begin(), moved.end(), rng);
        for (std::size_t t = 0; t < partial.size(); ++t) {
            partial[t].refit(pos, moved);
            full[t].refit(pos);
            QVERIFY2(sameSpheres(partial[t], full[t]), qPrintable(QString("long list, step %1 tree %2").arg(step).arg(t)));
        }
        QVERIFY(worstContainment(partial[1], pos) <= 0.0);
    }
    moved.push_back(static_cast<std::int32_t>(rest.size()));  // a bad index in a long list is refused too
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, partial[0].refit(pos, moved));
    moved.pop_back();
    // Unlisted motion leaves the spheres stale: the equality above is not automatic.
    moved.clear();
    localGrab(pos, rest, rest[0], 0.5, Vec3(0.3, 0.2, 0.1), moved);
    QVERIFY(!moved.empty());
    partial[1].refit(pos, {});
    full[1].refit(pos);
    QVERIFY(!sameSpheres(partial[1], full[1]));
    // Nothing moved: nothing refitted; a bad index is refused.
    partial[0].refit(pos, {});
    QCOMPARE(partial[0].lastRefitCount(), 0);
    const std::int32_t bad[] = {static_cast<std::int32_t>(rest.size())};
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, partial[0].refit(pos, bad));
    const std::int32_t negative[] = {-1};
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, partial[0].refit(pos, negative));
}

void TstSphereTree::partialUpdateChecksAndRebuilds()
{
    // The pinched vessel of reopeningACollapsedVesselTriggersRebuild, released with
    // every node listed as moved: the check (re-measuring only refitted leaves)
    // rebuilds on the same call as the full update does, to the same tree.
    const auto v = smallVessel();
    const auto& rest = v.mesh.restPositions;
    std::vector<Vec3> flat = rest;
    for (auto& p : flat) p.z() *= 0.02;
    std::vector<std::int32_t> all(rest.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::int32_t>(i);
    SphereTree u(trianglePrimitives(v.mesh.triangles), flat, SphereTreeDef{4, 1.5, 3});
    SphereTree w(trianglePrimitives(v.mesh.triangles), flat, SphereTreeDef{4, 1.5, 3});
    QVERIFY(!u.update(rest, {}));  // nothing moved: does not count towards the interval
    QVERIFY(!u.update(rest, all));
    QVERIFY(!w.update(rest));
    QVERIFY(!u.update(rest, {}));
    QVERIFY(!u.update(rest, {}));
    QVERIFY(!u.update(rest, all));
    QVERIFY(!w.update(rest));
    QVERIFY(u.update(rest, all));
    QVERIFY(w.update(rest));
    QCOMPARE(u.rebuildCount(), 2);
    QVERIFY(sameSpheres(u, w));
    // Small local grabs afterwards: the incremental measure follows the full one.
    std::vector<Vec3> pos = rest;
    std::vector<std::int32_t> moved;
    std::mt19937_64 rng(5003);
    std::uniform_real_distribution<double> r(0, 1);
    for (int step = 0; step < 30; ++step) {
        moved.clear();
        localGrab(pos, rest, rest[static_cast<std::size_t>(r(rng) * rest.size())], 0.8, Vec3(0.05, 0.1, -0.08), moved);
        const bool ru = u.update(pos, moved), rw = w.update(pos);
        QCOMPARE(ru, rw);
        QVERIFY(std::abs(u.degradation() - w.degradation()) < 1e-12);
    }
    QVERIFY(std::abs(u.degradation() - 1.0) > 1e-6);  // the grabs did change the measure
}

void TstSphereTree::lazyRefitStaysValid()
{
    // Lazy partial refits (a 0.02 mm margin): after 300 steps of small and large
    // local grabs every sphere still contains its children and its primitives
    // (tolerance 0), and small motions recompute far fewer spheres than exact
    // partial refits do.
    std::mt19937_64 rng(5004);
    std::uniform_real_distribution<double> u(0, 1), sgn(-1, 1);
    const auto v = smallVessel();
    const auto& rest = v.mesh.restPositions;
    SphereTreeDef lazyDef;
    lazyDef.rebuildDegradation = 1e9;
    lazyDef.refitMargin_mm = 0.02;
    SphereTreeDef exactDef = lazyDef;
    exactDef.refitMargin_mm = 0.0;
    SphereTree lazyTris(trianglePrimitives(v.mesh.triangles, 0.005), rest, lazyDef);
    SphereTree lazyCaps(capsulePrimitives(v.mesh.links, 0.01), rest, lazyDef);
    SphereTree exactTris(trianglePrimitives(v.mesh.triangles, 0.005), rest, exactDef);
    std::vector<Vec3> pos = rest;
    std::vector<std::int32_t> moved;
    long lazyCount = 0, exactCount = 0;
    for (int step = 0; step < 300; ++step) {
        moved.clear();
        // Mostly tremor-sized motion (5 um), every 25th step a 0.3 mm jerk.
        const double amp = step % 25 == 0 ? 0.3 : 0.005;
        localGrab(pos, rest, rest[static_cast<std::size_t>(u(rng) * rest.size())], 0.3 + u(rng),
                  amp * Vec3(sgn(rng), sgn(rng), sgn(rng)), moved);
        lazyTris.refit(pos, moved);
        lazyCaps.refit(pos, moved);
        exactTris.refit(pos, moved);
        lazyCount += lazyTris.lastRefitCount();
        exactCount += exactTris.lastRefitCount();
        QVERIFY2(worstContainment(lazyTris, pos) <= 0.0, qPrintable(QString("step %1").arg(step)));
        QVERIFY2(worstContainment(lazyCaps, pos) <= 0.0, qPrintable(QString("step %1").arg(step)));
    }
    QVERIFY2(lazyCount * 3 < exactCount, qPrintable(QString("%1 vs %2").arg(lazyCount).arg(exactCount)));
    QVERIFY(lazyCount > 0);
    QVERIFY_THROWS_EXCEPTION(DefinitionError, SphereTree(trianglePrimitives(v.mesh.triangles), rest,
                                                         SphereTreeDef{4, 1.5, 8, -0.1}));
}

void TstSphereTree::rigidMotionAndScalingDoNotDegrade()
{
    const auto v = smallVessel();
    const auto& rest = v.mesh.restPositions;
    SphereTree t(trianglePrimitives(v.mesh.triangles), rest);
    std::vector<Vec3> pos(rest.size());
    // Uniform scaling about any point scales every sphere alike: exactly 1 (up to padding).
    for (std::size_t i = 0; i < rest.size(); ++i) pos[i] = Vec3(1, 2, 3) + 2.5 * (rest[i] - Vec3(1, 2, 3));
    QVERIFY(!t.update(pos));
    QVERIFY(std::abs(t.measureDegradation(pos) - 1.0) < 1e-9);
    // A rotation moves the leaves' box centres, so the spheres change a little, but
    // nowhere near the rebuild threshold.
    const Eigen::AngleAxisd rot(0.7, Vec3(1, 1, 0).normalized());
    for (std::size_t i = 0; i < rest.size(); ++i) pos[i] = rot * rest[i] + Vec3(3, -1, 2);
    QVERIFY(!t.update(pos));
    QVERIFY(std::abs(t.measureDegradation(pos) - 1.0) < 0.1);
    // Bending the whole vessel through a right angle (a smooth, large, real deformation).
    for (std::size_t i = 0; i < rest.size(); ++i) {
        const Vec3& x = rest[i];
        const double phi = (x.x() + 6.0) / 6.0 * std::numbers::pi / 2, R = 6.0 / (std::numbers::pi / 2);
        pos[i] = {(R - x.z()) * std::sin(phi), x.y(), R - (R - x.z()) * std::cos(phi)};
    }
    QVERIFY(!t.update(pos));
    QVERIFY(t.measureDegradation(pos) < 1.2);
    QCOMPARE(t.rebuildCount(), 1);
}

void TstSphereTree::reopeningACollapsedVesselTriggersRebuild()
{
    // Built on a vessel pinched flat (z squeezed 50x: top and bottom walls touch), so
    // the build groups top- and bottom-wall faces together. Releasing it to round pulls
    // those groups apart while every face keeps its size: the refitted tree has degraded.
    const auto v = smallVessel();
    const auto& rest = v.mesh.restPositions;
    std::vector<Vec3> flat = rest;
    for (auto& p : flat) p.z() *= 0.02;
    SphereTree t(trianglePrimitives(v.mesh.triangles), flat);
    t.refit(rest);
    const double measured = t.measureDegradation(rest);
    const SphereTree fresh(trianglePrimitives(v.mesh.triangles), rest);
    const double actual = t.nodeRadiusSum() / fresh.nodeRadiusSum();
    // The measure crosses the threshold, and a fresh build really is much tighter.
    QVERIFY2(measured > 1.5, qPrintable(QString::number(measured)));
    QVERIFY2(actual > 1.25, qPrintable(QString::number(actual)));
    // (measured here 1.61 against an actual 1.31: the measure errs towards rebuilding)

    SphereTree u(trianglePrimitives(v.mesh.triangles), flat, SphereTreeDef{4, 1.5, 3});
    QCOMPARE(u.rebuildCount(), 1);
    QVERIFY(!u.update(rest));  // measured on every third update only
    QVERIFY(!u.update(rest));
    QVERIFY(u.update(rest));  // over the threshold: rebuilt
    QCOMPARE(u.rebuildCount(), 2);
    QCOMPARE(u.degradation(), 1.0);
    QCOMPARE(u.nodeRadiusSum(), fresh.nodeRadiusSum());
    for (int i = 0; i < 6; ++i) QVERIFY(!u.update(rest));
    // With a threshold above what the release does, no rebuild.
    SphereTree w(trianglePrimitives(v.mesh.triangles), flat, SphereTreeDef{4, measured + 0.01, 1});
    QVERIFY(!w.update(rest));
    QCOMPARE(w.rebuildCount(), 1);
}

void TstSphereTree::straighteningAHairpinThreadTriggersRebuild()
{
    // 101 nodes folded in half with 0.02 mm between the legs: the build pairs segment
    // i with its neighbour across the fold. Pulled straight, those groups span the
    // thread while each segment keeps its 0.05 mm length.
    const int n = 101;
    std::vector<Vec3> folded(n), straight(n);
    for (int i = 0; i < n; ++i) {
        const int j = i <= 50 ? i : 100 - i;
        folded[i] = {0.05 * j, i <= 50 ? 0.0 : 0.02, 0.0};
        straight[i] = {0.05 * i, 0.0, 0.0};
    }
    const SphereTreeDef def{2, 1.5, 1};
    SphereTree t(polylineCapsules(n, 0.01), folded, def);
    t.refit(straight);
    const SphereTree fresh(polylineCapsules(n, 0.01), straight, def);
    const double actual = t.nodeRadiusSum() / fresh.nodeRadiusSum();
    QVERIFY2(t.measureDegradation(straight) > 2.0, qPrintable(QString::number(t.degradation())));
    QVERIFY2(actual > 2.0, qPrintable(QString::number(actual)));
    SphereTree u(polylineCapsules(n, 0.01), folded, def);
    QVERIFY(u.update(straight));
    QCOMPARE(u.rebuildCount(), 2);
    QCOMPARE(u.nodeRadiusSum(), fresh.nodeRadiusSum());
}

void TstSphereTree::badDefinitionsAreRefused()
{
    const auto v = smallVessel();
    const auto& pos = v.mesh.restPositions;
    auto tris = v.mesh.triangles;
    tris[7][1] = static_cast<std::int32_t>(pos.size());
    try {
        SphereTree t(trianglePrimitives(tris), pos);
        QFAIL("an out-of-range node index was accepted");
    } catch (const DefinitionError& e) {
        QVERIFY(QString(e.what()).contains("PrimitiveList.nodes"));
        QVERIFY(QString(e.what()).contains("primitive 7"));
    }
    QVERIFY_THROWS_EXCEPTION(DefinitionError, SphereTree(trianglePrimitives(v.mesh.triangles), pos, SphereTreeDef{0, 1.5}));
    QVERIFY_THROWS_EXCEPTION(DefinitionError, SphereTree(trianglePrimitives(v.mesh.triangles), pos, SphereTreeDef{2, 0.5}));
    QVERIFY_THROWS_EXCEPTION(DefinitionError, SphereTree(trianglePrimitives(v.mesh.triangles), pos, SphereTreeDef{2, 1.5, 0}));
    QVERIFY_THROWS_EXCEPTION(DefinitionError, SphereTree(trianglePrimitives(v.mesh.triangles, -1.0), pos));
    // An empty object is a valid (empty) tree.
    const SphereTree empty(trianglePrimitives({}), pos);
    QCOMPARE(empty.nodeCount(), 0);
}

QTEST_GUILESS_MAIN(TstSphereTree)
#include "tst_sphere_tree.moc"
