// Pixels read back from the Qt3D render of a vessel: the vessel is drawn where its
// nodes project, in its colour; a pull moves it; instruments are drawn from their
// rigid parts and cast shadows onto the background (planar) and onto the vessels
// (shadow map).
#include "viewport_fixture.h"

#include <ui/viewport/vessel_lod.h>

#include <QtTest>

class TstViewportWidget : public QObject {
    Q_OBJECT
private slots:
    void vesselPixelsHaveVesselColour();
    void pullChangesImage();
    void instrumentsAndTheirShadows();
    void instrumentShadowOnVessel();
    void cutEndShowsWallThickness();
    void threadDrawnWhereItLies();
    void vesselShadowClosedAtBothEnds();
    void reducedVesselLooksLikeFullMesh();
    void coarseVesselFollowsNodes();
};

namespace {
using test::captureFrame;
using test::nodePosition;
using test::save;
using test::showViewport;

double hueDistance(const QColor& a, const QColor& b)
{
    const int dh = std::abs(a.hslHue() - b.hslHue());
    return std::min(dh, 360 - dh);
}

bool looksLikeVessel(const QColor& c)
{
    return hueDistance(c, ui::ViewportWidget::colourFor(simcore::SurfaceTag::Outer)) < 15 && c.red() > c.green() + 40;
}

}  // namespace

void TstViewportWidget::vesselPixelsHaveVesselColour()
{
    test::VesselScene f;
    ui::ViewportWidget w;
    QVERIFY(showViewport(w, {800, 600}));
    w.showSnapshot(f.snap);
    w.resetView();
    const QImage img = captureFrame(w);
    QVERIFY2(!img.isNull(), "no frame captured");
    save(img, QStringLiteral("viewport_vessel.png"));

    const int top = f.topNode(f.built.layout.rings / 2);
    const QPointF px = w.projectToPixel(f.built.mesh.restPositions[top]);
    QVERIFY2(img.rect().contains(px.toPoint()), qPrintable(QStringLiteral("node projects outside: %1,%2").arg(px.x()).arg(px.y())));
    const QColor onVessel = img.pixelColor(px.toPoint());
    // Lit shading changes brightness, not hue: the pixel has the vessel's hue,
    // far from the background's.
    QVERIFY2(looksLikeVessel(onVessel), qPrintable(onVessel.name()));

    // A point beside the vessel, on the lamp's side (no shadow there), shows the background mat.
    const simcore::Vec3 beside = f.built.mesh.restPositions[top] + simcore::Vec3(0, -1.5, -0.5);
    const QColor off = img.pixelColor(w.projectToPixel(beside).toPoint());
    QVERIFY2(hueDistance(off, ui::ViewportWidget::backgroundColour()) < 12, qPrintable(off.name()));
    QVERIFY2(off.blue() > off.red() + 30, qPrintable(off.name()));
}

void TstViewportWidget::pullChangesImage()
{
    test::VesselScene f;
    ui::ViewportWidget w;
    QVERIFY(showViewport(w, {800, 600}));
    w.showSnapshot(f.snap);
    w.resetView();
    const QImage before = captureFrame(w);

    // Grasp the free end and pull it 1.2 mm sideways (+y), fading to zero 10 rings back.
    const auto& L = f.built.layout;
    simcore::RenderSnapshot pulled = f.snap;
    pulled.id = f.snap.id + 1;
    std::vector<float>& pos = pulled.objects.front().positions;
    const int first = L.rings - 10;
    for (int hull = 0; hull < 2; ++hull)
        for (int ring = first; ring < L.rings; ++ring)
            for (int k = 0; k < L.nodesPerRing; ++k)
                pos[3 * std::size_t(L.node(hull, ring, k)) + 1] += 1.2f * float(ring - first + 1) / 10.f;
    w.showSnapshot(pulled);
    const QImage after = captureFrame(w);
    save(after, QStringLiteral("viewport_pulled.png"));
    QCOMPARE(after.size(), before.size());

    int changed = 0;
    for (int y = 0; y < after.height(); ++y)
        for (int x = 0; x < after.width(); ++x)
            if (QColor(after.pixel(x, y)).lightness() != QColor(before.pixel(x, y)).lightness()) ++changed;
    QVERIFY2(changed > 2000, qPrintable(QString::number(changed)));

    // The pulled end's top node is now drawn where it moved to, and where it was
    // before there is no vessel any more.
    const int end = f.topNode(L.rings - 3);  // pulled 0.96 mm, about twice the radius
    const simcore::Vec3 moved = nodePosition(pos, end);
    const QColor now = after.pixelColor(w.projectToPixel(moved).toPoint());
    QVERIFY2(looksLikeVessel(now), qPrintable(now.name()));
    const QColor vacated = after.pixelColor(w.projectToPixel(f.built.mesh.restPositions[end]).toPoint());
    const QColor was = before.pixelColor(w.projectToPixel(f.built.mesh.restPositions[end]).toPoint());
    QVERIFY2(looksLikeVessel(was), qPrintable(was.name()));
    QVERIFY2(!looksLikeVessel(vacated), qPrintable(vacated.name()));
}

void TstViewportWidget::instrumentsAndTheirShadows()
{
    test::VesselScene f;
    f.snap.instruments = simcore::defaultInstruments();
    ui::ViewportWidget w;
    QVERIFY(showViewport(w, {800, 600}));
    w.showSnapshot(f.snap);
    ui::MicroscopeView v = w.view();
    v.magnification = 10;  // wide enough for the shafts and their shadows
    v.focus_mm = QVector3D(-2, 0, 0.5);
    w.setView(v);
    const QImage img = captureFrame(w);
    save(img, QStringLiteral("viewport_instruments.png"));

    // A point on the forceps shaft, 8 mm up from the tip: instrument grey (unsaturated, bright).
    const simcore::RenderInstrument& forceps = f.snap.instruments.front();
    const auto& q = forceps.pose.orientation_wxyz;
    const simcore::Quat rot(q[0], q[1], q[2], q[3]);
    const simcore::Vec3 tip(forceps.pose.position_mm[0], forceps.pose.position_mm[1], forceps.pose.position_mm[2]);
    const simcore::Vec3 onShaft = tip + rot * simcore::Vec3(0, 0, 8.0);
    const QColor shaft = img.pixelColor(w.projectToPixel(onShaft).toPoint());
    QVERIFY2(shaft.hslSaturation() < 60 && shaft.lightness() > 90, qPrintable(shaft.name()));

    // Its shadow on the mat: follow the light from that point down to the mat.
    const QVector3D l = ui::ViewportWidget::towardsLight();
    const simcore::Vec3 towards(l.x(), l.y(), l.z());
    const double t = (onShaft.z() - w.backgroundZ()) / towards.z();
    const simcore::Vec3 shadowPoint = onShaft - t * towards;
    const QPoint sp = w.projectToPixel(shadowPoint).toPoint();
    QVERIFY2(img.rect().contains(sp), "shadow outside the image");
    const QColor inShadow = img.pixelColor(sp);
    // The same mat 1.5 mm further along +x, -y: away from the shadow (shafts lean along y).
    const QColor lit = img.pixelColor(w.projectToPixel(shadowPoint + simcore::Vec3(-1.5, 0.0, 0.0)).toPoint());
    QVERIFY2(hueDistance(lit, ui::ViewportWidget::backgroundColour()) < 12, qPrintable(lit.name()));
    QVERIFY2(inShadow.lightness() < 0.8 * lit.lightness(),
             qPrintable(QStringLiteral("shadow %1, lit %2").arg(inShadow.name(), lit.name())));
}

void TstViewportWidget::instrumentShadowOnVessel()
{
    // One forceps with its shaft level, across the vessel (local +z to world +y), 6 mm
    // above the top of the vessel's middle ring and moved against the lamp so that
    // the shaft's shadow falls on that top node: the eye, looking down, sees the
    // shaft 1.8 mm to -x of the node and the node itself in the shaft's shadow.
    test::VesselScene f;
    const int mid = f.built.layout.rings / 2;
    const simcore::Vec3 top = f.built.mesh.restPositions[f.topNode(mid)];
    const QVector3D l = ui::ViewportWidget::towardsLight();
    const simcore::Vec3 towards(l.x(), l.y(), l.z());
    const double height_mm = 6.0;
    const simcore::Vec3 onShaft = top + (height_mm / towards.z()) * towards;
    std::vector<simcore::RenderInstrument> instruments = simcore::defaultInstruments();
    simcore::RenderInstrument forceps = instruments.front();
    const double half = -0.25 * M_PI;  // -90 degrees about x
    forceps.pose.orientation_wxyz = {std::cos(half), std::sin(half), 0.0, 0.0};
    const simcore::Quat rot(forceps.pose.orientation_wxyz[0], forceps.pose.orientation_wxyz[1], 0.0, 0.0);
    const simcore::Vec3 tip = onShaft - rot * simcore::Vec3(0, 0, 10.0);  // 10 mm up the shaft (r 0.35 mm)
    forceps.pose.position_mm = {tip.x(), tip.y(), tip.z()};
    f.snap.instruments = {forceps};

    // A second top node 2.5..5 mm to +x: far from the shaft, its shadow and the jaws'.
    int other = -1;
    for (int ring = 0; ring < f.built.layout.rings && other < 0; ++ring) {
        const double dx = f.built.mesh.restPositions[f.topNode(ring)].x() - top.x();
        if (dx > 2.5 && dx < 5.0) other = f.topNode(ring);
    }
    QVERIFY2(other >= 0, "no ring 2.5..5 mm to +x of the middle one");
    const simcore::Vec3 outside = f.built.mesh.restPositions[other];

    ui::ViewportWidget w;
    QVERIFY(showViewport(w, {800, 600}));
    w.showSnapshot(f.snap);  // the first content fixes the light's field (vessels and tips)
    ui::MicroscopeView v = w.view();
    v.magnification = 10;
    v.focus_mm = QVector3D(float(top.x()), float(top.y()), float(top.z()));
    w.setView(v);
    const QImage shadowed = captureFrame(w);
    QVERIFY2(!shadowed.isNull(), "no frame captured");
    save(shadowed, QStringLiteral("viewport_shadow_on_vessel.png"));

    simcore::RenderSnapshot away = f.snap;  // the same forceps 100 mm to +x: out of the view and the light's field
    away.id = f.snap.id + 1;
    away.instruments.front().pose.position_mm[0] += 100.0;
    w.showSnapshot(away);
    const QImage lit = captureFrame(w);
    save(lit, QStringLiteral("viewport_shadow_away.png"));

    const QPoint p = w.projectToPixel(top).toPoint(), q = w.projectToPixel(outside).toPoint();
    QVERIFY(shadowed.rect().contains(p) && shadowed.rect().contains(q));
    const QColor inShadow = shadowed.pixelColor(p), sameLit = lit.pixelColor(p);
    qInfo("vessel top node: %s under the shadow, %s with the forceps away", qPrintable(inShadow.name()),
          qPrintable(sameLit.name()));
    QVERIFY2(looksLikeVessel(sameLit), qPrintable(sameLit.name()));
    QVERIFY2(looksLikeVessel(inShadow), qPrintable(inShadow.name()));  // darker, not covered by the shaft
    // Facing up, the top gets 0.55 kd of lamp light of its 0.18 + 0.55 + 0.35 (about
    // half); in the shadow 0.3 of that share is left: about two thirds of the lightness.
    QVERIFY2(inShadow.lightness() < 0.85 * sameLit.lightness(),
             qPrintable(QStringLiteral("shadow %1, lit %2").arg(inShadow.name(), sameLit.name())));
    // Outside the shadow the vessel is the same colour, to the rasteriser's last bit.
    const QColor a = shadowed.pixelColor(q), b = lit.pixelColor(q);
    QVERIFY2(looksLikeVessel(a), qPrintable(a.name()));
    QVERIFY2(std::abs(a.red() - b.red()) <= 1 && std::abs(a.green() - b.green()) <= 1 && std::abs(a.blue() - b.blue()) <= 1,
             qPrintable(QStringLiteral("outside %1 with, %2 without").arg(a.name(), b.name())));
}

void TstViewportWidget::cutEndShowsWallThickness()
{
    test::VesselScene f;
    ui::ViewportWidget w;
    QVERIFY(showViewport(w, {800, 600}));
    w.showSnapshot(f.snap);
    // Orbit round to look at the cut end (x = 0) obliquely from +x.
    ui::MicroscopeView v;
    v.focus_mm = QVector3D(0, 0, 0);
    v.magnification = 25;
    v.azimuth_deg = 90;
    v.elevation_deg = 35;
    w.setView(v);
    const QImage img = captureFrame(w);
    save(img, QStringLiteral("viewport_cut_end.png"));

    const simcore::VesselDef& def = f.vessel();
    const double end = def.origin.x() + def.length_mm;
    const double midWall = def.outerRadius_mm - 0.5 * def.wallThickness_mm;
    // The cut face half-way through the wall, on its upper rim and on its sides.
    for (const simcore::Vec3& p : {simcore::Vec3(end, 0, midWall), simcore::Vec3(end, midWall, 0), simcore::Vec3(end, -midWall, 0)}) {
        const QColor c = img.pixelColor(w.projectToPixel(p).toPoint());
        // Pale media: green high relative to red, unlike the adventitia (92/205).
        QVERIFY2(c.green() > 0.6 * c.red() && c.red() > 80, qPrintable(c.name()));
    }
    // Inside the ring: the lumen, dark red, and darker than the cut face.
    const QColor lumen = img.pixelColor(w.projectToPixel(simcore::Vec3(end, 0, 0)).toPoint());
    const QColor cut = img.pixelColor(w.projectToPixel(simcore::Vec3(end, 0, midWall)).toPoint());
    QVERIFY2(lumen.red() > lumen.green() + 30 && lumen.lightness() < cut.lightness() - 15,
             qPrintable(QStringLiteral("lumen %1 cut %2").arg(lumen.name(), cut.name())));
    // And the outer wall a millimetre back is the adventitia colour.
    const QColor outer = img.pixelColor(w.projectToPixel(simcore::Vec3(end - 1.0, 0, def.outerRadius_mm)).toPoint());
    QVERIFY2(outer.green() < 0.55 * outer.red(), qPrintable(outer.name()));
}

void TstViewportWidget::threadDrawnWhereItLies()
{
    // The suture is drawn from a thinned-out polyline (vertices within a quarter of
    // its radius of the chord are dropped) with a four-sided tube: every vertex of
    // the full polyline must still be covered by thread pixels.
    test::VesselScene f;
    f.snap.instruments = simcore::defaultInstruments();
    double floor_z = 0.0;
    for (std::size_t i = 2; i < f.snap.objects.front().positions.size(); i += 3)
        floor_z = std::min(floor_z, double(f.snap.objects.front().positions[i]));
    f.snap.threads.push_back(simcore::restingSuture(f.snap.instruments[1], floor_z - 1.0));
    const std::vector<float>& pts = f.snap.threads.front().points;
    ui::ViewportWidget w;
    QVERIFY(showViewport(w, {800, 600}));
    w.showSnapshot(f.snap);
    ui::MicroscopeView v = w.view();
    v.magnification = 25;  // the thread 2.8 px wide
    v.focus_mm = QVector3D(pts[pts.size() / 2 - 1], pts[pts.size() / 2], pts[pts.size() / 2 + 1]);
    w.setView(v);
    const QImage img = captureFrame(w);
    save(img, QStringLiteral("viewport_thread.png"));

    // Blue-black nylon, lit: darker in green than the mat and its shadow, bluer than red.
    auto looksLikeThread = [](const QColor& c) { return c.green() < 50 && c.blue() > c.red() + 15; };
    int inside = 0, covered = 0;
    for (std::size_t i = 0; i + 2 < pts.size(); i += 3) {
        const QPoint p = w.projectToPixel(simcore::Vec3(pts[i], pts[i + 1], pts[i + 2])).toPoint();
        if (!img.rect().adjusted(1, 1, -1, -1).contains(p)) continue;
        ++inside;
        bool hit = false;
        for (int dy = -1; dy <= 1 && !hit; ++dy)
            for (int dx = -1; dx <= 1 && !hit; ++dx) hit = looksLikeThread(img.pixelColor(p + QPoint(dx, dy)));
        covered += hit;
    }
    QVERIFY2(inside >= 20, qPrintable(QString::number(inside)));
    // Where an instrument's jaw lies over the thread it hides it: allow a tenth.
    QVERIFY2(covered >= 0.9 * inside, qPrintable(QStringLiteral("%1 of %2").arg(covered).arg(inside)));
}

void TstViewportWidget::vesselShadowClosedAtBothEnds()
{
    // The outer wall casts one winding of its flattened mesh; shadow-only caps over
    // the open ends close it. Without them the light would pass through the lumen's
    // opening at one end (the -x end for this lamp): follow the light from a point
    // inside each end's opening down to the mat; it must land in shadow.
    test::VesselScene f;
    ui::ViewportWidget w;
    QVERIFY(showViewport(w, {800, 600}));
    w.showSnapshot(f.snap);
    w.resetView();
    const QImage img = captureFrame(w);
    save(img, QStringLiteral("viewport_vessel_shadow.png"));

    const simcore::VesselDef& def = f.vessel();
    const double inner = def.outerRadius_mm - def.wallThickness_mm;
    const QVector3D l = ui::ViewportWidget::towardsLight();
    const simcore::Vec3 towards(l.x(), l.y(), l.z());
    for (const double x : {def.origin.x(), def.origin.x() + def.length_mm}) {
        const simcore::Vec3 inOpening(x, 0.6 * inner, 0.5 * inner);
        const simcore::Vec3 onMat = inOpening - (inOpening.z() - w.backgroundZ()) / towards.z() * towards;
        const QColor shadow = img.pixelColor(w.projectToPixel(onMat).toPoint());
        QVERIFY2(!looksLikeVessel(shadow), "the shadow point is hidden by the vessel: move it");
        // The same mat 1.5 mm further out in +y, beyond any shadow of the vessel.
        const QColor lit = img.pixelColor(w.projectToPixel(onMat + simcore::Vec3(0, 1.5, 0)).toPoint());
        QVERIFY2(hueDistance(lit, ui::ViewportWidget::backgroundColour()) < 12, qPrintable(lit.name()));
        QVERIFY2(shadow.lightness() < 0.8 * lit.lightness(),
                 qPrintable(QStringLiteral("end x=%1: shadow %2, lit %3").arg(x).arg(shadow.name(), lit.name())));
    }
}

namespace {

// Pixels whose channels differ by more than `tol` somewhere.
int differingPixels(const QImage& a, const QImage& b, int tol)
{
    int n = 0;
    for (int y = 0; y < std::min(a.height(), b.height()); ++y)
        for (int x = 0; x < std::min(a.width(), b.width()); ++x) {
            const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
            if (std::max({std::abs(p.red() - q.red()), std::abs(p.green() - q.green()), std::abs(p.blue() - q.blue())}) > tol) ++n;
        }
    return n;
}

int tissuePixels(const QImage& img)
{
    int n = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const QColor c = img.pixelColor(x, y);
            if (c.red() > c.green() + 30) ++n;
        }
    return n;
}

}  // namespace

void TstViewportWidget::reducedVesselLooksLikeFullMesh()
{
    // end-to-end-1mm: two 58-ring vessels. The reduced mesh (every third ring far from
    // the ends, the lumen only as deep as the eyes see into each open end) must draw
    // the same picture as the physics mesh: from above, and looking into the open
    // clamped ends at the lowest elevations the orbit allows.
    const curriculum::LoadedScene scene = curriculum::loadScene(QStringLiteral("end-to-end-1mm"));
    const simcore::RenderSnapshot snap = simcore::restSnapshot(scene.def);
    ui::ViewportWidget w;
    QVERIFY(showViewport(w, {800, 600}));
    w.showSnapshot(snap);
    struct Named { QString name; std::optional<ui::MicroscopeView> view; };
    ui::MicroscopeView intoB, intoA;
    intoB.focus_mm = QVector3D(6.1f, 0, 0);  // vessel_b's ring 0, open towards +x
    intoB.magnification = 25;
    intoB.azimuth_deg = 90;
    intoB.elevation_deg = 20;
    intoA = intoB;
    intoA.focus_mm = QVector3D(-6.1f, 0, 0);  // vessel_a's ring 0, open towards -x
    intoA.azimuth_deg = -90;
    intoA.elevation_deg = 30;
    for (const Named& n : {Named{QStringLiteral("top"), std::nullopt}, Named{QStringLiteral("into_b"), intoB},
                           Named{QStringLiteral("into_a"), intoA}}) {
        if (n.view) w.setView(*n.view);
        else w.resetView();
        w.setReducedVesselMesh(false);
        const int fullTriangles = w.vesselTriangleCount();
        const QImage full = captureFrame(w);
        w.setReducedVesselMesh(true);
        const int reducedTriangles = w.vesselTriangleCount();
        const QImage reduced = captureFrame(w);
        QVERIFY(!full.isNull() && !reduced.isNull());
        save(full, QStringLiteral("viewport_lod_%1_full.png").arg(n.name));
        save(reduced, QStringLiteral("viewport_lod_%1_reduced.png").arg(n.name));
        const int tissue = tissuePixels(full), diff = differingPixels(full, reduced, 24);
        qInfo("%s: %d of %d tissue pixels differ; %d of %d triangles", qPrintable(n.name), diff, tissue, reducedTriangles,
              fullTriangles);
        QVERIFY2(tissue > 5000, qPrintable(QString::number(tissue)));
        // The kept rings span the same straight tube, so the pictures agree to the pixel
        // (measured: 0 differ). A lumen cut too shallow shows its plug instead of the
        // lumen's floor: 3336 pixels differ by > 24 looking into vessel_b's opening with
        // the cut fixed at one band (checked).
        QVERIFY2(diff <= tissue / 2000,
                 qPrintable(QStringLiteral("%1: %2 of %3 tissue pixels differ").arg(n.name).arg(diff).arg(tissue)));
        if (!n.view)  // from above almost all of the lumen is cut away
            QVERIFY2(reducedTriangles < fullTriangles / 2,
                     qPrintable(QStringLiteral("%1 of %2 triangles").arg(reducedTriangles).arg(fullTriangles)));
        else
            QVERIFY(reducedTriangles < fullTriangles);
    }
    // Deep inside vessel_b's opening at 20 degrees: the lumen's floor 1.8 mm in is
    // seen through the opening (2 r_i / tan 20 = 2.06 mm), drawn as lumen.
    w.setView(intoB);
    const QImage img = captureFrame(w);
    const double ri = 0.5 - 0.125;
    const QColor floor = img.pixelColor(w.projectToPixel(simcore::Vec3(6.1 - 1.8, 0, -0.95 * ri)).toPoint());
    QVERIFY2(floor.red() > floor.green() + 30, qPrintable(floor.name()));
}

void TstViewportWidget::coarseVesselFollowsNodes()
{
    // A node on a ring the reduced mesh skips, pushed sideways (0.8 mm, more than the
    // radius) with its neighbourhood: the drawn surface goes with it, since it is
    // spanned by the moved nodes of the rings kept on either side.
    const curriculum::LoadedScene scene = curriculum::loadScene(QStringLiteral("end-to-end-1mm"));
    simcore::RenderSnapshot snap = simcore::restSnapshot(scene.def);
    const simcore::BuiltVessel built = simcore::buildVessel(scene.def.vessels.front().vessel);
    const auto plan = ui::viewport::planRings(snap.objects.front());
    const int R = built.layout.rings;
    int ring = R / 2;
    while (std::find(plan.drawn.begin(), plan.drawn.end(), ring) != plan.drawn.end()) ++ring;
    int top = -1;
    for (int k = 0; k < built.layout.nodesPerRing; ++k) {
        const int i = built.layout.node(0, ring, k);
        if (top < 0 || built.mesh.restPositions[i].z() > built.mesh.restPositions[top].z()) top = i;
    }
    const simcore::Vec3 rest = built.mesh.restPositions[top];
    std::vector<float>& p = snap.objects.front().positions;
    for (std::size_t i = 0; i + 2 < p.size(); i += 3) p[i + 1] += float(0.8 * std::exp(-std::pow((p[i] - rest.x()) / 0.6, 2)));
    snap.id = 2;

    ui::ViewportWidget w;
    QVERIFY(showViewport(w, {800, 600}));
    w.showSnapshot(snap);
    ui::MicroscopeView v;
    v.focus_mm = QVector3D(float(rest.x()), 0.4f, 0.f);
    v.magnification = 20;
    w.setView(v);
    QVERIFY(w.reducedVesselMesh());
    const QImage img = captureFrame(w);
    save(img, QStringLiteral("viewport_lod_bent.png"));
    const QColor moved = img.pixelColor(w.projectToPixel(test::nodePosition(p, top)).toPoint());
    QVERIFY2(looksLikeVessel(moved), qPrintable(moved.name()));
    const QColor old = img.pixelColor(w.projectToPixel(rest).toPoint());
    QVERIFY2(!looksLikeVessel(old), qPrintable(old.name()));
}

QTEST_MAIN(TstViewportWidget)
#include "tst_viewport_widget.moc"
