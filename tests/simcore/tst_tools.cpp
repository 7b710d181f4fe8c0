// Tool geometry and the grasp, poke and cut functions, against brute force.
#include <simcore/definition_error.h>
#include <simcore/tools/tool_actions.h>

#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace simcore;

namespace {

Pose somePose()
{
    Pose p;
    p.position_mm = Vec3(1.0, -2.0, 0.5);
    p.orientation = Quat(Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()));
    return p;
}

std::vector<Vec3> cloudAround(const ToolDef& d, const Pose& pose, int n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(-1.3 * d.jawLength_mm, 0.3 * d.jawLength_mm), uy(-d.jawWidth_mm, d.jawWidth_mm),
        uz(-0.8 * d.jawLength_mm, 0.8 * d.jawLength_mm);
    std::vector<Vec3> pts;
    for (int i = 0; i < n; ++i) pts.push_back(toSceneFrame(pose, Vec3(ux(rng), uy(rng), uz(rng))));
    return pts;
}

// Region between the jaws without margin, from angles rather than face normals.
bool betweenByAngle(const ToolDef& d, double opening, const Vec3& p)
{
    const double a = 0.5 * opening * d.maxOpening_deg * std::numbers::pi / 180.0;
    const Vec3 q = p + Vec3(d.jawLength_mm, 0, 0);
    return q.x() >= 0 && q.x() <= d.jawLength_mm * std::cos(a) && std::abs(q.y()) <= 0.5 * d.jawWidth_mm &&
           std::abs(q.z()) <= q.x() * std::tan(a);
}

// Brute-force crossing: walk the segment, bisect the sign change of y, and test
// the crossing against the sheared sector with 2-D cross products.
bool bruteForceCut(const ToolDef& d, const Pose& pose, double before, double after, const Vec3& a0, const Vec3& b0)
{
    const Vec3 a = toToolFrame(pose, a0), b = toToolFrame(pose, b0);
    constexpr int N = 400;
    for (int i = 0; i < N; ++i) {
        double lo = double(i) / N, hi = double(i + 1) / N;
        const Vec3 pl = a + lo * (b - a), ph = a + hi * (b - a);
        if ((pl.y() > 0) == (ph.y() > 0)) continue;
        for (int k = 0; k < 80; ++k) {
            const double mid = 0.5 * (lo + hi);
            const Vec3 pm = a + mid * (b - a);
            ((pm.y() > 0) == (pl.y() > 0) ? lo : hi) = mid;
        }
        const Vec3 x = a + 0.5 * (lo + hi) * (b - a);
        const double qx = x.x() + d.jawLength_mm, qz = std::abs(x.z());
        if (qx * qx + qz * qz > d.jawLength_mm * d.jawLength_mm) return false;
        const double a1 = 0.5 * after * d.maxOpening_deg * std::numbers::pi / 180.0;
        const double a2 = 0.5 * before * d.maxOpening_deg * std::numbers::pi / 180.0;
        // cross(e(a1), q) >= 0 and cross(e(a2), q) <= 0, e(t) = (cos t, sin t)
        return std::cos(a1) * qz - std::sin(a1) * qx >= 0 && std::cos(a2) * qz - std::sin(a2) * qx <= 0 && qx > 0;
    }
    return false;
}

}  // namespace

class TstTools : public QObject {
    Q_OBJECT
private slots:
    void defaultsAreValid();
    void partsAreClosedBoxesAtTheJaws();
    void graspSelectsExactlyTheNodesBetweenTheJaws();
    void graspedNodesFollowTheJawContactPoint();
    void threadPointIsTheNearestToTheTip();
    void pokePushesNodesOutOfTheJaws();
    void cutMatchesBruteForceCrossing();
};

void TstTools::defaultsAreValid()
{
    for (ToolKind k : {ToolKind::Forceps, ToolKind::NeedleHolder, ToolKind::MicroScissors}) validate(defaultToolDef(k));
    ToolDef d;
    d.jawLength_mm = 0;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, validate(d));
    d = {};
    d.graspClosure = 1.0;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, validate(d));
}

void TstTools::partsAreClosedBoxesAtTheJaws()
{
    const ToolDef d = defaultForcepsDef();
    for (double opening : {0.0, 0.5, 1.0}) {
        const auto parts = toolParts(d, opening);
        QCOMPARE(parts.size(), std::size_t(3));
        for (const ToolPart& p : parts) {
            QCOMPARE(p.triangles.size(), std::size_t(12));
            // Closed and outward: the divergence theorem gives the box volume as
            // a positive sum of signed tetrahedra.
            double vol = 0;
            for (const auto& t : p.triangles)
                vol += p.vertices[std::size_t(t[0])].dot(p.vertices[std::size_t(t[1])].cross(p.vertices[std::size_t(t[2])])) / 6.0;
            const double expected = p.role == ToolPart::Role::Shaft ? d.shaftLength_mm * d.shaftWidth_mm * d.shaftWidth_mm
                                                                    : d.jawLength_mm * d.jawWidth_mm * d.jawThickness_mm;
            QVERIFY2(std::abs(vol - expected) < 1e-9 * expected, qPrintable(QString::number(vol)));
        }
        // Jaw tips: at the origin when closed, symmetric about the x-y plane when open.
        const JawFrame up = jawFrame(d, opening, true), lo = jawFrame(d, opening, false);
        QVERIFY(std::abs(up.tip().z() + lo.tip().z()) < 1e-12);
        if (opening == 0.0) QVERIFY(up.tip().norm() < 1e-12);
        const double gap = up.tip().z() - lo.tip().z();
        QVERIFY(std::abs(gap - 2 * d.jawLength_mm * std::sin(jawHalfAngle_rad(d, opening))) < 1e-12);
    }
}

void TstTools::graspSelectsExactlyTheNodesBetweenTheJaws()
{
    ToolDef d = defaultForcepsDef();
    d.graspMargin_mm = 0.0;
    const Pose pose = somePose();
    const auto pts = cloudAround(d, pose, 20000, 3);
    const double opening = 0.2;
    const auto g = selectGraspNodes(d, pose, opening, pts);
    std::vector<std::int32_t> expected;
    for (std::size_t i = 0; i < pts.size(); ++i)
        if (betweenByAngle(d, opening, toToolFrame(pose, pts[i]))) expected.push_back(std::int32_t(i));
    QVERIFY(expected.size() > 20);
    QCOMPARE(g.size(), expected.size());
    for (std::size_t i = 0; i < g.size(); ++i) QCOMPARE(g[i].node, expected[i]);
}

void TstTools::graspedNodesFollowTheJawContactPoint()
{
    const ToolDef d = defaultForcepsDef();
    Pose pose = somePose();
    auto pts = cloudAround(d, pose, 5000, 5);
    const auto original = pts;
    GraspLatch latch;
    QCOMPARE(latch.update(d, 1.0), GraspLatch::Edge::None);
    QCOMPARE(latch.update(d, 0.2), GraspLatch::Edge::Grasp);
    const auto grasped = selectGraspNodes(d, pose, 0.2, pts);
    QVERIFY(grasped.size() > 5);
    // The forceps closes and moves along a curve, turning; a constraint holds
    // each grasped node at its contact point.
    double worst = 0;
    for (int k = 1; k <= 200; ++k) {
        const double s = k / 200.0;
        pose.position_mm = somePose().position_mm + Vec3(3 * s, std::sin(6 * s), -s * s);
        pose.orientation = somePose().orientation * Quat(Eigen::AngleAxisd(1.5 * s, Vec3(0.2, 1, 0).normalized()));
        const double opening = 0.2 * (1 - s);
        QCOMPARE(latch.update(d, opening), GraspLatch::Edge::None);
        for (const GraspedNode& g : grasped) pts[std::size_t(g.node)] = heldPosition(pose, g);
        // The contact point as seen from the jaw: on the upper jaw's inner face
        // once closed, at the same place along and across the jaw.
        const JawFrame up = jawFrame(d, 0.0, true);
        for (const GraspedNode& g : grasped) {
            const Vec3 q = g.contact_tool - up.hinge;
            const Vec3 onJaw = toSceneFrame(pose, up.hinge + q.dot(up.along) * up.along + q.dot(up.across) * up.across);
            worst = std::max(worst, (pts[std::size_t(g.node)] - onJaw).norm());
        }
    }
    QVERIFY2(worst < 1e-3, qPrintable(QString::number(worst)));
    // Release frees them: the latch opens, and nodes are no longer driven.
    QCOMPARE(latch.update(d, 0.6), GraspLatch::Edge::Release);
    std::size_t untouched = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) untouched += pts[i] == original[i];
    QCOMPARE(untouched, pts.size() - grasped.size());
}

void TstTools::threadPointIsTheNearestToTheTip()
{
    const ToolDef d = defaultNeedleHolderDef();
    const Pose pose = somePose();
    std::mt19937 rng(9);
    std::normal_distribution<double> step(0.0, 0.25);
    int found = 0;
    for (int trial = 0; trial < 40; ++trial) {
        std::vector<Vec3> line;
        Vec3 p(-2.5, step(rng), step(rng));
        for (int i = 0; i < 30; ++i) {
            line.push_back(toSceneFrame(pose, p));
            p += Vec3(0.12, step(rng) * 0.4, step(rng) * 0.4);
        }
        const auto g = selectThreadPoint(d, pose, 0.3, line);
        // Brute force: dense samples along the polyline.
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i + 1 < line.size(); ++i)
            for (int k = 0; k <= 400; ++k) {
                const Vec3 x = toToolFrame(pose, line[i] + (k / 400.0) * (line[i + 1] - line[i]));
                if (betweenJaws(d, 0.3, x)) best = std::min(best, x.norm());
            }
        QCOMPARE(g.has_value(), std::isfinite(best));
        if (!g) continue;
        ++found;
        const double dist = toToolFrame(pose, g->point).norm();
        // On or inside the region (the clipped point may sit on a face, to rounding).
        ToolDef loose = d;
        loose.graspMargin_mm += 1e-9;
        loose.jawWidth_mm += 2e-9;
        QVERIFY(betweenJaws(loose, 0.3, toToolFrame(pose, g->point) + Vec3(-1e-10, 0, 0)));
        QVERIFY2(dist <= best + 1e-12 && dist > best - 0.12 / 400 - 1e-9, qPrintable(QString("%1 vs %2").arg(dist).arg(best)));
    }
    QVERIFY(found > 5);
}

void TstTools::pokePushesNodesOutOfTheJaws()
{
    const ToolDef d = defaultForcepsDef();
    const Pose pose = somePose();
    for (double opening : {1.0, 0.0}) {
        const auto pts = cloudAround(d, pose, 20000, 13);
        const auto poked = pokeNodes(d, pose, opening, pts);
        QVERIFY(poked.size() > 10);
        const JawFrame jaws[2] = {jawFrame(d, opening, true), jawFrame(d, opening, false)};
        std::vector<bool> moved(pts.size(), false);
        for (const PokedNode& p : poked) {
            moved[std::size_t(p.node)] = true;
            const Vec3 after = toToolFrame(pose, p.position);
            for (const JawFrame& j : jaws) QVERIFY(jawPenetration(j, after) < 1e-9);
            // Pushed the shortest way out when only one jaw was entered.
            const Vec3 before = toToolFrame(pose, pts[std::size_t(p.node)]);
            const double d0 = jawPenetration(jaws[0], before), d1 = jawPenetration(jaws[1], before);
            if ((d0 > 0) != (d1 > 0) && opening == 1.0)
                QVERIFY(std::abs((after - before).norm() - std::max(d0, d1)) < 1e-9);
        }
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const Vec3 q = toToolFrame(pose, pts[i]);
            const bool inside = jawPenetration(jaws[0], q) > 0 || jawPenetration(jaws[1], q) > 0;
            QCOMPARE(bool(moved[i]), inside);
        }
    }
}

void TstTools::cutMatchesBruteForceCrossing()
{
    const ToolDef d = defaultMicroScissorsDef();
    const Pose pose = somePose();
    std::mt19937 rng(21);
    const auto nodes = cloudAround(d, pose, 3000, 17);
    std::uniform_int_distribution<int> pick(0, int(nodes.size()) - 1);
    std::vector<std::array<std::int32_t, 2>> links;
    for (int i = 0; i < 20000; ++i) {
        const int a = pick(rng);
        int b = pick(rng);
        if (a == b) continue;
        // Short links like a mesh's, so the test sees many near misses.
        if ((nodes[std::size_t(a)] - nodes[std::size_t(b)]).norm() > 1.5) continue;
        links.push_back({a, b});
    }
    QVERIFY(links.size() > 1000);
    for (auto [before, after] : {std::pair{1.0, 0.0}, std::pair{0.8, 0.4}, std::pair{0.3, 0.0}}) {
        const auto cut = cutSegments(d, pose, before, after, nodes, links);
        std::vector<std::int32_t> expected;
        for (std::size_t s = 0; s < links.size(); ++s)
            if (bruteForceCut(d, pose, before, after, nodes[std::size_t(links[s][0])], nodes[std::size_t(links[s][1])]))
                expected.push_back(std::int32_t(s));
        QVERIFY(expected.size() > 20);
        QCOMPARE(cut, expected);
    }
    // Opening blades cut nothing.
    QVERIFY(cutSegments(d, pose, 0.2, 0.9, nodes, links).empty());
    // A thread straight across the closing blades is cut in exactly one segment.
    std::vector<Vec3> thread;
    for (int i = 0; i <= 20; ++i) thread.push_back(toSceneFrame(pose, Vec3(-1.0, -1.0 + 0.1 * i + 0.013, 0.05)));
    const auto tc = cutPolyline(d, pose, 1.0, 0.0, thread);
    QCOMPARE(tc.size(), std::size_t(1));
    QCOMPARE(tc[0], 9);  // y changes sign between points 9 and 10
}

QTEST_GUILESS_MAIN(TstTools)
#include "tst_tools.moc"
