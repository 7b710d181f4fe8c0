#include <simcore/suture/knot.h>

#include <simcore/math/closest_points.h>

#include "spatial_hash.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>

namespace simcore {

namespace {

Vec3 unitOr(const Vec3& v, const Vec3& fallback)
{
    const double n = v.norm();
    return n > 1e-300 ? Vec3(v / n) : fallback;
}

// The thread closed far outside itself: rays from the centroid through each
// end reach a sphere ten radii out, joined there through a third point.
std::vector<Vec3> closeCurve(const std::vector<Vec3>& t)
{
    Vec3 c = Vec3::Zero();
    for (const auto& p : t) c += p;
    c /= double(t.size());
    double r = 1e-9;
    for (const auto& p : t) r = std::max(r, (p - c).norm());
    const Vec3 ua = unitOr(t.back() - c, Vec3::UnitX()), ub = unitOr(t.front() - c, -Vec3::UnitX());
    Vec3 mid = ua + ub;
    if (mid.norm() < 1e-3) mid = ua.unitOrthogonal();
    std::vector<Vec3> out = t;
    out.push_back(c + 10.0 * r * ua);
    out.push_back(c + 10.0 * r * mid.normalized());
    out.push_back(c + 10.0 * r * ub);
    return out;
}

struct Crossing {
    double overPos, underPos;  // segment index + parameter along the closed curve
};

std::vector<Crossing> diagram(const std::vector<Vec3>& closed, const Vec3& view)
{
    const Vec3 v = unitOr(view, Vec3::UnitZ());
    const Vec3 e1 = v.unitOrthogonal(), e2 = v.cross(e1);
    const int n = int(closed.size());
    std::vector<double> X(n), Y(n), Z(n);
    for (int i = 0; i < n; ++i) X[i] = closed[i].dot(e1), Y[i] = closed[i].dot(e2), Z[i] = closed[i].dot(v);
    std::vector<Crossing> out;
    // Sweep over x: only segments whose x-ranges overlap are tested.
    std::vector<double> lo(n), hi(n);
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) {
        const int i1 = (i + 1) % n;
        lo[i] = std::min(X[i], X[i1]);
        hi[i] = std::max(X[i], X[i1]);
        order[i] = i;
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) { return lo[a] < lo[b]; });
    for (int a = 0; a < n; ++a) {
        const int i = order[a], i1 = (i + 1) % n;
        const double ax = X[i], ay = Y[i], bx = X[i1], by = Y[i1];
        const double miny = std::min(ay, by), maxy = std::max(ay, by);
        for (int b = a + 1; b < n && lo[order[b]] <= hi[i]; ++b) {
            const int j = order[b], j1 = (j + 1) % n;
            if (j1 == i || i1 == j) continue;
            const double cx = X[j], cy = Y[j], dx = X[j1], dy = Y[j1];
            if (std::max(cy, dy) < miny || std::min(cy, dy) > maxy) continue;
            const double rx = bx - ax, ry = by - ay, sx = dx - cx, sy = dy - cy;
            const double den = rx * sy - ry * sx;
            if (den == 0.0) continue;
            const double qx = cx - ax, qy = cy - ay;
            const double t = (qx * sy - qy * sx) / den, u = (qx * ry - qy * rx) / den;
            if (t < 0.0 || t >= 1.0 || u < 0.0 || u >= 1.0) continue;
            const double zi = Z[i] + t * (Z[i1] - Z[i]), zj = Z[j] + u * (Z[j1] - Z[j]);
            if (zi >= zj)
                out.push_back({i + t, j + u});
            else
                out.push_back({j + u, i + t});
        }
    }
    return out;
}

// |det| of the Alexander matrix at t = -1 with one row and column removed,
// exactly, by elimination modulo a prime (|det| is far below it for any knot
// a thread of a few hundred edges can tie).
long long determinant(const std::vector<Crossing>& cr)
{
    const int n = int(cr.size());
    if (n <= 1) return 1;
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return cr[a].underPos < cr[b].underPos; });
    std::vector<double> unders(n);
    for (int k = 0; k < n; ++k) unders[k] = cr[order[k]].underPos;
    // Arc k runs from under-passage k to under-passage k+1.
    auto arcOf = [&](double pos) {
        const int k = int(std::upper_bound(unders.begin(), unders.end(), pos) - unders.begin()) - 1;
        return k < 0 ? n - 1 : k;
    };
    constexpr std::int64_t P = 2147483647;  // 2^31 - 1
    std::vector<std::int64_t> m(std::size_t(n) * n, 0);
    auto at = [&](int r, int c) -> std::int64_t& { return m[std::size_t(r) * n + c]; };
    for (int k = 0; k < n; ++k) {
        const Crossing& c = cr[order[k]];
        const int in = (k + n - 1) % n, out = k, over = arcOf(c.overPos);
        at(k, over) += 2;
        at(k, in) -= 1;
        at(k, out) -= 1;
    }
    const int N = n - 1;
    for (auto& e : m) e = ((e % P) + P) % P;
    auto inv = [&](std::int64_t a) {
        std::int64_t r = 1, e = P - 2;
        a %= P;
        while (e) {
            if (e & 1) r = r * a % P;
            a = a * a % P;
            e >>= 1;
        }
        return r;
    };
    std::int64_t det = 1;
    for (int col = 0; col < N; ++col) {
        int piv = -1;
        for (int r = col; r < N; ++r)
            if (at(r, col) != 0) {
                piv = r;
                break;
            }
        if (piv < 0) return 0;
        if (piv != col) {
            for (int c = 0; c < N; ++c) std::swap(at(piv, c), at(col, c));
            det = (P - det) % P;
        }
        det = det * at(col, col) % P;
        const std::int64_t iv = inv(at(col, col));
        for (int r = col + 1; r < N; ++r) {
            if (at(r, col) == 0) continue;
            const std::int64_t f = at(r, col) * iv % P;
            for (int c = col; c < N; ++c) at(r, c) = ((at(r, c) - f * at(col, c)) % P + P) % P;
        }
    }
    const std::int64_t sym = det > P / 2 ? det - P : det;
    return std::llabs(sym);
}

// Signed solid-angle contribution of a segment pair to the writhe (Klenin &
// Langowski 2000), as a mean signed crossing number over all view directions.
double pairCrossing(const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vec3& p4)
{
    const Vec3 r13 = p3 - p1, r14 = p4 - p1, r23 = p3 - p2, r24 = p4 - p2;
    const Vec3 n1 = r13.cross(r14), n2 = r14.cross(r24), n3 = r24.cross(r23), n4 = r23.cross(r13);
    if (n1.norm() < 1e-300 || n2.norm() < 1e-300 || n3.norm() < 1e-300 || n4.norm() < 1e-300) return 0.0;
    auto as = [](double x) { return std::asin(std::clamp(x, -1.0, 1.0)); };
    const Vec3 a = n1.normalized(), b = n2.normalized(), c = n3.normalized(), d = n4.normalized();
    const double omega = as(a.dot(b)) + as(b.dot(c)) + as(c.dot(d)) + as(d.dot(a));
    const double sign = ((p4 - p3).cross(p2 - p1)).dot(r13) >= 0 ? 1.0 : -1.0;
    return sign * omega / (2.0 * std::numbers::pi);
}

struct Pair {
    int i, j;
};

}  // namespace

long long knotDeterminant(const std::vector<Vec3>& thread, const Vec3& viewDirection, int* crossings)
{
    if (thread.size() < 4) {
        if (crossings) *crossings = 0;
        return 1;
    }
    const auto cr = diagram(closeCurve(thread), viewDirection);
    if (crossings) *crossings = int(cr.size());
    return determinant(cr);
}

namespace {

// The throws' contacts: pairs of segments of strands apart along the thread
// that come closer than cd, joined into clusters of pairs close in both strands,
// each cluster with its summed signed crossing (writhe) over |writhe| > 0.5. Arc
// positions refer to the thread resampled to no finer than a quarter of cd.
struct Cluster {
    double writhe = 0, meanI = 0;
    int count = 0, maxI = -1, minJ = 1 << 30;
};

// splitBySign: a cluster is cut where the sign of its crossings changes along the
// first strand, each part keeping |writhe| > 0.5 (smaller runs join the run before).
std::vector<Cluster> throwClusters(const std::vector<Vec3>& tIn, double cd, const KnotParams& prm, std::vector<double>& arc, bool splitBySign)
{
    // Contacts between strands, on the thread resampled to no finer than a
    // quarter of the contact distance (a finely sampled input would only
    // multiply the contact pairs).
    std::vector<Vec3> t{tIn.front()};
    for (std::size_t i = 1; i + 1 < tIn.size(); ++i)
        if ((tIn[i] - t.back()).norm() >= 0.25 * cd) t.push_back(tIn[i]);
    t.push_back(tIn.back());
    const int m = int(t.size()) - 1;
    arc.assign(t.size(), 0.0);
    double maxEdge = 0;
    for (int i = 0; i < m; ++i) {
        arc[i + 1] = arc[i] + (t[i + 1] - t[i]).norm();
        maxEdge = std::max(maxEdge, arc[i + 1] - arc[i]);
    }
    detail::SpatialHash hash;
    hash.reset(maxEdge + cd, 2 * std::size_t(m));
    for (int i = 0; i < m; ++i) {
        const Vec3 c = 0.5 * (t[i] + t[i + 1]);
        hash.insert(i, c, c);
    }
    std::vector<Pair> pairs;
    const Vec3 ext = Vec3::Constant(maxEdge + cd);
    for (int i = 0; i < m; ++i) {
        const Vec3 c = 0.5 * (t[i] + t[i + 1]);
        hash.query(c - ext, c + ext, [&](std::int32_t j) {
            if (j <= i || arc[j] - arc[i + 1] < prm.minArcSeparation_mm) return;
            const Vec3 lo = t[i].cwiseMin(t[i + 1]) - Vec3::Constant(cd);
            const Vec3 hi = t[i].cwiseMax(t[i + 1]) + Vec3::Constant(cd);
            const Vec3 qlo = t[j].cwiseMin(t[j + 1]), qhi = t[j].cwiseMax(t[j + 1]);
            if ((qlo.array() > hi.array()).any() || (qhi.array() < lo.array()).any()) return;
            if (closestSegmentSegment(t[i], t[i + 1], t[j], t[j + 1]).distance < cd) pairs.push_back({i, j});
        });
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
    pairs.erase(std::unique(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.i == b.i && a.j == b.j; }),
                pairs.end());
    // Union-find over pairs close in both strands.
    std::vector<int> parent(pairs.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    };
    for (std::size_t a = 0; a < pairs.size(); ++a)
        for (std::size_t b = a + 1; b < pairs.size() && pairs[b].i - pairs[a].i <= prm.clusterGap; ++b)
            if (std::abs(pairs[b].j - pairs[a].j) <= prm.clusterGap) parent[find(int(a))] = find(int(b));
    auto merge = [](Cluster& c, const Cluster& o) {
        c.writhe += o.writhe;
        c.meanI += o.meanI;
        c.count += o.count;
        c.maxI = std::max(c.maxI, o.maxI);
        c.minJ = std::min(c.minJ, o.minJ);
    };
    auto add = [&](Cluster& c, const Pair& p, double w) { merge(c, Cluster{w, double(p.i), 1, p.i, p.j}); };
    std::vector<Cluster> clusters;
    if (!splitBySign) {
        clusters.resize(pairs.size());
        for (std::size_t a = 0; a < pairs.size(); ++a)
            add(clusters[find(int(a))], pairs[a], pairCrossing(t[pairs[a].i], t[pairs[a].i + 1], t[pairs[a].j], t[pairs[a].j + 1]));
    } else {
        // Pairs are in order of i, so each cluster's pairs are met along the first strand.
        std::vector<std::vector<std::size_t>> members(pairs.size());
        for (std::size_t a = 0; a < pairs.size(); ++a) members[find(int(a))].push_back(a);
        for (const auto& mem : members) {
            std::vector<Cluster> runs;
            for (std::size_t a : mem) {
                const Pair& p = pairs[a];
                const double w = pairCrossing(t[p.i], t[p.i + 1], t[p.j], t[p.j + 1]);
                if (runs.empty() || (w > 0) != (runs.back().writhe > 0)) {
                    if (!runs.empty() && std::abs(runs.back().writhe) <= 0.5 && runs.size() > 1) {
                        // Too small to be a throw: back into the run before it.
                        const Cluster small = runs.back();
                        runs.pop_back();
                        merge(runs.back(), small);
                    }
                    if (runs.empty() || (w > 0) != (runs.back().writhe > 0)) runs.emplace_back();
                }
                add(runs.back(), p, w);
            }
            clusters.insert(clusters.end(), runs.begin(), runs.end());
        }
    }
    std::vector<Cluster> found;
    for (auto& c : clusters)
        if (c.count > 0 && std::abs(c.writhe) > 0.5) {
            c.meanI /= c.count;
            found.push_back(c);
        }
    return found;
}

}  // namespace

KnotResult recogniseKnot(const std::vector<Vec3>& tIn, const Vec3& viewDirection, const KnotParams& prm)
{
    KnotResult res;
    res.determinant = knotDeterminant(tIn, viewDirection, &res.crossings);
    if (res.determinant == 1) return res;

    long long rest = res.determinant;
    int singles = 0, doubles = 0;
    while (rest % 3 == 0) rest /= 3, ++singles;
    while (rest % 5 == 0) rest /= 5, ++doubles;
    if (rest != 1) {
        res.recognised = false;
        return res;
    }

    std::vector<double> arc;
    std::vector<Cluster> found = throwClusters(tIn, prm.contactDistance_mm, prm, arc, false);
    const int throws = singles + doubles;
    // Throws pulled tight onto each other touch all along: their contacts join into
    // fewer clusters than the determinant counts throws. At half (then a quarter of)
    // the contact distance only the strands that wind round each other still touch,
    // and the throws come apart; where they still do not, a throw of the other hand
    // is where the crossings change sign along the strand (tight 10-0 knots on
    // 0.1 mm edges, tst_knot_hand_tie).
    for (bool split : {false, true})
        for (double cd = prm.contactDistance_mm; int(found.size()) < throws && cd > 0.2 * prm.contactDistance_mm; cd *= 0.5) {
            if (!split && cd == prm.contactDistance_mm) continue;
            std::vector<double> closerArc;
            std::vector<Cluster> closer = throwClusters(tIn, cd, prm, closerArc, split);
            if (closer.size() > found.size()) found = std::move(closer), arc = std::move(closerArc);
        }
    res.throws = throws;
    // The determinant counts the throws; a contact cluster beyond that count is strands
    // that only lie on each other (a tail settled across the loop, half wound round a
    // leg: |writhe| 0.6-0.75 against 2.9 for a single throw), so the strongest clusters
    // are the throws.
    if (int(found.size()) > throws) {
        std::sort(found.begin(), found.end(), [](const Cluster& a, const Cluster& b) { return std::abs(a.writhe) > std::abs(b.writhe); });
        found.resize(throws);
    }
    if (int(found.size()) != throws) {
        res.recognised = false;
        return res;
    }
    // From the loop outward: the first strand's contacts move to smaller s.
    std::sort(found.begin(), found.end(), [](const Cluster& a, const Cluster& b) { return a.meanI > b.meanI; });
    std::vector<int> byMagnitude(throws);
    std::iota(byMagnitude.begin(), byMagnitude.end(), 0);
    std::sort(byMagnitude.begin(), byMagnitude.end(),
              [&](int a, int b) { return std::abs(found[a].writhe) > std::abs(found[b].writhe); });
    res.throwList.resize(throws);
    for (int k = 0; k < throws; ++k) {
        res.throwList[k].writhe = found[k].writhe;
        res.throwList[k].handedness = found[k].writhe > 0 ? 1 : -1;
        res.throwList[k].sInner = arc[found[k].maxI];
    }
    for (int k = 0; k < doubles; ++k) res.throwList[byMagnitude[k]].isDouble = true;
    res.loopLength_mm = arc[found[0].minJ] - arc[found[0].maxI + 1];
    if (throws == 1) {
        res.label = res.throwList[0].isDouble ? "surgeons" : "single";
    } else {
        bool alternating = true;
        for (int k = 1; k < throws; ++k) alternating &= res.throwList[k].handedness != res.throwList[k - 1].handedness;
        res.label = alternating ? "square" : "granny";
    }
    return res;
}

bool KnotMonitor::update(const KnotResult& r)
{
    bool now = false;
    if (r.throws > 0 && r.recognised) {
        tied_ = true;
        if (r.loopLength_mm > tightest_ + tolerance_) now = true;
        tightest_ = std::min(tightest_, r.loopLength_mm);
    } else if (tied_) {
        now = true;  // came undone
    }
    slipped_ |= now;
    return now;
}

}  // namespace simcore
