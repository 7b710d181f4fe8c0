// The vessel's link stiffnesses reproduce the wall's Young's modulus: a clamped
// vessel stretched by 1 % pulls on its clamps with E·A·0.01 (E·A/L times the
// elongation), within 10 %.
#include <simcore/tissue/quasi_static.h>
#include <simcore/tissue/vessel_builder.h>

#include <QtTest>

#include <numbers>

using namespace simcore;

class TstTissueVesselStiffness : public QObject {
    Q_OBJECT
private slots:
    void axialForceMatchesYoungsModulus_data();
    void axialForceMatchesYoungsModulus();
    void presetsHaveTheirSize();
};

void TstTissueVesselStiffness::axialForceMatchesYoungsModulus_data()
{
    QTest::addColumn<int>("nodes");
    QTest::addColumn<double>("stiffening");
    QTest::newRow("1k nodes, arterial stiffening") << 1000 << 5.0;
    QTest::newRow("3k nodes, arterial stiffening") << 3000 << 5.0;
    QTest::newRow("1k nodes, linear wall") << 1000 << 0.0;
}

void TstTissueVesselStiffness::axialForceMatchesYoungsModulus()
{
    QFETCH(int, nodes);
    QFETCH(double, stiffening);
    VesselDef d = vesselPreset(nodes);
    d.stiffening = stiffening;
    d.clampStart = d.clampEnd = true;
    const BuiltVessel v = buildVessel(d);
    MassSpringState s = restState(v.mesh);
    const double stretch = 0.01 * d.length_mm;
    for (int hull = 0; hull < 2; ++hull)
        for (int k = 0; k < d.nodesPerRing; ++k) s.positions[v.layout.node(hull, d.rings - 1, k)].x() += stretch;

    NewtonSolver newton(v.mesh, Vec3::Zero());
    const double rel = newton.solve(s, 1e-10, 50);
    QVERIFY2(rel <= 1e-10, qPrintable(QString("Newton stopped at relative residual %1").arg(rel)));

    // Reaction on the moved clamp: the links pull its nodes back along -x.
    std::vector<Vec3> f;
    newton.model().forces(s.positions, s.broken, f);
    double axial = 0.0;
    for (int hull = 0; hull < 2; ++hull)
        for (int k = 0; k < d.nodesPerRing; ++k) axial -= f[v.layout.node(hull, d.rings - 1, k)].x();
    const double ri = d.outerRadius_mm - d.wallThickness_mm;
    const double area = std::numbers::pi * (d.outerRadius_mm * d.outerRadius_mm - ri * ri);
    const double expected = d.youngsModulus_MPa * 1e6 * area / d.length_mm * stretch;  // uN
    QVERIFY2(std::abs(axial / expected - 1.0) < 0.10,
             qPrintable(QString("axial force %1 uN, E·A/L·dL = %2 uN (ratio %3)").arg(axial).arg(expected).arg(axial / expected)));
    qInfo("%d nodes, b = %.1f: axial force / (E A dL / L) = %.4f", int(v.mesh.nodeCount()), stiffening, axial / expected);
}

void TstTissueVesselStiffness::presetsHaveTheirSize()
{
    for (int n : {1000, 3000, 10000, 30000}) {
        const VesselDef d = vesselPreset(n);
        const int nodes = 2 * d.rings * d.nodesPerRing;
        QVERIFY2(std::abs(nodes - n) < 0.1 * n, qPrintable(QString("preset %1 has %2 nodes").arg(n).arg(nodes)));
        // Near-square wall cells: ring spacing within a factor 1.5 of the node spacing.
        const double h = d.length_mm / (d.rings - 1);
        const double s = 2 * std::numbers::pi * (d.outerRadius_mm - 0.5 * d.wallThickness_mm) / d.nodesPerRing;
        QVERIFY(h / s > 1 / 1.5 && h / s < 1.5);
    }
}

QTEST_GUILESS_MAIN(TstTissueVesselStiffness)
#include "tst_tissue_vessel_stiffness.moc"
