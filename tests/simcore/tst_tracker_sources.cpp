// Scripted, recorded and mouse/keyboard sources.
#include <simcore/definition_error.h>
#include <simcore/runtime/sample_feed.h>
#include <simcore/tracker/mouse_keyboard_source.h>
#include <simcore/tracker/recorded_source.h>
#include <simcore/tracker/scripted_source.h>

#include <QtTest>

#include <atomic>
#include <numbers>
#include <thread>

using namespace simcore;

namespace {

ScriptDef twoKeyframes()
{
    ScriptDef d;
    InstrumentScript s;
    s.instrument = Instrument::Left;
    Keyframe a, b;
    a.time_s = 0.0;
    a.pose.position_mm = Vec3(0, 0, 0);
    a.jaw = 1.0;
    b.time_s = 1.0;
    b.pose.position_mm = Vec3(10, -4, 2);
    b.pose.orientation = Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()));
    b.jaw = 0.0;
    s.keyframes = {a, b};
    d.instruments.push_back(s);
    return d;
}

// All samples a source produces until its end, through a SourceFeed, step by step.
std::vector<TrackerSample> collect(TrackerSource& src, double dt, double end)
{
    SourceFeed feed({&src});
    std::atomic<double> now{0.0};
    feed.start([&] { return now.load(); });
    std::vector<TrackerSample> all;
    for (std::uint64_t k = 0; static_cast<double>(k) * dt < end + dt; ++k) {
        now = static_cast<double>(k + 1) * dt;
        feed.samplesFor(k, static_cast<double>(k + 1) * dt, all);
    }
    feed.stop();
    return all;
}

}  // namespace

class TstTrackerSources : public QObject {
    Q_OBJECT
private slots:
    void linearAndSlerp();
    void catmullRomPassesThroughKeyframes();
    void catmullRomOnALineIsLinear();
    void invalidScriptsAreRefused();
    void scriptedSourceIsDeterministic();
    void recordedSourceReplaysExactly();
    void mouseKeyboardFromAnotherThread();
};

void TstTrackerSources::linearAndSlerp()
{
    const ScriptDef d = twoKeyframes();
    const TrackerSample m = evaluate(d.instruments[0], ScriptDef::Interpolation::Linear, 0.25);
    QVERIFY((m.pose.position_mm - Vec3(2.5, -1, 0.5)).norm() < 1e-12);
    QCOMPARE(m.jaw, 0.75);
    // A quarter of the way through a 90 degree turn is 22.5 degrees about z.
    QVERIFY(m.pose.orientation.angularDistance(Quat(Eigen::AngleAxisd(std::numbers::pi / 8, Vec3::UnitZ()))) < 1e-12);
    // Clamped outside the keyframes.
    QVERIFY((evaluate(d.instruments[0], ScriptDef::Interpolation::Linear, 5.0).pose.position_mm - Vec3(10, -4, 2)).norm() == 0);
}

void TstTrackerSources::catmullRomPassesThroughKeyframes()
{
    InstrumentScript s;
    const Vec3 pts[5] = {{0, 0, 0}, {1, 2, 0}, {3, 1, 1}, {4, 4, 0}, {6, 0, -1}};
    const double ts[5] = {0, 0.3, 0.5, 1.2, 2.0};
    for (int i = 0; i < 5; ++i) {
        Keyframe k;
        k.time_s = ts[i];
        k.pose.position_mm = pts[i];
        s.keyframes.push_back(k);
    }
    for (int i = 0; i < 5; ++i)
        QVERIFY((evaluate(s, ScriptDef::Interpolation::CatmullRom, ts[i]).pose.position_mm - pts[i]).norm() < 1e-12);
    // C1: the velocity from both sides of an inner keyframe agrees.
    const double h = 1e-6;
    const Vec3 vl = (evaluate(s, ScriptDef::Interpolation::CatmullRom, 0.5).pose.position_mm -
                     evaluate(s, ScriptDef::Interpolation::CatmullRom, 0.5 - h).pose.position_mm) / h;
    const Vec3 vr = (evaluate(s, ScriptDef::Interpolation::CatmullRom, 0.5 + h).pose.position_mm -
                     evaluate(s, ScriptDef::Interpolation::CatmullRom, 0.5).pose.position_mm) / h;
    QVERIFY2((vl - vr).norm() < 1e-3 * vl.norm(), qPrintable(QString::number((vl - vr).norm())));
}

void TstTrackerSources::catmullRomOnALineIsLinear()
{
    // Uniform motion along a line: the non-uniform Catmull-Rom tangents equal
    // the velocity, so the curve is the straight uniform motion itself.
    InstrumentScript s;
    for (double t : {0.0, 0.4, 1.0, 1.5}) {
        Keyframe k;
        k.time_s = t;
        k.pose.position_mm = Vec3(3 * t, -t, 2 * t);
        s.keyframes.push_back(k);
    }
    for (double t = 0.4; t <= 1.0; t += 0.05)
        QVERIFY((evaluate(s, ScriptDef::Interpolation::CatmullRom, t).pose.position_mm - Vec3(3 * t, -t, 2 * t)).norm() < 1e-12);
}

void TstTrackerSources::invalidScriptsAreRefused()
{
    ScriptDef d = twoKeyframes();
    d.instruments[0].keyframes[1].time_s = 0.0;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, validate(d));
    d = twoKeyframes();
    d.instruments[0].keyframes[0].jaw = 1.5;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, validate(d));
    d = twoKeyframes();
    d.sampleRate_hz = 0;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, ScriptedSource{d});
    d = twoKeyframes();
    d.instruments.push_back(d.instruments[0]);
    QVERIFY_THROWS_EXCEPTION(DefinitionError, validate(d));
}

void TstTrackerSources::scriptedSourceIsDeterministic()
{
    ScriptedSource a(twoKeyframes()), b(twoKeyframes());
    const auto sa = collect(a, 1e-3, 1.0);
    const auto sb = collect(b, 1e-3, 1.0);
    // 100 Hz from t = 0 to t = 1 inclusive: 101 samples, in time order.
    QCOMPARE(sa.size(), std::size_t(101));
    QCOMPARE(sb.size(), sa.size());
    for (std::size_t i = 0; i < sa.size(); ++i) {
        QCOMPARE(sa[i].time_s, static_cast<double>(i) / 100.0);
        QVERIFY(sa[i].pose.position_mm == sb[i].pose.position_mm);
        QVERIFY(sa[i].pose.orientation.coeffs() == sb[i].pose.orientation.coeffs());
    }
    QCOMPARE(a.end_s(), 1.0);
}

void TstTrackerSources::recordedSourceReplaysExactly()
{
    std::vector<TrackerSample> in;
    for (int i = 0; i < 300; ++i) {
        TrackerSample s;
        s.time_s = 0.003 * i;
        s.instrument = (i % 2) ? Instrument::Right : Instrument::Left;
        s.pose.position_mm = Vec3(std::sin(i * 0.1), i * 0.01, 0.3);
        s.jaw = (i % 10) / 10.0;
        s.valid = (i % 50) != 0;
        in.push_back(s);
    }
    RecordedSource src(in);
    const auto out = collect(src, 1e-3, 1.0);
    QCOMPARE(out.size(), in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
        QCOMPARE(out[i].time_s, in[i].time_s);
        QVERIFY(out[i].pose.position_mm == in[i].pose.position_mm);
        QCOMPARE(out[i].jaw, in[i].jaw);
        QCOMPARE(out[i].valid, in[i].valid);
    }
    std::vector<TrackerSample> unsorted = in;
    std::swap(unsorted[3], unsorted[7]);
    QVERIFY_THROWS_EXCEPTION(DefinitionError, RecordedSource{unsorted});
}

void TstTrackerSources::mouseKeyboardFromAnotherThread()
{
    // The GUI thread pushes 1000 deltas of 0.01 mm while the source emits; the
    // final pose is their exact sum and every emitted x lies on the way there.
    MouseKeyboardSource src(1000.0);
    src.start(steadySourceClock());
    std::thread gui([&] {
        for (int i = 0; i < 1000; ++i) {
            src.pushPoseDelta(Instrument::Right, Vec3(0.01, 0, 0));
            if (i % 100 == 0) src.setJaw(Instrument::Right, 0.5);
        }
    });
    gui.join();
    const double deadline = 0;  // bounded wait below: at most 2 s for one fresh sample
    (void)deadline;
    std::vector<TrackerSample> got;
    for (int tries = 0; tries < 2000; ++tries) {
        src.drain(got);
        if (!got.empty() && got.back().instrument == Instrument::Right && std::abs(got.back().pose.position_mm.x() - 10.0) < 1e-9) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    src.stop();
    QVERIFY(!got.empty());
    QVERIFY(std::abs(src.pose(Instrument::Right).position_mm.x() - 10.0) < 1e-9);
    double last = -1;
    for (const auto& s : got) {
        if (s.instrument != Instrument::Right) continue;
        QVERIFY(s.pose.position_mm.x() >= last - 1e-12);
        QVERIFY(s.pose.position_mm.x() <= 10.0 + 1e-9);
        last = s.pose.position_mm.x();
    }
    QVERIFY(std::abs(last - 10.0) < 1e-9);
}

QTEST_GUILESS_MAIN(TstTrackerSources)
#include "tst_tracker_sources.moc"
