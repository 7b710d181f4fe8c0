#include "bench_tissue_scenario.h"

#include <simcore/tissue/quasi_static.h>

#include <QCryptographicHash>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace microsim::bench::tissue {

using simcore::Vec3;

namespace {
const Vec3 kGravity(0.0, 0.0, -9810.0);
}

Scenario::Scenario(int approxNodes, double fraction)
    : def(simcore::vesselPreset(approxNodes)), deltaFraction(fraction)
{
    def.clampStart = def.clampEnd = true;
    vessel = simcore::buildVessel(def);
    delta_mm = fraction * def.outerRadius_mm;
    const auto& L = vessel.layout;
    const int R = def.rings, N = def.nodesPerRing;
    auto patch = [&](int ring, int k) {
        return std::vector<int>{L.node(0, ring, k), L.node(0, ring, (k + 1) % N), L.node(0, ring, (k + N - 1) % N),
                                L.node(0, ring - 1, k), L.node(0, ring + 1, k)};
    };
    grab1 = patch(R / 2, 0);
    grab2 = patch(R / 4, N / 4);
    auto outward = [&](int node) {
        Vec3 p = vessel.mesh.restPositions[node];
        p.x() = 0.0;
        return p.normalized();
    };
    dir1 = outward(grab1[0]);
    dir2 = outward(grab2[0]);
}

void Scenario::apply(simcore::MassSpringState& s, int frame) const
{
    const auto& rest = vessel.mesh.restPositions;
    const double t1 = std::min(1.0, double(frame) / frames);
    for (int a : grab1) {
        s.held[a] = 1;
        s.positions[a] = rest[a] + t1 * delta_mm * dir1;
    }
    if (frame >= secondGrabFrame) {
        const double t2 = double(frame - secondGrabFrame) / (frames - secondGrabFrame);
        for (int a : grab2) {
            s.held[a] = 1;
            s.positions[a] = rest[a] + t2 * delta_mm * dir2;
        }
    }
}

double Scenario::error(const simcore::MassSpringState& s, const std::vector<Vec3>& ref) const
{
    double e = 0.0;
    for (std::size_t a = 0; a < ref.size(); ++a) {
        const double d = (s.positions[a] - ref[a]).squaredNorm();
        if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();  // a diverged solver
        e = std::max(e, d);
    }
    return std::sqrt(e) / delta_mm;
}

namespace {

QString cacheKey(const Scenario& sc)
{
    const auto& d = sc.def;
    const QString text = QStringLiteral("v3 %1 %2 %3 %4 %5 %6 %7 %8 %9 %10 %11")
                             .arg(d.outerRadius_mm, 0, 'g', 17).arg(d.wallThickness_mm, 0, 'g', 17)
                             .arg(d.length_mm, 0, 'g', 17).arg(d.rings).arg(d.nodesPerRing)
                             .arg(d.youngsModulus_MPa, 0, 'g', 17).arg(d.stiffening, 0, 'g', 17)
                             .arg(sc.delta_mm, 0, 'g', 17).arg(sc.frames).arg(sc.secondGrabFrame)
                             .arg(d.density_g_per_mm3, 0, 'g', 17);
    return QString::fromLatin1(QCryptographicHash::hash(text.toUtf8(), QCryptographicHash::Sha1).toHex().left(16));
}

bool readFrames(QFile& f, Frames& frames, std::size_t count, qint64 n)
{
    frames.assign(count, std::vector<Vec3>(n));
    for (auto& fr : frames)
        for (auto& p : fr)
            if (f.read(reinterpret_cast<char*>(p.data()), 3 * sizeof(double)) != qint64(3 * sizeof(double))) return false;
    return true;
}

void writeFrames(QFile& f, const Frames& frames)
{
    for (const auto& fr : frames)
        for (const auto& p : fr) f.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(double));
}

}  // namespace

References computeReferences(const Scenario& sc, const QString& cacheDir)
{
    References out;
    const qint64 n = sc.nodes();
    const QString path = cacheDir.isEmpty() ? QString()
        : QDir(cacheDir).filePath(QStringLiteral("tissue-ref-%1-%2.bin").arg(n).arg(cacheKey(sc)));
    if (!path.isEmpty()) {
        QFile f(path);
        if (f.open(QIODevice::ReadOnly) && f.size() == qint64(sizeof(double)) * (2 + n * 3 * sc.frames)) {
            double escapes = 0.0;
            f.read(reinterpret_cast<char*>(&out.worstResidual), sizeof(double));
            f.read(reinterpret_cast<char*>(&escapes), sizeof(double));
            out.escapes = static_cast<int>(escapes);
            if (readFrames(f, out.frames, sc.frames, n)) {
                out.fromCache = true;
                return out;
            }
            out = References();
        }
    }
    QElapsedTimer timer;
    timer.start();
    simcore::NewtonSolver newton(sc.vessel.mesh, kGravity);
    // Inexact Newton (PCG) brings each frame close and exact Newton (direct) finishes it
    // as a stable equilibrium: the reference is defined by its residual and its
    // stability, not by the solver that got there. Multigrid-preconditioned CG with a
    // tight tolerance usually reaches 1e-10 alone, at a fraction of a sparse
    // factorisation per iteration (10k nodes: minutes instead of the quarter hour exact
    // Newton alone took).
    simcore::PcgNewtonDef pd;
    pd.preconditioner = simcore::PcgPreconditioner::Multigrid;
    pd.cgIterations = 200;
    pd.cgTolerance = 1e-6;
    simcore::PcgNewtonSolver start(sc.vessel.mesh, kGravity, pd);
    simcore::MassSpringState s = simcore::restState(sc.vessel.mesh);
    for (int f = 1; f <= sc.frames; ++f) {
        sc.apply(s, f);
        start.prepare(s);
        // Only while it descends: its residual line search may climb towards a saddle.
        for (int k = 0; k < 40 && start.model().residual(s).relative() > 1e-10; ++k) {
            const std::vector<Vec3> before = s.positions;
            const double e0 = start.model().potentialEnergy(before, s.broken);
            start.iterate(s);
            if (start.model().potentialEnergy(s.positions, s.broken) > e0) {
                s.positions = before;
                break;
            }
        }
        const double rel = newton.solveStable(s, 1e-10, 30);
        out.escapes += newton.escapes();
        std::fprintf(stderr, "reference frame %2d: relative residual %.2g, %d saddle escapes, %d negative pivots\n", f, rel,
                     newton.escapes(), newton.pivotsLeft());
        out.worstResidual = std::max(out.worstResidual, rel);
        out.frames.push_back(s.positions);
    }
    out.seconds = timer.elapsed() / 1000.0;
    if (!path.isEmpty()) {
        QDir().mkpath(cacheDir);
        QFile f(path);
        if (f.open(QIODevice::WriteOnly)) {
            const double escapes = out.escapes;
            f.write(reinterpret_cast<const char*>(&out.worstResidual), sizeof(double));
            f.write(reinterpret_cast<const char*>(&escapes), sizeof(double));
            writeFrames(f, out.frames);
        }
    }
    return out;
}

}  // namespace microsim::bench::tissue
