// `microsim-cli bench tissue [--json] [--quick] [--plot FILE.svg] [--cache DIR|--no-cache]`
// The tracking benchmark of issue 3: every quasi-static solver, warm-started, given
// the same wall-clock budget per frame, against converged references.
#include "bench_registry.h"
#include "bench_tissue_plot.h"
#include "bench_tissue_scenario.h"
#ifdef MICROSIM_HAVE_BULLET
#include "bench_tissue_bullet.h"
#endif

#include <simcore/tissue/grid_multigrid.h>
#include <simcore/tissue/pcg_newton.h>
#include <simcore/tissue/relaxation.h>

#include <Eigen/SparseCholesky>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <QThread>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace microsim::bench::tissue {
namespace {

using simcore::MassSpringState;
using simcore::Vec3;
using Clock = std::chrono::steady_clock;
const Vec3 kGravity(0.0, 0.0, -9810.0);
constexpr const char* kDefaultSolver = "newton-pcg";

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

struct Tracking {
    double meanError = 0, worstError = 0, meanResidual = 0, meanFrameMs = 0, worstFrameMs = 0, meanIterations = 0;
    double meanCoarse = 0;  // newton-pcg: coarse corrections per frame (counted in meanIterations too)
};

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

// Cost of one work unit: median of 5 on the first frame, measured before tracking
// so that one slow sample (a shared machine) cannot starve a whole run. Each sample
// starts the frame afresh and times its first unit ([0]: for CG-step units the one
// that opens a Newton iteration, as every frame's first does), its second ([1]: for
// CG-step units one that continues the iteration; otherwise a second whole iteration)
// and, for newton-pcg, a coarse correction ([2]).
enum UnitKind { kOpens, kContinues, kCoarse, kUnitKinds };
// newton-pcg spends what is left of a frame's budget after its CG units, when that is
// too little for another, on one coarse correction (PcgNewtonSolver::coarseCorrection).
bool gCoarse = true;

std::array<double, kUnitKinds> unitCost(const Scenario& sc, simcore::QuasiStaticSolver& solver)
{
    auto* pcg = dynamic_cast<simcore::PcgNewtonSolver*>(&solver);
    std::vector<double> c[kUnitKinds];
    for (int k = 0; k < 5; ++k) {
        MassSpringState s = simcore::restState(sc.vessel.mesh);
        if (pcg) pcg->resetWarmStart(s);
        sc.apply(s, 1);
        solver.prepare(s);
        auto timed = [&](std::vector<double>& v) {
            const auto t0 = Clock::now();
            solver.iterate(s);
            v.push_back(msSince(t0));
        };
        timed(c[kOpens]);
        timed(c[kContinues]);
        if (pcg && gCoarse) {
            const auto t0 = Clock::now();
            pcg->coarseCorrection(s);
            c[kCoarse].push_back(msSince(t0));
        }
    }
    return {median(c[kOpens]), median(c[kContinues]), c[kCoarse].empty() ? 0.0 : median(c[kCoarse])};
}

// Runs the 30 frames from the rest shape. Each frame: place the grabs, prepare
// (constraint updates, predictor), then iterate while the next iteration is
// expected to fit the budget (median of the calibration and the last 8 measured
// iteration costs; zero iterations when even one does not fit).
bool gFrameLog = false;  // --frame-log: one stderr line per tracked frame

Tracking track(const Scenario& sc, const References& refs, simcore::QuasiStaticSolver& solver, double budgetMs)
{
    const std::array<double, kUnitKinds> calibrated = unitCost(sc, solver);
    if (gFrameLog)
        std::fprintf(stderr, "  unit costs: opens %.3f ms, continues %.3f ms, coarse %.3f ms\n", calibrated[kOpens],
                     calibrated[kContinues], calibrated[kCoarse]);
    MassSpringState s = simcore::restState(sc.vessel.mesh);
    if (auto* p = dynamic_cast<simcore::PcgNewtonSolver*>(&solver)) {
        p->resetWarmStart(s);
        p->dropCachedColumns();  // the calibration held the first grab already
    }
    Tracking t;
    // CG-step units come in two kinds of different cost: the one that opens a Newton
    // iteration (linearisation, V-cycle, product) and those that continue it (V-cycle,
    // product); a frame's coarse correction is a third. Each kind has its own running
    // estimate; the calibration seeds them.
    auto* pcg = dynamic_cast<simcore::PcgNewtonSolver*>(&solver);
    const bool twoKinds = pcg && pcg->def().workUnit == simcore::PcgWorkUnit::CgStep;
    std::vector<double> recent[kUnitKinds] = {{calibrated[kOpens]}, {twoKinds ? calibrated[kContinues] : calibrated[kOpens]},
                                              {calibrated[kCoarse]}};
    double iterCost = calibrated[0];
    for (int f = 1; f <= sc.frames; ++f) {
        sc.apply(s, f);
        const auto t0 = Clock::now();
        solver.prepare(s);
        const double prepareMs = msSince(t0);
        int it = 0, coarse = 0;
        auto timedUnit = [&](int kind, auto&& unit) {
            const auto ti = Clock::now();
            unit();
            auto& r = recent[kind];
            r.push_back(msSince(ti));
            if (r.size() > 9) r.erase(r.begin() + 1);  // keep the calibration
            ++it;
        };
        for (;;) {
            // A frame's first unit always opens (the grabs moved).
            const int kind = twoKinds && it > 0 && pcg->iterationOpen() ? kContinues : kOpens;
            iterCost = median(recent[kind]);
            if (msSince(t0) + iterCost <= budgetMs) {
                timedUnit(kind, [&] { solver.iterate(s); });
                continue;
            }
            if (pcg && gCoarse && coarse == 0 && msSince(t0) + median(recent[kCoarse]) <= budgetMs) {
                timedUnit(kCoarse, [&] { pcg->coarseCorrection(s); });
                coarse = 1;
                continue;
            }
            break;
        }
        const double frameMs = msSince(t0);
        t.meanFrameMs += frameMs / sc.frames;
        t.worstFrameMs = std::max(t.worstFrameMs, frameMs);
        t.meanIterations += double(it) / sc.frames;
        t.meanCoarse += double(coarse) / sc.frames;
        const double e = sc.error(s, refs.frames[f - 1]);
        t.meanError += e / sc.frames;
        t.worstError = std::max(t.worstError, e);
        t.meanResidual += solver.model().residual(s).relative() / sc.frames;
        if (gFrameLog)
            std::fprintf(stderr, "  frame %2d: prepare %.2f ms, %d units (%d coarse; unit %.2f ms), frame %.2f ms, error %.4g\n", f,
                         prepareMs, it, coarse, iterCost, frameMs, e);
    }
    return t;
}

// --probe N: fixed N units per frame, error and relative residual after every unit,
// and a hash of the final positions (stderr). --probe-direct F: from frame F on, also
// converge newton-direct from the tracked state and print its error, and the energy and
// negative pivots of the exact stiffness (Sylvester inertia of its LDLT: the number of
// unstable directions) there and at the reference. --probe-times: median costs of the
// solver's passes at the last reference frame instead.
int gProbeDirect = 0;
bool gProbeTimes = false;

void probe(const Scenario& sc, const References& refs, simcore::QuasiStaticSolver& solver, int units)
{
    if (gProbeTimes) {
        const auto& mesh = sc.vessel.mesh;
        const simcore::ForceModel& m = solver.model();
        MassSpringState st = simcore::restState(mesh);
        st.positions = refs.frames.back();
        std::vector<Vec3> f;
        std::vector<Eigen::Matrix3d> blocks;
        std::vector<int> dof;
        const int n = simcore::freeDofMap(mesh, simcore::restState(mesh), dof);
        std::vector<std::array<int, 2>> ld(m.linkCount());
        for (std::size_t l = 0; l < ld.size(); ++l) ld[l] = {dof[m.linkNode(l, 0)], dof[m.linkNode(l, 1)]};
        simcore::GridMultigrid mg(mesh.grid, dof, n);
        mg.setFineLinks(ld);
        mg.setOperator(m.stiffness(mesh.restPositions, st.broken, dof, n, true), std::vector<std::uint8_t>(n, 1));
        Eigen::VectorXd x = Eigen::VectorXd::Random(3 * n), y, z;
        auto time = [&](const char* what, auto fn) {
            std::vector<double> c;
            for (int k = 0; k < 21; ++k) {
                const auto t0 = Clock::now();
                fn();
                c.push_back(msSince(t0));
            }
            std::fprintf(stderr, "%s: %.3f ms\n", what, median(c));
        };
        time("forces", [&] { m.forces(st.positions, st.broken, f); });
        time("residual", [&] { (void)m.residual(st); });
        time("linkBlocks", [&] { m.linkBlocks(st.positions, st.broken, blocks); });
        time("forcesAndBlocks", [&] { m.forcesAndBlocks(st.positions, st.broken, f, blocks); });
        time("setFineBlocks", [&] { mg.setFineBlocks(blocks); });
        time("linkProduct", [&] { simcore::linkProduct(ld, blocks, x, y); });
        time("vcycle", [&] { mg.apply(x, z); });
        time("coarse", [&] { mg.applyCoarse(x, z); });
        {
            const auto ls = mg.levelSizes();
            const auto nz = mg.levelNonZeros();
            for (std::size_t l = 0; l < ls.size(); ++l) std::fprintf(stderr, "level %zu: %d nodes, %ld nonzeros\n", l, ls[l], nz[l]);
        }
        if (auto* pcg = dynamic_cast<simcore::PcgNewtonSolver*>(&solver)) {
            MassSpringState cs = st;
            sc.apply(cs, sc.frames);
            pcg->resetWarmStart(cs);
            pcg->prepare(cs);
            time("coarseCorrection", [&] { pcg->coarseCorrection(cs); });
        }
        return;
    }
    MassSpringState s = simcore::restState(sc.vessel.mesh);
    if (auto* p = dynamic_cast<simcore::PcgNewtonSolver*>(&solver)) p->resetWarmStart(s);
    for (int f = 1; f <= sc.frames; ++f) {
        sc.apply(s, f);
        solver.prepare(s);
        std::fprintf(stderr, "frame %2d predictor %.3g (res %.2g):", f, sc.error(s, refs.frames[f - 1]), solver.model().residual(s).relative());
        for (int k = 0; k < units; ++k) {
            solver.iterate(s);
            std::fprintf(stderr, " %.3g (%.2g)", sc.error(s, refs.frames[f - 1]), solver.model().residual(s).relative());
        }
        if (gProbeDirect > 0 && f >= gProbeDirect) {
            MassSpringState c = s;
            simcore::NewtonSolver nd(sc.vessel.mesh, kGravity);
            const double rel = nd.solve(c, 1e-10, 40);
            std::fprintf(stderr, " | direct from here: %.3g (res %.2g)", sc.error(c, refs.frames[f - 1]), rel);
            auto inertia = [&](const MassSpringState& st) {
                std::vector<int> dof;
                const int n = simcore::freeDofMap(sc.vessel.mesh, st, dof);
                Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(nd.model().stiffness(st.positions, st.broken, dof, n, false));
                int neg = 0;
                for (int i = 0; i < ldlt.vectorD().size(); ++i) neg += ldlt.vectorD()[i] < 0;
                return neg;
            };
            MassSpringState r = c;
            r.positions = refs.frames[f - 1];
            std::fprintf(stderr, " tracked energy %.9g neg %d; direct energy %.9g neg %d; reference energy %.9g neg %d",
                         nd.model().potentialEnergy(s.positions, s.broken), inertia(s),
                         nd.model().potentialEnergy(c.positions, c.broken), inertia(c),
                         nd.model().potentialEnergy(r.positions, r.broken), inertia(r));
        }
        std::fprintf(stderr, "\n");
    }
    std::uint64_t h = 1469598103934665603ull;
    for (const Vec3& p : s.positions)
        for (int r = 0; r < 3; ++r) {
            std::uint64_t b;
            std::memcpy(&b, &p[r], 8);
            h = (h ^ b) * 1099511628211ull;
        }
    std::fprintf(stderr, "state hash %016llx\n", static_cast<unsigned long long>(h));
}

#ifdef MICROSIM_HAVE_BULLET
Tracking trackBullet(const Scenario& sc, const References& refs, BulletPeer& peer, double budgetMs)
{
    peer.reset();
    Tracking t;
    double stepCost = 0.0;
    MassSpringState s = simcore::restState(sc.vessel.mesh);
    const simcore::ForceModel model(sc.vessel.mesh, kGravity);
    for (int f = 1; f <= sc.frames; ++f) {
        const auto t0 = Clock::now();
        peer.apply(f);
        int it = 0;
        while (msSince(t0) + stepCost <= budgetMs) {
            const auto ti = Clock::now();
            peer.step();
            const double c = msSince(ti);
            stepCost = stepCost == 0.0 ? c : 0.8 * stepCost + 0.2 * c;
            ++it;
        }
        const double frameMs = msSince(t0);
        t.meanFrameMs += frameMs / sc.frames;
        t.worstFrameMs = std::max(t.worstFrameMs, frameMs);
        t.meanIterations += double(it) / sc.frames;
        sc.apply(s, f);
        peer.positions(s.positions);
        const double e = sc.error(s, refs.frames[f - 1]);
        t.meanError += e / sc.frames;
        t.worstError = std::max(t.worstError, e);
        t.meanResidual += model.residual(s).relative() / sc.frames;
    }
    return t;
}
#endif

// Cold start at the last frame's grab: error against solver time.
Curve convergence(const Scenario& sc, const References& refs, simcore::QuasiStaticSolver& solver, double capMs,
                  const QString& label)
{
    MassSpringState s = simcore::restState(sc.vessel.mesh);
    if (auto* p = dynamic_cast<simcore::PcgNewtonSolver*>(&solver)) p->resetWarmStart(s);
    sc.apply(s, sc.frames);
    Curve c;
    c.label = label;
    double elapsed = 0.0;
    const auto t0 = Clock::now();
    solver.prepare(s);
    elapsed += msSince(t0);
    c.points.push_back({std::max(elapsed, 1e-3), sc.error(s, refs.frames.back())});
    double nextRecord = elapsed;
    while (elapsed < capMs) {
        const auto ti = Clock::now();
        solver.iterate(s);
        elapsed += msSince(ti);
        if (elapsed >= nextRecord || elapsed >= capMs) {
            const double e = sc.error(s, refs.frames.back());
            c.points.push_back({elapsed, e});
            nextRecord = elapsed * 1.08;  // log-spaced samples
            if (e < 1e-4) break;
        }
    }
    return c;
}

double timeTo(const Curve& c, double level)
{
    for (const auto& p : c.points)
        if (p.second <= level) return p.first;
    return std::numeric_limits<double>::quiet_NaN();
}

QJsonValue jsonMs(double v) { return std::isnan(v) ? QJsonValue() : QJsonValue(std::round(v * 100) / 100); }

const char* preconditionerName(simcore::PcgPreconditioner p)
{
    switch (p) {
    case simcore::PcgPreconditioner::RestCholesky: return "rest-cholesky";
    case simcore::PcgPreconditioner::IncompleteCholesky: return "incomplete-cholesky";
    case simcore::PcgPreconditioner::Multigrid: return "multigrid";
    }
    return "?";
}

struct RelaxParams {
    double alphaScale = 1.0, maxDistance = std::numeric_limits<double>::infinity(), cutoff = 0.0;
};

void setRelax(simcore::RelaxationSolver& r, const RelaxParams& p)
{
    r.def().alphaScale = p.alphaScale;
    r.def().maxDistance_mm = p.maxDistance;
    r.def().forceCutoff_uN = p.cutoff;
}

QString machineName()
{
    QFile f(QStringLiteral("/proc/cpuinfo"));
    if (f.open(QIODevice::ReadOnly))
        for (const QByteArray& line : f.readAll().split('\n'))
            if (line.startsWith("model name")) return QString::fromLatin1(line.mid(line.indexOf(':') + 1).trimmed());
    return QStringLiteral("unknown");
}

double loadAverage()
{
    QFile f(QStringLiteral("/proc/loadavg"));
    if (!f.open(QIODevice::ReadOnly)) return -1.0;
    return f.readAll().split(' ').value(0).toDouble();
}

int run(const BenchArgs& args)
{
    QStringList a = args.args;
    const bool quick = a.removeAll(QStringLiteral("--quick")) > 0;
    const bool noCache = a.removeAll(QStringLiteral("--no-cache")) > 0;
    // Quick exploration of the default solver's settings: its tracking rows only.
    const bool pcgOnly = a.removeAll(QStringLiteral("--pcg-only")) > 0;
    const bool exactTangent = a.removeAll(QStringLiteral("--exact-tangent")) > 0;
    gCoarse = a.removeAll(QStringLiteral("--no-coarse")) == 0;
    // The default solver spends a budget in CG-step units (PcgWorkUnit::CgStep): a frame
    // whose budget is smaller than a whole Newton iteration still takes part of one.
    QString workUnit = QStringLiteral("cg");
    gFrameLog = a.removeAll(QStringLiteral("--frame-log")) > 0;
    int localSweeps = -1, cgIterations = -1, mgDegree = -1, probeUnits = 0;
    QString preconditioner;
    QList<int> sizesOption;
    QList<double> deltasOption;
    QString plotPath, cacheDir = QDir::temp().filePath(QStringLiteral("microsim-bench-cache"));
    for (int i = 0; i < a.size(); ++i) {
        if (a[i] == QLatin1String("--plot") && i + 1 < a.size()) plotPath = a[++i];
        else if (a[i] == QLatin1String("--cache") && i + 1 < a.size()) cacheDir = a[++i];
        else if (a[i] == QLatin1String("--local-sweeps") && i + 1 < a.size()) localSweeps = a[++i].toInt();
        else if (a[i] == QLatin1String("--cg-iterations") && i + 1 < a.size()) cgIterations = a[++i].toInt();
        else if (a[i] == QLatin1String("--preconditioner") && i + 1 < a.size()) preconditioner = a[++i];
        else if (a[i] == QLatin1String("--mg-degree") && i + 1 < a.size()) mgDegree = a[++i].toInt();
        else if (a[i] == QLatin1String("--probe") && i + 1 < a.size()) probeUnits = a[++i].toInt();
        else if (a[i] == QLatin1String("--probe-direct") && i + 1 < a.size()) gProbeDirect = a[++i].toInt();
        else if (a[i] == QLatin1String("--probe-times")) gProbeTimes = true;
        else if (a[i] == QLatin1String("--work-unit") && i + 1 < a.size()) workUnit = a[++i];
        else if (a[i] == QLatin1String("--deltas") && i + 1 < a.size()) {
            for (const QString& v : a[++i].split(QLatin1Char(','))) deltasOption.append(v.toDouble());
        } else if (a[i] == QLatin1String("--sizes") && i + 1 < a.size()) {
            for (const QString& v : a[++i].split(QLatin1Char(','))) sizesOption.append(v.toInt());
        }
        else {
            std::fprintf(stderr, "bench tissue: unknown option '%s'\n"
                                 "usage: microsim-cli bench tissue [--json] [--quick] [--plot FILE.svg] [--cache DIR | --no-cache] [--sizes 1000,3000,...] [--deltas 0.2,1] [--local-sweeps N] [--cg-iterations N] [--preconditioner cholesky|ic|multigrid] [--mg-degree N] [--exact-tangent] [--no-coarse] [--work-unit iteration|cg] [--pcg-only] [--frame-log] [--probe N [--probe-direct F] [--probe-times]]\n",
                         qPrintable(a[i]));
            return 2;
        }
    }
    if (noCache) cacheDir.clear();
    QTextStream err(stderr);
    const QList<int> sizes = !sizesOption.isEmpty() ? sizesOption : quick ? QList<int>{1000, 3000} : QList<int>{1000, 3000, 10000};
    const QList<double> budgets{2.0, 10.0, 33.0};
    const QList<double> deltas = deltasOption.isEmpty() ? QList<double>{0.2, 1.0} : deltasOption;
    const double load0 = loadAverage();
    QElapsedTimer wall;
    wall.start();

    QJsonArray rows, refInfo;
    std::vector<Curve> curves;
    for (int size : sizes) {
        simcore::PcgNewtonSolver* pcgPtr = nullptr;
        std::unique_ptr<simcore::PcgNewtonSolver> pcg;
        std::unique_ptr<simcore::RelaxationSolver> relax;
        std::unique_ptr<simcore::NewtonSolver> direct;
        std::vector<RelaxParams> tuned(budgets.size());
#ifdef MICROSIM_HAVE_BULLET
        std::unique_ptr<BulletPeer> bullet;
#endif
        for (double delta : deltas) {
            const Scenario sc(size, delta);
            err << "tissue: " << sc.nodes() << " nodes, delta " << delta << " R: references..." << Qt::endl;
            const References refs = computeReferences(sc, cacheDir);
            refInfo.append(QJsonObject{{"nodes", sc.nodes()}, {"delta", delta}, {"worst_relative_residual", refs.worstResidual},
                                       {"saddle_escapes", refs.escapes}, {"cached", refs.fromCache}, {"seconds", refs.seconds}});
            if (!pcg) {
                const auto t0 = Clock::now();
                pcg = std::make_unique<simcore::PcgNewtonSolver>(sc.vessel.mesh, kGravity);
                if (localSweeps >= 0) pcg->def().localSweeps = localSweeps;
                if (cgIterations > 0) pcg->def().cgIterations = cgIterations;
                if (preconditioner == QLatin1String("ic")) pcg->def().preconditioner = simcore::PcgPreconditioner::IncompleteCholesky;
                else if (preconditioner == QLatin1String("cholesky")) pcg->def().preconditioner = simcore::PcgPreconditioner::RestCholesky;
                else if (preconditioner == QLatin1String("multigrid")) pcg->def().preconditioner = simcore::PcgPreconditioner::Multigrid;
                if (mgDegree > 0) pcg->def().multigrid.smootherDegree = mgDegree;
                if (exactTangent) pcg->def().exactTangent = true;
                if (workUnit == QLatin1String("cg")) pcg->def().workUnit = simcore::PcgWorkUnit::CgStep;
                else if (workUnit == QLatin1String("iteration")) pcg->def().workUnit = simcore::PcgWorkUnit::NewtonIteration;
                pcgPtr = pcg.get();
                err << "tissue: newton-pcg factor " << msSince(t0) << " ms, " << pcg->factorNonZeros() << " nonzeros" << Qt::endl;
                relax = std::make_unique<simcore::RelaxationSolver>(sc.vessel.mesh, kGravity);
                direct = std::make_unique<simcore::NewtonSolver>(sc.vessel.mesh, kGravity);
            }
            // The paper's relaxation at its best: alpha searched per mesh, distance
            // limit and force cutoff per budget (tuned at delta = 0.2 R, reused at 1 R).
            if (probeUnits > 0) {
                probe(sc, refs, *pcgPtr, probeUnits);
                continue;
            }
            if (pcgOnly) {
                for (double budget : budgets) {
                    const Tracking tp = track(sc, refs, *pcgPtr, budget);
                    err << "tissue: " << sc.nodes() << " nodes delta " << delta << " budget " << budget << " ms: newton-pcg mean "
                        << tp.meanError << " worst " << tp.worstError << " iterations/frame " << tp.meanIterations
                        << " (coarse " << tp.meanCoarse << ") frame ms " << tp.meanFrameMs << " worst frame ms " << tp.worstFrameMs
                        << Qt::endl;
                }
                continue;
            }
            if (delta == deltas.first()) {
                RelaxParams best;
                double bestErr = 1e300;
                for (double as : {0.5, 1.0, 1.5, 1.9}) {  // stable below 2 (tst_tissue_quasi_static)
                    RelaxParams p;
                    p.alphaScale = as;
                    setRelax(*relax, p);
                    const double e = track(sc, refs, *relax, 10.0).meanError;
                    if (std::isfinite(e) && e < bestErr) bestErr = e, best = p;
                }
                const double R = sc.def.outerRadius_mm;
                for (int b = 0; b < budgets.size(); ++b) {
                    RelaxParams bp = best;
                    double be = 1e300;
                    for (double dist : {std::numeric_limits<double>::infinity(), 4.0 * R, 2.0 * R})
                        for (double cut : quick ? std::vector<double>{0.0, 1.0} : std::vector<double>{0.0, 0.1, 1.0}) {
                            RelaxParams p = best;
                            p.maxDistance = dist;
                            p.cutoff = cut;
                            setRelax(*relax, p);
                            const double e = track(sc, refs, *relax, budgets[b]).meanError;
                            if (std::isfinite(e) && e < be) be = e, bp = p;
                        }
                    tuned[b] = bp;
                }
            }
            for (int b = 0; b < budgets.size(); ++b) {
                const double budget = budgets[b];
                setRelax(*relax, tuned[b]);
                const Tracking tr = track(sc, refs, *relax, budget);
                const Tracking tp = track(sc, refs, *pcgPtr, budget);
                auto row = [&](const char* name, const Tracking& t, QJsonObject params) {
                    QJsonObject r{{"solver", name}, {"nodes", sc.nodes()}, {"budget_ms", budget}, {"delta", delta},
                                  {"mean_error", t.meanError}, {"worst_error", t.worstError},
                                  {"default", QString::fromLatin1(name) == QLatin1String(kDefaultSolver)},
                                  {"mean_residual", t.meanResidual}, {"frame_ms", t.meanFrameMs}, {"worst_frame_ms", t.worstFrameMs},
                                  {"iterations_per_frame", t.meanIterations}, {"params", params}};
                    if (&t != &tr) r.insert("relaxation_error_ratio", tr.meanError / std::max(t.meanError, 1e-300));
                    return r;
                };
                rows.append(row("relaxation", tr,
                                QJsonObject{{"alpha_scale", tuned[b].alphaScale}, {"alpha_mm_per_uN", relax->alpha()},
                                            {"max_distance_mm", std::isfinite(tuned[b].maxDistance) ? QJsonValue(tuned[b].maxDistance) : QJsonValue()},
                                            {"force_cutoff_uN", tuned[b].cutoff}, {"breadth_first", true}}));
                QJsonObject pcgRow = row(kDefaultSolver, tp, QJsonObject{{"cg_iterations", pcgPtr->def().cgIterations},
                                                                {"preconditioner", preconditionerName(pcgPtr->effectivePreconditioner())},
                                                                {"mg_smoother_degree", pcgPtr->def().multigrid.smootherDegree},
                                                                {"predictor", pcgPtr->def().predictor},
                                                                {"work_unit", pcgPtr->def().workUnit == simcore::PcgWorkUnit::CgStep ? "cg-step" : "newton-iteration"},
                                                                {"exact_tangent", pcgPtr->def().exactTangent},
                                                                {"coarse_correction", gCoarse},
                                                                {"local_sweeps", pcgPtr->def().localSweeps},
                                                                {"local_depth", pcgPtr->def().localDepth}});
                pcgRow.insert("coarse_corrections_per_frame", tp.meanCoarse);
                rows.append(pcgRow);
                err << "tissue: " << sc.nodes() << " nodes delta " << delta << " budget " << budget << " ms: relaxation "
                    << tr.meanError << ", newton-pcg " << tp.meanError << Qt::endl;
#ifdef MICROSIM_HAVE_BULLET
                if (!bullet) bullet = std::make_unique<BulletPeer>(sc);
                else bullet->rebind(sc);
                const Tracking tb = trackBullet(sc, refs, *bullet, budget);
                rows.append(row("bullet-softbody", tb, QJsonObject{{"piterations", bullet->iterationsPerStep()},
                                                                 {"substep_s", 1.0 / 300.0}, {"kDP", 0.2}, {"kLST", 1.0}}));
#endif
            }
            // Time to reach 10 %, 1 %, 0.1 % from a cold start at the final grab.
            const QString tag = QStringLiteral("%1 nodes, delta %2 R").arg(sc.nodes()).arg(delta);
            setRelax(*relax, tuned.back());
            const double cap = quick ? 1500.0 : 4000.0;
            std::vector<std::pair<const char*, Curve>> cs;
            cs.emplace_back("relaxation", convergence(sc, refs, *relax, cap, QStringLiteral("relaxation, ") + tag));
            cs.emplace_back(kDefaultSolver, convergence(sc, refs, *pcgPtr, cap, QStringLiteral("newton-pcg, ") + tag));
            cs.emplace_back("newton-direct", convergence(sc, refs, *direct, quick ? 3000.0 : 20000.0, QStringLiteral("newton-direct, ") + tag));
            for (auto& [name, c] : cs) {
                const double t10 = timeTo(c, 0.1), t1 = timeTo(c, 0.01), t01 = timeTo(c, 0.001);
                for (qsizetype i = 0; i < rows.size(); ++i) {
                    QJsonObject r = rows[i].toObject();
                    if (r["solver"].toString() == QLatin1String(name) && r["nodes"].toInt() == sc.nodes() && r["delta"].toDouble() == delta) {
                        r.insert("time_to_10pct_ms", jsonMs(t10));
                        r.insert("time_to_1pct_ms", jsonMs(t1));
                        r.insert("time_to_0p1pct_ms", jsonMs(t01));
                        rows[i] = r;
                    }
                }
                if (QLatin1String(name) == QLatin1String("newton-direct"))
                    rows.append(QJsonObject{{"solver", name}, {"nodes", sc.nodes()}, {"budget_ms", QJsonValue()}, {"delta", delta},
                                            {"default", false}, {"note", "converged reference solver; one iteration exceeds every budget"},
                                            {"time_to_10pct_ms", jsonMs(t10)}, {"time_to_1pct_ms", jsonMs(t1)}, {"time_to_0p1pct_ms", jsonMs(t01)}});
                curves.push_back(c);
            }
        }
    }
    if (!plotPath.isEmpty()) writePlot(plotPath, curves, machineName());

    const QJsonObject machine{{"cpu", machineName()}, {"logical_cpus", QThread::idealThreadCount()},
                              {"load_average_start", load0}, {"load_average_end", loadAverage()},
                              {"note", "2 CPUs shared with the other engineers: see the load averages"}};
    if (args.json) {
        QJsonArray jc;
        for (const auto& c : curves) {
            QJsonArray pts;
            for (const auto& p : c.points) pts.append(QJsonArray{p.first, p.second});
            jc.append(QJsonObject{{"label", c.label}, {"points", pts}});
        }
        const QJsonObject doc{{"benchmark", "tissue"}, {"frames", 30}, {"quick", quick}, {"machine", machine},
                              {"default_solver", kDefaultSolver}, {"references", refInfo}, {"rows", rows},
                              {"curves", jc}, {"seconds", wall.elapsed() / 1000.0}};
        std::fputs(QJsonDocument(doc).toJson(QJsonDocument::Indented).constData(), stdout);
    } else {
        QTextStream out(stdout);
        out << "Machine: " << machine["cpu"].toString() << ", " << QThread::idealThreadCount() << " logical CPUs, load "
            << load0 << " (shared)\n\n";
        out << "| solver | nodes | delta/R | budget ms | mean error | worst error | residual | iters/frame | time to 10/1/0.1 % (ms) |\n";
        out << "|---|---|---|---|---|---|---|---|---|\n";
        auto f = [](const QJsonValue& v) { return v.isNull() || v.isUndefined() ? QStringLiteral("-") : QString::number(v.toDouble(), 'g', 3); };
        for (const auto& v : rows) {
            const QJsonObject r = v.toObject();
            out << "| " << r["solver"].toString() << (r["default"].toBool() ? " (default)" : "") << " | " << r["nodes"].toInt()
                << " | " << r["delta"].toDouble() << " | " << f(r["budget_ms"]) << " | " << f(r["mean_error"]) << " | "
                << f(r["worst_error"]) << " | " << f(r["mean_residual"]) << " | " << f(r["iterations_per_frame"]) << " | "
                << f(r["time_to_10pct_ms"]) << " / " << f(r["time_to_1pct_ms"]) << " / " << f(r["time_to_0p1pct_ms"]) << " |\n";
        }
        out << "\nTotal " << wall.elapsed() / 1000.0 << " s\n";
    }
    return 0;
}

const BenchRegistration reg{{"tissue", "quasi-static vessel solvers: error vs per-frame budget (issue 3)", &run}};

}  // namespace
}  // namespace microsim::bench::tissue
