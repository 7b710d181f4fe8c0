// Link forces are the negative gradient of the energy, the stiffness is their
// Jacobian, the laws follow their closed forms, tearing and over-strain are
// reported, and degenerate meshes are refused.
#include "tissue_test_meshes.h"

#include <simcore/definition_error.h>
#include <simcore/tissue/force_model.h>
#include <simcore/tissue/vessel_builder.h>

#include <Eigen/Dense>
#include <QtTest>

#include <random>

using namespace simcore;
using namespace tissue_test;

class TstTissueForces : public QObject {
    Q_OBJECT
private slots:
    void lawsFollowClosedForms();
    void forcesAreEnergyGradient();
    void stiffnessIsForceJacobian();
    void projectedStiffnessIsPositiveSemiDefinite();
    void fusedPassMatchesSeparatePasses();
    void gershgorinBoundsHighestFrequency();
    void tearingAndOverStrainEvents();
    void nonHomogeneousVessel();
    void refusesDegenerateMeshes_data();
    void refusesDegenerateMeshes();
};

namespace {

std::vector<Vec3> perturbed(const MassSpringTemplate& t, double amount, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-amount, amount);
    std::vector<Vec3> x = t.restPositions;
    for (auto& p : x) p += Vec3(u(rng), u(rng), u(rng));
    return x;
}

}  // namespace

void TstTissueForces::lawsFollowClosedForms()
{
    MassSpringTemplate t;
    t.laws = {law(100.0), law(100.0, 5.0)};
    addNode(t, {0, 0, 0}, 1, 0, true);
    addNode(t, {2, 0, 0}, 1, 0, false);
    addLink(t, 0, 1, 0);
    addLink(t, 0, 1, 1, 3.0);
    const ForceModel fm(t, Vec3::Zero());
    for (double strain : {-0.2, 0.05, 0.3}) {
        const double len = 2.0 * (1.0 + strain);
        const double d = len - 2.0;
        QCOMPARE(fm.tension(0, len).tension, 100.0 * d);
        const double stiff = strain > 0 ? 300.0 * std::exp(5.0 * strain) : 300.0;
        QVERIFY(std::abs(fm.tension(1, len).tension - stiff * d) < 1e-12 * std::abs(stiff * d));
        const double slope = strain > 0 ? stiff * (1.0 + 5.0 * strain) : 300.0;
        QVERIFY(std::abs(fm.tension(1, len).slope - slope) < 1e-12 * slope);
    }
}

void TstTissueForces::forcesAreEnergyGradient()
{
    const MassSpringTemplate t = prismStrip(4, 0.0);
    const ForceModel fm(t, Vec3(0, 0, -9810));
    const std::vector<Vec3> x = perturbed(t, 0.15, 1);
    const std::vector<std::uint8_t> broken(t.linkCount(), 0);
    std::vector<Vec3> f;
    fm.forces(x, broken, f);
    const double h = 1e-6;
    double worst = 0.0, scale = 0.0;
    for (std::size_t a = 0; a < x.size(); ++a)
        for (int c = 0; c < 3; ++c) {
            std::vector<Vec3> xp = x, xm = x;
            xp[a][c] += h;
            xm[a][c] -= h;
            const double grad = (fm.potentialEnergy(xp, broken) - fm.potentialEnergy(xm, broken)) / (2 * h);
            worst = std::max(worst, std::abs(grad + f[a][c]));
            scale = std::max(scale, std::abs(f[a][c]));
        }
    QVERIFY2(worst < 1e-6 * scale, qPrintable(QString("worst %1 scale %2").arg(worst).arg(scale)));
}

void TstTissueForces::stiffnessIsForceJacobian()
{
    const MassSpringTemplate t = prismStrip(3, 0.0);
    const ForceModel fm(t, Vec3(0, 0, -9810));
    MassSpringState s = restState(t);
    s.positions = perturbed(t, 0.2, 2);  // some links compressed, some stretched
    std::vector<int> dof;
    const int n = freeDofMap(t, s, dof);
    const Eigen::MatrixXd k = Eigen::MatrixXd(fm.stiffness(s.positions, s.broken, dof, n, false));
    QVERIFY((k - k.transpose()).norm() < 1e-12 * k.norm());
    const double h = 1e-6;
    double worst = 0.0;
    for (std::size_t a = 0; a < t.nodeCount(); ++a)
        for (int c = 0; c < 3; ++c) {
            if (dof[a] < 0) continue;
            std::vector<Vec3> xp = s.positions, xm = s.positions, fp, fm2;
            xp[a][c] += h;
            xm[a][c] -= h;
            fm.forces(xp, s.broken, fp);
            fm.forces(xm, s.broken, fm2);
            for (std::size_t b = 0; b < t.nodeCount(); ++b)
                if (dof[b] >= 0)
                    for (int r = 0; r < 3; ++r) {
                        const double fd = -(fp[b][r] - fm2[b][r]) / (2 * h);
                        worst = std::max(worst, std::abs(fd - k(3 * dof[b] + r, 3 * dof[a] + c)));
                    }
        }
    QVERIFY2(worst < 1e-5 * k.cwiseAbs().maxCoeff(), qPrintable(QString("worst %1").arg(worst)));
}

void TstTissueForces::projectedStiffnessIsPositiveSemiDefinite()
{
    const MassSpringTemplate t = prismStrip(3, 0.0);
    const ForceModel fm(t, Vec3::Zero());
    MassSpringState s = restState(t);
    s.positions = perturbed(t, 0.25, 3);
    std::vector<int> dof;
    const int n = freeDofMap(t, s, dof);
    const Eigen::MatrixXd exact = Eigen::MatrixXd(fm.stiffness(s.positions, s.broken, dof, n, false));
    const Eigen::MatrixXd proj = Eigen::MatrixXd(fm.stiffness(s.positions, s.broken, dof, n, true));
    const double minExact = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(exact).eigenvalues().minCoeff();
    const double minProj = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(proj).eigenvalues().minCoeff();
    QVERIFY2(minExact < 0.0, "the perturbation should compress some links enough to make K indefinite");
    QVERIFY(minProj > -1e-9 * proj.norm());
}

// The solver's one-pass residual and tangent must be the two separate passes bit for
// bit (the runtime's results must not move), and the dropped geometric terms must turn
// the projected blocks back into the exact stiffness.
void TstTissueForces::fusedPassMatchesSeparatePasses()
{
    const MassSpringTemplate t = prismStrip(3, 0.0);
    const ForceModel fm(t, Vec3(0, 0, -9810));
    MassSpringState s = restState(t);
    s.positions = perturbed(t, 0.25, 3);  // compressed and stretched links
    s.broken[1] = 1;
    std::vector<Vec3> ext(t.nodeCount(), Vec3(3.0, -2.0, 5.0));
    std::vector<Vec3> f1, f2;
    std::vector<Eigen::Matrix3d> b1, b2;
    std::vector<ForceModel::DroppedGeometry> dropped, dropped2;
    fm.forces(s.positions, s.broken, f1, ext);
    fm.linkBlocks(s.positions, s.broken, b1, &dropped);
    fm.forcesAndBlocks(s.positions, s.broken, f2, b2, ext, &dropped2);
    QVERIFY(f1 == f2);
    QCOMPARE(b1.size(), b2.size());
    for (std::size_t l = 0; l < b1.size(); ++l) QVERIFY2(b1[l] == b2[l], qPrintable(QString("link %1").arg(l)));
    QCOMPARE(dropped.size(), dropped2.size());
    QVERIFY(!dropped.empty());

    std::vector<int> dof;
    const int n = freeDofMap(t, s, dof);
    const Eigen::MatrixXd exact = Eigen::MatrixXd(fm.stiffness(s.positions, s.broken, dof, n, false));
    std::vector<Eigen::Matrix3d> full = b1;
    for (const auto& d : dropped) full[d.link] += d.g * (Eigen::Matrix3d::Identity() - d.u * d.u.transpose());
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    for (std::size_t l = 0; l < full.size(); ++l) {
        const int a = dof[fm.linkNode(l, 0)], b = dof[fm.linkNode(l, 1)];
        if (a >= 0) k.block<3, 3>(3 * a, 3 * a) += full[l];
        if (b >= 0) k.block<3, 3>(3 * b, 3 * b) += full[l];
        if (a >= 0 && b >= 0) {
            k.block<3, 3>(3 * a, 3 * b) -= full[l];
            k.block<3, 3>(3 * b, 3 * a) -= full[l];
        }
    }
    QVERIFY2((k - exact).norm() <= 1e-12 * exact.norm(), qPrintable(QString("%1").arg((k - exact).norm() / exact.norm())));
}

void TstTissueForces::gershgorinBoundsHighestFrequency()
{
    const MassSpringTemplate t = prismStrip(5, 0.0);
    const ForceModel fm(t, Vec3::Zero());
    MassSpringState s = restState(t);
    s.positions = perturbed(t, 0.1, 4);
    std::vector<int> dof;
    const int n = freeDofMap(t, s, dof);
    const Eigen::MatrixXd k = Eigen::MatrixXd(fm.stiffness(s.positions, s.broken, dof, n, false));
    Eigen::VectorXd minv(3 * n);
    for (std::size_t a = 0; a < t.nodeCount(); ++a)
        if (dof[a] >= 0) minv.segment<3>(3 * dof[a]).setConstant(1.0 / std::sqrt(t.masses[a]));
    const Eigen::MatrixXd a = minv.asDiagonal() * k * minv.asDiagonal();
    const double omega = std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues().maxCoeff());
    const double bound = fm.gershgorinOmegaMax(s);
    QVERIFY2(bound >= omega && bound < 3.0 * omega,
             qPrintable(QString("omega %1 bound %2").arg(omega).arg(bound)));
}

void TstTissueForces::tearingAndOverStrainEvents()
{
    MassSpringTemplate t;
    t.laws = {law(100.0)};
    addNode(t, {0, 0, 0}, 1, 0, true);
    addNode(t, {1, 0, 0}, 1, 0, false);
    addNode(t, {2, 0, 0}, 1, 0, false);
    addLink(t, 0, 1, 0);
    addLink(t, 1, 2, 0);
    const ForceModel fm(t, Vec3::Zero());
    MassSpringState s = restState(t);
    std::vector<TissueEvent> ev;
    s.positions[2].x() = 2.4;  // link 1 at 40 %: over-strained (damage 30 %), not torn (60 %)
    QCOMPARE(fm.updateStrainEvents(s, ev), 0);
    QCOMPARE(int(ev.size()), 1);
    QCOMPARE(ev[0].kind, TissueEvent::Kind::OverStrain);
    QCOMPARE(ev[0].link, 1);
    QVERIFY(std::abs(ev[0].strain - 0.4) < 1e-12);
    ev.clear();
    fm.updateStrainEvents(s, ev);
    QVERIFY(ev.empty());  // reported once per crossing
    s.positions[2].x() = 2.7;
    QCOMPARE(fm.updateStrainEvents(s, ev), 1);
    QCOMPARE(ev.back().kind, TissueEvent::Kind::Tear);
    QCOMPARE(int(s.broken[1]), 1);
    std::vector<Vec3> f;
    fm.forces(s.positions, s.broken, f);
    QCOMPARE(f[2].norm(), 0.0);  // the torn link pulls no more
}

void TstTissueForces::nonHomogeneousVessel()
{
    VesselDef d = defaultVesselDef();
    d.stiffnessGradient = 1.0;
    const BuiltVessel v = buildVessel(d);
    const ForceModel fm(v.mesh, Vec3::Zero());
    // Axial links (law "axial") of the first and last ring gaps: scale 1 + gradient x position.
    double first = 0.0, last = 0.0;
    for (std::size_t l = 0; l < v.mesh.linkCount(); ++l) {
        if (v.mesh.laws[v.mesh.linkLaw[l]].name != "axial") continue;
        const int ring = (v.mesh.links[l][0] / d.nodesPerRing) % d.rings;
        if (ring == 0) first = fm.linkK0(l);
        if (ring == d.rings - 2) last = fm.linkK0(l);
    }
    const double expected = (1.0 + (d.rings - 1.5) / (d.rings - 1)) / (1.0 + 0.5 / (d.rings - 1));
    QVERIFY(std::abs(last / first - expected) < 1e-12);
    // Anisotropic: the link sets carry different stiffnesses.
    QVERIFY(v.mesh.laws.size() == 4);
    QVERIFY(v.mesh.laws[0].k0 != v.mesh.laws[1].k0);
}

void TstTissueForces::refusesDegenerateMeshes_data()
{
    QTest::addColumn<int>("defect");
    QTest::addColumn<QString>("field");
    QTest::newRow("zero-length link") << 0 << "MassSpringTemplate.links[1]";
    QTest::newRow("zero mass") << 1 << "MassSpringTemplate.masses[2]";
    QTest::newRow("negative mass") << 2 << "MassSpringTemplate.masses[2]";
    QTest::newRow("link to a missing node") << 3 << "MassSpringTemplate.links[1]";
    QTest::newRow("missing law") << 4 << "MassSpringTemplate.links[0]";
    QTest::newRow("self link") << 5 << "MassSpringTemplate.links[1]";
}

void TstTissueForces::refusesDegenerateMeshes()
{
    QFETCH(int, defect);
    QFETCH(QString, field);
    MassSpringTemplate t;
    t.laws = {law(100.0)};
    addNode(t, {0, 0, 0}, 1, 0, true);
    addNode(t, {1, 0, 0}, 1, 0, false);
    addNode(t, {2, 0, 0}, 1, 0, false);
    addLink(t, 0, 1, 0);
    addLink(t, 1, 2, 0);
    switch (defect) {
    case 0: t.restLengths[1] = 0.0; break;
    case 1: t.masses[2] = 0.0; break;
    case 2: t.masses[2] = -1.0; break;
    case 3: t.links[1][1] = 7; break;
    case 4: t.linkLaw[0] = 3; break;
    case 5: t.links[1][1] = 1; break;
    }
    try {
        validate(t);
        QFAIL("degenerate mesh accepted");
    } catch (const DefinitionError& e) {
        QCOMPARE(QString::fromStdString(e.field()), field);
    }
    QVERIFY_THROWS_EXCEPTION(DefinitionError, ForceModel(t, Vec3::Zero()));
}

QTEST_GUILESS_MAIN(TstTissueForces)
#include "tst_tissue_forces.moc"
