#include "chain_projection.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace simcore::detail {

namespace {

// The fallback sweeps only bring a stalled set back into Newton's reach: Newton finishes
// from a relative first-edge error of 1e-3 in a few iterations, while sweeping on to
// 1e-8 took most of a step (their rate is about the run's slack).
constexpr double kSweepTolerance = 1e-3;
// Newton is judged stalled when its error has not halved over three iterations: where it
// stalls (a taut sub-span next to a contact-weighted node) it gains about 1 % an
// iteration (docs/suture.md, session 5), so waiting longer only delays the fallback.
constexpr int kStallIterations = 3;
constexpr double kStallRatio = 0.5;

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

// Sum of the rest lengths from node from to node to: the farthest the pins can be apart.
double reachOf(const std::vector<double>& rest, int from, int to)
{
    double reach = 0.0;
    for (int i = from; i < to; ++i) reach += rest[i];
    return reach;
}

// A span with less slack than this (relative to its reach) is laid as a tent: the
// sweeps below converge at a rate of about the slack, so a thread pulled nearly straight
// through two holes would cost thousands of passes.
constexpr double kTentSlack = 1e-3;

// The least-squares answer to a taut span: straight between the pins, every edge
// stretched by the same factor.
void layStraight(std::vector<Vec3>& x, const std::vector<double>& rest, int from, int to, double reach)
{
    const Vec3 x0 = x[from], span = x[to] - x[from];
    double along = 0.0;
    for (int i = from + 1; i < to; ++i) {
        along += rest[i - 1];
        x[i] = x0 + (along / reach) * span;
    }
}

// Pins closer than the edges reach, by a little: the run's edges in two straight legs
// meeting at an apex (the triangle of the two legs' lengths and the pins' distance),
// every edge exact. The apex leans the way the run already bulges.
bool layTent(std::vector<Vec3>& x, const std::vector<double>& rest, int from, int to, double reach)
{
    const Vec3 p0 = x[from], p1 = x[to];
    const double dist = (p1 - p0).norm();
    if (!(dist > 0.0)) return false;
    // The split nearest half the reach: the legs' lengths l1 + l2 = reach.
    int apex = from + 1;
    double l1 = rest[from];
    while (apex + 1 < to && l1 + rest[apex] <= 0.5 * reach) l1 += rest[apex++];
    const double l2 = reach - l1;
    if (std::abs(l1 - l2) >= dist) return false;
    const Vec3 u = (p1 - p0) / dist;
    Vec3 bulge = Vec3::Zero();
    for (int i = from + 1; i < to; ++i) bulge += x[i] - p0;
    bulge -= u * u.dot(bulge);
    const Vec3 w = bulge.norm() > 1e-12 * reach ? Vec3(bulge.normalized()) : Vec3(u.unitOrthogonal());
    // Apex at distance l1 from p0 and l2 from p1.
    const double along = (l1 * l1 - l2 * l2 + dist * dist) / (2.0 * dist);
    const double off = std::sqrt(std::max(0.0, l1 * l1 - along * along));
    const Vec3 top = p0 + along * u + off * w;
    const Vec3 d1 = (top - p0) / l1, d2 = (p1 - top) / l2;
    double s = 0.0;
    for (int i = from + 1; i < apex; ++i) x[i] = p0 + (s += rest[i - 1]) * d1;
    x[apex] = top;
    s = 0.0;
    for (int i = apex + 1; i < to; ++i) x[i] = top + (s += rest[i - 1]) * d2;
    return true;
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
        auto fabrik = [&] {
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
                if (std::abs((x[a] - x[a - 1]).norm() / rest[a - 1] - 1.0) < kSweepTolerance) break;
            }
        };
        if (left && right) {
            // Pins at least as far apart as the edges between them reach: no placement
            // meets every length, and the sweeps would spend all their passes converging
            // to the straight line (in the stitch pull, half the calls and nearly all of a
            // step's time).
            const double reach = reachOf(rest, a - 1, b + 1), dist = (x[b + 1] - x[a - 1]).norm();
            if (dist >= reach)
                layStraight(x, rest, a - 1, b + 1, reach);
            else if (!(dist >= (1.0 - kTentSlack) * reach && layTent(x, rest, a - 1, b + 1, reach)))
                fabrik();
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

// The pair rows join the length rows of one Newton iteration: J W J^T = [T B; B^T D],
// T the tridiagonal of the lengths (already factored into w.lambda = T^-1 r). By the
// Schur complement on the rows, S = D - B^T T^-1 B (one tridiagonal solve per row)
// gives the rows' multipliers mu, and then lambda = T^-1 (r - B mu); w.hx gets each
// node's share of J_rows^T mu. Rows of w.active only; a node of a row that is outside
// [first, last] or pinned stays where it is.
void addPairRows(const std::vector<Vec3>& x, const std::vector<double>& invMass, int first, int last, const NormalLocks* locks,
                 const PairRows& pairs, ChainProjectionWork& w)
{
    const int m = last - first, k = int(w.active.size());
    auto moves = [&](int i) { return i >= first && i <= last && invMass[i] > 0; };
    auto mobile = [&](int i, const Vec3& v) -> Vec3 { return invMass[i] * (locks && locks->count[i] > 0 ? locks->free(i, v) : v); };
    // B's columns have at most eight nonzeros (the edges at a row's four nodes): kept as
    // lists, so that B^T T^-1 B costs k^2 times eight, not k^2 times the run's length.
    w.ycol.resize(std::size_t(m) * k);
    w.scratch.assign(m, 0.0);
    w.bnz.resize(std::size_t(k) * 8);
    w.bnzCount.assign(k, 0);
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(k, k);
    Eigen::VectorXd r2(k);
    for (int c = 0; c < k; ++c) {
        const auto& row = pairs.rows[w.active[c]];
        double* b = w.scratch.data();
        auto touch = [&](int e, double v) {
            b[e] += v;
            auto* nz = &w.bnz[std::size_t(c) * 8];
            int& n = w.bnzCount[c];
            int j = 0;
            while (j < n && nz[j].first != e) ++j;
            if (j == n) nz[n++] = {e, 0.0};
        };
        double g = -row.target;
        for (int q = 0; q < 4; ++q) {
            const int i = row.node[q];
            g += row.w[q] * row.n.dot(x[i]);
            if (!moves(i)) continue;
            const Vec3 wv = mobile(i, row.w[q] * row.n);
            // J_e is -d_e/l_e at node e and +d_e/l_e at node e + 1.
            if (i > first) touch(i - 1 - first, w.invRest[i - 1 - first] * w.d[i - 1 - first].dot(wv));
            if (i < last) touch(i - first, -w.invRest[i - first] * w.d[i - first].dot(wv));
            for (int c2 = c; c2 < k; ++c2) {
                const auto& row2 = pairs.rows[w.active[c2]];
                for (int q2 = 0; q2 < 4; ++q2)
                    if (row2.node[q2] == i) S(c, c2) += row2.w[q2] * row2.n.dot(wv);
            }
        }
        r2(c) = g;
        solveTridiagonal(w.diag.data(), w.off.data(), b, w.cp.data(), &w.ycol[std::size_t(c) * m], m);
        auto* nz = &w.bnz[std::size_t(c) * 8];
        for (int j = 0; j < w.bnzCount[c]; ++j) {
            nz[j].second = b[nz[j].first];
            b[nz[j].first] = 0.0;
        }
    }
    for (int c = 0; c < k; ++c) {
        const auto* nz = &w.bnz[std::size_t(c) * 8];
        for (int c2 = c; c2 < k; ++c2) {
            const double* y = &w.ycol[std::size_t(c2) * m];
            double bty = 0.0;
            for (int j = 0; j < w.bnzCount[c]; ++j) bty += nz[j].second * y[nz[j].first];
            S(c, c2) -= bty;
            S(c2, c) = S(c, c2);
        }
        double bty0 = 0.0;
        for (int j = 0; j < w.bnzCount[c]; ++j) bty0 += nz[j].second * w.lambda[nz[j].first];
        r2(c) -= bty0;
        // Two rows on nearly the same nodes and normal are nearly dependent: a small
        // diagonal keeps S solvable and shares their demand.
        S(c, c) += 1e-9 * (1.0 + std::abs(S(c, c)));
    }
    // Contact pushes, it does not pull: a row whose multiplier would hold its pair
    // together (mu > 0 moves the first edge toward the second) is let go, and the
    // others are solved again (a few rounds of an active set).
    Eigen::VectorXd mu = S.ldlt().solve(r2);
    std::vector<char> on(k, 1);
    for (int round = 0; round < 4; ++round) {
        bool changed = false;
        for (int c = 0; c < k; ++c)
            if (on[c] && mu(c) > 0) on[c] = 0, changed = true;
        if (!changed) break;
        Eigen::MatrixXd Sa = S;
        Eigen::VectorXd ra = r2;
        for (int c = 0; c < k; ++c)
            if (!on[c]) {
                Sa.row(c).setZero();
                Sa.col(c).setZero();
                Sa(c, c) = 1.0;
                ra(c) = 0.0;
            }
        mu = Sa.ldlt().solve(ra);
    }
    for (int c = 0; c < k; ++c) {
        const double* y = &w.ycol[std::size_t(c) * m];
        for (int e = 0; e < m; ++e) w.lambda[e] -= y[e] * mu(c);
    }
    std::fill(w.hx.begin(), w.hx.end(), Vec3::Zero());
    for (int c = 0; c < k; ++c) {
        const auto& row = pairs.rows[w.active[c]];
        for (int q = 0; q < 4; ++q)
            if (moves(row.node[q])) w.hx[row.node[q] - first] += (mu(c) * row.w[q]) * row.n;
    }
}

double newton(std::vector<Vec3>& x, const std::vector<double>& rest, const std::vector<double>& invMass, int first, int last,
              ChainProjectionWork& w, int maxIterations, double tolerance, const NormalLocks* locks, const PairRows* pairs)
{
    auto locked = [&](int i) { return locks && locks->count[i] > 0; };
    const int m = last - first;  // edges
    if (m <= 0) return 0.0;
    // Pair rows with a node that moves in this run; their other nodes stay where they are.
    auto moves = [&](int i) { return i >= first && i <= last && invMass[i] > 0; };
    w.active.clear();
    if (pairs)
        for (int r = 0; r < int(pairs->rows.size()); ++r) {
            const auto& row = pairs->rows[r];
            if (moves(row.node[0]) || moves(row.node[1]) || moves(row.node[2]) || moves(row.node[3])) w.active.push_back(r);
        }
    const int k = int(w.active.size());
    w.hx.assign(k > 0 ? m + 1 : 0, Vec3::Zero());
    w.d.resize(m);
    w.diag.resize(m);
    w.off.resize(m);
    w.rhs.resize(m);
    w.lambda.resize(m);
    w.cp.resize(m);
    w.dx.resize(m + 1);
    // Reciprocal rest lengths, once a call: the iterations below only multiply.
    w.invRest.resize(m);
    for (int e = 0; e < m; ++e) w.invRest[e] = 1.0 / rest[first + e];
    // The residual at x: edge vectors, C = (|d|^2 - l^2) / (2 l) (its gradient is d / l, and
    // |C| / l is the relative length error to first order), the max relative error and the
    // merit (sum of squared relative errors) over the edges that can move. False as soon
    // as the merit reaches `bound` (the terms are >= 0: a line-search try has failed). An
    // accepted try has so computed the next iteration's residual.
    auto residual = [&](double bound, double& merit, double& maxErr) {
        merit = 0.0, maxErr = 0.0;
        for (int e = 0; e < m; ++e) {
            const int i = first + e;
            w.d[e] = x[i + 1] - x[i];
            const double l = rest[i], il = w.invRest[e];
            const double c = 0.5 * (w.d[e].squaredNorm() - l * l) * il;
            w.rhs[e] = c;
            if (invMass[i] + invMass[i + 1] <= 0) continue;
            const double q = c * il;
            maxErr = std::max(maxErr, std::abs(q));
            merit += q * q;
            if (!(merit < bound)) return false;
        }
        return true;
    };
    double err = 0.0, merit0 = 0.0;
    residual(1e300, merit0, err);
    double errThreeAgo = 1e300, err1 = 1e300, err2 = 1e300;
    for (int it = 0; it <= maxIterations; ++it) {
        // With pair rows, one iteration at least: the lengths may be met while a row is not.
        if ((err < tolerance && (k == 0 || it > 0)) || it == maxIterations) break;
        // Stalled (an infeasible or badly conditioned set): stop spending
        // iterations; the caller's fallback takes over.
        if (it >= kStallIterations && err > kStallRatio * errThreeAgo) break;
        errThreeAgo = err2, err2 = err1, err1 = err;
        for (int e = 0; e < m; ++e) {
            const int i = first + e;
            const double il = w.invRest[e];
            const double wsum = invMass[i] + invMass[i + 1];
            if (wsum <= 0) {
                w.diag[e] = 1.0;
                w.rhs[e] = 0.0;
                w.off[e] = 0.0;
                continue;
            }
            // A tiny floor keeps collapsed edges (zero length) solvable.
            if (!locked(i) && !locked(i + 1)) {
                w.diag[e] = wsum * std::max(w.d[e].squaredNorm() * (il * il), 1e-6);
            } else {
                // a^T W a with W = w P at a locked node: only the free part of the edge
                // direction moves its length.
                const Vec3 a = w.d[e] * il;
                const double q0 = locked(i) ? locks->free(i, a).squaredNorm() : a.squaredNorm();
                const double q1 = locked(i + 1) ? locks->free(i + 1, a).squaredNorm() : a.squaredNorm();
                w.diag[e] = std::max(invMass[i] * q0 + invMass[i + 1] * q1, 1e-6 * wsum);
            }
            // Rows of edges whose both nodes are pinned carry no coupling.
            if (e + 1 < m && invMass[i + 1] + invMass[i + 2] > 0) {
                const Vec3 de = locked(i + 1) ? locks->free(i + 1, w.d[e]) : w.d[e];
                w.off[e] = -invMass[i + 1] * de.dot(w.d[e + 1]) * (il * w.invRest[e + 1]);
            } else {
                w.off[e] = 0.0;
            }
        }
        solveTridiagonal(w.diag.data(), w.off.data(), w.rhs.data(), w.cp.data(), w.lambda.data(), m);
        if (k > 0) addPairRows(x, invMass, first, last, locks, *pairs, w);
        // dx = -W J^T lambda; J^T lambda at node i = lambda_{i-1} d_{i-1}/l_{i-1} - lambda_i d_i/l_i.
        for (int e = 0; e <= m; ++e) {
            const int i = first + e;
            Vec3 g = Vec3::Zero();
            if (invMass[i] > 0) {
                if (e > 0) g += (w.lambda[e - 1] * w.invRest[e - 1]) * w.d[e - 1];
                if (e < m) g -= (w.lambda[e] * w.invRest[e]) * w.d[e];
                if (k > 0) g += w.hx[e];
            }
            w.dx[e] = -invMass[i] * (locked(i) ? locks->free(i, g) : g);
        }
        // Far from the constraint set (a collapsed average) the full Newton step
        // can overshoot: backtrack on the merit. Each try moves x from the last
        // one (to the start plus alpha dx), so the start need not be kept.
        double alpha = 1.0, applied = 0.0;
        for (int tries = 0; tries < 12; ++tries, alpha *= 0.5) {
            const double by = alpha - applied;
            for (int e = 0; e <= m; ++e) x[first + e] += by * w.dx[e];
            applied = alpha;
            double merit = 0.0, tryErr = 0.0;
            if (residual(merit0, merit, tryErr)) {
                err = tryErr, merit0 = merit;
                break;
            }
            // No try descended: leave x at the last one, with its residual.
            if (tries == 11) residual(1e300, merit0, err);
        }
    }
    return err;
}

}  // namespace

void solveTridiagonal(const double* diag, const double* off, const double* rhs, double* cp, double* lambda, int m)
{
    auto pivot = [&](double b, int e) { return b > 1e-9 * diag[e] ? b : diag[e]; };
    const int k = (m - 1) / 2;  // the middle row: k rows above it, m - 1 - k below
    int top = 0, bottom = m - 1;
    auto eliminateTop = [&](int e) {  // row e from above: cp[e] couples it to e + 1
        const double inv = 1.0 / pivot(e > 0 ? diag[e] - off[e - 1] * cp[e - 1] : diag[e], e);
        cp[e] = off[e] * inv;
        lambda[e] = (rhs[e] - (e > 0 ? off[e - 1] * lambda[e - 1] : 0.0)) * inv;
    };
    auto eliminateBottom = [&](int e) {  // row e from below: cp[e] couples it to e - 1
        const double inv = 1.0 / pivot(e < m - 1 ? diag[e] - off[e] * cp[e + 1] : diag[e], e);
        cp[e] = off[e - 1] * inv;
        lambda[e] = (rhs[e] - (e < m - 1 ? off[e] * lambda[e + 1] : 0.0)) * inv;
    };
    for (; top < k && bottom > k; ++top, --bottom) {
        eliminateTop(top);
        eliminateBottom(bottom);
    }
    for (; top < k; ++top) eliminateTop(top);
    for (; bottom > k; --bottom) eliminateBottom(bottom);
    double piv = diag[k], r = rhs[k];
    if (k > 0) piv -= off[k - 1] * cp[k - 1], r -= off[k - 1] * lambda[k - 1];
    if (k < m - 1) piv -= off[k] * cp[k + 1], r -= off[k] * lambda[k + 1];
    lambda[k] = r / pivot(piv, k);
    for (int up = k - 1, down = k + 1; up >= 0 || down < m; --up, ++down) {
        if (up >= 0) lambda[up] -= cp[up] * lambda[up + 1];
        if (down < m) lambda[down] -= cp[down] * lambda[down - 1];
    }
}

// Normals closer than 30 degrees to a lock replace it (see NormalLocks::add).
constexpr double kSameNormal = 0.866;

void NormalLocks::add(int i, const Vec3& n)
{
    const double len = n.norm();
    if (!(len > 0.0)) return;
    const Vec3 u = n / len;
    // A node sliding over a curved obstacle is put back along a slightly different
    // normal in each pass: that replaces the old direction rather than locking a
    // second one (two nearly parallel locks would pin the node). Only normals at a
    // real angle to every lock so far (a crease, a second obstacle) add one.
    auto& d = dir[i];
    int k = 0;
    while (k < count[i] && std::abs(d[k].dot(u)) < kSameNormal) ++k;
    if (k == count[i]) {
        if (count[i] == 3) return;
        ++count[i];
    }
    // Direction k becomes u; the others are made orthogonal to it again.
    d[k] = u;
    std::swap(d[0], d[k]);
    int kept = 1;
    for (int j = 1; j < count[i]; ++j) {
        Vec3 v = d[j];
        for (int q = 0; q < kept; ++q) v -= d[q].dot(v) * d[q];
        const double vl = v.norm();
        if (vl > 1e-3) d[kept++] = v / vl;
    }
    count[i] = std::uint8_t(kept);
}

bool NormalLocks::any() const
{
    return std::any_of(count.begin(), count.end(), [](std::uint8_t c) { return c > 0; });
}

double projectChainLengths(std::vector<Vec3>& x, const std::vector<double>& rest, const std::vector<double>& invMass,
                           int first, int last, ChainProjectionWork& w, int maxIterations, double tolerance,
                           const NormalLocks* locks, const PairRows* pairs)
{
    if (locks && !locks->any()) locks = nullptr;
    if (pairs && pairs->rows.empty()) pairs = nullptr;
    // Each run between pinned nodes on its own: pinned nodes do not move, so the runs
    // are independent, and one that stalls no longer cuts the others' line searches or
    // sends them through the fallback.
    double worst = 0.0;
    for (int a = first; a < last;) {
        int b = a + 1;
        while (b < last && invMass[b] > 0) ++b;
        if (b > a + 1 || invMass[a] > 0 || invMass[b] > 0) {
            double err = newton(x, rest, invMass, a, b, w, std::min(maxIterations, 20), tolerance, locks, pairs);
            if (err >= tolerance) {
                sweepRuns(x, rest, invMass, a, b, false, tolerance);
                err = newton(x, rest, invMass, a, b, w, maxIterations, tolerance, locks, pairs);
            }
            worst = std::max(worst, err);
        }
        a = b;
    }
    return worst;
}

}  // namespace simcore::detail
