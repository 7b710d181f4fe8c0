// Pixels read back from the Qt3D render of a vessel: the vessel is drawn where its
// nodes project, in its colour, on the background colour elsewhere.
#include <curriculum/scene_loader.h>
#include <simcore/tissue/vessel_builder.h>
#include <ui/viewport/viewport_widget.h>

#include <QSignalSpy>
#include <QtTest>

class TstViewportWidget : public QObject {
    Q_OBJECT
private slots:
    void vesselPixelsHaveVesselColour();
};

namespace {
QImage captureFrame(ui::ViewportWidget& w)
{
    // Several frames may pass before uploaded buffers show; take the latest.
    QImage last;
    for (int attempt = 0; attempt < 6; ++attempt) {
        QSignalSpy spy(&w, &ui::ViewportWidget::captured);
        w.requestCapture();
        if (!spy.wait(10000)) continue;
        last = spy.takeFirst().at(0).value<QImage>();
        QTest::qWait(50);
    }
    return last;
}

double hueDistance(const QColor& a, const QColor& b)
{
    const int dh = std::abs(a.hslHue() - b.hslHue());
    return std::min(dh, 360 - dh);
}
}  // namespace

void TstViewportWidget::vesselPixelsHaveVesselColour()
{
    const curriculum::LoadedScene scene = curriculum::loadScene(QStringLiteral("vessel-handling"));
    const simcore::RenderSnapshot snap = simcore::restSnapshot(scene.def);
    const simcore::BuiltVessel built = simcore::buildVessel(scene.def.vessels.front().vessel);

    ui::ViewportWidget w;
    w.resize(800, 600);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.showSnapshot(snap);
    w.resetView();
    const QImage img = captureFrame(w);
    QVERIFY2(!img.isNull(), "no frame captured");
    if (qEnvironmentVariableIsSet("MICROSIM_TEST_OUTPUT"))
        img.save(qEnvironmentVariable("MICROSIM_TEST_OUTPUT") + QStringLiteral("/viewport_vessel.png"));

    // The top of the outer hull, half-way along the vessel, faces the camera.
    const auto& L = built.layout;
    int top = -1;
    double bestZ = -1e9;
    for (int k = 0; k < L.nodesPerRing; ++k) {
        const int i = L.node(0, L.rings / 2, k);
        if (built.mesh.restPositions[i].z() > bestZ) {
            bestZ = built.mesh.restPositions[i].z();
            top = i;
        }
    }
    const QPointF px = w.projectToPixel(built.mesh.restPositions[top]);
    QVERIFY2(img.rect().contains(px.toPoint()), qPrintable(QStringLiteral("node projects outside: %1,%2").arg(px.x()).arg(px.y())));
    const QColor onVessel = img.pixelColor(px.toPoint());
    const QColor vessel = ui::ViewportWidget::colourFor(simcore::SurfaceTag::Outer);
    const QColor bg = ui::ViewportWidget::backgroundColour();
    // Lit shading changes brightness, not hue: the pixel has the vessel's hue,
    // far from the background's.
    QVERIFY2(hueDistance(onVessel, vessel) < 15, qPrintable(onVessel.name()));
    QVERIFY2(onVessel.red() > onVessel.green() + 40, qPrintable(onVessel.name()));

    // A point well beside the vessel (2 radii off its side) shows the background.
    const simcore::Vec3 beside = built.mesh.restPositions[top] + simcore::Vec3(0, 1.5, -0.5);
    const QColor off = img.pixelColor(w.projectToPixel(beside).toPoint());
    QCOMPARE(off.rgb(), bg.rgb());
}

QTEST_MAIN(TstViewportWidget)
#include "tst_viewport_widget.moc"
