// The thread's drawn polyline: vertices are dropped only where the chord that
// replaces them stays within the tolerance, so the tube is where the thread is.
#include <ui/viewport/shadow_cap.h>
#include <ui/viewport/tube_geometry.h>
#include <ui/viewport/vessel_lod.h>

#include <curriculum/scene_loader.h>
#include <simcore/tissue/vessel_builder.h>

#include <QtTest>

#include <algorithm>
#include <cmath>

class TstViewportGeometry : public QObject {
    Q_OBJECT
private slots:
    void straightLineKeepsEndsAndSpan();
    void arcStaysWithinTolerance();
    void kinkIsKept();
    void tubeHasARingPerVertex();
    void annulusGetsTwoOppositeCaps();
    void closedSurfaceGetsNoCap();
    void allRingsReproduceTheBuildersSurfaces();
    void ringPlanKeepsEndsAndSpacing();
    void lumenCutCoversEverySightLine();
    void lumenPlugsFaceTheirOpening();
};

namespace {

using ui::viewport::simplifyPolyline;

double distanceToSegment(const double* p, const double* a, const double* b)
{
    double ab[3], ap[3], len2 = 0, dot = 0;
    for (int k = 0; k < 3; ++k) {
        ab[k] = b[k] - a[k];
        ap[k] = p[k] - a[k];
        len2 += ab[k] * ab[k];
        dot += ap[k] * ab[k];
    }
    const double t = len2 > 0 ? std::clamp(dot / len2, 0.0, 1.0) : 0.0;
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += std::pow(ap[k] - t * ab[k], 2);
    return std::sqrt(d2);
}

// Every input vertex lies within tol of the simplified polyline (brute force: the
// nearest of all its segments).
double worstDeviation(const std::vector<float>& in, const std::vector<float>& out)
{
    double worst = 0;
    for (std::size_t i = 0; i < in.size() / 3; ++i) {
        const double p[3] = {in[3 * i], in[3 * i + 1], in[3 * i + 2]};
        double best = 1e9;
        for (std::size_t s = 0; s + 1 < out.size() / 3; ++s) {
            const double a[3] = {out[3 * s], out[3 * s + 1], out[3 * s + 2]};
            const double b[3] = {out[3 * s + 3], out[3 * s + 4], out[3 * s + 5]};
            best = std::min(best, distanceToSegment(p, a, b));
        }
        worst = std::max(worst, best);
    }
    return worst;
}

}  // namespace

void TstViewportGeometry::straightLineKeepsEndsAndSpan()
{
    std::vector<float> line;
    for (int i = 0; i < 100; ++i) line.insert(line.end(), {0.1f * float(i), 0.f, 0.5f});
    const std::vector<float> out = simplifyPolyline(line, 0.0025f, 16);
    // 99 segments in chords of at most 16: ceil(99 / 16) = 7 chords, 8 vertices.
    QCOMPARE(out.size() / 3, std::size_t(8));
    QCOMPARE(out[0], line[0]);
    QCOMPARE(out[out.size() - 3], line[line.size() - 3]);
    QVERIFY(worstDeviation(line, out) < 1e-6);
}

void TstViewportGeometry::arcStaysWithinTolerance()
{
    // A 10 mm radius arc in 0.1 mm steps: the chord of k segments deviates by
    // about (0.1 k)^2 / (8 R), so a 0.0025 mm tolerance allows k = 4 (0.002 mm) but
    // not 5 (0.0031 mm): the 200 segments need about 50 chords.
    const double R = 10.0, tol = 0.0025;
    std::vector<float> arc;
    for (int i = 0; i <= 200; ++i) {
        const double a = 0.01 * i;
        arc.insert(arc.end(), {float(R * std::cos(a)), float(R * std::sin(a)), 0.f});
    }
    const std::vector<float> out = simplifyPolyline(arc, float(tol), 16);
    QVERIFY2(worstDeviation(arc, out) <= tol * 1.001, qPrintable(QString::number(worstDeviation(arc, out))));
    const std::size_t chords = out.size() / 3 - 1;
    QVERIFY2(chords >= 45 && chords <= 55, qPrintable(QString::number(chords)));
}

void TstViewportGeometry::kinkIsKept()
{
    // A right-angle corner (a thread bent round the needle holder's jaw) survives.
    std::vector<float> line;
    for (int i = 0; i <= 10; ++i) line.insert(line.end(), {0.1f * float(i), 0.f, 0.f});
    for (int i = 1; i <= 10; ++i) line.insert(line.end(), {1.f, 0.1f * float(i), 0.f});
    const std::vector<float> out = simplifyPolyline(line, 0.0025f, 16);
    QCOMPARE(out.size() / 3, std::size_t(3));
    QCOMPARE(out[3], 1.f);
    QCOMPARE(out[4], 0.f);
    QVERIFY(worstDeviation(line, out) < 1e-6);
}

void TstViewportGeometry::tubeHasARingPerVertex()
{
    const std::vector<float> line = {0, 0, 0, 1, 0, 0, 2, 0, 0};
    const ui::viewport::TubeGeometry g = ui::viewport::buildTube(line, 0.01f, 4);
    QCOMPARE(g.positions.size(), std::size_t(3 * 3 * 4));
    QCOMPARE(g.indices.size(), std::size_t(2 * 4 * 6));  // two segments, four quads each
    for (std::size_t v = 0; v < g.positions.size() / 3; ++v) {
        const float y = g.positions[3 * v + 1], z = g.positions[3 * v + 2];
        QVERIFY(std::abs(std::hypot(y, z) - 0.01f) < 1e-6f);
    }
}

namespace {
// Signed area (z of the cross product, halved) of the triangles in the x-y plane.
double signedArea(const std::vector<std::uint32_t>& tri, const std::vector<double>& x, const std::vector<double>& y)
{
    double a = 0;
    for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
        const auto i = tri[t], j = tri[t + 1], k = tri[t + 2];
        a += 0.5 * ((x[j] - x[i]) * (y[k] - y[i]) - (x[k] - x[i]) * (y[j] - y[i]));
    }
    return a;
}
}  // namespace

void TstViewportGeometry::annulusGetsTwoOppositeCaps()
{
    // An annulus in the x-y plane (outer nodes 0..N-1 at radius 1, inner N..2N-1 at
    // 0.6), wound counter-clockwise seen from +z as the vessel builder winds its ends.
    const int N = 24;
    std::vector<double> x, y;
    for (double r : {1.0, 0.6})
        for (int k = 0; k < N; ++k) {
            x.push_back(r * std::cos(2 * M_PI * k / N));
            y.push_back(r * std::sin(2 * M_PI * k / N));
        }
    std::vector<std::uint32_t> ring;
    for (std::uint32_t k = 0; k < std::uint32_t(N); ++k) {
        const std::uint32_t kn = (k + 1) % N;
        ring.insert(ring.end(), {k, kn, N + kn, k, N + kn, N + k});
    }
    QVERIFY(signedArea(ring, x, y) > 0);
    const std::vector<std::uint32_t> caps = ui::viewport::boundaryCaps(ring);
    QCOMPARE(caps.size(), std::size_t(2 * (N - 2) * 3));  // a fan of N - 2 triangles per loop
    // Split by loop: the outer fan uses only outer nodes, the inner one only inner.
    std::vector<std::uint32_t> outer, innerFan;
    for (std::size_t t = 0; t < caps.size(); t += 3) {
        std::vector<std::uint32_t>& to = caps[t] < std::uint32_t(N) ? outer : innerFan;
        for (int e = 0; e < 3; ++e) {
            QCOMPARE(caps[t + e] < std::uint32_t(N), caps[t] < std::uint32_t(N));
            to.push_back(caps[t + e]);
        }
    }
    // The outer fan covers the polygon of the outer loop (annulus and opening) facing
    // +z like the annulus; the inner fan covers the opening facing -z.
    const double polygon = [](double r, int n) { return 0.5 * n * r * r * std::sin(2 * M_PI / n); }(1.0, N);
    const double opening = 0.36 * polygon;
    QVERIFY(std::abs(signedArea(outer, x, y) - polygon) < 1e-9);
    QVERIFY(std::abs(signedArea(innerFan, x, y) + opening) < 1e-9);
}

void TstViewportGeometry::closedSurfaceGetsNoCap()
{
    const std::vector<std::uint32_t> tetrahedron = {0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3};
    QVERIFY(ui::viewport::boundaryCaps(tetrahedron).empty());
    QVERIFY(ui::viewport::boundaryCaps({}).empty());
}

namespace {

// vessel_b of end-to-end-1mm (58 rings, 26 around, 6 mm: rings 0.105 mm apart): ring
// 0 (clamped, open) at x = 6.1, axis -x, the cut end at x = 0.1.
struct EndToEndVessel {
    curriculum::LoadedScene scene = curriculum::loadScene(QStringLiteral("end-to-end-1mm"));
    simcore::RenderObject object = simcore::restSnapshot(scene.def).objects.at(1);
    const simcore::VesselDef& def() const { return scene.def.vessels.at(1).vessel; }
};

const std::vector<std::uint32_t>& indicesOf(const simcore::RenderObject& o, simcore::SurfaceTag tag)
{
    for (const auto& s : o.surfaces)
        if (s.tag == tag) return s.indices;
    static const std::vector<std::uint32_t> none;
    return none;
}

Eigen::Vector3f at(const std::vector<float>& p, std::uint32_t i) { return {p[3 * i], p[3 * i + 1], p[3 * i + 2]}; }

}  // namespace

void TstViewportGeometry::allRingsReproduceTheBuildersSurfaces()
{
    // With every ring drawn the bands are the builder's triangles, in its order and
    // winding: the numbering and winding assumed for the coarse bands are the builder's.
    EndToEndVessel v;
    QVERIFY(ui::viewport::isRingTube(v.object));
    const auto plan = ui::viewport::planRings(v.object, {0.f, 0.f});
    QCOMPARE(int(plan.drawn.size()), v.object.rings.rings);
    const int bands = int(plan.drawn.size()) - 1;
    QVERIFY(ui::viewport::hullBands(plan, 0, 0, bands) == indicesOf(v.object, simcore::SurfaceTag::Outer));
    QVERIFY(ui::viewport::hullBands(plan, 1, 0, bands) == indicesOf(v.object, simcore::SurfaceTag::Lumen));
    // A torn mesh (other triangle counts) is drawn as given.
    simcore::RenderObject torn = v.object;
    for (auto& s : torn.surfaces)
        if (s.tag == simcore::SurfaceTag::Outer) s.indices.resize(s.indices.size() - 3);
    QVERIFY(!ui::viewport::isRingTube(torn));
}

void TstViewportGeometry::ringPlanKeepsEndsAndSpacing()
{
    EndToEndVessel v;
    const ui::viewport::RingDetail detail;
    const auto plan = ui::viewport::planRings(v.object, detail);
    const int R = v.object.rings.rings;
    const double spacing = v.def().length_mm / (R - 1);
    std::vector<bool> kept(std::size_t(R), false);
    for (int r : plan.drawn) kept[std::size_t(r)] = true;
    for (int r = 0; r < R; ++r) {
        const double fromEnd = std::min(r, R - 1 - r) * spacing;
        if (fromEnd <= detail.fullDetailNearEnds_mm - 1e-3) QVERIFY2(kept[std::size_t(r)], qPrintable(QString::number(r)));
    }
    for (std::size_t i = 1; i < plan.drawn.size(); ++i)
        QVERIFY((plan.drawn[i] - plan.drawn[i - 1]) * spacing <= detail.maxSpacing_mm + 1e-4);
    // 0.105 mm rings, 0.32 mm allowed: every third ring in the middle 4.4 mm.
    QVERIFY2(plan.drawn.size() < 0.6 * R, qPrintable(QString::number(plan.drawn.size())));
}

void TstViewportGeometry::lumenCutCoversEverySightLine()
{
    // Brute force: rays from the eye through a grid over the opening at ring 0, into
    // the straight lumen (a cylinder of the inner radius); where each ray meets the
    // wall must lie within the drawn lumen. And at the top-down working view the
    // lumen is cut short (it is what the reduction saves).
    EndToEndVessel v;
    const auto plan = ui::viewport::planRings(v.object);
    const auto& d = v.def();
    const double ri = d.outerRadius_mm - d.wallThickness_mm;
    const Eigen::Vector3d opening(6.1, 0, 0), axis(-1, 0, 0);  // into the lumen
    const int bands = int(plan.drawn.size()) - 1;
    const double ringSpacing = d.length_mm / (v.object.rings.rings - 1);
    for (double elevation_deg : {20.0, 35.0, 60.0, 89.0}) {
        for (double azimuth_deg : {0.0, 30.0}) {
            const double el = qDegreesToRadians(elevation_deg), az = qDegreesToRadians(azimuth_deg);
            // The eye 200 mm away, outside the opening (+x side), up by the elevation.
            const Eigen::Vector3d eye =
                opening + 200.0 * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
            const ui::viewport::LumenCut cut = ui::viewport::lumenCut(v.object.positions, plan, {eye.cast<float>()});
            const double drawnDepth =
                cut.whole(plan) ? d.length_mm : plan.drawn[std::size_t(cut.fromStart)] * ringSpacing;
            double deepest = 0;
            for (int iy = -10; iy <= 10; ++iy)
                for (int iz = -10; iz <= 10; ++iz) {
                    const Eigen::Vector3d q = opening + Eigen::Vector3d(0, ri * iy / 10.0, ri * iz / 10.0);
                    if (q.y() * q.y() + q.z() * q.z() >= ri * ri) continue;
                    const Eigen::Vector3d dir = (q - eye).normalized();
                    // q + t dir meets y^2 + z^2 = ri^2 (the lumen), t > 0.
                    const double a = dir.y() * dir.y() + dir.z() * dir.z(), b = 2 * (q.y() * dir.y() + q.z() * dir.z()),
                                 c = q.y() * q.y() + q.z() * q.z() - ri * ri;
                    const double t = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
                    deepest = std::max(deepest, (t * dir).dot(axis));
                }
            QVERIFY2(deepest <= drawnDepth,
                     qPrintable(QStringLiteral("el %1 az %2: seen %3 mm deep, drawn %4").arg(elevation_deg).arg(azimuth_deg).arg(deepest).arg(drawnDepth)));
            // Closed form for the line of sight through the opening's centre: D / tan(theta - margin).
            const double theta = std::acos((opening - eye).normalized().dot(axis));
            const double expected = 2 * ri / std::tan(theta - 0.07);
            QVERIFY(std::abs(ui::viewport::visibleLumenDepth(v.object.positions, plan, true, eye.cast<float>(), 0.07f) - expected) <
                    0.02 * expected + 1e-3);
            if (elevation_deg > 80) QVERIFY2(drawnDepth < 1.0, qPrintable(QString::number(drawnDepth)));
            QVERIFY(cut.fromStart <= bands);
        }
    }
}

void TstViewportGeometry::lumenPlugsFaceTheirOpening()
{
    EndToEndVessel v;
    const auto plan = ui::viewport::planRings(v.object);
    const Eigen::Vector3f above(0.f, 0.f, 200.f);  // top-down: both ends cut short
    const auto cut = ui::viewport::lumenCut(v.object.positions, plan, {above});
    QVERIFY(!cut.whole(plan));
    const auto plugs = ui::viewport::lumenPlugs(plan, cut);
    const int N = v.object.rings.nodesPerRing;
    QCOMPARE(int(plugs.size()), 2 * 3 * (N - 2));
    const auto& p = v.object.positions;
    const float startRingX = at(p, plan.rings.node(1, plan.drawn[std::size_t(cut.fromStart)], 0)).x();
    double startArea = 0, endArea = 0;
    for (std::size_t t = 0; t < plugs.size(); t += 3) {
        const Eigen::Vector3f a = at(p, plugs[t]), b = at(p, plugs[t + 1]), c = at(p, plugs[t + 2]);
        const Eigen::Vector3f n = 0.5f * (b - a).cross(c - a);
        // Ring 0 opens towards +x (x = 6.1), the cut end towards -x (x = 0.1).
        const bool atStart = std::abs(a.x() - startRingX) < 1e-4f;
        QVERIFY2((atStart ? n.x() : -n.x()) > 0.f, "a plug faces away from its opening");
        (atStart ? startArea : endArea) += n.norm();
    }
    const double ri = v.def().outerRadius_mm - v.def().wallThickness_mm, polygon = 0.5 * N * ri * ri * std::sin(2 * M_PI / N);
    QVERIFY(std::abs(startArea - polygon) < 1e-3 * polygon && std::abs(endArea - polygon) < 1e-3 * polygon);
}

QTEST_GUILESS_MAIN(TstViewportGeometry)
#include "tst_viewport_geometry.moc"
