#include <simcore/definition_error.h>
#include <simcore/tissue/vessel_builder.h>

#include <QtTest>

#include <cmath>
#include <map>
#include <numbers>

using namespace simcore;

class TstVesselBuilder : public QObject {
    Q_OBJECT
private slots:
    void counts();
    void hullRadiiAndClamps();
    void surfaceIsClosedAndOutward();
    void massMatchesDensity();
    void sheetIsAClosedFlatSlab();
    void refusesBadDefinitions_data();
    void refusesBadDefinitions();
};

void TstVesselBuilder::counts()
{
    VesselDef d;
    d.rings = 10;
    d.nodesPerRing = 12;
    const auto v = buildVessel(d);
    QCOMPARE(int(v.mesh.nodeCount()), 2 * 10 * 12);
    // per hull: N·R circumferential + 3·N·(R-1) axial/shear; between hulls 3·N·R
    const int N = 12, R = 10;
    QCOMPARE(int(v.mesh.linkCount()), 2 * (N * R + 3 * N * (R - 1)) + 3 * N * R);
    // outer + lumen: 2 triangles per quad each, plus 2 annuli of 2N triangles
    QCOMPARE(int(v.mesh.triangles.size()), 2 * 2 * N * (R - 1) + 2 * 2 * N);
}

void TstVesselBuilder::hullRadiiAndClamps()
{
    const VesselDef d = defaultVesselDef();
    const auto v = buildVessel(d);
    const double ri = d.outerRadius_mm - d.wallThickness_mm;
    for (int hull = 0; hull < 2; ++hull)
        for (int r = 0; r < d.rings; ++r)
            for (int k = 0; k < d.nodesPerRing; ++k) {
                const int i = v.layout.node(hull, r, k);
                const Vec3 p = v.mesh.restPositions[i];
                const double radial = std::hypot(p.y(), p.z());
                QVERIFY(std::abs(radial - (hull == 0 ? d.outerRadius_mm : ri)) < 1e-12);
                QVERIFY(std::abs(p.x() - (d.origin.x() + d.length_mm * r / (d.rings - 1))) < 1e-12);
                QCOMPARE(bool(v.mesh.fixed[i]), r == 0);  // default: clamp at the start only
            }
}

void TstVesselBuilder::surfaceIsClosedAndOutward()
{
    const VesselDef d = defaultVesselDef();
    const auto v = buildVessel(d);
    // Closed, consistently oriented 2-manifold: every directed edge appears once and
    // its reverse once.
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : v.mesh.triangles)
        for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
    for (const auto& [edge, count] : directed) {
        QCOMPARE(count, 1);
        QVERIFY(directed.count({edge.second, edge.first}) == 1);
    }
    // Divergence theorem: the signed volume of the outward surface equals the wall
    // volume of the two polygonal hulls.
    double vol = 0;
    for (const auto& t : v.mesh.triangles) {
        const Vec3& a = v.mesh.restPositions[t[0]];
        const Vec3& b = v.mesh.restPositions[t[1]];
        const Vec3& c = v.mesh.restPositions[t[2]];
        vol += a.dot(b.cross(c)) / 6.0;
    }
    const int N = d.nodesPerRing;
    const double polygon = 0.5 * N * std::sin(2 * std::numbers::pi / N);
    const double ri = d.outerRadius_mm - d.wallThickness_mm;
    const double expected = polygon * (d.outerRadius_mm * d.outerRadius_mm - ri * ri) * d.length_mm;
    QVERIFY2(std::abs(vol - expected) < 1e-9 * expected, qPrintable(QString("vol %1 expected %2").arg(vol).arg(expected)));
}

void TstVesselBuilder::massMatchesDensity()
{
    const VesselDef d = defaultVesselDef();
    const auto v = buildVessel(d);
    double total = 0;
    for (double m : v.mesh.masses) total += m;
    const double ri = d.outerRadius_mm - d.wallThickness_mm;
    const double expected = d.density_g_per_mm3 * std::numbers::pi
        * (d.outerRadius_mm * d.outerRadius_mm - ri * ri) * d.length_mm;
    QVERIFY(std::abs(total - expected) < 1e-12 * expected);
}

void TstVesselBuilder::sheetIsAClosedFlatSlab()
{
    VesselDef d = defaultVesselDef();
    d.shape = VesselShape::Sheet;
    d.width_mm = 4.0;
    d.wallThickness_mm = 0.15;
    d.length_mm = 3.0;
    d.rings = 16;
    d.nodesPerRing = 21;
    d.origin = Vec3(-3.1, 0, 0);
    d.axis = Vec3(1, 0, 0);
    const auto v = buildVessel(d);
    QCOMPARE(v.mesh.nodeCount(), std::size_t(2 * 16 * 21));
    for (int k = 0; k < 21; ++k) {
        // Upper face at +t/2, lower at -t/2, evenly across y in [-2, 2].
        QVERIFY(std::abs(v.mesh.restPositions[v.layout.node(0, 3, k)].z() - 0.075) < 1e-12);
        QVERIFY(std::abs(v.mesh.restPositions[v.layout.node(1, 3, k)].z() + 0.075) < 1e-12);
        QVERIFY(std::abs(std::abs(v.mesh.restPositions[v.layout.node(0, 3, k)].y()) - std::abs(-2.0 + 0.2 * k)) < 1e-12);
    }
    // Closed and consistently oriented, like the tube.
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : v.mesh.triangles)
        for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
    for (const auto& [edge, count] : directed) {
        QCOMPARE(count, 1);
        QVERIFY(directed.count({edge.second, edge.first}) == 1);
    }
    // Its outward volume is the slab's, and the faces point the way their tags say.
    double vol = 0;
    for (std::size_t t = 0; t < v.mesh.triangles.size(); ++t) {
        const auto& tri = v.mesh.triangles[t];
        const Vec3& a = v.mesh.restPositions[tri[0]];
        const Vec3& b = v.mesh.restPositions[tri[1]];
        const Vec3& c = v.mesh.restPositions[tri[2]];
        vol += a.dot(b.cross(c)) / 6.0;
        const Vec3 n = (b - a).cross(c - a).normalized();
        if (v.mesh.triangleTags[t] == SurfaceTag::Outer) QVERIFY(n.z() > 0.999);
        if (v.mesh.triangleTags[t] == SurfaceTag::Lumen) QVERIFY(n.z() < -0.999);
    }
    QVERIFY(std::abs(vol - 4.0 * 0.15 * 3.0) < 1e-9);
    // The far edge and both sides are held; the slit edge (last row) is free.
    int fixed = 0;
    for (auto f : v.mesh.fixed) fixed += f;
    QCOMPARE(fixed, 2 * (21 + 2 * 15));
    QCOMPARE(int(v.mesh.fixed[v.layout.node(0, 15, 10)]), 0);
    double total = 0;
    for (double m : v.mesh.masses) total += m;
    QVERIFY(std::abs(total - d.density_g_per_mm3 * 4.0 * 0.15 * 3.0) < 1e-12 * total);
}

void TstVesselBuilder::refusesBadDefinitions_data()
{
    QTest::addColumn<QString>("field");
    QTest::addColumn<double>("value");
    QTest::newRow("wall thicker than radius") << "wallThickness_mm" << 0.6;
    QTest::newRow("zero radius") << "outerRadius_mm" << 0.0;
    QTest::newRow("one ring") << "rings" << 1.0;
    QTest::newRow("two nodes per ring") << "nodesPerRing" << 2.0;
    QTest::newRow("negative length") << "length_mm" << -1.0;
}

void TstVesselBuilder::refusesBadDefinitions()
{
    QFETCH(QString, field);
    QFETCH(double, value);
    VesselDef d;
    if (field == "wallThickness_mm") d.wallThickness_mm = value;
    if (field == "outerRadius_mm") d.outerRadius_mm = value;
    if (field == "rings") d.rings = int(value);
    if (field == "nodesPerRing") d.nodesPerRing = int(value);
    if (field == "length_mm") d.length_mm = value;
    try {
        buildVessel(d);
        QFAIL("definition was accepted");
    } catch (const DefinitionError& e) {
        QCOMPARE(QString::fromStdString(e.field()), "VesselDef." + field);
    }
}

QTEST_GUILESS_MAIN(TstVesselBuilder)
#include "tst_vessel_builder.moc"
