// `microsim-cli bench collision [--json] [--steps N] [--brute-every N] [--variant expert|expert-10k|3k|10k|scene|scene-10k|all] [--windows S,S,..] [--window-steps N]
//  [--engines fcl-aabb,fcl-obbrss,brute-force] [--vessel-margin MM]` (microsim always runs)
//
// Per step of a deforming two-vessel scene: refit time, each query's time and the
// total, for the microsim sphere trees, FCL 0.7 (AABB and OBBRSS BVHs) and brute
// force, on the same shapes. Every engine must report the same contact counts as
// microsim on every step it runs (closest distances within 1e-6 mm; FCL's counts
// may differ only by contacts within kBand of the reach, which its GJK tolerance
// cannot decide); a mismatch makes the benchmark exit with 1.
#include "bench_collision_engine.h"
#include "bench_collision_recorded.h"
#include "bench_registry.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>
#include <QTextStream>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace microsim::bench::collision {

namespace {

QString machineName()
{
    QFile f(QStringLiteral("/proc/cpuinfo"));
    if (f.open(QIODevice::ReadOnly))
        for (const QByteArray& line : f.readAll().split('\n'))
            if (line.startsWith("model name")) return QString::fromUtf8(line.mid(line.indexOf(':') + 1)).trimmed();
    return QStringLiteral("unknown");
}

// Simulated s of each window's first step. The expert's first stitch (3k vessels,
// the shipped 14 s slots): approach from 0, drive 2.066 s, catch 3.703 s, extract
// 4.858 s, pull 5.786 s, ready 7.510 s. The windows: the end of the approach, the tip
// through vessel a's wall, the needle drawn out of b, and mid-pull, where the thread
// tightens and vessel b's wall follows it.
const std::vector<double> kExpertWindows{1.98, 2.35, 5.0, 6.2};
// expert-10k: the simulation of 10k-node vessels costs minutes of recording, so by
// default two shorter windows: the drive and the pull.
const std::vector<double> kExpert10kWindows{2.35, 6.0};
constexpr int kExpert10kWindowSteps = 50;

double median(std::vector<double> v)
{
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct EngineRecord {
    std::unique_ptr<Engine> engine;
    int every = 1;  // runs on steps k with k % every == 0
    std::vector<double> ms[PhaseCount];
    std::vector<double> total, totalNoSwept;
    long contacts[PhaseCount] = {};
    int steps = 0;
};

struct VariantResult {
    QString name;
    int vesselNodes = 0, vesselTriangles = 0, threadSegments = 0, forcepsTriangles = 0;
    std::vector<EngineRecord> engines;
    int mismatches = 0;
    int borderline = 0;  // FCL counts that differ only within kBand of the reach
    double movedA = 0, movedB = 0;  // mean vessel nodes moved per step
    int steps = 0;                  // timed steps
    QString description;            // recorded runs: scene, autopilot, windows
};

VariantResult runVariant(const QString& name, Scene& scene, int steps, int bruteEvery, const QStringList& engines,
                         QTextStream& err)
{
    VariantResult out;
    out.name = name;
    const SceneSize& size = scene.size;
    out.vesselNodes = static_cast<int>(scene.restA.size());
    out.vesselTriangles = static_cast<int>(scene.vesselTriangles.size());
    out.threadSegments = size.threadSegments;
    out.forcepsTriangles = static_cast<int>(scene.forcepsTriangles.size());
    out.engines.push_back({makeMicrosimEngine(scene), 1, {}, {}, {}, {}, 0});
    if (engines.contains(QLatin1String("fcl-aabb"))) out.engines.push_back({makeFclAabbEngine(scene), 1, {}, {}, {}, {}, 0});
    if (engines.contains(QLatin1String("fcl-obbrss"))) out.engines.push_back({makeFclObbrssEngine(scene), 1, {}, {}, {}, {}, 0});
    if (engines.contains(QLatin1String("brute-force")))
        out.engines.push_back({makeBruteForceEngine(scene), bruteEvery, {}, {}, {}, {}, 0});

    using clock = std::chrono::steady_clock;
    int timed = 0;  // steps timed so far (recorded runs skip their windows' lead frames)
    for (int frame = 0; frame < steps; ++frame) {
        scene.advance(frame + 1);
        if (scene.lead) {
            // The step before a window: the trees follow the jump from the previous
            // window untimed, so that the window's first step refits only its own motion.
            double unused = 0;
            for (auto& r : out.engines) r.engine->run(Refit, scene, unused);
            continue;
        }
        const int k = timed++;
        out.movedA += double(scene.movedA.size());
        out.movedB += double(scene.movedB.size());
        long reference[PhaseCount] = {}, bandLo[PhaseCount] = {}, bandHi[PhaseCount] = {};
        double referenceClosest = 0;
        for (std::size_t e = 0; e < out.engines.size(); ++e) {
            EngineRecord& r = out.engines[e];
            if (k % r.every != 0) continue;
            ++r.steps;
            double total = 0, swept = 0;
            for (int p = 0; p < PhaseCount; ++p) {
                if (!r.engine->supports(p)) continue;
                double closest = 0;
                const auto t0 = clock::now();
                const long n = r.engine->run(p, scene, closest);
                const double ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
                r.ms[p].push_back(ms);
                r.contacts[p] += n;
                total += ms;
                if (p == Swept) swept = ms;
                if (e == 0) {
                    reference[p] = n;
                    if (p == Closest) referenceClosest = closest;
                    if (!r.engine->band(p, scene, bandLo[p], bandHi[p])) bandLo[p] = bandHi[p] = n;
                    continue;
                }
                // Brute force runs the same exact primitives: it must agree to the
                // contact. FCL may differ only on contacts within kBand of the reach.
                const bool fcl = r.every == 1;
                bool ok = n == reference[p];
                if (!ok && fcl && n >= bandLo[p] && n <= bandHi[p]) {
                    ok = true;
                    ++out.borderline;
                    if (out.borderline <= 20)
                        err << name << " step " << k << " " << phaseName(p) << ": " << r.engine->name() << " " << n
                            << " vs microsim " << reference[p] << ", within the " << kBand << " mm band ["
                            << bandLo[p] << ", " << bandHi[p] << "]\n";
                }
                if (p == Closest && std::abs(closest - referenceClosest) > 1e-6) ok = false;
                if (!ok && out.mismatches++ < 20)
                    err << name << " step " << k << " " << phaseName(p) << ": " << r.engine->name() << " " << n
                        << (p == Closest ? QStringLiteral(" (sum %1 mm)").arg(closest, 0, 'g', 12) : QString())
                        << " vs microsim " << reference[p]
                        << (p == Closest ? QStringLiteral(" (sum %1 mm)").arg(referenceClosest, 0, 'g', 12) : QString())
                        << "\n";
            }
            r.total.push_back(total);
            r.totalNoSwept.push_back(total - swept);
        }
    }
    out.steps = timed;
    out.movedA /= std::max(timed, 1);
    out.movedB /= std::max(timed, 1);
    return out;
}

int run(const BenchArgs& args)
{
    int steps = 200, bruteEvery = 50;
    // The expert's windows (simulated s of each window's first step; phases in
    // docs/collision.md): approach, the needle through vessel a's wall, the
    // extraction, the thread pull.
    std::vector<double> windowStarts = kExpertWindows;
    int windowSteps = 100;
    bool windowsGiven = false;  // --windows / --window-steps apply to expert-10k too
    QString variant = QStringLiteral("all");
    // microsim always runs: it is the reference the others are checked against.
    QStringList engines{QStringLiteral("microsim"), QStringLiteral("fcl-aabb"), QStringLiteral("fcl-obbrss"),
                        QStringLiteral("brute-force")};
    QTextStream err(stderr);
    for (int i = 0; i < args.args.size(); ++i) {
        const QString& a = args.args[i];
        const bool hasValue = i + 1 < args.args.size();
        if (a == QLatin1String("--steps") && hasValue) steps = args.args[++i].toInt();
        else if (a == QLatin1String("--brute-every") && hasValue) bruteEvery = args.args[++i].toInt();
        else if (a == QLatin1String("--variant") && hasValue) variant = args.args[++i];
        else if (a == QLatin1String("--engines") && hasValue) engines = args.args[++i].split(QLatin1Char(','));
        else if (a == QLatin1String("--windows") && hasValue) {
            windowStarts.clear();
            for (const QString& t : args.args[++i].split(QLatin1Char(','))) windowStarts.push_back(t.toDouble());
            windowsGiven = true;
        } else if (a == QLatin1String("--window-steps") && hasValue) {
            windowSteps = args.args[++i].toInt();
            windowsGiven = true;
        }
        else if (a == QLatin1String("--vessel-margin") && hasValue) setMicrosimVesselMargin(args.args[++i].toDouble());
        else {
            err << "usage: microsim-cli bench collision [--json] [--steps N] [--brute-every N] [--variant expert|expert-10k|3k|10k|scene|scene-10k|all] [--windows S,S,..] [--window-steps N] [--engines fcl-aabb,fcl-obbrss,brute-force] [--vessel-margin MM]\n";
            return 2;
        }
    }
    const QStringList variants{"expert", "expert-10k", "3k", "10k", "scene", "scene-10k", "all"};
    if (steps < 1 || bruteEvery < 1 || windowSteps < 1 || windowStarts.empty() || !variants.contains(variant)) {
        err << "bench collision: --steps, --window-steps and --brute-every must be >= 1, --windows a list of times, --variant expert, expert-10k, 3k, 10k, scene, scene-10k or all\n";
        return 2;
    }

    std::vector<VariantResult> results;
    const bool all = variant == QLatin1String("all");
    if (all || variant == QLatin1String("3k")) {
        Scene s(SceneSize{});
        results.push_back(runVariant(QStringLiteral("3k"), s, steps, bruteEvery, engines, err));
    }
    if (all || variant == QLatin1String("10k")) {
        SceneSize big;
        big.vesselNodes = 10000;
        Scene s(big);
        results.push_back(runVariant(QStringLiteral("10k"), s, steps, bruteEvery, engines, err));
    }
    // The shipped scene's stages themselves: the motion the collision stage really
    // sees. `expert`: the stitch autopilot's windows (the main variant); `scene`:
    // the forceps taking and lifting vessel a's wall (grasp-lift closes its jaws at 2.9 s).
    struct Recorded {
        QString name, autopilot;
        std::vector<RecordWindow> windows;
        int nodes;
        bool inAll;
    };
    std::vector<RecordWindow> expertWindows;
    for (double t : windowStarts) expertWindows.push_back({t, windowSteps});
    std::vector<RecordWindow> expert10kWindows = expertWindows;
    if (!windowsGiven) {
        expert10kWindows.clear();
        for (double t : kExpert10kWindows) expert10kWindows.push_back({t, kExpert10kWindowSteps});
    }
    const std::vector<Recorded> recorded{
        {QStringLiteral("expert"), QStringLiteral("expert"), expertWindows, 0, true},
        {QStringLiteral("expert-10k"), QStringLiteral("expert"), expert10kWindows, 10000, false},
        {QStringLiteral("scene"), QStringLiteral("grasp-lift"), {{2.801, steps}}, 0, true},
        {QStringLiteral("scene-10k"), QStringLiteral("grasp-lift"), {{2.801, steps}}, 10000, false}};
    for (const Recorded& rv : recorded) {
        if (!(variant == rv.name || (all && rv.inAll))) continue;
        const auto t0 = std::chrono::steady_clock::now();
        const RecordedRun run = recordRun(QStringLiteral("end-to-end-1mm"), rv.autopilot, rv.windows, rv.nodes);
        err << "bench collision: " << rv.name << ": " << run.description << " (recorded in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s)\n";
        Scene s(run.frames, run.triangles);
        results.push_back(runVariant(rv.name, s, s.frameCount() - 1, bruteEvery, engines, err));
        results.back().description = run.description;
    }
    // The main variant first.
    std::stable_sort(results.begin(), results.end(), [](const VariantResult& a, const VariantResult& b) {
        return a.name.startsWith(QLatin1String("expert")) && !b.name.startsWith(QLatin1String("expert"));
    });
    int mismatches = 0;
    for (const auto& v : results) mismatches += v.mismatches;

    if (args.json) {
        QJsonArray rows, variants;
        for (const auto& v : results) {
            variants.append(QJsonObject{{"variant", v.name}, {"vesselNodes", v.vesselNodes},
                                        {"vesselTriangles", v.vesselTriangles}, {"threadSegments", v.threadSegments},
                                        {"forcepsTriangles", v.forcepsTriangles}, {"mismatches", v.mismatches},
                                        {"borderline", v.borderline}, {"movedNodesA", v.movedA},
                                        {"movedNodesB", v.movedB}, {"steps", v.steps},
                                        {"source", v.description}});
            for (const auto& r : v.engines) {
                auto row = [&](const QString& phase, double ms, qint64 contacts) {
                    QJsonObject o{{"variant", v.name}, {"engine", r.engine->name()}, {"phase", phase}, {"ms", ms}, {"steps", r.steps}};
                    if (contacts >= 0) o.insert("contacts", contacts);
                    rows.append(o);
                };
                for (int p = 0; p < PhaseCount; ++p)
                    if (r.engine->supports(p)) row(QString::fromLatin1(phaseName(p)), median(r.ms[p]), p == Refit ? -1 : r.contacts[p]);
                row(QStringLiteral("total"), median(r.total), -1);
                row(QStringLiteral("total-without-swept"), median(r.totalNoSwept), -1);
            }
        }
        const QJsonObject doc{{"benchmark", "collision"},
                              {"machine", machineName()},
                              {"steps", steps},
                              {"bruteForceEvery", bruteEvery},
                              {"stepSeconds", Scene::dt},
                              {"variants", variants},
                              {"mismatches", mismatches},
                              {"rows", rows}};
        std::fputs(QJsonDocument(doc).toJson(QJsonDocument::Indented).constData(), stdout);
    } else {
        QTextStream out(stdout);
        out << "collision benchmark on " << machineName() << ", " << steps << " steps of " << Scene::dt * 1e3
            << " ms; brute force every " << bruteEvery << " steps; medians in ms per step\n";
        for (const auto& v : results) {
            out << "\nvariant " << v.name << ": 2 vessels x " << v.vesselNodes << " nodes / " << v.vesselTriangles
                << " triangles, thread " << v.threadSegments << " segments, 2 forceps x " << v.forcepsTriangles
                << " triangles; vessel nodes moved per step (mean): a " << v.movedA << ", b " << v.movedB << "\n";
            out << QStringLiteral("%1").arg("phase", -22);
            for (const auto& r : v.engines) out << QStringLiteral("%1").arg(r.engine->name(), 13);
            out << QStringLiteral("%1\n").arg("contacts", 12);
            for (int p = 0; p < PhaseCount; ++p) {
                out << QStringLiteral("%1").arg(phaseName(p), -22);
                for (const auto& r : v.engines)
                    out << (r.engine->supports(p) ? QStringLiteral("%1").arg(median(r.ms[p]), 13, 'f', 4) : QStringLiteral("%1").arg("n/a", 13));
                out << QStringLiteral("%1\n").arg(p == Refit ? QString("-") : QString::number(v.engines[0].contacts[p]), 12);
            }
            out << QStringLiteral("%1").arg("total", -22);
            for (const auto& r : v.engines) out << QStringLiteral("%1").arg(median(r.total), 13, 'f', 4);
            out << "\n" << QStringLiteral("%1").arg("total-without-swept", -22);
            for (const auto& r : v.engines) out << QStringLiteral("%1").arg(median(r.totalNoSwept), 13, 'f', 4);
            out << "\nmismatches: " << v.mismatches << ", FCL differences within " << kBand << " mm of the reach: " << v.borderline << "\n";
        }
    }
    if (mismatches > 0) err << "bench collision: " << mismatches << " contact-count mismatches between engines\n";
    return mismatches > 0 ? 1 : 0;
}

const BenchRegistration reg{{"collision", "sphere trees vs FCL 0.7 vs brute force on deforming vessels", &run}};

}  // namespace
}  // namespace microsim::bench::collision
