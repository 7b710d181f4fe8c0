// Stereo modes read back from the render: side-by-side disparity has the sign
// (and size) the off-axis frusta predict, cross-eyed swaps the halves, anaglyph
// writes the left eye to red only and the right eye to green/blue only,
// quad-buffer falls back to mono here, and switching modes leaks no Qt3D nodes.
#include "viewport_fixture.h"

#include <QSignalSpy>
#include <QtTest>

class TstViewportStereo : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void sideBySideDisparity_data();
    void sideBySideDisparity();
    void anaglyphChannels();
    void quadBufferFallsBackToMono();
    void switchingModesLeaksNothing();

private:
    std::unique_ptr<ui::ViewportWidget> w_;
    simcore::RenderSnapshot snap_;
};

namespace {
using test::captureFrame;
using test::save;

// Centroid of the vessel-red pixels within columns [x0, x1).
QPointF vesselCentroid(const QImage& img, int x0, int x1)
{
    double sx = 0, sy = 0;
    int n = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = x0; x < x1; ++x) {
            const QColor c = img.pixelColor(x, y);
            if (c.red() > c.green() + 60 && c.red() > c.blue() + 60) {
                sx += x;
                sy += y;
                ++n;
            }
        }
    return n > 50 ? QPointF(sx / n, sy / n) : QPointF(-1, -1);
}

simcore::Vec3 centreOf(const simcore::RenderObject& o)
{
    simcore::Vec3 c = simcore::Vec3::Zero();
    const std::size_t n = o.positions.size() / 3;
    for (std::size_t i = 0; i < n; ++i) c += simcore::Vec3(o.positions[3 * i], o.positions[3 * i + 1], o.positions[3 * i + 2]);
    return c / double(n);
}
}  // namespace

void TstViewportStereo::init()
{
    snap_ = test::VesselScene().snap;
    w_ = std::make_unique<ui::ViewportWidget>();
    QVERIFY(test::showViewport(*w_, {800, 600}));
    w_->showSnapshot(snap_);
    ui::MicroscopeView v = w_->view();
    v.magnification = 10;  // each half 16 mm wide: the 6 mm vessel fits with its disparity
    w_->setView(v);
}

void TstViewportStereo::cleanup() { w_.reset(); }

void TstViewportStereo::sideBySideDisparity_data()
{
    QTest::addColumn<int>("mode");
    QTest::addColumn<double>("convergence");
    // The vessel lies ~200 mm from the eyes (the working distance).
    QTest::newRow("parallel, converging in front: uncrossed") << int(ui::StereoMode::SideBySide) << 190.0;
    QTest::newRow("parallel, converging behind: crossed") << int(ui::StereoMode::SideBySide) << 212.0;
    QTest::newRow("cross-eyed, converging in front") << int(ui::StereoMode::CrossEyed) << 190.0;
    QTest::newRow("cross-eyed, converging behind") << int(ui::StereoMode::CrossEyed) << 212.0;
}

void TstViewportStereo::sideBySideDisparity()
{
    QFETCH(int, mode);
    QFETCH(double, convergence);
    const auto m = ui::StereoMode(mode);
    w_->setStereoMode(m);
    QCOMPARE(int(w_->stereoMode()), mode);
    w_->setConvergenceDistance(convergence);
    const QImage img = captureFrame(*w_);
    QVERIFY(!img.isNull());
    save(img, QStringLiteral("stereo_%1_%2.png").arg(ui::stereoModeName(m)).arg(int(convergence)));
    const int half = img.width() / 2;
    const QPointF inLeftHalf = vesselCentroid(img, 0, half), inRightHalf = vesselCentroid(img, half, img.width());
    QVERIFY(inLeftHalf.x() >= 0 && inRightHalf.x() >= 0);
    const bool crossEyed = m == ui::StereoMode::CrossEyed;
    // x of the vessel in each eye's own image.
    const double xLeftEye = crossEyed ? inRightHalf.x() - half : inLeftHalf.x();
    const double xRightEye = crossEyed ? inLeftHalf.x() : inRightHalf.x() - half;
    const double measured = xLeftEye - xRightEye;

    // Off-axis frusta: a point nearer than the convergence distance has crossed
    // disparity (left-eye image further right), a farther one uncrossed.
    const simcore::Vec3 c = centreOf(snap_.objects.front());
    const double eyeDistance = 200.0 + (w_->view().focus_mm.z() - c.z());
    const double expectedSign = eyeDistance < convergence ? +1.0 : -1.0;
    QVERIFY2(measured * expectedSign > 5.0, qPrintable(QStringLiteral("disparity %1 px").arg(measured)));
    // And its size is what projecting the vessel's centre through both eyes gives.
    const double predicted = (w_->projectToPixel(c, ui::Eye::Left).x() - (crossEyed ? half : 0)) -
                             (w_->projectToPixel(c, ui::Eye::Right).x() - (crossEyed ? 0 : half));
    QVERIFY2(std::abs(measured - predicted) < std::max(3.0, 0.15 * std::abs(predicted)),
             qPrintable(QStringLiteral("measured %1 predicted %2").arg(measured).arg(predicted)));
    // No vertical disparity: the eyes sit side by side.
    QVERIFY(std::abs(inLeftHalf.y() - inRightHalf.y()) < 1.5);
}

void TstViewportStereo::anaglyphChannels()
{
    // A white vessel: whichever eye sees it shows in that eye's channels only.
    snap_.objects.front().colour = simcore::RenderColour{1.f, 1.f, 1.f};
    snap_.id += 1;
    w_->showSnapshot(snap_);
    w_->setStereoMode(ui::StereoMode::Anaglyph);
    w_->setConvergenceDistance(160.0);  // large disparity: the two eyes' vessels do not overlap
    const QImage img = captureFrame(*w_);
    save(img, QStringLiteral("stereo_anaglyph.png"));
    const simcore::Vec3 c = centreOf(snap_.objects.front()) + simcore::Vec3(0, 0, 0.45);  // top of the wall
    const QPointF pl = w_->projectToPixel(c, ui::Eye::Left), pr = w_->projectToPixel(c, ui::Eye::Right);
    QVERIFY2(pr.x() - pl.x() > 60, "eyes' images overlap");  // behind convergence: uncrossed
    const QColor atLeft = img.pixelColor(pl.toPoint()), atRight = img.pixelColor(pr.toPoint());
    // Left eye's vessel: red bright, green/blue from the right eye's background.
    QVERIFY2(atLeft.red() > 180 && atLeft.green() < 130 && atLeft.blue() < 140, qPrintable(atLeft.name()));
    // Right eye's vessel: green/blue bright, red from the left eye's background.
    QVERIFY2(atRight.red() < 90 && atRight.green() > 180 && atRight.blue() > 180, qPrintable(atRight.name()));
}

void TstViewportStereo::quadBufferFallsBackToMono()
{
    QSignalSpy fallback(w_.get(), &ui::ViewportWidget::stereoFallback);
    w_->setStereoMode(ui::StereoMode::SideBySide);
    w_->setStereoMode(ui::StereoMode::QuadBuffer);
    QCOMPARE(fallback.count(), 1);
    QVERIFY(!fallback.first().at(0).toString().isEmpty());
    QCOMPARE(int(w_->stereoMode()), int(ui::StereoMode::Mono));
    // Xvfb offers no stereo visuals.
    QVERIFY(!ui::ViewportWidget::stereoBuffersAvailable());
    const QImage img = captureFrame(*w_);
    QVERIFY(vesselCentroid(img, 0, img.width()).x() >= 0);
}

void TstViewportStereo::switchingModesLeaksNothing()
{
    const ui::StereoMode modes[] = {ui::StereoMode::Mono, ui::StereoMode::SideBySide, ui::StereoMode::CrossEyed,
                                    ui::StereoMode::Anaglyph, ui::StereoMode::QuadBuffer};
    std::map<int, int> countOf;
    w_->setStereoMode(ui::StereoMode::Mono);
    QTest::qWait(20);
    const int start = w_->sceneNodeCount();
    for (int i = 0; i < 50; ++i) {
        const ui::StereoMode m = modes[i % 5];
        w_->setStereoMode(m);
        QTest::qWait(10);  // let frames render with each graph
        const int n = w_->sceneNodeCount();
        auto [it, first] = countOf.try_emplace(int(m), n);
        QVERIFY2(first || it->second == n, qPrintable(QStringLiteral("mode %1: %2 then %3 nodes").arg(int(m)).arg(it->second).arg(n)));
    }
    w_->setStereoMode(ui::StereoMode::Mono);
    QCOMPARE(w_->sceneNodeCount(), start);
    const QImage img = captureFrame(*w_);
    QVERIFY(vesselCentroid(img, 0, img.width()).x() >= 0);  // still draws
}

QTEST_MAIN(TstViewportStereo)
#include "tst_viewport_stereo.moc"
