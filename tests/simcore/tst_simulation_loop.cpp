// The fixed-step loop: sample consumption, dropout, determinism across modes
// and load, record and replay, pause / resume / restart, snapshots.
#include <simcore/runtime/double_buffered.h>
#include <simcore/runtime/simulation_loop.h>
#include <simcore/tracker/recorded_source.h>
#include <simcore/tracker/scripted_source.h>

#include <QtTest>

#include <atomic>
#include <cmath>
#include <numbers>
#include <thread>

using namespace simcore;

namespace {

ScriptDef script(double seconds)
{
    ScriptDef d;
    d.interpolation = ScriptDef::Interpolation::CatmullRom;
    for (Instrument ins : {Instrument::Left, Instrument::Right}) {
        InstrumentScript s;
        s.instrument = ins;
        const double side = ins == Instrument::Left ? -1.0 : 1.0;
        for (int k = 0; k <= static_cast<int>(seconds * 4); ++k) {
            Keyframe f;
            f.time_s = k * 0.25;
            f.pose.position_mm = Vec3(side * (2 + std::sin(k * 0.7)), std::cos(k * 1.3), 1 + 0.1 * k);
            f.pose.orientation = Quat(Eigen::AngleAxisd(0.2 * k * side, Vec3(0.3, 1, 0.2).normalized()));
            f.jaw = 0.5 + 0.5 * std::sin(k * 0.9);
            s.keyframes.push_back(f);
        }
        d.instruments.push_back(s);
    }
    return d;
}

// A stand-in for tissue / suture / collision: state driven by the instruments
// and by the peers' previous outputs, hashed bit by bit.
struct Driven final : Stage {
    explicit Driven(int id) : id_(id) {}
    std::string_view name() const override { return "driven"; }
    void attach(const StepPhase& p) override { out_.attach(&p); }
    void step(const StepContext& ctx) override
    {
        auto& o = out_.current();
        const auto& prev = out_.previous();
        const auto& peer = peer_->out_.previous();
        o.resize(prev.size());
        const InstrumentState& ins = ctx.instruments[static_cast<std::size_t>(id_ % 2)];
        for (std::size_t i = 0; i < prev.size(); ++i)
            o[i] = 0.9 * prev[i] + 0.05 * std::tanh(peer[(i + 1) % peer.size()]) +
                   0.05 * (ins.pose.position_mm[static_cast<Eigen::Index>(i % 3)] * ins.jaw + (ins.valid ? 0.0 : 1.0));
    }
    void flip() override { out_.flip(); }
    void reset() override { out_.reset(std::vector<double>(32, 0.0)); }
    std::uint64_t stateHash() const override
    {
        const auto& v = out_.latest();
        return hashBytes(v.data(), v.size() * sizeof(double));
    }
    int id_;
    Driven* peer_ = nullptr;
    DoubleBuffered<std::vector<double>> out_;
};

struct Rig {
    Driven a{0}, b{1}, c{2};
    StageRunner runner;
    explicit Rig(StageMode mode) : runner(mode)
    {
        a.peer_ = &b;
        b.peer_ = &c;
        c.peer_ = &a;
        runner.add(a);
        runner.add(b);
        runner.add(c);
    }
};

struct Outcome {
    std::uint64_t hash = 0;
    LoopStats stats;
    std::vector<RuntimeEvent> events;
};

Outcome runScripted(StageMode mode, double seconds, RecordingWriter* rec = nullptr, double duration = 0.0)
{
    ScriptedSource src(script(seconds));
    SourceFeed feed({&src});
    Rig rig(mode);
    SimulationLoopDef def;
    def.duration_s = duration;
    SimulationLoop loop(def, feed, rig.runner, rec);
    Outcome o;
    o.stats = loop.run();
    o.hash = loop.stateHash();
    o.events = loop.events();
    return o;
}

}  // namespace

class TstSimulationLoop : public QObject {
    Q_OBJECT
private slots:
    void stepsConsumeTheSamplesTheyCover();
    void dropoutHoldsStillAndRaisesEvents();
    void determinismAcrossModesAndLoad();
    void recordAndReplayGiveTheSameHash();
    void pauseResumeRestart();
    void realTimeModeReportsLag();
    void snapshotsReachTheDisplay();
};

void TstSimulationLoop::stepsConsumeTheSamplesTheyCover()
{
    ScriptedSource src(script(1.0));
    SourceFeed feed({&src});
    StageRunner runner;
    SimulationLoop loop({}, feed, runner);
    std::size_t consumed = 0;
    bool ok = true;
    double lastTime = -1;
    TrackerSample newestLeft;
    loop.setStepHook([&](const StepContext& ctx) {
        for (const TrackerSample& s : ctx.samples) {
            ok = ok && s.time_s <= ctx.time_s && s.time_s > lastTime;  // each sample once, in the step covering it
            if (s.instrument == Instrument::Left) newestLeft = s;
        }
        for (const TrackerSample& s : ctx.samples) lastTime = std::max(lastTime, s.time_s);
        consumed += ctx.samples.size();
        // With no interpolation delay the state is the newest consumed sample.
        if (newestLeft.time_s > 0) ok = ok && ctx.instruments[0].pose.position_mm == newestLeft.pose.position_mm;
    });
    const LoopStats st = loop.run();
    QVERIFY(ok);
    QCOMPARE(st.steps, std::uint64_t(1000));
    QCOMPARE(consumed, std::size_t(2 * 101));  // 100 Hz, t = 0 .. 1 inclusive, two instruments
}

void TstSimulationLoop::dropoutHoldsStillAndRaisesEvents()
{
    // The left instrument moves until 0.5 s, is silent until 1.0 s, then moves again.
    std::vector<TrackerSample> samples;
    for (int i = 0; i <= 150; ++i) {
        const double t = i * 0.01;
        if (t > 0.5 + 1e-9 && t < 1.0 - 1e-9) continue;
        TrackerSample s;
        s.time_s = t;
        s.pose.position_mm = Vec3(t, 0, 0);
        samples.push_back(s);
    }
    RecordedSource src(samples);
    SourceFeed feed({&src});
    StageRunner runner;
    SimulationLoopDef def;
    def.input.dropoutTimeout_s = 0.1;
    def.duration_s = 1.5;
    SimulationLoop loop(def, feed, runner);
    Vec3 heldAt = Vec3::Constant(-1);
    bool heldStill = true;
    loop.setStepHook([&](const StepContext& ctx) {
        const InstrumentState& l = ctx.instruments[0];
        if (ctx.time_s > 0.61 && ctx.time_s < 0.99) {
            heldStill = heldStill && !l.valid && l.pose.position_mm == Vec3(0.5, 0, 0);
            heldAt = l.pose.position_mm;
        }
    });
    const LoopStats st = loop.run();
    QCOMPARE(st.steps, std::uint64_t(1500));  // the run goes on
    QVERIFY(heldStill);
    QVERIFY(heldAt == Vec3(0.5, 0, 0));
    const auto& ev = loop.events();
    QCOMPARE(ev.size(), std::size_t(2));
    QCOMPARE(ev[0].type, RuntimeEvent::Type::TrackerDropout);
    // Silent for more than 0.1 s after the sample at 0.5 s: the first step ending after 0.6 s.
    QVERIFY(std::abs(ev[0].t - 0.601) < 1e-9);
    QCOMPARE(ev[1].type, RuntimeEvent::Type::TrackerRecovered);
    QVERIFY(std::abs(ev[1].t - 1.0) < 1.5e-3);
    QVERIFY(loop.instruments()[0].valid);
    QVERIFY(loop.instruments()[0].pose.position_mm == Vec3(1.5, 0, 0));
}

void TstSimulationLoop::determinismAcrossModesAndLoad()
{
    const Outcome lock = runScripted(StageMode::Lockstep, 10.0);
    const Outcome thr = runScripted(StageMode::Threaded, 10.0);
    QCOMPARE(lock.stats.steps, std::uint64_t(10000));
    QCOMPARE(thr.stats.steps, lock.stats.steps);
    QCOMPARE(thr.hash, lock.hash);
    // Again with two busy threads competing for this machine's cores.
    std::atomic<bool> stop{false};
    std::vector<std::thread> load;
    for (int i = 0; i < 2; ++i)
        load.emplace_back([&] {
            volatile double x = 0;
            while (!stop.load(std::memory_order_relaxed)) x = x + std::sqrt(x + 1.0);
        });
    const Outcome loaded = runScripted(StageMode::Threaded, 10.0);
    stop = true;
    for (auto& t : load) t.join();
    QCOMPARE(loaded.hash, lock.hash);
}

void TstSimulationLoop::recordAndReplayGiveTheSameHash()
{
    MemorySink sink;
    RecordingHeader h;
    h.programVersion = "test";
    h.sceneName = "stand-in";
    RecordingWriter writer(sink, h, 4096);
    const Outcome live = runScripted(StageMode::Threaded, 3.0, &writer);
    const Recording rec = readRecording(sink.data);
    QVERIFY(rec.finished);
    QCOMPARE(rec.totalSteps, live.stats.steps);
    QCOMPARE(QString::fromStdString(rec.finalStateHash), QString::fromStdString(hashHex(live.hash)));
    for (StageMode mode : {StageMode::Lockstep, StageMode::Threaded}) {
        ReplayFeed feed(rec);
        Rig rig(mode);
        SimulationLoop loop({}, feed, rig.runner);
        const LoopStats st = loop.run();
        QCOMPARE(st.steps, live.stats.steps);
        QCOMPARE(loop.stateHash(), live.hash);
    }
}

void TstSimulationLoop::pauseResumeRestart()
{
    const Outcome reference = runScripted(StageMode::Lockstep, 4.0);
    ScriptedSource src(script(4.0));
    SourceFeed feed({&src});
    Rig rig(StageMode::Threaded);
    SimulationLoop loop({}, feed, rig.runner);
    loop.start();
    loop.pause();
    for (int i = 0; i < 5000 && !loop.holding(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    QVERIFY(loop.holding());
    const double t1 = loop.simulatedTime();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    QCOMPARE(loop.simulatedTime(), t1);  // paused at a boundary: nothing advances
    loop.resume();
    // Let it run a little, then restart: the attempt starts over at step 0 and,
    // with the same input, ends in the same state as an uninterrupted run.
    for (int i = 0; i < 5000 && loop.simulatedTime() < t1 + 0.05 && loop.simulatedTime() < 3.9; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    loop.restart();
    loop.join();
    QCOMPARE(loop.stats().steps, std::uint64_t(4000));
    QCOMPARE(loop.stateHash(), reference.hash);
}

void TstSimulationLoop::realTimeModeReportsLag()
{
    ScriptedSource src(script(1.0));
    SourceFeed feed({&src});
    Rig rig(StageMode::Lockstep);
    SimulationLoopDef def;
    def.realtime = true;
    def.duration_s = 0.2;
    SimulationLoop loop(def, feed, rig.runner);
    const LoopStats st = loop.run();
    QCOMPARE(st.steps, std::uint64_t(200));
    QVERIFY(st.maxLag_s >= 0.0);
    // Lag events are only raised above the threshold, and each is counted.
    for (const auto& e : loop.events())
        if (e.type == RuntimeEvent::Type::Lag) QVERIFY(e.value > def.lagThreshold_s);
    // Real time gives the same state as fast mode: the wall clock never enters a step.
    QCOMPARE(loop.stateHash(), runScripted(StageMode::Lockstep, 1.0, nullptr, 0.2).hash);
}

void TstSimulationLoop::snapshotsReachTheDisplay()
{
    ScriptedSource src(script(2.0));
    SourceFeed feed({&src});
    Rig rig(StageMode::Threaded);
    SimulationLoop loop({}, feed, rig.runner);
    std::atomic<bool> done{false};
    std::uint64_t lastId = 0;
    bool increasing = true;
    std::thread display([&] {
        while (!done.load()) {
            if (loop.snapshots().acquire()) {
                const RenderSnapshot& s = loop.snapshots().front();
                increasing = increasing && s.id > lastId;
                lastId = s.id;
            }
        }
    });
    loop.start();
    loop.join();
    done = true;
    display.join();
    QVERIFY(increasing);
    loop.snapshots().acquire();
    const RenderSnapshot& last = loop.snapshots().front();
    QCOMPARE(last.id, loop.stats().snapshots);
    QCOMPARE(last.time_s, 2.0);
    QCOMPARE(last.objects.size(), std::size_t(2));  // both instruments
    QCOMPARE(loop.stats().snapshots, std::uint64_t(2000 / 16));  // every 16th step; the last is one of them
}

QTEST_GUILESS_MAIN(TstSimulationLoop)
#include "tst_simulation_loop.moc"
