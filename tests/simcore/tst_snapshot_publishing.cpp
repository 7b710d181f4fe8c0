// When the loop publishes snapshots: every N steps, and in real time also once
// publishInterval_s of wall time has passed, so a simulation behind the clock
// still gives the display a fresh state per frame. Publishing never changes a step.
#include <simcore/definition_error.h>
#include <simcore/runtime/double_buffered.h>
#include <simcore/runtime/simulation_loop.h>
#include <simcore/tracker/scripted_source.h>

#include <QtTest>

#include <chrono>
#include <cmath>
#include <thread>

using namespace simcore;

namespace {

ScriptDef script(double seconds)
{
    ScriptDef d;
    InstrumentScript s;
    s.instrument = Instrument::Left;
    for (int k = 0; k <= static_cast<int>(seconds * 10); ++k) {
        Keyframe f;
        f.time_s = k * 0.1;
        f.pose.position_mm = Vec3(std::sin(k * 0.7), std::cos(k * 1.3), 1 + 0.1 * k);
        f.jaw = 0.5;
        s.keyframes.push_back(f);
    }
    d.instruments.push_back(s);
    return d;
}

// A stage whose every step takes at least sleep_ms of wall time: a simulation that
// cannot keep up with the clock. Its state follows the instrument, hashed bit by bit.
struct Slow final : Stage {
    explicit Slow(double sleep_ms) : sleep_ms_(sleep_ms) {}
    std::string_view name() const override { return "slow"; }
    void attach(const StepPhase& p) override { out_.attach(&p); }
    void step(const StepContext& ctx) override
    {
        if (sleep_ms_ > 0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(sleep_ms_));
        const double x = ctx.instruments[0].pose.position_mm.x();
        out_.current() = 0.9 * out_.previous() + 0.1 * x;
    }
    void flip() override { out_.flip(); }
    void reset() override { out_.reset(0.0); }
    std::uint64_t stateHash() const override
    {
        const double v = out_.latest();
        return hashBytes(&v, sizeof v);
    }
    double sleep_ms_;
    DoubleBuffered<double> out_;
};

struct Run {
    LoopStats stats;
    std::uint64_t hash = 0;
};

Run run(bool realtime, double sleep_ms, double interval_s, std::uint32_t every, double duration_s)
{
    ScriptedSource src(script(1.0));
    SourceFeed feed({&src});
    Slow stage(sleep_ms);
    StageRunner runner(StageMode::Threaded);
    runner.add(stage);
    SimulationLoopDef def;
    def.realtime = realtime;
    def.duration_s = duration_s;
    def.publishEverySteps = every;
    def.publishInterval_s = interval_s;
    def.lagThreshold_s = 10.0;  // behind the clock on purpose
    SimulationLoop loop(def, feed, runner);
    Run r;
    r.stats = loop.run();
    r.hash = loop.stateHash();
    return r;
}

}  // namespace

class TstSnapshotPublishing : public QObject {
    Q_OBJECT
private slots:
    void slowRealTimeRunPublishesEveryStep();
    void fastModeIgnoresTheWallClock();
    void intervalZeroPublishesByStepsOnly();
    void badDefinitionsAreRejected();
};

// Every step sleeps 12 ms, longer than the 1/120 s interval: each boundary finds the
// interval passed, so each step publishes (40 steps, 40 snapshots), where steps alone
// would give 40 / 16 rounded down + the last = 3. The state is the fast run's.
void TstSnapshotPublishing::slowRealTimeRunPublishesEveryStep()
{
    const Run slow = run(true, 12.0, 1.0 / 120.0, 16, 0.04);
    QCOMPARE(slow.stats.steps, std::uint64_t(40));
    QCOMPARE(slow.stats.snapshots, std::uint64_t(40));
    QVERIFY(slow.stats.publishTime_s >= 0.0);
    QVERIFY(slow.stats.maxPublish_s <= slow.stats.publishTime_s);
    QVERIFY(slow.stats.wallTime_s >= 40 * 0.012);
    const Run fast = run(false, 0.0, 1.0 / 120.0, 16, 0.04);
    QCOMPARE(slow.hash, fast.hash);
}

// Without the real-time clock the wall time means nothing to a display: by steps only.
void TstSnapshotPublishing::fastModeIgnoresTheWallClock()
{
    const Run r = run(false, 12.0, 1.0 / 120.0, 16, 0.04);
    QCOMPARE(r.stats.steps, std::uint64_t(40));
    QCOMPARE(r.stats.snapshots, std::uint64_t(3));  // steps 16, 32 and the last
}

void TstSnapshotPublishing::intervalZeroPublishesByStepsOnly()
{
    const Run r = run(true, 12.0, 0.0, 16, 0.04);
    QCOMPARE(r.stats.snapshots, std::uint64_t(3));
    QCOMPARE(r.hash, run(false, 0.0, 0.0, 16, 0.04).hash);
}

void TstSnapshotPublishing::badDefinitionsAreRejected()
{
    SimulationLoopDef d;
    d.publishInterval_s = -1.0;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, validate(d));
    d.publishInterval_s = std::nan("");
    QVERIFY_THROWS_EXCEPTION(DefinitionError, validate(d));
    d = {};
    d.threadNice = 20;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, validate(d));
    d.threadNice = -1;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, validate(d));
}

QTEST_GUILESS_MAIN(TstSnapshotPublishing)
#include "tst_snapshot_publishing.moc"
