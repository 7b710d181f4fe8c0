// Per-node external forces (MassSpringState::externalForces): a single node on a
// spring settles where k (l - l0) = |f| for every quasi-static solver and every
// dynamic integrator; a vessel pulled at a few nodes reaches the converged
// newton-direct state with every solver; the potential energy is consistent with
// the forces (its gradient is -f), and a badly sized array is refused.
#include "tissue_test_meshes.h"

#include <simcore/definition_error.h>
#include <simcore/tissue/dynamics.h>
#include <simcore/tissue/pcg_newton.h>
#include <simcore/tissue/relaxation.h>
#include <simcore/tissue/vessel_builder.h>

#include <QtTest>

#include <limits>

using namespace simcore;
using namespace tissue_test;

namespace {

const Vec3 kGravity(0, 0, -9810);

// Anchor (fixed) at the origin, one free node at (l0, 0, 0), a constant spring k.
struct SingleSpring {
    MassSpringTemplate mesh;
    double k = 1000.0;  // uN/mm
    double l0 = 0.5;    // mm
    double m = 1e-3;    // g
    double c = 1.0;     // g/s: axial damping ratio 0.5, lateral ~1 at the load below
    Vec3 f{30.0, 40.0, 120.0};  // uN, |f| = 130: the link turns by 77 degrees and stretches 0.13 mm

    SingleSpring()
    {
        mesh.laws = {law(k)};
        addNode(mesh, {0, 0, 0}, m, c, true);
        addNode(mesh, {l0, 0, 0}, m, c, false);
        addLink(mesh, 0, 1, 0);
    }
    // Equilibrium: the link points along f and carries |f|.
    Vec3 expected() const { return (l0 + f.norm() / k) * f.normalized(); }
    MassSpringState loaded() const
    {
        MassSpringState s = restState(mesh);
        s.externalForces.assign(mesh.nodeCount(), Vec3::Zero());
        s.externalForces[1] = f;
        return s;
    }
};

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

struct Pull {
    BuiltVessel vessel;
    std::vector<int> pulled;
    std::vector<int> held;
};

// Small vessel clamped at both ends; three outer nodes at mid-length pulled outward
// (radially, along +z) and, optionally, two outer nodes at a quarter held down.
Pull smallVesselPull(bool withHeld)
{
    VesselDef d = defaultVesselDef();
    d.rings = 12;
    d.nodesPerRing = 12;
    d.length_mm = 3.0;
    d.clampStart = d.clampEnd = true;
    Pull p;
    p.vessel = buildVessel(d);
    const auto& L = p.vessel.layout;
    p.pulled = {L.node(0, 6, 3), L.node(0, 6, 2), L.node(0, 6, 4)};  // k = 3: top of the ring (+z)
    if (withHeld) p.held = {L.node(0, 3, 9), L.node(0, 3, 10)};
    return p;
}

MassSpringState pulledState(const Pull& p, double force_uN)
{
    const auto& mesh = p.vessel.mesh;
    MassSpringState s = restState(mesh);
    s.externalForces.assign(mesh.nodeCount(), Vec3::Zero());
    for (int a : p.pulled) s.externalForces[a] = Vec3(0, 0, force_uN);
    for (int a : p.held) {
        s.held[a] = 1;
        s.positions[a] += Vec3(0, 0, -0.03);
    }
    return s;
}

constexpr double kPull_uN = 300.0;

}  // namespace

class TstTissueExternalForce : public QObject {
    Q_OBJECT
private slots:
    void singleNodeQuasiStatic_data();
    void singleNodeQuasiStatic();
    void singleNodeDynamics_data();
    void singleNodeDynamics();
    void potentialGradientIncludesExternal();
    void vesselPullMatchesNewtonDirect_data();
    void vesselPullMatchesNewtonDirect();
    void forcedNodesWakeTheRelaxation();
    void badlySizedArrayIsRefused();
};

void TstTissueExternalForce::singleNodeQuasiStatic_data()
{
    QTest::addColumn<QString>("solver");
    QTest::addColumn<int>("iterations");
    QTest::newRow("newton-direct") << "newton-direct" << 30;
    QTest::newRow("newton-pcg") << "newton-pcg" << 60;
    QTest::newRow("relaxation") << "relaxation" << 3000;
}

void TstTissueExternalForce::singleNodeQuasiStatic()
{
    QFETCH(QString, solver);
    QFETCH(int, iterations);
    const SingleSpring sp;
    auto qs = makeQuasiStaticSolver(solver.toStdString(), sp.mesh, Vec3::Zero());
    MassSpringState s = sp.loaded();
    // Several frames, as in the simulation (the relaxation re-evaluates alpha per frame).
    for (int frame = 0; frame < 5; ++frame) qs->step(s, iterations);
    const Vec3 x = s.positions[1];
    const double stretch = x.norm() - sp.l0;
    const double forceError = std::abs(sp.k * stretch - sp.f.norm()) / sp.f.norm();
    const double positionError = (x - sp.expected()).norm() / (sp.f.norm() / sp.k);
    QVERIFY2(forceError < 1e-9, qPrintable(QString("k dl vs |f|: relative %1").arg(forceError)));
    QVERIFY2(positionError < 1e-9, qPrintable(QString("position error %1 of the stretch").arg(positionError)));
}

void TstTissueExternalForce::singleNodeDynamics_data()
{
    QTest::addColumn<int>("integrator");
    QTest::addColumn<double>("dt");
    QTest::addColumn<double>("seconds");
    QTest::newRow("forward-euler") << int(Integrator::ForwardEuler) << 1e-4 << 0.3;
    QTest::newRow("symplectic-euler") << int(Integrator::SymplecticEuler) << 1e-4 << 0.3;
    QTest::newRow("rk2") << int(Integrator::Rk2) << 1e-4 << 0.3;
    QTest::newRow("rk4") << int(Integrator::Rk4) << 1e-4 << 0.3;
    QTest::newRow("implicit-euler") << int(Integrator::ImplicitEuler) << 1e-3 << 0.5;
}

void TstTissueExternalForce::singleNodeDynamics()
{
    QFETCH(int, integrator);
    QFETCH(double, dt);
    QFETCH(double, seconds);
    const SingleSpring sp;
    DynamicsDef def;
    def.integrator = static_cast<Integrator>(integrator);
    def.dt_s = dt;
    def.gravity_mm_per_s2 = Vec3::Zero();
    def.newtonIterations = 30;
    def.newtonTolerance = 1e-14;
    // The guard stays on: with the external force missing from the potential energy,
    // the work it does would look like an energy jump and the steps would be rejected.
    // Forward Euler is the exception: from rest its first step gains kinetic energy
    // before the position moves (x advances with the old v = 0), which the guard rejects
    // whatever the force.
    def.guard = def.integrator != Integrator::ForwardEuler;
    DynamicsSolver dyn(sp.mesh, def);
    MassSpringState s = sp.loaded();
    int guardEvents = 0;
    const int steps = static_cast<int>(std::lround(seconds / dt));
    for (int k = 0; k < steps; ++k) {
        dyn.step(s);
        for (const auto& e : dyn.events())
            if (e.kind == TissueEvent::Kind::StepRetried || e.kind == TissueEvent::Kind::StepFailed) ++guardEvents;
    }
    QCOMPARE(guardEvents, 0);
    const Vec3 x = s.positions[1];
    const double forceError = std::abs(sp.k * (x.norm() - sp.l0) - sp.f.norm()) / sp.f.norm();
    const double positionError = (x - sp.expected()).norm() / (sp.f.norm() / sp.k);
    QVERIFY2(forceError < 1e-9, qPrintable(QString("k dl vs |f|: relative %1").arg(forceError)));
    QVERIFY2(positionError < 1e-9, qPrintable(QString("position error %1 of the stretch").arg(positionError)));
}

void TstTissueExternalForce::potentialGradientIncludesExternal()
{
    const MassSpringTemplate t = prismStrip(3, 0.0);
    const ForceModel fm(t, kGravity);
    MassSpringState s = restState(t);
    s.externalForces.assign(t.nodeCount(), Vec3::Zero());
    for (std::size_t a = 0; a < t.nodeCount(); ++a) {
        s.positions[a] += Vec3(0.01 * a, -0.02, 0.03 * std::cos(double(a)));
        s.externalForces[a] = Vec3(5.0 * a, -7.0, 11.0 - a);
    }
    std::vector<Vec3> f;
    fm.forces(s.positions, s.broken, f, s.externalForces);
    const double h = 1e-6;
    double worst = 0.0, scale = 0.0;
    for (std::size_t a = 0; a < t.nodeCount(); ++a)
        for (int r = 0; r < 3; ++r) {
            std::vector<Vec3> xp = s.positions, xm = s.positions;
            xp[a][r] += h;
            xm[a][r] -= h;
            const double grad = (fm.potentialEnergy(xp, s.broken, s.externalForces)
                                 - fm.potentialEnergy(xm, s.broken, s.externalForces))
                                / (2 * h);
            worst = std::max(worst, std::abs(grad + f[a][r]));
            scale = std::max(scale, std::abs(f[a][r]));
        }
    QVERIFY2(worst < 1e-6 * scale, qPrintable(QString("gradient error %1 of %2 uN").arg(worst).arg(scale)));
    // Without the external forces the energy gradient would be off by exactly f_ext.
    std::vector<Vec3> f0;
    fm.forces(s.positions, s.broken, f0);
    QVERIFY((f[4] - f0[4] - s.externalForces[4]).norm() < 1e-9 * scale);
}

void TstTissueExternalForce::vesselPullMatchesNewtonDirect_data()
{
    QTest::addColumn<QString>("solver");
    QTest::addColumn<bool>("withHeld");
    QTest::addColumn<int>("iterations");
    QTest::addColumn<double>("tolerance");  // max node error / max displacement of the reference
    QTest::newRow("newton-pcg") << "newton-pcg" << false << 60 << 1e-8;
    QTest::newRow("newton-pcg, held too") << "newton-pcg" << true << 60 << 1e-8;
    QTest::newRow("relaxation") << "relaxation" << false << 20000 << 1e-3;
    QTest::newRow("relaxation, held too") << "relaxation" << true << 20000 << 1e-3;
    QTest::newRow("implicit-euler") << "implicit-euler" << false << 40 << 1e-8;
}

void TstTissueExternalForce::vesselPullMatchesNewtonDirect()
{
    QFETCH(QString, solver);
    QFETCH(bool, withHeld);
    QFETCH(int, iterations);
    QFETCH(double, tolerance);
    const Pull p = smallVesselPull(withHeld);
    const auto& mesh = p.vessel.mesh;

    MassSpringState ref = pulledState(p, kPull_uN);
    NewtonSolver newton(mesh, kGravity);
    const double rel = newton.solve(ref, 1e-10, 60);
    QVERIFY2(rel <= 1e-10, qPrintable(QString("reference residual %1").arg(rel)));
    const double moved = maxDistance(ref.positions, mesh.restPositions);
    // The pull must deform the wall noticeably, or the comparison means nothing.
    QVERIFY2(moved > 0.02 && moved < 0.2, qPrintable(QString("reference moved %1 mm").arg(moved)));
    MassSpringState free = pulledState(p, 0.0);
    newton.solve(free, 1e-10, 60);
    QVERIFY(maxDistance(ref.positions, free.positions) > 0.5 * moved);  // the pull, not gravity, moved it

    MassSpringState s = pulledState(p, kPull_uN);
    if (solver == "implicit-euler") {
        // Implicit Euler with a step far beyond the slowest period (M + hC + h^2 K ~ h^2 K)
        // settles on the static equilibrium in a few steps.
        DynamicsDef def;
        def.integrator = Integrator::ImplicitEuler;
        def.dt_s = 1.0;
        def.gravity_mm_per_s2 = kGravity;
        def.newtonIterations = 20;
        DynamicsSolver dyn(mesh, def);
        for (int k = 0; k < iterations; ++k) dyn.step(s);
    } else {
        auto qs = makeQuasiStaticSolver(solver.toStdString(), mesh, kGravity);
        if (auto* r = dynamic_cast<RelaxationSolver*>(qs.get())) r->def().alphaScale = 1.9;
        qs->step(s, iterations);
    }
    const double err = maxDistance(s.positions, ref.positions) / moved;
    QVERIFY2(err < tolerance, qPrintable(QString("%1: max error %2 of the displacement (%3 mm), residual %4")
                                             .arg(solver)
                                             .arg(err)
                                             .arg(moved)
                                             .arg(newton.model().residual(s).relative())));
}

void TstTissueExternalForce::forcedNodesWakeTheRelaxation()
{
    // Nothing held, a distance limit: the pulled nodes are the sources, so they and
    // their neighbourhood move while nodes beyond the limit stay asleep.
    const Pull p = smallVesselPull(false);
    const auto& mesh = p.vessel.mesh;
    RelaxationSolver relax(mesh, Vec3::Zero(), {.alphaScale = 1.0, .maxDistance_mm = 0.6});
    MassSpringState s = pulledState(p, kPull_uN);
    relax.step(s, 200);
    QVERIFY(relax.activeNodes() > p.pulled.size());
    QVERIFY(relax.activeNodes() < mesh.nodeCount() / 2);
    for (int a : p.pulled) QVERIFY((s.positions[a] - mesh.restPositions[a]).z() > 1e-3);
    int still = 0;
    for (std::size_t a = 0; a < mesh.nodeCount(); ++a) {
        double nearest = std::numeric_limits<double>::infinity();
        for (int b : p.pulled) nearest = std::min(nearest, (mesh.restPositions[a] - mesh.restPositions[b]).norm());
        if (nearest > 0.6) {
            QCOMPARE(s.positions[a], mesh.restPositions[a]);
            ++still;
        }
    }
    QVERIFY(still > 0);
}

void TstTissueExternalForce::badlySizedArrayIsRefused()
{
    const SingleSpring sp;
    MassSpringState s = sp.loaded();
    s.externalForces.pop_back();
    for (const char* name : {"newton-direct", "newton-pcg", "relaxation"}) {
        auto qs = makeQuasiStaticSolver(name, sp.mesh, Vec3::Zero());
        QVERIFY_THROWS_EXCEPTION(DefinitionError, qs->step(s, 1));
    }
    DynamicsSolver dyn(sp.mesh, DynamicsDef{});
    QVERIFY_THROWS_EXCEPTION(DefinitionError, dyn.step(s));
    s.externalForces.assign(sp.mesh.nodeCount(), Vec3(0, std::numeric_limits<double>::quiet_NaN(), 0));
    QVERIFY_THROWS_EXCEPTION(DefinitionError, makeQuasiStaticSolver("newton-pcg", sp.mesh, Vec3::Zero())->step(s, 1));
}

QTEST_GUILESS_MAIN(TstTissueExternalForce)
#include "tst_tissue_external_force.moc"
