// Frame pacing: the viewport polls its SnapshotSource once per displayed frame and
// counts for the fps report only frames that showed a new snapshot id.
#include <ui/viewport/static_snapshot_source.h>

#include "viewport_fixture.h"

#include <QtTest>

class TstViewportFrames : public QObject {
    Q_OBJECT
private slots:
    void staticSceneCountsOneFrame();
    void changingSourceCountsEveryNewId();
    void everyOtherFrameNew();
};

namespace {
using test::runFrames;
using test::showViewport;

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

}  // namespace

void TstViewportFrames::staticSceneCountsOneFrame()
{
    ui::StaticSnapshotSource source(test::sceneWithInstruments());
    ui::ViewportWidget w;
    QVERIFY(showViewport(w, {640, 480}, &source));
    QVERIFY(runFrames(w, 30));
    const ui::FpsReport r = w.fpsReport();
    QVERIFY(r.displayedFrames >= 30);
    QCOMPARE(r.frames, 1);  // the scene never changed after it first appeared
    QCOMPARE(w.shownSnapshot().id, source.newestId());
}

void TstViewportFrames::changingSourceCountsEveryNewId()
{
    ui::StaticSnapshotSource source(test::sceneWithInstruments());
    source.setAnimated(true);  // a new snapshot at every poll
    ui::ViewportWidget w;
    QVERIFY(showViewport(w, {640, 480}, &source));
    QVERIFY(runFrames(w, 5));
    w.resetFrameStats();
    int fresh = 0;
    QVERIFY(runFrames(w, 30, [&](bool f) { fresh += f ? 1 : 0; }));
    const ui::FpsReport r = w.fpsReport();
    QCOMPARE(fresh, r.displayedFrames);
    QCOMPARE(r.frames, r.displayedFrames);
    QVERIFY(r.fps_mean > 0.0 && r.fps_p5 > 0.0 && r.fps_p5 <= r.fps_mean * 1.5);
}

void TstViewportFrames::everyOtherFrameNew()
{
    SteppedSource source(test::sceneWithInstruments());
    ui::ViewportWidget w;
    QVERIFY(showViewport(w, {640, 480}, &source));
    QVERIFY(runFrames(w, 5));
    w.resetFrameStats();
    int n = 0;
    // Publish after every second frame: the frame after a publish is new, the other not.
    QVERIFY(runFrames(w, 40, [&](bool) {
        if (++n % 2 == 0) source.publish();
    }));
    const ui::FpsReport r = w.fpsReport();
    QVERIFY2(std::abs(r.frames - r.displayedFrames / 2) <= 1,
             qPrintable(QStringLiteral("%1 new of %2").arg(r.frames).arg(r.displayedFrames)));
    // The display kept drawing at its own pace: it polled once per frame, never waited.
    QVERIFY(source.polls <= r.displayedFrames + 6);
}

QTEST_MAIN(TstViewportFrames)
#include "tst_viewport_frames.moc"
