// `microsim-cli bench runtime [--json] [--seconds S] [--cost-us A,B,C] [--scene-seconds S]`:
// tracker-sample-to-published-snapshot latency, steps per second in lockstep
// vs threaded with stand-in stages of a given cost, snapshot publish cost, and
// steps per second of the shipped scenes' real stages.
#include "bench_registry.h"
#include "bench_runtime_scenes.h"

#include <simcore/runtime/double_buffered.h>
#include <simcore/runtime/simulation_loop.h>
#include <simcore/tracker/scripted_source.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

namespace {

using namespace simcore;
using Clock = std::chrono::steady_clock;

double nowS() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

// Fixed work per step, calibrated once to microseconds on this machine; the
// amount is fixed during the runs (no clock in a step).
volatile double g_sink = 0;
double work(std::uint64_t n, double seed)
{
    double v = seed;
    for (std::uint64_t i = 0; i < n; ++i) v = std::sin(v + 1e-3) * 0.999 + 1e-4;
    return v;
}
double iterationsPerUs()
{
    const auto t0 = Clock::now();
    g_sink = work(2'000'000, 0.3);
    return 2'000'000 / std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

struct StandIn final : Stage {
    StandIn(const char* name, std::uint64_t iters) : name_(name), iters_(iters) {}
    std::string_view name() const override { return name_; }
    void attach(const StepPhase& p) override { out_.attach(&p); }
    void step(const StepContext& ctx) override
    {
        out_.current() = work(iters_, out_.previous() + peer_->out_.previous() * 1e-3 + ctx.instruments[0].pose.position_mm.x() * 1e-6);
    }
    void flip() override { out_.flip(); }
    void reset() override { out_.reset(0.1); }
    std::uint64_t stateHash() const override
    {
        const double v = out_.latest();
        return hashBytes(&v, sizeof v);
    }
    const char* name_;
    std::uint64_t iters_;
    StandIn* peer_ = nullptr;
    DoubleBuffered<double> out_;
};

struct Stages {
    StandIn tissue, suture, collision;
    Stages(double ipu, const std::vector<double>& costUs)
        : tissue("tissue", std::uint64_t(ipu * costUs[0])), suture("suture", std::uint64_t(ipu * costUs[1])),
          collision("collision", std::uint64_t(ipu * costUs[2]))
    {
        tissue.peer_ = &collision;
        suture.peer_ = &tissue;
        collision.peer_ = &suture;
    }
    void addTo(StageRunner& r)
    {
        r.add(tissue);
        r.add(suture);
        r.add(collision);
    }
};

ScriptDef benchScript(double seconds)
{
    ScriptDef d;
    InstrumentScript s;
    for (int k = 0; k <= int(seconds * 10); ++k) {
        Keyframe f;
        f.time_s = k * 0.1;
        f.pose.position_mm = Vec3(std::sin(k), std::cos(k), 0.1 * k);
        s.keyframes.push_back(f);
    }
    d.instruments.push_back(s);
    return d;
}

struct Throughput {
    double stepsPerS = 0;
    std::string hash;
};

Throughput throughput(StageMode mode, double ipu, const std::vector<double>& cost, double seconds)
{
    ScriptedSource src(benchScript(seconds));
    SourceFeed feed({&src});
    Stages st(ipu, cost);
    StageRunner runner(mode);
    st.addTo(runner);
    SimulationLoopDef def;
    def.duration_s = seconds;
    SimulationLoop loop(def, feed, runner);
    const auto t0 = Clock::now();
    const LoopStats s = loop.run();
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    return {double(s.steps) / wall, hashHex(loop.stateHash())};
}

// A live source the bench pushes samples into directly, so the measured latency
// is the runtime's, not a polling source's tick.
class PushSource final : public TrackerSource {
public:
    void start(SourceClock clock) override
    {
        clearStopped();
        std::lock_guard lock(m_);
        clock_ = std::move(clock);
    }
    void stop() override { markStopped(); }
    double push(double x)
    {
        std::lock_guard lock(m_);
        TrackerSample s;
        s.time_s = clock_();
        s.pose.position_mm = Vec3(x, 0, 0);
        publishSample(s);
        advanceHorizon(s.time_s);
        return s.time_s;
    }

private:
    std::mutex m_;
    SourceClock clock_;
};

double percentile(std::vector<double> v, double p)
{
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const std::size_t i = std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5));
    return v[i];
}

struct Latency {
    std::vector<double> us;
    double maxLag_ms = 0;
    std::uint64_t lagSteps = 0;
};

Latency latency(StageMode mode, double ipu, const std::vector<double>& cost, double seconds, std::uint32_t publishEvery)
{
    PushSource src;
    SourceFeed feed({&src});
    Stages st(ipu, cost);
    StageRunner runner(mode);
    st.addTo(runner);
    SimulationLoopDef def;
    def.duration_s = seconds;
    def.realtime = true;
    def.lagThreshold_s = 0.05;
    def.publishEverySteps = publishEvery;
    def.input.dropoutTimeout_s = 1.0;
    SimulationLoop loop(def, feed, runner);
    std::map<long, double> sentAt;  // sequence -> wall time, s
    std::mutex m;
    std::atomic<bool> done{false};
    Latency out;
    std::thread display([&] {
        long seen = -1;
        while (!done.load()) {
            if (loop.snapshots().acquire()) {
                const RenderSnapshot& s = loop.snapshots().front();
                const double t = nowS();
                if (!s.objects.empty()) {
                    const long seq = std::lround(s.objects[0].positions[0]);
                    if (seq > seen) {
                        std::lock_guard lock(m);
                        auto it = sentAt.find(seq);
                        if (it != sentAt.end()) out.us.push_back((t - it->second) * 1e6);
                        seen = seq;
                    }
                }
            } else {
                std::this_thread::sleep_for(std::chrono::microseconds(20));
            }
        }
    });
    loop.start();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (long seq = 1; seq < long(seconds * 1000 / 7) - 20; ++seq) {
        {
            std::lock_guard lock(m);
            sentAt[seq] = nowS();
        }
        src.push(double(seq));
        std::this_thread::sleep_for(std::chrono::microseconds(7000 + (seq * 37) % 1000));  // ~140 Hz, off the step grid
    }
    loop.join();
    done = true;
    display.join();
    out.maxLag_ms = loop.stats().maxLag_s * 1e3;
    out.lagSteps = loop.stats().lagSteps;
    return out;
}

RenderSnapshot bigSnapshot()
{
    RenderSnapshot s;
    for (int o = 0; o < 2; ++o) {
        RenderObject r;
        r.name = o ? "vessel_b" : "vessel_a";
        r.positions.assign(3 * 3000, 0.5f);
        r.surfaces.resize(1);
        r.surfaces[0].indices.assign(3 * 6000, 1);
        s.objects.push_back(std::move(r));
    }
    RenderObject t;
    t.name = "thread";
    t.kind = RenderObject::Kind::Thread;
    t.positions.assign(3 * 200, 0.1f);
    s.objects.push_back(std::move(t));
    return s;
}

struct PublishCost {
    double fillAndPublishUs = 0, publishOnlyUs = 0;
};

PublishCost publishCost()
{
    TripleBuffer<RenderSnapshot> tb(bigSnapshot());
    const RenderSnapshot source = bigSnapshot();
    std::vector<double> full, swap;
    for (int i = 0; i < 2000; ++i) {
        auto t0 = Clock::now();
        RenderSnapshot& b = tb.back();
        b.id = std::uint64_t(i);
        for (std::size_t o = 0; o < source.objects.size(); ++o) b.objects[o].positions = source.objects[o].positions;
        tb.publish();
        full.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
        t0 = Clock::now();
        tb.publish();
        swap.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
        if (i % 3 == 0) tb.acquire();
    }
    return {percentile(full, 0.5), percentile(swap, 0.5)};
}

QString cpuModel()
{
    QFile f(QStringLiteral("/proc/cpuinfo"));
    if (!f.open(QIODevice::ReadOnly)) return {};
    for (const QByteArray& line : f.readAll().split('\n'))
        if (line.startsWith("model name")) return QString::fromUtf8(line.mid(line.indexOf(':') + 1)).trimmed();
    return {};
}

int run(const microsim::bench::BenchArgs& a)
{
    double seconds = 2.0;
    std::vector<double> cost = {300, 120, 150};  // tissue, suture, collision, µs per step
    for (int i = 0; i + 1 < a.args.size(); ++i) {
        if (a.args[i] == QLatin1String("--seconds")) seconds = std::max(0.2, a.args[i + 1].toDouble());
        if (a.args[i] == QLatin1String("--cost-us")) {
            const QStringList p = a.args[i + 1].split(QLatin1Char(','));
            if (p.size() == 3)
                for (int k = 0; k < 3; ++k) cost[std::size_t(k)] = p[k].toDouble();
        }
    }
    const double ipu = iterationsPerUs();
    const Throughput lock = throughput(StageMode::Lockstep, ipu, cost, seconds);
    const Throughput thr = throughput(StageMode::Threaded, ipu, cost, seconds);
    const Throughput lockFree = throughput(StageMode::Lockstep, ipu, {0, 0, 0}, seconds);
    const Throughput thrFree = throughput(StageMode::Threaded, ipu, {0, 0, 0}, seconds);
    const Latency latL = latency(StageMode::Lockstep, ipu, cost, seconds, 1);
    const Latency latT = latency(StageMode::Threaded, ipu, cost, seconds, 1);
    const Latency lat16 = latency(StageMode::Lockstep, ipu, cost, seconds, 16);
    const PublishCost pc = publishCost();
    bool identical = lock.hash == thr.hash && lockFree.hash == thrFree.hash;
    double sceneSeconds = 3.0;
    for (int i = 0; i + 1 < a.args.size(); ++i)
        if (a.args[i] == QLatin1String("--scene-seconds")) sceneSeconds = std::max(0.1, a.args[i + 1].toDouble());
    const QJsonArray scenes = microsim::bench::runtime::sceneThroughput(sceneSeconds, &identical);

    auto latObj = [](const Latency& l) {
        return QJsonObject{{QStringLiteral("median_us"), percentile(l.us, 0.5)},
                           {QStringLiteral("p99_us"), percentile(l.us, 0.99)},
                           {QStringLiteral("samples"), double(l.us.size())},
                           {QStringLiteral("max_lag_ms"), l.maxLag_ms},
                           {QStringLiteral("lag_steps"), double(l.lagSteps)}};
    };
    QJsonObject doc{
        {QStringLiteral("benchmark"), QStringLiteral("runtime")},
        {QStringLiteral("machine"), QStringLiteral("%1, %2 hardware threads").arg(cpuModel()).arg(std::thread::hardware_concurrency())},
        {QStringLiteral("simulated_seconds_per_run"), seconds},
        {QStringLiteral("dt_s"), 1e-3},
        {QStringLiteral("stage_cost_us"), QJsonArray{cost[0], cost[1], cost[2]}},
        {QStringLiteral("steps_per_s"),
         QJsonObject{{QStringLiteral("lockstep"), lock.stepsPerS},
                     {QStringLiteral("threaded"), thr.stepsPerS},
                     {QStringLiteral("threaded_over_lockstep"), thr.stepsPerS / lock.stepsPerS},
                     {QStringLiteral("lockstep_empty_stages"), lockFree.stepsPerS},
                     {QStringLiteral("threaded_empty_stages"), thrFree.stepsPerS}}},
        {QStringLiteral("lockstep_threaded_identical"), identical},
        {QStringLiteral("latency_sample_to_snapshot"),
         QJsonObject{{QStringLiteral("lockstep_publish_every_step"), latObj(latL)},
                     {QStringLiteral("threaded_publish_every_step"), latObj(latT)},
                     {QStringLiteral("lockstep_publish_every_16_steps"), latObj(lat16)}}},
        {QStringLiteral("snapshot_publish"),
         QJsonObject{{QStringLiteral("nodes"), 6200},
                     {QStringLiteral("copy_and_publish_median_us"), pc.fillAndPublishUs},
                     {QStringLiteral("publish_only_median_us"), pc.publishOnlyUs}}},
        {QStringLiteral("scenes"), scenes},
    };
    QTextStream out(stdout);
    if (a.json) {
        out << QJsonDocument(doc).toJson(QJsonDocument::Indented);
    } else {
        out << "runtime benchmark on " << doc[QStringLiteral("machine")].toString() << "\n";
        out << QStringLiteral("steps/s lockstep %1, threaded %2 (ratio %3); empty stages %4 / %5\n")
                   .arg(lock.stepsPerS, 0, 'f', 0).arg(thr.stepsPerS, 0, 'f', 0).arg(thr.stepsPerS / lock.stepsPerS, 0, 'f', 2)
                   .arg(lockFree.stepsPerS, 0, 'f', 0).arg(thrFree.stepsPerS, 0, 'f', 0);
        out << QStringLiteral("latency sample->snapshot median/p99 us: lockstep %1/%2, threaded %3/%4, publish every 16: %5/%6\n")
                   .arg(percentile(latL.us, 0.5), 0, 'f', 0).arg(percentile(latL.us, 0.99), 0, 'f', 0)
                   .arg(percentile(latT.us, 0.5), 0, 'f', 0).arg(percentile(latT.us, 0.99), 0, 'f', 0)
                   .arg(percentile(lat16.us, 0.5), 0, 'f', 0).arg(percentile(lat16.us, 0.99), 0, 'f', 0);
        out << QStringLiteral("snapshot publish (6200 nodes) copy+publish %1 us, publish only %2 us\n")
                   .arg(pc.fillAndPublishUs, 0, 'f', 2).arg(pc.publishOnlyUs, 0, 'f', 3);
        for (const QJsonValue& v : scenes) {
            const QJsonObject r = v.toObject();
            out << QStringLiteral("%1 + %2: steps/s lockstep %3, threaded %4 (ratio %5, real-time factor %6)\n")
                       .arg(r[QStringLiteral("scene")].toString(), r[QStringLiteral("autopilot")].toString())
                       .arg(r[QStringLiteral("lockstep_steps_per_s")].toDouble(), 0, 'f', 0)
                       .arg(r[QStringLiteral("threaded_steps_per_s")].toDouble(), 0, 'f', 0)
                       .arg(r[QStringLiteral("threaded_over_lockstep")].toDouble(), 0, 'f', 2)
                       .arg(r[QStringLiteral("real_time_factor_threaded")].toDouble(), 0, 'f', 2);
        }
        out << "lockstep and threaded identical: " << (identical ? "yes" : "NO") << "\n";
    }
    return identical ? 0 : 1;
}

const microsim::bench::BenchRegistration reg{{"runtime", "tracker-to-snapshot latency, lockstep vs threaded steps/s, publish cost", &run}};

}  // namespace
