// Frame pacing: the viewport polls its SnapshotSource once per displayed frame and
// counts for the fps report only frames that showed a new snapshot id.
#include <curriculum/scene_loader.h>
#include <ui/viewport/snapshot_source.h>
#include <ui/viewport/static_snapshot_source.h>
#include <ui/viewport/viewport_widget.h>

#include <QSignalSpy>
#include <QtTest>

class TstViewportFrames : public QObject {
    Q_OBJECT
private slots:
    void staticSceneCountsOneFrame();
    void changingSourceCountsEveryNewId();
    void everyOtherFrameNew();
};

namespace {
// A source whose newest id advances only when the test says so.
class SteppedSource : public ui::SnapshotSource {
public:
    explicit SteppedSource(simcore::RenderSnapshot s) : snap_(std::move(s)) {}
    std::uint64_t newestId() const override { return snap_.id; }
    bool newest(simcore::RenderSnapshot& out) override
    {
        ++polls;
        if (out.id == snap_.id) return false;
        out = snap_;
        return true;
    }
    void publish() { ++snap_.id; }
    int polls = 0;

private:
    simcore::RenderSnapshot snap_;
};

simcore::RenderSnapshot scene()
{
    simcore::RenderSnapshot s = simcore::restSnapshot(curriculum::loadScene(QStringLiteral("vessel-handling")).def);
    s.instruments = simcore::defaultInstruments();
    return s;
}

void runFrames(ui::ViewportWidget& w, int n, const std::function<void(bool)>& each = {})
{
    int seen = 0;
    auto c = QObject::connect(&w, &ui::ViewportWidget::frameDisplayed, &w, [&](bool fresh) {
        ++seen;
        if (each) each(fresh);
    });
    QTRY_VERIFY_WITH_TIMEOUT(seen >= n, 60000);
    QObject::disconnect(c);
}
}  // namespace

void TstViewportFrames::staticSceneCountsOneFrame()
{
    ui::StaticSnapshotSource source(scene());
    ui::ViewportWidget w;
    w.resize(640, 480);
    w.setSnapshotSource(&source);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    runFrames(w, 30);
    const ui::FpsReport r = w.fpsReport();
    QVERIFY(r.displayedFrames >= 30);
    QCOMPARE(r.frames, 1);  // the scene never changed after it first appeared
    QCOMPARE(w.shownSnapshot().id, source.newestId());
}

void TstViewportFrames::changingSourceCountsEveryNewId()
{
    ui::StaticSnapshotSource source(scene());
    source.setAnimated(true);  // a new snapshot at every poll
    ui::ViewportWidget w;
    w.resize(640, 480);
    w.setSnapshotSource(&source);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    runFrames(w, 5);
    w.resetFrameStats();
    int fresh = 0;
    runFrames(w, 30, [&](bool f) { fresh += f ? 1 : 0; });
    const ui::FpsReport r = w.fpsReport();
    QCOMPARE(fresh, r.displayedFrames);
    QCOMPARE(r.frames, r.displayedFrames);
    QVERIFY(r.fps_mean > 0.0 && r.fps_p5 > 0.0 && r.fps_p5 <= r.fps_mean * 1.5);
}

void TstViewportFrames::everyOtherFrameNew()
{
    SteppedSource source(scene());
    ui::ViewportWidget w;
    w.resize(640, 480);
    w.setSnapshotSource(&source);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    runFrames(w, 5);
    w.resetFrameStats();
    int n = 0;
    // Publish after every second frame: the frame after a publish is new, the other not.
    runFrames(w, 40, [&](bool) {
        if (++n % 2 == 0) source.publish();
    });
    const ui::FpsReport r = w.fpsReport();
    QVERIFY2(std::abs(r.frames - r.displayedFrames / 2) <= 1,
             qPrintable(QStringLiteral("%1 new of %2").arg(r.frames).arg(r.displayedFrames)));
    // The display kept drawing at its own pace: it polled once per frame, never waited.
    QVERIFY(source.polls <= r.displayedFrames + 6);
}

QTEST_MAIN(TstViewportFrames)
#include "tst_viewport_frames.moc"
