// Quasi-static solvers against closed forms and against a converged Newton
// reference (relative residual 1e-10) on a vessel grab; the paper's relaxation
// options (breadth-first order, distance limit, force cutoff, alpha bound);
// constraint changes, determinism and tearing.
#include "tissue_test_meshes.h"

#include <simcore/tissue/pcg_newton.h>
#include <simcore/tissue/relaxation.h>
#include <simcore/tissue/vessel_builder.h>

#include <QtTest>

#include <limits>

using namespace simcore;
using namespace tissue_test;

namespace {

const Vec3 kGravity(0, 0, -9810);

struct Grab {
    BuiltVessel vessel;
    std::vector<int> nodes, second;
    double delta = 0.05;  // mm
};

Grab smallVesselGrab()
{
    VesselDef d = defaultVesselDef();
    d.rings = 12;
    d.nodesPerRing = 12;
    d.length_mm = 3.0;
    d.clampStart = d.clampEnd = true;
    Grab g;
    g.vessel = buildVessel(d);
    const auto& L = g.vessel.layout;
    g.nodes = {L.node(0, 6, 0), L.node(0, 6, 1), L.node(0, 6, 11)};
    g.second = {L.node(0, 3, 3), L.node(0, 3, 4)};
    return g;
}

void hold(MassSpringState& s, const Grab& g, const std::vector<int>& nodes, const Vec3& dir)
{
    for (int a : nodes) {
        s.held[a] = 1;
        s.positions[a] = g.vessel.mesh.restPositions[a] + g.delta * dir;
    }
}

double maxDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double e = (a[i] - b[i]).norm();
        if (!std::isfinite(e)) return std::numeric_limits<double>::infinity();
        d = std::max(d, e);
    }
    return d;
}

MassSpringState reference(const Grab& g, bool withSecond, bool withFirst = true)
{
    MassSpringState s = restState(g.vessel.mesh);
    if (withFirst) hold(s, g, g.nodes, Vec3::UnitZ());
    if (withSecond) hold(s, g, g.second, -Vec3::UnitY());
    NewtonSolver newton(g.vessel.mesh, kGravity);
    const double rel = newton.solve(s, 1e-10, 50);
    if (!(rel <= 1e-10)) qFatal("reference did not converge: %g", rel);
    return s;
}

}  // namespace

class TstTissueQuasiStatic : public QObject {
    Q_OBJECT
private slots:
    void hangingChain_data();
    void hangingChain();
    void vesselGrabMatchesReference_data();
    void vesselGrabMatchesReference();
    void breadthFirstBeatsIndexOrder();
    void distanceLimitLeavesFarNodesAsleep();
    void forceCutoffStopsPropagation();
    void alphaBeyondTheBoundDiverges();
    void pcgFollowsConstraintChanges();
    void stepIsDeterministic();
    void predictorColumnsAreReusedExactly();
    void residualReuseKeepsArithmetic();
    void exactTangentMatchesReference();
    void cgStepUnitsSplitNewtonIterations();
    void stepTearsOverstretchedLinks();
    void stableSolveLeavesASaddle();
};

void TstTissueQuasiStatic::hangingChain_data()
{
    QTest::addColumn<QString>("solver");
    QTest::addColumn<int>("iterations");
    QTest::addColumn<double>("tolerance");  // mm
    QTest::newRow("newton-direct") << "newton-direct" << 10 << 1e-12;
    QTest::newRow("newton-pcg") << "newton-pcg" << 20 << 1e-12;
    QTest::newRow("relaxation") << "relaxation" << 3000 << 1e-9;
}

void TstTissueQuasiStatic::hangingChain()
{
    QFETCH(QString, solver);
    QFETCH(int, iterations);
    QFETCH(double, tolerance);
    const int n = 10;
    const double m = 1e-3, k = 1000.0, l0 = 0.5, g = 9810.0;
    const MassSpringTemplate t = tissue_test::hangingChain(n, m, k, l0);
    auto qs = makeQuasiStaticSolver(solver.toStdString(), t, kGravity);
    MassSpringState s = restState(t);
    qs->step(s, iterations);
    // Link s from the top carries the weight of the n - s + 1 nodes below it.
    double z = 0.0, worst = 0.0;
    for (int i = 1; i <= n; ++i) {
        z -= l0 + (n - i + 1) * m * g / k;
        worst = std::max(worst, std::abs(s.positions[i].z() - z) + std::hypot(s.positions[i].x(), s.positions[i].y()));
    }
    QVERIFY2(worst < tolerance, qPrintable(QString("worst %1 mm").arg(worst)));
}

void TstTissueQuasiStatic::vesselGrabMatchesReference_data()
{
    QTest::addColumn<QString>("solver");
    QTest::addColumn<int>("iterations");
    QTest::addColumn<double>("tolerance");  // max node error / delta
    QTest::newRow("newton-pcg") << "newton-pcg" << 12 << 1e-8;
    // The paper's relaxation converges, slowly: the wall's stiff radial links bound
    // alpha while bending is soft (the tracking benchmark measures the lag this causes).
    QTest::newRow("relaxation") << "relaxation" << 50000 << 1e-3;
}

void TstTissueQuasiStatic::vesselGrabMatchesReference()
{
    QFETCH(QString, solver);
    QFETCH(int, iterations);
    QFETCH(double, tolerance);
    const Grab g = smallVesselGrab();
    const MassSpringState ref = reference(g, false);
    auto qs = makeQuasiStaticSolver(solver.toStdString(), g.vessel.mesh, kGravity);
    if (auto* r = dynamic_cast<RelaxationSolver*>(qs.get())) r->def().alphaScale = 4.0;  // converges faster here than at the bound
    MassSpringState s = restState(g.vessel.mesh);
    hold(s, g, g.nodes, Vec3::UnitZ());
    const double start = maxDistance(s.positions, ref.positions) / g.delta;
    qs->step(s, iterations);
    const double err = maxDistance(s.positions, ref.positions) / g.delta;
    qInfo("%s: error %.3e of delta after %d iterations (start %.3f)", qPrintable(solver), err, iterations, start);
    QVERIFY(start > 0.3);
    QVERIFY2(err < tolerance, qPrintable(QString("error %1").arg(err)));
}

namespace {

// A chain of 30 nodes from node 0 (fixed) along -z, no gravity, its last node held
// 0.3 mm beyond rest: every link stretches by 0.01 mm. The index order runs from the
// clamp towards the pulled end, breadth-first from the pulled end towards the clamp.
struct PulledChain {
    MassSpringTemplate mesh = tissue_test::hangingChain(30, 1e-3, 1000.0, 0.5);
    MassSpringState start()
    {
        MassSpringState s = restState(mesh);
        s.held[30] = 1;
        s.positions[30].z() -= 0.3;
        return s;
    }
    MassSpringState converged()
    {
        MassSpringState s = start();
        for (int i = 0; i <= 30; ++i) s.positions[i].z() = -i * 0.51;
        return s;
    }
};

}  // namespace

void TstTissueQuasiStatic::breadthFirstBeatsIndexOrder()
{
    // The paper: visiting nodes breadth-first from the displaced ones converges faster.
    PulledChain c;
    const MassSpringState ref = c.converged();
    double err[2];
    for (int bfs = 0; bfs < 2; ++bfs) {
        RelaxationDef def;
        def.breadthFirst = bfs == 1;
        RelaxationSolver r(c.mesh, Vec3::Zero(), def);
        MassSpringState s = c.start();
        r.step(s, 5);
        err[bfs] = maxDistance(s.positions, ref.positions);
    }
    qInfo("max error after 5 sweeps: index order %.4f mm, breadth-first %.4f mm", err[0], err[1]);
    QVERIFY(err[1] < 0.9 * err[0]);  // measured 0.86
}

void TstTissueQuasiStatic::distanceLimitLeavesFarNodesAsleep()
{
    const Grab g = smallVesselGrab();
    RelaxationDef def;
    def.maxDistance_mm = 0.6;
    RelaxationSolver r(g.vessel.mesh, kGravity, def);
    MassSpringState s = restState(g.vessel.mesh);
    hold(s, g, g.nodes, Vec3::UnitZ());
    r.step(s, 200);
    int moved = 0, far = 0;
    for (std::size_t a = 0; a < s.positions.size(); ++a) {
        if (s.held[a] || g.vessel.mesh.fixed[a]) continue;
        double d = 1e9;
        for (int h : g.nodes) d = std::min(d, (g.vessel.mesh.restPositions[a] - g.vessel.mesh.restPositions[h]).norm());
        const bool changed = s.positions[a] != g.vessel.mesh.restPositions[a];
        if (d > def.maxDistance_mm) {
            ++far;
            QVERIFY(!changed);  // asleep: not even gravity moved it
        } else {
            moved += changed;
        }
    }
    QVERIFY(far > 0);
    QCOMPARE(moved + far + int(g.nodes.size()) + 2 * 2 * 12, int(s.positions.size()));
    QCOMPARE(int(r.activeNodes()), moved);
}

void TstTissueQuasiStatic::forceCutoffStopsPropagation()
{
    const Grab g = smallVesselGrab();
    RelaxationDef def;
    def.forceCutoff_uN = 1e30;  // nothing passes the sweep on beyond the first ring of neighbours
    RelaxationSolver r(g.vessel.mesh, kGravity, def);
    MassSpringState s = restState(g.vessel.mesh);
    hold(s, g, g.nodes, Vec3::UnitZ());
    r.step(s, 5);
    std::vector<int> neighbour(s.positions.size(), 0);
    for (const auto& l : g.vessel.mesh.links)
        for (int e = 0; e < 2; ++e)
            if (s.held[l[e]]) neighbour[l[1 - e]] = 1;
    int movedNeighbours = 0;
    for (std::size_t a = 0; a < s.positions.size(); ++a) {
        if (s.held[a]) continue;
        const bool changed = s.positions[a] != g.vessel.mesh.restPositions[a];
        if (neighbour[a]) movedNeighbours += changed;
        else QVERIFY(!changed);
    }
    QVERIFY(movedNeighbours > 0);
}

void TstTissueQuasiStatic::alphaBeyondTheBoundDiverges()
{
    // On the uniform chain every node has the same 3x3 block: alpha lambda_max = 2
    // x alphaScale... the update is stable below alphaScale 2 and diverges above.
    PulledChain c;
    const MassSpringState ref = c.converged();
    auto run = [&](double scale) {
        RelaxationDef def;
        def.alphaScale = scale;
        RelaxationSolver r(c.mesh, Vec3::Zero(), def);
        MassSpringState s = c.start();
        r.step(s, 3000);
        return maxDistance(s.positions, ref.positions);
    };
    const double at = run(1.0), below = run(1.8), above = run(2.3);
    qInfo("after 3000 sweeps: alphaScale 1: %.3e mm, 1.8: %.3e mm, 2.3: %.3e mm", at, below, above);
    QVERIFY(at < 1e-6);
    QVERIFY(below < 1e-6);
    QVERIFY(!(above < 1.0));  // diverged (or NaN)
}

void TstTissueQuasiStatic::pcgFollowsConstraintChanges()
{
    const Grab g = smallVesselGrab();
    PcgNewtonSolver pcg(g.vessel.mesh, kGravity);
    MassSpringState s = restState(g.vessel.mesh);
    hold(s, g, g.nodes, Vec3::UnitZ());
    pcg.step(s, 15);
    QVERIFY(maxDistance(s.positions, reference(g, false).positions) < 1e-8 * g.delta);
    hold(s, g, g.second, -Vec3::UnitY());  // grab more nodes: no refactorisation
    pcg.step(s, 15);
    QVERIFY(maxDistance(s.positions, reference(g, true).positions) < 1e-8 * g.delta);
    for (int a : g.nodes) s.held[a] = 0;   // release the first grab
    pcg.step(s, 15);
    QVERIFY(maxDistance(s.positions, reference(g, true, false).positions) < 1e-8 * g.delta);
}

void TstTissueQuasiStatic::stepIsDeterministic()
{
    const Grab g = smallVesselGrab();
    for (const char* name : {"newton-pcg", "relaxation"}) {
        std::vector<Vec3> out[2];
        for (int run = 0; run < 2; ++run) {
            auto qs = makeQuasiStaticSolver(name, g.vessel.mesh, kGravity);
            MassSpringState s = restState(g.vessel.mesh);
            for (int f = 1; f <= 5; ++f) {
                for (int a : g.nodes) {
                    s.held[a] = 1;
                    s.positions[a] = g.vessel.mesh.restPositions[a] + 0.01 * f * Vec3::UnitZ();
                }
                qs->step(s, 3);
            }
            out[run] = s.positions;
        }
        QVERIFY2(out[0] == out[1], name);  // bit-identical
    }
}

// A poke changes the held set every step. The predictor's columns K0^-1 e_j are kept per
// dof: a solver that reuses them must give bit for bit what one that recomputes
// every column gives, and solve only for dofs it never held before.
void TstTissueQuasiStatic::predictorColumnsAreReusedExactly()
{
    const Grab g = smallVesselGrab();
    PcgNewtonSolver cached(g.vessel.mesh, kGravity), fresh(g.vessel.mesh, kGravity);
    MassSpringState a = restState(g.vessel.mesh), b = a;
    const std::vector<int> pokes[3] = {g.nodes, g.second, {g.nodes[0], g.second[1]}};
    for (int f = 1; f <= 9; ++f) {
        for (MassSpringState* s : {&a, &b}) {
            std::fill(s->held.begin(), s->held.end(), 0);
            for (int n : pokes[f % 3]) {
                s->held[n] = 1;
                s->positions[n] = g.vessel.mesh.restPositions[n] + 0.005 * f * Vec3::UnitZ();
            }
        }
        fresh.dropCachedColumns();
        cached.step(a, 2);
        fresh.step(b, 2);
        QVERIFY2(a.positions == b.positions, qPrintable(QString("frame %1").arg(f)));
        QVERIFY(fresh.cachedColumns() == 3 * pokes[f % 3].size());
    }
    QCOMPARE(cached.cachedColumns(), std::size_t(3 * (g.nodes.size() + g.second.size())));
    QVERIFY(maxDistance(a.positions, g.vessel.mesh.restPositions) > 0.01);  // it did move
}

// Consecutive iterations start from the previous line search's residual instead of a
// new force pass: four iterations of one solver must equal, bit for bit, four solvers
// that each do one iteration from the same state (none of which has a residual to reuse).
void TstTissueQuasiStatic::residualReuseKeepsArithmetic()
{
    const Grab g = smallVesselGrab();
    MassSpringState a = restState(g.vessel.mesh);
    hold(a, g, g.nodes, Vec3::UnitZ());
    MassSpringState b = a;
    PcgNewtonSolver one(g.vessel.mesh, kGravity);
    one.prepare(a);
    for (int k = 0; k < 4; ++k) one.iterate(a);
    QVERIFY(one.reusedResiduals() >= 2);
    for (int k = 0; k < 4; ++k) {
        PcgNewtonSolver fresh(g.vessel.mesh, kGravity);
        if (k > 0) fresh.resetWarmStart(b);  // held nodes already placed: no predictor motion
        fresh.prepare(b);
        fresh.iterate(b);
        QCOMPARE(fresh.reusedResiduals(), 0L);
    }
    QVERIFY(a.positions == b.positions);
    // A changed state (an external force) must not reuse the residual.
    a.externalForces.assign(g.vessel.mesh.nodeCount(), Vec3::Zero());
    a.externalForces[g.second[0]] = Vec3(0, 0, 50);
    const long before = one.reusedResiduals();
    one.iterate(a);
    QCOMPARE(one.reusedResiduals(), before);
}

// Conjugate gradients on the exact tangent (opt-in) converge to the same equilibrium.
void TstTissueQuasiStatic::exactTangentMatchesReference()
{
    const Grab g = smallVesselGrab();
    const MassSpringState ref = reference(g, true);
    PcgNewtonDef def;
    def.exactTangent = true;
    PcgNewtonSolver pcg(g.vessel.mesh, kGravity, def);
    MassSpringState s = restState(g.vessel.mesh);
    hold(s, g, g.nodes, Vec3::UnitZ());
    hold(s, g, g.second, -Vec3::UnitY());
    pcg.step(s, 20);
    const double err = maxDistance(s.positions, ref.positions) / g.delta;
    qInfo("exact tangent: error %.3e of delta after 20 iterations", err);
    QVERIFY2(err < 1e-8, qPrintable(QString("error %1").arg(err)));
}

// PcgWorkUnit::CgStep: each unit is one CG step of the open Newton iteration, applied at
// once. Two units (cgIterations = 2) must give a whole Newton iteration bit for bit while
// its line search accepts the full step; a single unit must already lower the residual
// (the budgeted benchmark relies on a partial iteration being progress); fixed unit
// counts are deterministic and converge to the reference.
void TstTissueQuasiStatic::cgStepUnitsSplitNewtonIterations()
{
    const Grab g = smallVesselGrab();
    const MassSpringState ref = reference(g, false);
    PcgNewtonDef unitDef;
    unitDef.workUnit = PcgWorkUnit::CgStep;
    PcgNewtonSolver whole(g.vessel.mesh, kGravity), units(g.vessel.mesh, kGravity, unitDef);
    MassSpringState a = restState(g.vessel.mesh);
    hold(a, g, g.nodes, Vec3::UnitZ());
    MassSpringState b = a;
    whole.prepare(a);
    units.prepare(b);
    QVERIFY(a.positions == b.positions);
    const double r0 = units.model().residual(b).relative();
    units.iterate(b);
    const double r1 = units.model().residual(b).relative();
    qInfo("one CG unit: relative residual %.3e -> %.3e (x %.3f)", r0, r1, r1 / r0);
    QVERIFY2(r1 < 0.3 * r0, qPrintable(QString("%1 -> %2").arg(r0).arg(r1)));
    units.iterate(b);
    for (int k = 0; k < 2; ++k) whole.iterate(a);
    for (int k = 0; k < 3; ++k) units.iterate(b);  // closes the second, opens the third
    whole.iterate(a);
    units.iterate(b);
    QVERIFY(a.positions == b.positions);  // 3 iterations = 6 units
    for (int k = 0; k < 40; ++k) units.iterate(b);
    const double err = maxDistance(b.positions, ref.positions) / g.delta;
    qInfo("46 CG units: error %.3e of delta", err);
    QVERIFY2(err < 1e-8, qPrintable(QString("error %1").arg(err)));
    // Deterministic over frames with a fixed unit count, and a frame's predictor closes
    // the open iteration (an odd unit count leaves one open at every frame's end).
    std::vector<Vec3> out[2];
    for (int run = 0; run < 2; ++run) {
        PcgNewtonSolver qs(g.vessel.mesh, kGravity, unitDef);
        MassSpringState s = restState(g.vessel.mesh);
        for (int f = 1; f <= 5; ++f) {
            for (int n : g.nodes) {
                s.held[n] = 1;
                s.positions[n] = g.vessel.mesh.restPositions[n] + 0.01 * f * Vec3::UnitZ();
            }
            qs.step(s, 3);
        }
        out[run] = s.positions;
    }
    QVERIFY(out[0] == out[1]);
}

void TstTissueQuasiStatic::stepTearsOverstretchedLinks()
{
    MassSpringTemplate t = tissue_test::hangingChain(3, 1e-3, 1000.0, 0.5);
    PcgNewtonSolver pcg(t, Vec3::Zero());
    MassSpringState s = restState(t);
    s.held[3] = 1;
    s.positions[3].z() = -3.0;  // 1.5 mm of rest length stretched to 3 mm: 100 % strain
    pcg.step(s, 20);
    int tears = 0;
    for (const auto& e : pcg.events()) tears += e.kind == TissueEvent::Kind::Tear;
    QVERIFY(tears >= 1);
    QVERIFY(std::find(s.broken.begin(), s.broken.end(), 1) != s.broken.end());
}

// Two links of 0.5 mm between a fixed node and one held 0.8 mm below it, the middle
// node on the line: an equilibrium (no force at all by symmetry), but a saddle, since
// each compressed link pushes the node sideways once it leaves the line. The stable
// equilibria are the buckled ones, both links at rest length, 0.3 mm off the line.
void TstTissueQuasiStatic::stableSolveLeavesASaddle()
{
    const MassSpringTemplate t = tissue_test::hangingChain(2, 1e-3, 1000.0, 0.5);
    MassSpringState saddle = restState(t);
    saddle.held[2] = 1;
    saddle.positions[2].z() = -0.8;
    saddle.positions[1].z() = -0.4;
    NewtonSolver newton(t, Vec3::Zero());
    MassSpringState plain = saddle;
    QCOMPARE(newton.solve(plain, 1e-10, 50), 0.0);
    QVERIFY(plain.positions == saddle.positions);
    QCOMPARE(newton.negativePivots(plain), 2);  // both directions across the line

    MassSpringState s = saddle;
    const double rel = newton.solveStable(s, 1e-10, 50);
    const Vec3 p = s.positions[1];
    const double off = std::hypot(p.x(), p.y());
    qInfo("escapes %d, node %.12f %.12f %.12f, residual %.2g", newton.escapes(), p.x(), p.y(), p.z(), rel);
    QVERIFY(rel <= 1e-10);
    QCOMPARE(newton.escapes(), 1);
    QVERIFY2(std::abs(off - 0.3) < 1e-9, qPrintable(QString("off the line by %1 mm").arg(off)));
    QVERIFY(std::abs(p.z() + 0.4) < 1e-9);
    const double e = newton.model().potentialEnergy(s.positions, s.broken);
    QVERIFY2(e < 1e-15, qPrintable(QString("energy %1 nJ, 10 nJ at the saddle").arg(e)));
}

QTEST_GUILESS_MAIN(TstTissueQuasiStatic)
#include "tst_tissue_quasi_static.moc"
