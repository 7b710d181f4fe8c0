// The collision world: only the pairs the interaction table names are tested,
// self-collision only for objects that ask, contacts as plain arrays that match
// brute force, broad-phase culling, and continuous pairs for needle edges.
#include "collision_fixtures.h"

#include <simcore/collision/brute_force.h>
#include <simcore/collision/collision_world.h>
#include <simcore/definition_error.h>
#include <simcore/tissue/vessel_builder.h>

#include <QtTest>

using namespace simcore;
using namespace collision_fixtures;

class TstCollisionWorld : public QObject {
    Q_OBJECT
private slots:
    void onlyNamedPairsAreTested();
    void broadPhaseSkipsDistantPairs();
    void continuousPairReportsEntry();
    void movedNodeListsGiveTheSameContacts();
    void badTablesAreRefused();
};

namespace {

struct Scene {
    BuiltVessel a, b;
    std::vector<Vec3> pa, pb, thread, tool;
    Mesh forceps;
};

Scene makeScene()
{
    Scene s;
    VesselDef d;
    d.rings = 16;
    d.nodesPerRing = 16;
    d.length_mm = 3.0;
    d.origin = {-3.05, 0, 0};
    s.a = buildVessel(d);
    d.origin = {3.05, 0, 0};
    d.axis = {-1, 0, 0};
    s.b = buildVessel(d);
    s.pa = s.a.mesh.restPositions;
    s.pb = s.b.mesh.restPositions;
    // A thread looping through both vessel ends across the gap, folded onto itself.
    for (int i = 0; i < 120; ++i) {
        const double u = i / 119.0 * 4 * std::numbers::pi;
        s.thread.push_back({0.9 * std::sin(u), 0.45 * std::cos(u), 0.35 * std::sin(0.5 * u)});
    }
    // Forceps lying across both vessels' tops (tip at +x end over vessel b).
    s.forceps = forcepsMesh(8, 0.2);
    for (const auto& p : s.forceps.rest) s.tool.push_back(p + Vec3(2.0, 0, 0.5));
    return s;
}

long bruteCount(const PrimitiveList& a, std::span<const Vec3> pa, const PrimitiveList& b, std::span<const Vec3> pb)
{
    std::vector<PairHit> h;
    brute::queryPairs(a, pa, b, pb, h);
    return static_cast<long>(h.size());
}

}  // namespace

void TstCollisionWorld::onlyNamedPairsAreTested()
{
    Scene s = makeScene();
    CollisionWorld w;
    const auto vesselA = trianglePrimitives(s.a.mesh.triangles), vesselB = trianglePrimitives(s.b.mesh.triangles);
    const auto thread = polylineCapsules(120, 0.02), jaws = trianglePrimitives(s.forceps.triangles);
    w.addObject({"vessel-a", vesselA, false, {}}, s.pa);
    w.addObject({"vessel-b", vesselB, false, {}}, s.pb);
    const int th = w.addObject({"thread", thread, true, {}}, s.thread);
    w.addObject({"forceps", jaws, false, {}}, s.tool);
    // A single-vessel lesson's table: vessel b is in the scene but named nowhere.
    w.addInteraction({"thread", "vessel-a", false});
    w.addInteraction({"forceps", "vessel-a", false});
    w.addInteraction({"thread", "forceps", false});
    QCOMPARE(w.pairs().size(), std::size_t(4));  // three named + thread's self pair
    QCOMPARE(w.pairs()[3].a, th);
    QCOMPARE(w.pairs()[3].b, th);

    for (int k = 0; k < 3; ++k) {
        for (int o = 0; o < w.objectCount(); ++o) w.setPositions(o, o == 0 ? s.pa : o == 1 ? s.pb : o == 2 ? s.thread : s.tool);
        const Contacts& c = w.step();
        // The arrays are parallel.
        for (auto n : {c.primitiveA.size(), c.primitiveB.size(), c.point.size(), c.normal.size(), c.depth.size(),
                       c.timeOfImpact.size(), c.entering.size()})
            QCOMPARE(n, c.size());
        long perPair[4] = {0, 0, 0, 0};
        for (std::size_t i = 0; i < c.size(); ++i) {
            ++perPair[c.pair[i]];
            QCOMPARE(c.timeOfImpact[i], 1.0);
            QVERIFY(c.depth[i] >= 0);
            QVERIFY(std::abs(c.normal[i].norm() - 1.0) < 1e-12);
        }
        QCOMPARE(perPair[0], bruteCount(thread, s.thread, vesselA, s.pa));
        QCOMPARE(perPair[1], bruteCount(jaws, s.tool, vesselA, s.pa));
        QCOMPARE(perPair[2], bruteCount(thread, s.thread, jaws, s.tool));
        std::vector<PairHit> self;
        brute::querySelf(thread, s.thread, self);
        QCOMPARE(perPair[3], static_cast<long>(self.size()));
        // The scene really has contacts everywhere, including the unnamed pairs.
        QVERIFY(perPair[0] > 0 && perPair[1] > 0 && perPair[3] > 0);
        QVERIFY(bruteCount(thread, s.thread, vesselB, s.pb) > 0);
        QVERIFY(bruteCount(jaws, s.tool, vesselB, s.pb) > 0);
        // Move everything a little for the next round.
        for (auto& p : s.thread) p += Vec3(0.01, 0.005, 0);
        for (auto& p : s.tool) p += Vec3(-0.05, 0, -0.02);
    }
}

void TstCollisionWorld::broadPhaseSkipsDistantPairs()
{
    Scene s = makeScene();
    CollisionWorld w;
    w.addObject({"vessel-a", trianglePrimitives(s.a.mesh.triangles), false, {}}, s.pa);
    const int tool = w.addObject({"forceps", trianglePrimitives(s.forceps.triangles), false, {}}, s.tool);
    w.addInteraction({"forceps", "vessel-a", false});
    w.step();
    QCOMPARE(w.pairsNarrowTested(), 1);
    for (auto& p : s.tool) p += Vec3(0, 0, 20);  // lifted out of the field
    w.setPositions(tool, s.tool);
    QCOMPARE(w.step().size(), std::size_t(0));
    QCOMPARE(w.pairsNarrowTested(), 0);
}

void TstCollisionWorld::continuousPairReportsEntry()
{
    VesselDef d;
    d.wallThickness_mm = 0.1;
    const BuiltVessel v = buildVessel(d);
    std::vector<Vec3> vessel = v.mesh.restPositions;
    // A needle as three edges, tip first, pointing down 0.03 mm above the vessel's top.
    std::vector<Vec3> needle{{-3.05, 0.013, 0.53}, {-3.05, 0.013, 0.58}, {-3.05, 0.013, 0.63}, {-3.05, 0.013, 0.68}};
    CollisionWorld w;
    const int vi = w.addObject({"vessel", trianglePrimitives(v.mesh.triangles), false, {}}, vessel);
    const int ni = w.addObject({"needle", polylineCapsules(4, 0.0), false, {}}, needle);
    w.addInteraction({"needle", "vessel", true});
    QCOMPARE(w.step().size(), std::size_t(0));
    for (auto& p : needle) p.z() -= 0.2;  // 200 mm/s over a 1 ms step
    w.setPositions(ni, needle);
    w.setPositions(vi, vessel);
    const Contacts& c = w.step();
    // Edge 0 (tip) enters the outer face and leaves through the lumen; edge 1 follows
    // its tail into the outer face. Times in order of the crossing heights.
    QVERIFY(c.size() >= 3);
    int entries = 0, exits = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
        const auto tag = v.mesh.triangleTags[c.primitiveB[i]];
        if (c.entering[i]) {
            QCOMPARE(tag, SurfaceTag::Outer);
            ++entries;
        } else {
            QCOMPARE(tag, SurfaceTag::Lumen);
            ++exits;
        }
        QVERIFY(c.timeOfImpact[i] > 0 && c.timeOfImpact[i] < 1);
    }
    QVERIFY(entries >= 2 && exits >= 1);
    // The tip's entry: where the edge 0 first touches, at the tip (0.03 mm of 0.2 mm).
    QCOMPARE(c.primitiveA[0], 0);
    QVERIFY(std::abs(c.timeOfImpact[0] - 0.15) < 0.01);
}

void TstCollisionWorld::movedNodeListsGiveTheSameContacts()
{
    // Two worlds over the same scene, one told the whole positions every step, one
    // only the nodes that moved (a local grab on the vessel, the needle pushed
    // through its wall, the thread sliding): the contacts agree field for field.
    VesselDef d;
    d.wallThickness_mm = 0.1;
    const BuiltVessel v = buildVessel(d);
    const auto& rest = v.mesh.restPositions;
    std::vector<Vec3> vessel = rest;
    std::vector<Vec3> needle{{-0.4, 0.013, 0.56}, {-0.4, 0.013, 0.61}, {-0.4, 0.013, 0.66}, {-0.4, 0.013, 0.71}};
    std::vector<Vec3> thread;
    for (int i = 0; i < 80; ++i) thread.push_back({-1.6 + 0.02 * i, 0.05 * std::sin(0.3 * i), 0.5 + 0.005 * std::cos(0.2 * i)});
    std::vector<std::int32_t> needleNodes{0, 1, 2, 3}, threadNodes(thread.size());
    for (std::size_t i = 0; i < thread.size(); ++i) threadNodes[i] = static_cast<std::int32_t>(i);
    CollisionWorld full, listed;
    for (CollisionWorld* w : {&full, &listed}) {
        w->addObject({"vessel", trianglePrimitives(v.mesh.triangles), false, {}}, vessel);
        w->addObject({"needle", polylineCapsules(4, 0.0), false, {}}, needle);
        w->addObject({"thread", polylineCapsules(80, 0.01), true, {}}, thread);
        w->addInteraction({"needle", "vessel", true});
        w->addInteraction({"thread", "vessel", false});
    }
    long swept = 0, discrete = 0;
    std::vector<std::int32_t> moved;
    for (int step = 0; step < 40; ++step) {
        // The grab lifts the wall under the thread and lets it sink back.
        const Vec3 shift(0, 0, 0.01 * (step < 20 ? 1 : -1));
        moved.clear();
        for (std::size_t i = 0; i < rest.size(); ++i) {
            const double q = (rest[i] - Vec3(-1.0, 0, 0.5)).squaredNorm() / (0.6 * 0.6);
            if (q >= 1) continue;
            vessel[i] += (1 - q) * (1 - q) * shift;
            moved.push_back(static_cast<std::int32_t>(i));
        }
        for (auto& p : needle) p.z() -= 0.02;  // 20 mm/s
        for (auto& p : thread) p.x() += 0.002;
        full.setPositions(0, vessel);
        full.setPositions(1, needle);
        full.setPositions(2, thread);
        listed.setPositions(0, vessel, moved);
        listed.setPositions(1, needle, needleNodes);
        listed.setPositions(2, thread, threadNodes);
        const Contacts& a = full.step();
        const Contacts& b = listed.step();
        QCOMPARE(b.size(), a.size());
        QVERIFY(a.pair == b.pair && a.primitiveA == b.primitiveA && a.primitiveB == b.primitiveB);
        QVERIFY(a.point == b.point && a.normal == b.normal && a.depth == b.depth);
        QVERIFY(a.timeOfImpact == b.timeOfImpact && a.entering == b.entering);
        for (std::size_t i = 0; i < a.size(); ++i) (a.pair[i] == 0 ? swept : discrete) += 1;
        QVERIFY(listed.tree(0).lastRefitCount() < listed.tree(0).nodeCount() / 2);
    }
    QVERIFY(swept >= 2 && discrete > 40);
    // An unlisted object keeps its tree; a bad index is refused.
    const std::int32_t bad[] = {static_cast<std::int32_t>(rest.size())};
    QVERIFY_THROWS_EXCEPTION(DefinitionError, listed.setPositions(0, vessel, bad));
}

void TstCollisionWorld::badTablesAreRefused()
{
    Scene s = makeScene();
    CollisionWorld w;
    w.addObject({"vessel-a", trianglePrimitives(s.a.mesh.triangles), false, {}}, s.pa);
    w.addObject({"thread", polylineCapsules(120, 0.02), false, {}}, s.thread);
    QVERIFY_THROWS_EXCEPTION(DefinitionError, w.addObject({"thread", polylineCapsules(120, 0.02), false, {}}, s.thread));
    QVERIFY_THROWS_EXCEPTION(DefinitionError, w.addInteraction({"thread", "vessel-b", false}));
    QVERIFY_THROWS_EXCEPTION(DefinitionError, w.addInteraction({"thread", "thread", false}));
    QVERIFY_THROWS_EXCEPTION(DefinitionError, w.addInteraction({"vessel-a", "thread", true}));
    w.addInteraction({"thread", "vessel-a", false});
    QVERIFY_THROWS_EXCEPTION(DefinitionError, w.addInteraction({"vessel-a", "thread", false}));
    QVERIFY_THROWS_EXCEPTION(DefinitionError, w.setPositions(0, s.thread));
}

QTEST_GUILESS_MAIN(TstCollisionWorld)
#include "tst_collision_world.moc"
