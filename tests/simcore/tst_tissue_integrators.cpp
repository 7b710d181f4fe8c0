// Dynamic integrators: observed order of accuracy by step halving, measured
// stability limits against theory, the Gershgorin step limit and the stability
// guard, and the damped settling of a hanging chain to its closed-form equilibrium.
#include "tissue_test_meshes.h"

#include <simcore/tissue/dynamics.h>

#include <Eigen/Dense>
#include <QtTest>

#include <numbers>

using namespace simcore;
using namespace tissue_test;

class TstTissueIntegrators : public QObject {
    Q_OBJECT
private slots:
    void observedOrder_data();
    void observedOrder();
    void stabilityLimit_data();
    void stabilityLimit();
    void undampedAmplificationMatchesTheory_data();
    void undampedAmplificationMatchesTheory();
    void gershgorinLimitKeepsExplicitStepsStable();
    void guardRollsBackAndRetries();
    void guardGivesUpAndRestores();
    void dampedChainSettlesToEquilibrium();
};

namespace {

DynamicsDef plainDef(Integrator in, double dt)
{
    DynamicsDef d;
    d.integrator = in;
    d.dt_s = dt;
    d.gravity_mm_per_s2 = Vec3(0, 0, -9810);
    d.limitStepByGershgorin = false;
    d.guard = false;
    d.newtonIterations = 30;
    d.newtonTolerance = 1e-14;
    return d;
}

// Integrates the prism strip from a deformed start to time T with step dt.
MassSpringState integrate(Integrator in, double dt, double T)
{
    static const MassSpringTemplate t = prismStrip(3, 2e-3);
    DynamicsSolver solver(t, plainDef(in, dt));
    MassSpringState s = restState(t);
    for (std::size_t a = 0; a < t.nodeCount(); ++a)
        if (!t.fixed[a]) s.positions[a] += Vec3(0.02 * a, -0.03, 0.05 * std::sin(double(a)));
    const int steps = static_cast<int>(std::lround(T / dt));
    for (int k = 0; k < steps; ++k) solver.step(s);
    return s;
}

double distance(const MassSpringState& a, const MassSpringState& b)
{
    double d = 0.0;
    for (std::size_t i = 0; i < a.positions.size(); ++i) {
        d += (a.positions[i] - b.positions[i]).squaredNorm();
        d += 1e-4 * (a.velocities[i] - b.velocities[i]).squaredNorm();  // velocities in mm per 10 ms
    }
    return std::sqrt(d);
}

// One free node on a spring to a fixed node, along x: omega = sqrt(k / m).
MassSpringTemplate oscillator(double k, double m)
{
    MassSpringTemplate t;
    t.laws = {law(k)};
    addNode(t, {0, 0, 0}, 1.0, 0.0, true);
    addNode(t, {1, 0, 0}, m, 0.0, false);
    addLink(t, 0, 1, 0);
    return t;
}

// Largest |x - rest| over the steps, relative to the initial amplitude.
double growth(Integrator in, double omegaDt, int steps)
{
    const double k = 400.0, m = 1.0;
    const MassSpringTemplate t = oscillator(k, m);
    DynamicsDef d = plainDef(in, omegaDt / std::sqrt(k / m));
    d.gravity_mm_per_s2.setZero();
    DynamicsSolver solver(t, d);
    MassSpringState s = restState(t);
    s.positions[1].x() += 1e-3;
    double worst = 0.0;
    for (int i = 0; i < steps; ++i) {
        solver.step(s);
        worst = std::max(worst, std::abs(s.positions[1].x() - 1.0) / 1e-3);
        if (worst > 1e3) break;
    }
    return worst;
}

// sqrt(lambda_max(M^-1 K)) at rest, dense.
double omegaMax(const MassSpringTemplate& t)
{
    const ForceModel fm(t, Vec3::Zero());
    const MassSpringState s = restState(t);
    std::vector<int> dof;
    const int n = freeDofMap(t, s, dof);
    const Eigen::MatrixXd k = Eigen::MatrixXd(fm.stiffness(s.positions, s.broken, dof, n, false));
    Eigen::VectorXd w(3 * n);
    for (std::size_t a = 0; a < t.nodeCount(); ++a)
        if (dof[a] >= 0) w.segment<3>(3 * dof[a]).setConstant(1.0 / std::sqrt(t.masses[a]));
    const Eigen::MatrixXd a = w.asDiagonal() * k * w.asDiagonal();
    return std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues().maxCoeff());
}

}  // namespace

void TstTissueIntegrators::observedOrder_data()
{
    QTest::addColumn<int>("integrator");
    QTest::addColumn<double>("dt");
    QTest::addColumn<double>("order");
    // omega_max of the strip is ~2.5e3 rad/s: steps well inside every stability region.
    QTest::newRow("forward Euler") << int(Integrator::ForwardEuler) << 5e-6 << 1.0;
    QTest::newRow("RK2 midpoint") << int(Integrator::Rk2) << 4e-5 << 2.0;
    QTest::newRow("RK4") << int(Integrator::Rk4) << 1.6e-4 << 4.0;
    QTest::newRow("implicit Euler") << int(Integrator::ImplicitEuler) << 5e-6 << 1.0;
}

void TstTissueIntegrators::observedOrder()
{
    QFETCH(int, integrator);
    QFETCH(double, dt);
    QFETCH(double, order);
    const auto in = static_cast<Integrator>(integrator);
    const double T = 0.0064;
    const MassSpringState a = integrate(in, dt, T);
    const MassSpringState b = integrate(in, dt / 2, T);
    const MassSpringState c = integrate(in, dt / 4, T);
    const double p = std::log2(distance(a, b) / distance(b, c));
    qInfo("differences %.3e %.3e", distance(a, b), distance(b, c));
    qInfo("%s: observed order %.3f", integratorName(in), p);
    QVERIFY2(std::abs(p - order) <= 0.15, qPrintable(QString("observed order %1, expected %2").arg(p).arg(order)));
}

void TstTissueIntegrators::stabilityLimit_data()
{
    QTest::addColumn<int>("integrator");
    QTest::addColumn<double>("theory");
    QTest::newRow("symplectic Euler: omega dt < 2") << int(Integrator::SymplecticEuler) << 2.0;
    QTest::newRow("RK4: omega dt < 2 sqrt 2") << int(Integrator::Rk4) << 2.0 * std::numbers::sqrt2;
}

void TstTissueIntegrators::stabilityLimit()
{
    QFETCH(int, integrator);
    QFETCH(double, theory);
    const auto in = static_cast<Integrator>(integrator);
    // Bisect omega dt between a stable and an unstable value: stable = the amplitude
    // stays within 100x over 4000 steps.
    double lo = 0.5 * theory, hi = 1.5 * theory;
    QVERIFY(growth(in, lo, 4000) < 100.0);
    QVERIFY(growth(in, hi, 4000) >= 100.0);
    for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        (growth(in, mid, 4000) < 100.0 ? lo : hi) = mid;
    }
    qInfo("%s: measured limit omega dt = %.4f (theory %.4f)", integratorName(in), lo, theory);
    QVERIFY2(std::abs(lo - theory) < 0.01 * theory, qPrintable(QString("measured %1 theory %2").arg(lo).arg(theory)));
}

void TstTissueIntegrators::undampedAmplificationMatchesTheory_data()
{
    QTest::addColumn<int>("integrator");
    QTest::addColumn<double>("omegaDt");
    QTest::addColumn<double>("perStep");  // |amplification|^2 per step
    // Forward Euler: |1 + i w|^2 = 1 + w^2 > 1 for every step: unstable undamped.
    QTest::newRow("forward Euler, w = 0.05") << int(Integrator::ForwardEuler) << 0.05 << 1.0 + 0.05 * 0.05;
    QTest::newRow("forward Euler, w = 0.3") << int(Integrator::ForwardEuler) << 0.3 << 1.0 + 0.3 * 0.3;
    // RK2: |1 + i w - w^2/2|^2 = 1 + w^4 / 4.
    QTest::newRow("RK2, w = 0.5") << int(Integrator::Rk2) << 0.5 << 1.0 + std::pow(0.5, 4) / 4.0;
}

void TstTissueIntegrators::undampedAmplificationMatchesTheory()
{
    QFETCH(int, integrator);
    QFETCH(double, omegaDt);
    QFETCH(double, perStep);
    const double k = 400.0, m = 1.0, omega = std::sqrt(k / m);
    const MassSpringTemplate t = oscillator(k, m);
    DynamicsDef d = plainDef(static_cast<Integrator>(integrator), omegaDt / omega);
    d.gravity_mm_per_s2.setZero();
    DynamicsSolver solver(t, d);
    MassSpringState s = restState(t);
    const double a0 = 1e-6;  // small: the linear spring is exactly linear along x
    s.positions[1].x() += a0;
    const int steps = 200;
    for (int i = 0; i < steps; ++i) solver.step(s);
    // Energy-norm amplitude^2 = x^2 + (v/omega)^2 grows by perStep each step.
    const double x = s.positions[1].x() - 1.0, v = s.velocities[1].x() / omega;
    const double ratio = (x * x + v * v) / (a0 * a0);
    QVERIFY2(std::abs(std::log(ratio) / steps - std::log(perStep)) < 1e-6 * std::log(perStep) + 1e-12,
             qPrintable(QString("per step %1 expected %2").arg(std::exp(std::log(ratio) / steps)).arg(perStep)));
}

void TstTissueIntegrators::gershgorinLimitKeepsExplicitStepsStable()
{
    MassSpringTemplate t = prismStrip(4, 1e-3);
    t.fixed[2] = 1;  // clamp the whole first triangle: the strip cantilevers, sag ~ 0.01 mm
    for (Integrator in : {Integrator::SymplecticEuler, Integrator::Rk4}) {
        for (bool limit : {true, false}) {
            // 1.5x the true stability limit of the highest mode.
            const double hmax = DynamicsSolver(t, plainDef(in, 1.0)).maxStableStep(restState(t));
            const double dt = 1.5 * DynamicsSolver::stabilityRadius(in) / omegaMax(t);
            QVERIFY(hmax < dt);
            DynamicsDef d = plainDef(in, dt);
            d.limitStepByGershgorin = limit;
            DynamicsSolver solver(t, d);
            MassSpringState s = restState(t);
            StepReport rep;
            const double e0 = solver.totalEnergy(s);
            double rise = 0.0;
            for (int i = 0; i < 200; ++i) {
                rep = solver.step(s);
                rise = std::max(rise, solver.totalEnergy(s) - e0);
            }
            // Energy scale: the strip's weight lifted by 1 mm.
            double scale = 0.0;
            for (double m : t.masses) scale += m * 9810.0;
            bool finite = true;
            for (const Vec3& p : s.positions) finite = finite && p.allFinite();
            // A blow-up tears links (strain > 60 %) long before it overflows.
            const bool torn = std::find(s.broken.begin(), s.broken.end(), 1) != s.broken.end();
            if (limit) {
                QVERIFY(!torn);
                QVERIFY(rep.substeps >= int(std::ceil(dt / hmax)));
                QVERIFY(finite);
                QVERIFY2(rise <= 1e-6 * scale, qPrintable(QString("%1 gained %2").arg(integratorName(in)).arg(rise / scale)));
            } else {
                QVERIFY2(torn || !finite || !(rise < 1e3 * scale),
                         qPrintable(QString("%1 without the limit stayed stable").arg(integratorName(in))));
            }
        }
    }
}

void TstTissueIntegrators::guardRollsBackAndRetries()
{
    // Symplectic Euler at omega dt = 3 (limit 2) without the Gershgorin limit: the
    // guard sees the energy jump, rolls back and halves until the step is stable.
    const double k = 400.0, m = 1.0;
    const MassSpringTemplate t = oscillator(k, m);
    DynamicsDef d = plainDef(Integrator::SymplecticEuler, 3.0 / std::sqrt(k / m));
    d.gravity_mm_per_s2.setZero();
    d.guard = true;
    DynamicsSolver solver(t, d);
    MassSpringState s = restState(t);
    s.positions[1].x() += 0.01;
    bool retried = false;
    for (int i = 0; i < 50; ++i) {
        const StepReport rep = solver.step(s);
        QVERIFY(!rep.failed);
        for (const auto& e : solver.events()) retried = retried || e.kind == TissueEvent::Kind::StepRetried;
    }
    QVERIFY(retried);
    QVERIFY(std::abs(s.positions[1].x() - 1.0) < 0.011);  // no growth
}

void TstTissueIntegrators::guardGivesUpAndRestores()
{
    const MassSpringTemplate t = oscillator(400.0, 1.0);
    DynamicsDef d = plainDef(Integrator::ForwardEuler, 0.5);  // omega dt = 10
    d.gravity_mm_per_s2.setZero();
    d.guard = true;
    d.maxRetries = 2;
    DynamicsSolver solver(t, d);
    MassSpringState s = restState(t);
    s.positions[1].x() += 0.01;
    const Vec3 before = s.positions[1];
    const StepReport rep = solver.step(s);
    QVERIFY(rep.failed);
    QCOMPARE(int(solver.events().size()), 1);
    QCOMPARE(solver.events()[0].kind, TissueEvent::Kind::StepFailed);
    QCOMPARE(solver.events()[0].retries, 2);
    QCOMPARE(s.positions[1], before);
}

void TstTissueIntegrators::dampedChainSettlesToEquilibrium()
{
    // Closed form: link s (from the top) carries the weight of the n - s + 1 nodes below.
    const int n = 8;
    const double m = 1e-3, k = 1000.0, l0 = 0.5, g = 9810.0;  // top link at 16 % strain
    MassSpringTemplate t = hangingChain(n, m, k, l0);
    for (auto& c : t.damping) c = 0.05;  // near-critical damping of the lowest mode
    DynamicsDef d = plainDef(Integrator::ImplicitEuler, 2e-3);
    d.guard = true;
    DynamicsSolver solver(t, d);
    MassSpringState s = restState(t);
    for (int i = 0; i < 3000; ++i) solver.step(s);
    double z = 0.0, worst = 0.0;
    for (int i = 1; i <= n; ++i) {
        z -= l0 + (n - i + 1) * m * g / k;
        worst = std::max(worst, std::abs(s.positions[i].z() - z));
    }
    QVERIFY2(worst < 1e-9, qPrintable(QString("worst %1 mm").arg(worst)));
}

QTEST_GUILESS_MAIN(TstTissueIntegrators)
#include "tst_tissue_integrators.moc"
