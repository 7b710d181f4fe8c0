#include "chain_projection.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace simcore::detail {

namespace {

Vec3 unitOr(const Vec3& v, const Vec3& fallback)
{
    const double n = v.norm();
    return n > 1e-300 ? Vec3(v / n) : fallback;
}

// Follow-the-leader sweeps (FABRIK between two pinned nodes): every pass is
// exact but the last edge, so it converges from any start where Newton may not.
double runError(const std::vector<Vec3>& x, const std::vector<double>& rest, int from, int to)
{
    double e = 0.0;
    for (int i = from; i < to; ++i) e = std::max(e, std::abs((x[i + 1] - x[i]).norm() / rest[i] - 1.0));
    return e;
}

// oneSidedOnly: sweep only the runs with a single pinned neighbour (free tails),
// which one follow-the-leader pass from the pin makes exact.
void sweepRuns(std::vector<Vec3>& x, const std::vector<double>& rest, const std::vector<double>& invMass, int first, int last,
               bool oneSidedOnly, double tolerance)
{
    for (int a = first; a <= last;) {
        if (invMass[a] <= 0) {
            ++a;
            continue;
        }
        int b = a;
        while (b + 1 <= last && invMass[b + 1] > 0) ++b;
        const bool left = a > first, right = b < last;
        if ((oneSidedOnly && left == right) || runError(x, rest, std::max(a - 1, first), std::min(b + 1, last)) < tolerance) {
            a = b + 1;
            continue;
        }
        auto up = [&](int from, int to) {
            for (int i = from; i <= to; ++i) x[i] = x[i - 1] + rest[i - 1] * unitOr(x[i] - x[i - 1], Vec3::UnitX());
        };
        auto down = [&](int from, int to) {
            for (int i = from; i >= to; --i) x[i] = x[i + 1] + rest[i] * unitOr(x[i] - x[i + 1], Vec3::UnitX());
        };
        if (left && right) {
            for (int pass = 0; pass < 4000; ++pass) {
                if (pass == 50) {
                    // A chain folded onto one line stays on it under these
                    // sweeps: bow it out of the line once.
                    const Vec3 axis = unitOr(x[b + 1] - x[a - 1], Vec3::UnitX());
                    const Vec3 p1 = axis.unitOrthogonal(), p2 = axis.cross(p1);
                    for (int i = a; i <= b; ++i)
                        x[i] += 0.3 * rest[i - 1] * (std::sin(0.7 * i) * p1 + std::cos(1.3 * i) * p2);
                }
                up(a, b);
                down(b, a);
                if (std::abs((x[a] - x[a - 1]).norm() / rest[a - 1] - 1.0) < 1e-8) break;
            }
        } else if (left) {
            up(a, b);
        } else if (right) {
            down(b, a);
        } else {
            const int mid = (a + b) / 2;
            up(mid + 1, b);
            down(mid - 1, a);
        }
        a = b + 1;
    }
}

// Gradient of a row at one of its edge's nodes (end 0: node edge, end 1: node edge + 1).
inline Vec3 rowGradient(const ChainProjectionWork& w, const std::vector<double>& rest, const std::vector<ChainPoint>& points,
                        int first, int r, int end)
{
    const int e = w.rowEdge[r];
    const int comp = w.rowComp[r];
    if (comp < 0) {
        const Vec3 g = w.d[e] / rest[first + e];
        return end == 0 ? Vec3(-g) : g;
    }
    const double f = points[w.pointOfEdge[e]].f;
    Vec3 g = Vec3::Zero();
    g[comp] = end == 0 ? 1.0 - f : f;
    return g;
}

double newton(std::vector<Vec3>& x, const std::vector<double>& rest, const std::vector<double>& invMass, int first, int last,
              ChainProjectionWork& w, const std::vector<ChainPoint>& points, int maxIterations, double tolerance)
{
    const int m = last - first;  // edges
    if (m <= 0) return 0.0;
    // Row structure: per edge its length row, then its point's three rows.
    w.pointOfEdge.assign(m, -1);
    for (int k = 0; k < int(points.size()); ++k) {
        const int e = points[k].edge - first;
        if (e >= 0 && e < m) w.pointOfEdge[e] = k;
    }
    w.rowEdge.clear();
    w.rowComp.clear();
    w.groupStart.resize(m + 1);
    for (int e = 0; e < m; ++e) {
        w.groupStart[e] = int(w.rowEdge.size());
        w.rowEdge.push_back(e), w.rowComp.push_back(-1);
        if (w.pointOfEdge[e] >= 0)
            for (int c = 0; c < 3; ++c) w.rowEdge.push_back(e), w.rowComp.push_back(c);
    }
    const int nRows = int(w.rowEdge.size());
    w.groupStart[m] = nRows;
    w.rowFirst.resize(nRows);
    w.rowOffset.resize(nRows + 1);
    int nVals = 0;
    for (int r = 0; r < nRows; ++r) {
        const int e = w.rowEdge[r];
        w.rowFirst[r] = w.groupStart[e > 0 ? e - 1 : 0];
        w.rowOffset[r] = nVals;
        nVals += r - w.rowFirst[r] + 1;
    }
    w.rowOffset[nRows] = nVals;
    w.vals.resize(nVals);
    w.diagD.resize(nRows);
    w.d.resize(m);
    w.rhs.resize(nRows);
    w.lambda.resize(nRows);
    w.g0.resize(nRows);
    w.g1.resize(nRows);

    auto residuals = [&]() {
        double err = 0.0, merit = 0.0;
        for (int e = 0; e < m; ++e) {
            const int i = first + e;
            w.d[e] = x[i + 1] - x[i];
            const double l = rest[i];
            const bool moves = invMass[i] + invMass[i + 1] > 0;
            // C = (|d|^2 - l^2) / (2 l): its gradient is d / l, and |C| / l is the
            // relative length error to first order.
            const int r = w.groupStart[e];
            const double c = moves ? (w.d[e].squaredNorm() - l * l) / (2.0 * l) : 0.0;
            w.rhs[r] = c;
            err = std::max(err, std::abs(c) / l);
            merit += (c / l) * (c / l);
            if (w.pointOfEdge[e] >= 0) {
                const ChainPoint& pt = points[w.pointOfEdge[e]];
                const Vec3 cp = (1.0 - pt.f) * x[i] + pt.f * x[i + 1] - pt.target;
                for (int k = 0; k < 3; ++k) w.rhs[r + 1 + k] = cp[k];
                err = std::max(err, cp.cwiseAbs().maxCoeff() / l);
                merit += cp.squaredNorm() / (l * l);
            }
        }
        return std::pair{err, merit};
    };

    double err = 0.0, merit0 = 0.0, errThreeAgo = 1e300, err1 = 1e300, err2 = 1e300;
    std::tie(err, merit0) = residuals();
    for (int it = 0; it <= maxIterations; ++it) {
        if (err < tolerance || it == maxIterations) break;
        // Stalled (an infeasible or badly conditioned set): stop spending
        // iterations; the caller's fallback takes over.
        if (it >= 8 && err > 0.9 * errThreeAgo) break;
        errThreeAgo = err2, err2 = err1, err1 = err;
        ++w.iterations;
        // A = J W J^T in envelope storage, factored in place as L D L^T.
        for (int r = 0; r < nRows; ++r) {
            w.g0[r] = rowGradient(w, rest, points, first, r, 0);
            w.g1[r] = rowGradient(w, rest, points, first, r, 1);
        }
        for (int r = 0; r < nRows; ++r) {
            const int e = w.rowEdge[r];
            const int i = first + e;
            double* row = &w.vals[w.rowOffset[r]];
            const int fc = w.rowFirst[r];
            const double wi = invMass[i], wj = invMass[i + 1];
            const Vec3 g0 = wi * w.g0[r], g1 = wj * w.g1[r];
            for (int c = fc; c <= r; ++c)  // rows of the previous edge share node i only
                row[c - fc] = w.rowEdge[c] == e ? g0.dot(w.g0[c]) + g1.dot(w.g1[c]) : g0.dot(w.g1[c]);
            if (wi + wj <= 0) {
                // Both nodes pinned: the row carries nothing.
                for (int c = fc; c < r; ++c) row[c - fc] = 0.0;
                row[r - fc] = 1.0;
                w.rhs[r] = 0.0;
            } else if (w.rowComp[r] < 0) {
                // A tiny floor keeps collapsed edges (zero length) solvable.
                row[r - fc] = std::max(row[r - fc], (wi + wj) * 1e-6);
            }
        }
        for (int r = 0; r < nRows; ++r) {
            double* row = &w.vals[w.rowOffset[r]];
            const int fr = w.rowFirst[r];
            for (int c = fr; c <= r; ++c) {
                const double* rowc = &w.vals[w.rowOffset[c]];
                const int fcc = w.rowFirst[c];
                double sum = row[c - fr];
                for (int k = std::max(fr, fcc); k < c; ++k) sum -= row[k - fr] * w.diagD[k] * rowc[k - fcc];
                if (c < r) {
                    row[c - fr] = sum / w.diagD[c];
                } else {
                    w.diagD[r] = sum;
                    row[c - fr] = 1.0;
                }
            }
        }
        for (int r = 0; r < nRows; ++r) {
            const double* row = &w.vals[w.rowOffset[r]];
            const int fr = w.rowFirst[r];
            double sum = w.rhs[r];
            for (int k = fr; k < r; ++k) sum -= row[k - fr] * w.lambda[k];
            w.lambda[r] = sum;
        }
        for (int r = 0; r < nRows; ++r) w.lambda[r] /= w.diagD[r];
        for (int r = nRows - 1; r >= 0; --r) {
            const double* row = &w.vals[w.rowOffset[r]];
            const int fr = w.rowFirst[r];
            const double lr = w.lambda[r];
            for (int k = fr; k < r; ++k) w.lambda[k] -= row[k - fr] * lr;
        }
        // dx = -W J^T lambda.
        w.x0.assign(x.begin() + first, x.begin() + last + 1);
        w.dx.assign(m + 1, Vec3::Zero());
        for (int r = 0; r < nRows; ++r) {
            const int e = w.rowEdge[r];
            w.dx[e] -= w.lambda[r] * w.g0[r];
            w.dx[e + 1] -= w.lambda[r] * w.g1[r];
        }
        for (int e = 0; e <= m; ++e) w.dx[e] *= invMass[first + e];
        // Far from the constraint set (a collapsed average) the full Newton step
        // can overshoot: backtrack on the sum of squared residuals.
        double alpha = 1.0;
        bool descended = false;
        for (int tries = 0; tries < 12 && !descended; ++tries, alpha *= 0.5) {
            for (int e = 0; e <= m; ++e) x[first + e] = w.x0[e] + alpha * w.dx[e];
            double merit;
            std::tie(err, merit) = residuals();  // also the next iteration's residuals
            descended = merit < merit0;
            if (descended) merit0 = merit;
        }
        if (!descended) break;
    }
    return err;
}

}  // namespace

double projectChainLengths(std::vector<Vec3>& x, const std::vector<double>& rest, const std::vector<double>& invMass,
                           int first, int last, ChainProjectionWork& w, const std::vector<ChainPoint>& points,
                           int maxIterations, double tolerance)
{
    ++w.calls;
    double err = newton(x, rest, invMass, first, last, w, points, std::min(maxIterations, 20), tolerance);
    if (err < tolerance) return err;
    ++w.fallbacks;
    // Fallback: each point's edge laid through its point along its present
    // direction and held there while the sweeps bring the runs between into
    // reach; Newton then finishes with the points free to turn again.
    w.savedInvMass = invMass;
    for (const auto& pt : points) {
        const int e = pt.edge;
        if (e < first || e >= last) continue;
        const Vec3 u = unitOr(x[e + 1] - x[e], Vec3::UnitX());
        x[e] = pt.target - pt.f * rest[e] * u;
        x[e + 1] = pt.target + (1.0 - pt.f) * rest[e] * u;
        w.savedInvMass[e] = w.savedInvMass[e + 1] = 0.0;
    }
    sweepRuns(x, rest, w.savedInvMass, first, last, false, tolerance);
    return newton(x, rest, invMass, first, last, w, points, maxIterations, tolerance);
}

}  // namespace simcore::detail
