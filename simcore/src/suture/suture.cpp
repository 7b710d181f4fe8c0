#include <simcore/suture/suture.h>

#include <simcore/definition_error.h>
#include <simcore/math/closest_points.h>

#include "chain_projection.h"
#include "spatial_hash.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

namespace simcore {

namespace {

// Inverse-mass factor of a node in contact in the length projections between
// contact passes and in the last one, so that they restore the edges mostly by
// moving the free nodes. (1e-2 between passes is 2-3 times faster but leaves
// 0.2 thread radii of penetration on a forceps jaw.)
constexpr double kContactInvMassFactor = 1e-3;
constexpr double kFinalContactInvMassFactor = 1e-3;
// Relative edge-length error at which the projections between contact passes stop
// (Newton's last iteration there, 1e-6 to 1e-12, would be undone by the next pass),
// and that of every other projection.
constexpr double kBetweenPassesTolerance = 1e-6;
constexpr double kProjectionTolerance = 1e-11;
// A contact pass that moves no node further than this (relative to the diameter) has
// nothing left for another projection and pass to do.
constexpr double kSettled = 1e-6;

Vec3 unitOr(const Vec3& v, const Vec3& fallback)
{
    const double n = v.norm();
    return n > 1e-300 ? Vec3(v / n) : fallback;
}

struct Piece {
    std::vector<Vec3> x, vel, xOld, fwd, bwd, start, start2;
    std::vector<std::uint8_t> contact;  // this step's contact pass touched the node
    detail::NormalLocks locks;          // the obstacle normals it was put against
    detail::PairRows pairRows;          // the self-contacts the projection keeps this step
    std::vector<double> rest, arc, baseInvMass, invMass;
    std::vector<std::uint8_t> pinned;
    bool needle = false;
    int needleEdges = 0;
    NeedlePose needlePose;  // kept with the needle nodes: held pose, or the rigid fit
    int nodeCount() const { return int(x.size()); }
    double length() const { return arc.back(); }
    int edgeAt(double s) const
    {
        const int m = int(rest.size());
        const auto it = std::upper_bound(arc.begin(), arc.end(), s);
        return std::clamp(int(it - arc.begin()) - 1, 0, m - 1);
    }
    double swageArc() const { return needle ? arc[needleEdges] : 0.0; }
};

// A stretch between two hard constraints: thread straight along the polyline of
// the constraint points, every edge scaled by lambda.
struct Stretch {
    std::vector<int> ids;  // constraints in order of s, hard at both ends
    double lambda = 1.0;
    double tension = 0.0;  // uN
};

}  // namespace

struct Suture::Impl {
    SutureDef def;
    std::vector<Piece> pieces;
    std::vector<ConstraintState> cons;
    std::vector<Vec3> needleLocal;  // template nodes tip..swage in the needle frame
    std::vector<SurfaceRef> surfaces;
    std::vector<CapsuleObstacle> capsules;
    std::vector<PlaneObstacle> planes;
    bool gravity = true;
    bool selfContact = true;
    double time = 0.0;
    std::vector<SutureEvent> events;
    std::vector<TissueForce> forces;
    std::vector<std::vector<Stretch>> stretches;  // per piece, this step
    detail::ChainProjectionWork work;
    detail::SpatialHash edgeHash;
    std::vector<detail::SpatialHash> triHash;
    std::vector<std::array<std::int32_t, 2>> edgeIds;  // (piece, edge) of hashed edges
    std::vector<std::uint8_t> nearPierce;              // scratch, per node of the piece in contact
    std::vector<std::array<Vec3, 2>> edgeBoxes;        // swept box of each hashed edge
    std::vector<std::int32_t> edgeStamp;               // pair de-duplication (items repeat over cells)
    std::vector<std::array<std::int32_t, 4>> selfPairs; // (piece, edge, piece, edge) candidates of the Verlet list
    std::vector<std::vector<Vec3>> selfLo, selfHi;     // per node: box of the list's build (swept, grown by the margin)
    std::vector<std::vector<std::uint32_t>> triStamp;  // per surface, per triangle
    // Per surface, per triangle: its unit normal, computed once a step (contactStep)
    // when a node first tests it, not in each of the step's contact passes.
    std::vector<std::vector<Vec3>> triNormal;
    std::vector<std::vector<std::uint64_t>> triNormalStep;
    std::uint32_t stampClock = 0;
    std::vector<std::vector<Vec3>> triSnapshot;        // surface positions at the last hash build
    std::vector<double> triMargin;                     // mm, growth of the hashed triangle boxes
    std::vector<int> scratchList, scratchHards;        // step scratch (no allocation once warm)
    std::vector<Vec3> scratchPts;
    std::vector<double> scratchCum;
    std::vector<std::uint8_t> scratchInStretch;
    std::vector<std::array<Vec3, 2>> triBox;           // per surface: box of its hashed (grown) triangles
    std::vector<std::array<Vec3, 2>> capsuleBoxes;     // per capsule: its box grown by the contact distance
    std::vector<std::uint64_t> triBuild;               // per surface: count of its hash's builds
    struct NodeTriangles {
        std::uint64_t build = 0;        // the hash build (triBuild) the candidates came from
        Vec3 lo, hi;                    // mm, the box they were queried with
        std::vector<std::int32_t> tris;
    };
    std::vector<std::vector<std::vector<NodeTriangles>>> triCache;  // [surface][piece][node]
    std::uint64_t contactStep = 0;

    // ---------------------------------------------------------------- geometry
    Vec3 posed(const NeedlePose& p, int k) const { return p.position + p.orientation * needleLocal[k]; }

    Vec3 pointAt(const Piece& pc, double s) const
    {
        const int e = pc.edgeAt(s);
        const double f = std::clamp((s - pc.arc[e]) / pc.rest[e], 0.0, 1.0);
        return pc.x[e] + f * (pc.x[e + 1] - pc.x[e]);
    }

    void rebuildArc(Piece& pc)
    {
        pc.arc.resize(pc.x.size());
        pc.arc[0] = 0.0;
        for (std::size_t i = 0; i < pc.rest.size(); ++i) pc.arc[i + 1] = pc.arc[i] + pc.rest[i];
    }

    // The needle stays rigid: its nodes are refitted about the swage (pinned
    // Kabsch), so the swage and the thread behind it keep their place.
    void rigidifyNeedle(Piece& pc, bool apply = true)
    {
        if (!pc.needle) return;
        const int sw = pc.needleEdges;
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
        for (int k = 0; k < sw; ++k) h += (needleLocal[k] - needleLocal[sw]) * (pc.x[k] - pc.x[sw]).transpose();
        Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Eigen::Matrix3d v = svd.matrixV();
        const Eigen::Matrix3d u = svd.matrixU();
        if ((v * u.transpose()).determinant() < 0) v.col(2) *= -1.0;
        const Eigen::Matrix3d r = v * u.transpose();
        pc.needlePose.orientation = Quat(r).normalized();
        pc.needlePose.position = pc.x[sw] - r * needleLocal[sw];
        if (apply)
            for (int k = 0; k < sw; ++k) pc.x[k] = pc.x[sw] + r * (needleLocal[k] - needleLocal[sw]);
    }

    bool needleHeld(int piece) const
    {
        for (const auto& c : cons)
            if (c.active && c.onNeedle && c.piece == piece) return true;
        return false;
    }

    // A soft constraint still on the needle of a held needle only records where
    // the rigid needle crosses it; it steers nothing.
    bool passive(const ConstraintState& c) const
    {
        const Piece& pc = pieces[c.piece];
        return c.kind != ConstraintKind::Hard && pc.needle && c.s < pc.swageArc();
    }

    // ---------------------------------------------------------------- step parts
    void updateTargets()
    {
        for (auto& c : cons) {
            if (!c.active) continue;
            c.tensionBefore_uN = c.tensionAfter_uN = 0.0;
            c.force_uN.setZero();
            if (c.kind == ConstraintKind::Pierce) {
                const auto& ref = surfaces.at(c.anchor.surface);
                const auto& p = *ref.positions;
                c.point = c.anchor.barycentric[0] * p[c.anchor.nodes[0]] + c.anchor.barycentric[1] * p[c.anchor.nodes[1]]
                          + c.anchor.barycentric[2] * p[c.anchor.nodes[2]];
            } else if (c.onNeedle) {
                c.s = pieces[c.piece].swageArc();
                c.point = posed(c.needlePose, pieces[c.piece].needleEdges);
            }
        }
    }

    void slideOut(int id)
    {
        auto& c = cons[id];
        c.active = false;
        SutureEvent ev;
        ev.kind = SutureEvent::Kind::SlidOut;
        ev.time_s = time;
        ev.position = c.point;
        ev.piece = c.piece;
        ev.constraint = id;
        events.push_back(ev);
    }

    // Along the thread (1D): slide soft constraints, find stretches, break.
    // Returns false when the piece broke (the caller resolves it again).
    bool resolve(int p)
    {
        Piece& pc = pieces[p];
        auto& list = scratchList;
        list.clear();
        for (int id = 0; id < int(cons.size()); ++id) {
            auto& c = cons[id];
            if (!c.active || c.piece != p) continue;
            if (passive(c)) {
                // Where the held needle crosses the hole: closest point of the needle polygon.
                double best = 1e300, sBest = 0.0;
                for (int e = 0; e < pc.needleEdges; ++e) {
                    const double t = closestOnSegment(c.point, pc.x[e], pc.x[e + 1]);
                    const double dd = (pc.x[e] + t * (pc.x[e + 1] - pc.x[e]) - c.point).squaredNorm();
                    if (dd < best) best = dd, sBest = pc.arc[e] + t * pc.rest[e];
                }
                c.s = sBest >= pc.swageArc() - 1e-9 ? pc.swageArc() + 1e-9 : sBest;
                if (!passive(c)) list.push_back(id);
                continue;
            }
            list.push_back(id);
        }
        std::sort(list.begin(), list.end(), [&](int a, int b) { return cons[a].s < cons[b].s; });
        const int n = int(list.size());
        auto S = [&](int k) -> double& { return cons[list[k]].s; };
        auto D = [&](int k) { return (cons[list[k + 1]].point - cons[list[k]].point).norm(); };
        auto hard = [&](int k) { return cons[list[k]].kind == ConstraintKind::Hard; };
        auto& hards = scratchHards;
        hards.clear();
        for (int k = 0; k < n; ++k)
            if (hard(k)) hards.push_back(k);
        const double len = pc.length();

        auto backward = [&](int from, int to) {  // softs from..to-1 bounded above by list[to]
            for (int k = to - 1; k >= from; --k) S(k) = std::min(S(k), S(k + 1) - D(k));
        };
        auto forward = [&](int from, int to) {  // softs from+1..to bounded below by list[from]
            for (int k = from + 1; k <= to; ++k) S(k) = std::max(S(k), S(k - 1) + D(k - 1));
        };

        if (hards.empty()) {
            // Free at both ends: a taut span pulls thread in from both sides equally.
            for (int sweep = 0; sweep < 2 * n; ++sweep)
                for (int k = 0; k + 1 < n; ++k) {
                    const double deficit = D(k) - (S(k + 1) - S(k));
                    if (deficit > 0) S(k) -= 0.5 * deficit, S(k + 1) += 0.5 * deficit;
                }
        } else {
            if (hards.front() > 0) backward(0, hards.front());
            if (hards.back() < n - 1) forward(hards.back(), n - 1);
            for (std::size_t h = 0; h + 1 < hards.size(); ++h) {
                const int a = hards[h], b = hards[h + 1];
                double demanded = 0.0;
                for (int k = a; k < b; ++k) demanded += D(k);
                const double available = S(b) - S(a);
                if (demanded > available * (1.0 + 1e-12)) {
                    Stretch st;
                    st.lambda = demanded / available;
                    st.tension = def.axialStiffness_uN * (st.lambda - 1.0);
                    double acc = 0.0;
                    for (int k = a; k <= b; ++k) {
                        st.ids.push_back(list[k]);
                        if (k > a && k < b) S(k) = S(a) + acc / st.lambda;
                        if (k < b) acc += D(k);
                    }
                    if (st.tension > def.breakingTension_uN) {
                        breakPiece(p, st);
                        return false;
                    }
                    for (int k = a; k <= b; ++k) {
                        if (k > a) cons[list[k]].tensionBefore_uN = st.tension;
                        if (k < b) cons[list[k]].tensionAfter_uN = st.tension;
                    }
                    stretches[p].push_back(std::move(st));
                } else if (b > a + 1) {
                    forward(a, b - 1);
                    backward(a + 1, b);
                }
            }
        }
        // A span with a soft end nearly taut (less slack than an edge) is pulled
        // taut: the constrained edges, laid through their points along the chain,
        // would otherwise stick out of the straight line by up to an edge and leave
        // the free nodes between them too little thread (the projection then
        // stretches an edge). The soft end slides toward the slacker side, so
        // the nearly taut run is laid straight like a slid one.
        if (!hards.empty())
            for (int sweep = 0; sweep < 2 * n; ++sweep) {
                bool changed = false;
                for (int k = 0; k + 1 < n; ++k) {
                    const double slack = S(k + 1) - S(k) - D(k);
                    const double margin = std::max(pc.rest[pc.edgeAt(S(k))], pc.rest[pc.edgeAt(S(k + 1))]);
                    if (!(slack > 0.0 && slack < margin)) continue;
                    const double before = k > 0 ? S(k) - S(k - 1) - D(k - 1) : S(k);
                    const double after = k + 2 < n ? S(k + 2) - S(k + 1) - D(k + 1) : len - S(k + 1);
                    const bool moveLow = !hard(k) && (hard(k + 1) || before >= after);
                    if (moveLow) S(k) += slack;
                    else if (!hard(k + 1)) S(k + 1) -= slack;
                    else continue;
                    changed = true;
                }
                if (!changed) break;
            }
        // Spans pulled exactly straight (the slid ones) are laid straight: the
        // length projection has no interior solution there.
        for (int k = 0; k + 1 < n; ++k) {
            const double avail = S(k + 1) - S(k);
            if (avail <= 0 || D(k) < avail * (1.0 - 1e-7)) continue;
            bool inStretch = false;
            for (const auto& st : stretches[p])
                for (std::size_t j = 0; j + 1 < st.ids.size(); ++j) inStretch |= st.ids[j] == list[k] && st.ids[j + 1] == list[k + 1];
            if (inStretch) continue;
            Stretch st;
            st.ids = {list[k], list[k + 1]};
            st.lambda = D(k) / avail;
            st.tension = 0.0;
            stretches[p].push_back(std::move(st));
        }
        for (int k = 0; k < n; ++k)
            if (S(k) < 0.0 || S(k) > len) slideOut(list[k]);
        return true;
    }

    // Breaks at the weakest point of the stretch: the sharpest bend (stress
    // concentration), the first such node from the lower-s jaw on ties.
    void breakPiece(int p, const Stretch& st)
    {
        Piece& pc = pieces[p];
        const double sa = cons[st.ids.front()].s, sb = cons[st.ids.back()].s;
        const int ea = pc.edgeAt(sa), eb = pc.edgeAt(sb);
        int k = std::clamp((ea + eb + 1) / 2, 1, pc.nodeCount() - 2);
        double worst = -1.0;
        for (int i = std::max(ea + 1, 1); i <= std::min(eb, pc.nodeCount() - 2); ++i) {
            const Vec3 u = unitOr(pc.x[i] - pc.x[i - 1], Vec3::UnitX()), v = unitOr(pc.x[i + 1] - pc.x[i], Vec3::UnitX());
            const double bend = 1.0 - u.dot(v);
            if (bend > worst + 1e-9) worst = bend, k = i;
        }
        if (pc.needle && k <= pc.needleEdges) k = pc.needleEdges + 1;  // the steel needle does not break
        SutureEvent ev;
        ev.kind = SutureEvent::Kind::Break;
        ev.time_s = time;
        ev.tension_uN = st.tension;
        ev.position = pc.x[k];
        ev.piece = p;
        ev.newPiece = int(pieces.size());
        events.push_back(ev);

        Piece nb;
        const double sk = pc.arc[k];
        nb.x.assign(pc.x.begin() + k, pc.x.end());
        nb.vel.assign(nb.x.size(), Vec3::Zero());
        nb.rest.assign(pc.rest.begin() + k, pc.rest.end());
        nb.baseInvMass.assign(pc.baseInvMass.begin() + k, pc.baseInvMass.end());
        pc.x.resize(k + 1);
        pc.vel.resize(k + 1);
        pc.rest.resize(k);
        pc.baseInvMass.resize(k + 1);
        rebuildArc(pc);
        rebuildArc(nb);
        for (auto& c : cons)
            if (c.active && c.piece == p && c.s > sk) c.piece = ev.newPiece, c.s -= sk;
        pieces.push_back(std::move(nb));
        stretches.emplace_back();
        stretches[p].clear();
    }

    void placeStretch(Piece& pc, const Stretch& st)
    {
        auto& pts = scratchPts;
        auto& cum = scratchCum;
        pts.clear();
        cum.assign(1, 0.0);
        for (int id : st.ids) pts.push_back(cons[id].point);
        for (std::size_t k = 1; k < pts.size(); ++k) cum.push_back(cum.back() + (pts[k] - pts[k - 1]).norm());
        const double s0 = cons[st.ids.front()].s, s1 = cons[st.ids.back()].s;
        const int ea = pc.edgeAt(s0), eb = pc.edgeAt(s1);
        const Vec3 dirFirst = unitOr(pts[1] - pts[0], Vec3::UnitX());
        const Vec3 dirLast = unitOr(pts.back() - pts[pts.size() - 2], dirFirst);
        for (int i = ea; i <= eb + 1; ++i) {
            const double a = (pc.arc[i] - s0) * st.lambda;
            Vec3 q;
            if (a <= 0) {
                q = pts[0] + a * dirFirst;
            } else if (a >= cum.back()) {
                q = pts.back() + (a - cum.back()) * dirLast;
            } else {
                std::size_t k = std::upper_bound(cum.begin(), cum.end(), a) - cum.begin() - 1;
                k = std::min(k, pts.size() - 2);
                const double seg = cum[k + 1] - cum[k];
                q = seg > 0 ? Vec3(pts[k] + (a - cum[k]) / seg * (pts[k + 1] - pts[k])) : pts[k];
            }
            pc.x[i] = q;
            pc.pinned[i] = 1;
        }
    }

    // Two straight spans meeting at a constraint (a taut thread pulled through a
    // hole at an angle): the edge that contains the constraint's s cannot lie on
    // both lines, and each span laying its end edges straight would leave one edge
    // across the corner too long or too short. The three edges around the corner
    // are laid instead as a symmetric trapezoid between the last node of the
    // first line and the first node of the second (both exact on their lines),
    // bulging toward the constraint point: every edge keeps its length and the
    // thread cuts the corner by less than one edge.
    void roundCorners(Piece& pc, int p)
    {
        const auto& sts = stretches[p];
        for (std::size_t i = 0; i < sts.size(); ++i)
            for (std::size_t j = 0; j < sts.size(); ++j) {
                if (i == j || sts[i].ids.back() != sts[j].ids.front()) continue;
                if (std::abs(sts[i].lambda - 1.0) > 1e-9 || std::abs(sts[j].lambda - 1.0) > 1e-9) continue;
                const ConstraintState& c = cons[sts[i].ids.back()];
                const int e = pc.edgeAt(c.s);
                if (e < 1 || e + 2 >= pc.nodeCount()) continue;
                if (pc.arc[e - 1] < cons[sts[i].ids.front()].s - 1e-12 || pc.arc[e + 2] > cons[sts[j].ids.back()].s + 1e-12) continue;
                const double r0 = pc.rest[e - 1], r1 = pc.rest[e], r2 = pc.rest[e + 1];
                if (std::abs(r0 - r2) > 1e-12 * r0) continue;
                const Vec3 p1 = pc.x[e - 1], p2 = pc.x[e + 2];
                const double dist = (p2 - p1).norm();
                if (!(dist > 1e-300) || dist > r0 + r1 + r2) continue;
                const Vec3 w = (p2 - p1) / dist;
                Vec3 nrm = (c.point - p1) - (c.point - p1).dot(w) * w;
                nrm = unitOr(nrm, w.unitOrthogonal());
                const double along = 0.5 * (dist - r1);
                const double h = std::sqrt(std::max(0.0, r0 * r0 - along * along));
                pc.x[e] = p1 + along * w + h * nrm;
                pc.x[e + 1] = p2 - along * w + h * nrm;
                pc.pinned[e] = pc.pinned[e + 1] = 1;
            }
    }

    // Follow-the-leader (paper): every constrained edge is placed through its
    // constraint point; from each, followers move to edge length along the line
    // to their old position, up and down to the next constraint or an end;
    // between two constraints both propagations are averaged and the exact
    // length projection restores every edge.
    void kinematic(int p)
    {
        Piece& pc = pieces[p];
        const int n = pc.nodeCount();
        pc.xOld = pc.x;
        pc.pinned.assign(n, 0);
        for (const auto& c : cons)
            if (c.active && c.onNeedle && c.piece == p) {
                for (int k = 0; k <= pc.needleEdges; ++k) pc.x[k] = posed(c.needlePose, k), pc.pinned[k] = 1;
                pc.needlePose = c.needlePose;
            }
        for (const auto& st : stretches[p]) placeStretch(pc, st);
        roundCorners(pc, p);
        auto& inStretch = scratchInStretch;
        inStretch.assign(cons.size(), 0);
        for (const auto& st : stretches[p])
            for (int id : st.ids) inStretch[id] = 1;
        for (int id = 0; id < int(cons.size()); ++id) {
            const auto& c = cons[id];
            if (!c.active || c.piece != p || c.onNeedle || inStretch[id] || passive(c)) continue;
            const int e = pc.edgeAt(c.s);
            const double l = pc.rest[e];
            const double f = std::clamp((c.s - pc.arc[e]) / l, 0.0, 1.0);
            if (pc.pinned[e] && pc.pinned[e + 1]) continue;
            if (pc.pinned[e]) {
                pc.x[e + 1] = pc.x[e] + l * unitOr(c.point - pc.x[e], pc.x[e + 1] - pc.x[e]);
            } else if (pc.pinned[e + 1]) {
                pc.x[e] = pc.x[e + 1] + l * unitOr(c.point - pc.x[e + 1], pc.x[e] - pc.x[e + 1]);
            } else {
                Vec3 u;
                if (c.kind == ConstraintKind::Hard && c.direction.squaredNorm() > 0) {
                    u = c.direction.normalized();
                    if (u.dot(pc.x[e + 1] - pc.x[e]) < 0) u = -u;
                } else {
                    // The joint is spherical: the edge turns with the chord of its neighbours.
                    const Vec3 chord = pc.xOld[std::min(e + 2, n - 1)] - pc.xOld[std::max(e - 1, 0)];
                    u = unitOr(chord, unitOr(pc.xOld[e + 1] - pc.xOld[e], Vec3::UnitX()));
                }
                pc.x[e] = c.point - f * l * u;
                pc.x[e + 1] = c.point + (1.0 - f) * l * u;
            }
            pc.pinned[e] = pc.pinned[e + 1] = 1;
        }
        bool any = false;
        for (int i = 0; i < n; ++i) any |= pc.pinned[i] != 0;
        if (!any) return;

        pc.fwd.resize(n);
        bool twoSided = false;
        for (int a = 0; a < n;) {
            if (pc.pinned[a]) {
                ++a;
                continue;
            }
            int b = a;
            while (b + 1 < n && !pc.pinned[b + 1]) ++b;
            const bool left = a > 0, right = b < n - 1;
            // Each follower moves to edge length along the line to its old position.
            auto down = [&](int i, const Vec3& lead) -> Vec3 {  // from the leader above (i - 1)
                return lead + pc.rest[i - 1] * unitOr(pc.xOld[i] - lead, pc.xOld[i] - pc.xOld[i - 1]);
            };
            auto up = [&](int i, const Vec3& lead) -> Vec3 {  // from the leader below (i + 1)
                return lead + pc.rest[i] * unitOr(pc.xOld[i] - lead, pc.xOld[i] - pc.xOld[i + 1]);
            };
            if (left && right) {
                // Both propagations in one loop, then their average: the two chains of
                // square roots are independent, and the processor overlaps them.
                pc.bwd.resize(n);
                Vec3 fromAbove = pc.x[a - 1], fromBelow = pc.x[b + 1];
                for (int k = 0; k <= b - a; ++k) {
                    fromAbove = pc.fwd[a + k] = down(a + k, fromAbove);
                    fromBelow = pc.bwd[b - k] = up(b - k, fromBelow);
                }
                for (int i = a; i <= b; ++i) pc.x[i] = 0.5 * (pc.fwd[i] + pc.bwd[i]);
                twoSided = true;
            } else if (left) {
                for (int i = a; i <= b; ++i) pc.x[i] = down(i, pc.x[i - 1]);
            } else if (right) {
                for (int i = b; i >= a; --i) pc.x[i] = up(i, pc.x[i + 1]);
            }
            a = b + 1;
        }
        if (twoSided) {
            setInvMass(pc);
            detail::projectChainLengths(pc.x, pc.rest, pc.invMass, 0, n - 1, work);
        }
        if (!needleHeld(p)) rigidifyNeedle(pc);
    }

    void setInvMass(Piece& pc)
    {
        pc.invMass.resize(pc.x.size());
        for (std::size_t i = 0; i < pc.x.size(); ++i) pc.invMass[i] = pc.pinned[i] ? 0.0 : pc.baseInvMass[i];
    }

    void markNearPierce(int p, int surface)
    {
        const Piece& pc = pieces[p];
        nearPierce.assign(pc.x.size(), 0);
        for (const auto& c : cons) {
            if (!c.active || c.piece != p || c.kind != ConstraintKind::Pierce || c.anchor.surface != surface) continue;
            const int e = pc.edgeAt(c.s);
            const int reach = 2 + int(std::ceil(3.0 * def.diameter_mm / pc.rest[e]));
            for (int i = std::max(0, e - reach); i <= std::min(pc.nodeCount() - 1, e + 1 + reach); ++i) nearPierce[i] = 1;
        }
        if (pc.needle)  // the needle's own passage through tissue is the tools' business
            for (int i = 0; i <= pc.needleEdges; ++i) nearPierce[i] = 1;
    }

    // Contacts are judged against the previous step's positions (xOld, contact
    // free up to the projection's residue): a node or edge that was outside an
    // obstacle and is now inside it, or has passed through it within this step,
    // is put back on the side it came from. That makes contact continuous in
    // effect (no tunnelling however far a node moves in one step) while each
    // test stays a closest-point query.
    void capsuleContact(Piece& pc, int i, const CapsuleObstacle& cp, double r)
    {
        Vec3& x = pc.x[i];
        const Vec3& x0 = pc.xOld[i];
        const Vec3 ab = cp.b - cp.a;
        const double R = cp.radius + r;
        const Vec3 q = cp.a + closestOnSegment(x, cp.a, cp.b) * ab;
        const Vec3 q0 = cp.a + closestOnSegment(x0, cp.a, cp.b) * ab;
        const double dist0 = (x0 - q0).norm();
        const Vec3 n0 = unitOr(x0 - q0, Vec3::UnitZ());
        const bool outside0 = dist0 >= R - 0.5 * r;
        const double dist = (x - q).norm();
        if (dist < R) {
            Vec3 dir = unitOr(x - q, n0);
            if (outside0 && dir.dot(n0) < 0) dir = n0;  // crossed the axis within the step
            x = q + R * dir;
            pc.contact[i] = 1;
            pc.locks.add(i, dir);
        } else if (outside0) {
            const auto sweep = closestSegmentSegment(x0, x, cp.a, cp.b);
            if (sweep.distance < R && (x - q).dot(n0) < 0) {  // passed right through
                x = q + R * n0;
                pc.contact[i] = 1;
                pc.locks.add(i, n0);
            }
        }
    }

    // Node against a tissue triangle, one-sided by the face normal.
    void triangleContact(Piece& pc, int i, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& nt, double r)
    {
        Vec3& x = pc.x[i];
        const Vec3& x0 = pc.xOld[i];
        const double d0 = (x0 - a).dot(nt);
        if (d0 < -r) return;  // came from behind the face (inside the wall): not this face's business
        const double d = (x - a).dot(nt);
        if (d < r) {
            // Swept: where the path first comes within r of the plane, is that over the face?
            const double t = d0 > d ? std::clamp((d0 - r) / (d0 - d), 0.0, 1.0) : 1.0;
            const Vec3 p = x0 + t * (x - x0);
            const Vec3 onPlane = p - (p - a).dot(nt) * nt;
            if (closestPointTriangle(onPlane, a, b, c).distance < 1e-9 * (1.0 + r)) {
                x += (r - d) * nt;
                pc.contact[i] = 1;
                pc.locks.add(i, nt);
                return;
            }
        }
        // Near an edge or corner of the face. No point of the face is nearer than its
        // plane, so a node a radius or more from the plane is clear of it.
        if (std::abs(d) >= r) return;
        const auto h = closestPointTriangle(x, a, b, c);
        if (h.distance >= r) return;
        const Vec3 n = (x - h.point).dot(nt) >= 0 ? unitOr(x - h.point, nt) : nt;
        x = h.point + r * n;
        pc.contact[i] = 1;
        pc.locks.add(i, n);
    }

    void contacts()
    {
        const double r = 0.5 * def.diameter_mm;
        // A node whose path this step (previous to current position) stays outside a
        // capsule's box grown by the contact distance can neither be in it nor have
        // passed through it: most of the thread is nowhere near a jaw.
        capsuleBoxes.resize(capsules.size());
        for (std::size_t k = 0; k < capsules.size(); ++k) {
            const auto& cp = capsules[k];
            const Vec3 grow = Vec3::Constant(cp.radius + r);
            capsuleBoxes[k] = {cp.a.cwiseMin(cp.b) - grow, cp.a.cwiseMax(cp.b) + grow};
        }
        for (auto& pc : pieces)
            for (int i = 0; i < pc.nodeCount(); ++i) {
                if (pc.pinned[i]) continue;
                Vec3& x = pc.x[i];
                for (const auto& pl : planes) {
                    const double dist = (x - pl.point).dot(pl.normal);
                    if (dist < r) {
                        x += (r - dist) * pl.normal;
                        pc.contact[i] = 1;
                        pc.locks.add(i, pl.normal);
                    }
                }
                for (std::size_t k = 0; k < capsules.size(); ++k) {
                    const auto& box = capsuleBoxes[k];
                    const Vec3 lo = x.cwiseMin(pc.xOld[i]), hi = x.cwiseMax(pc.xOld[i]);
                    if ((lo.array() > box[1].array()).any() || (hi.array() < box[0].array()).any()) continue;
                    capsuleContact(pc, i, capsules[k], r);
                }
            }
        for (int sidx = 0; sidx < int(surfaces.size()); ++sidx) {
            const auto& ref = surfaces[sidx];
            if (!ref.collide || !ref.positions || !ref.triangles) continue;
            const auto& P = *ref.positions;
            const auto& T = *ref.triangles;
            const auto& hash = triHash[sidx];
            const auto& box = triBox[sidx];
            for (int p = 0; p < int(pieces.size()); ++p) {
                auto& pc = pieces[p];
                markNearPierce(p, sidx);
                auto& cache = triCache[sidx][p];
                cache.resize(pc.x.size());
                for (int i = 0; i < pc.nodeCount(); ++i) {
                    if (pc.pinned[i] || nearPierce[i]) continue;
                    const Vec3 ext = Vec3::Constant(r);
                    const Vec3 lo = pc.xOld[i].cwiseMin(pc.x[i]) - ext, hi = pc.xOld[i].cwiseMax(pc.x[i]) + ext;
                    // Most of the thread is nowhere near a given vessel.
                    if ((lo.array() > box[1].array()).any() || (hi.array() < box[0].array()).any()) continue;
                    // Candidates from the hash, queried with the box grown by two
                    // radii and kept, for the step's later contact passes and the
                    // following steps, while the node's swept box stays inside it and
                    // the hash is not rebuilt: until then the hash holds every
                    // triangle's box as built, grown by more than the triangle has
                    // moved since, so the same query would give the same candidates.
                    NodeTriangles& nt = cache[i];
                    if (nt.build != triBuild[sidx] || (lo.array() < nt.lo.array()).any() || (hi.array() > nt.hi.array()).any()) {
                        nt.build = triBuild[sidx];
                        nt.lo = lo - 2.0 * ext;
                        nt.hi = hi + 2.0 * ext;
                        nt.tris.clear();
                        ++stampClock;
                        const auto& snap = triSnapshot[sidx];
                        const Vec3 pad = Vec3::Constant(triMargin[sidx]);
                        hash.query(nt.lo, nt.hi, [&](std::int32_t t) {
                            if (triStamp[sidx][t] == stampClock) return;
                            triStamp[sidx][t] = stampClock;
                            // The cell's other triangles: only those whose box as hashed
                            // (at the build, grown by the margin) meets the query box.
                            const Vec3 &a = snap[T[t][0]], &b = snap[T[t][1]], &c = snap[T[t][2]];
                            const Vec3 tlo = a.cwiseMin(b).cwiseMin(c) - pad, thi = a.cwiseMax(b).cwiseMax(c) + pad;
                            if ((tlo.array() > nt.hi.array()).any() || (thi.array() < nt.lo.array()).any()) return;
                            nt.tris.push_back(t);
                        });
                    }
                    for (const std::int32_t t : nt.tris) {
                        const Vec3 &a = P[T[t][0]], &b = P[T[t][1]], &c = P[T[t][2]];
                        if (triNormalStep[sidx][t] != contactStep) {
                            triNormalStep[sidx][t] = contactStep;
                            triNormal[sidx][t] = unitOr((b - a).cross(c - a), Vec3::UnitZ());
                        }
                        triangleContact(pc, i, a, b, c, triNormal[sidx][t], r);
                    }
                }
            }
        }
        if (selfContact) selfContacts();
    }

    // The triangle hashes hold boxes grown by a margin and are rebuilt only when
    // a surface node has moved further than that margin since the last build
    // (a static or slowly deforming vessel costs one pass over its nodes).
    void buildTriangleHashes()
    {
        triHash.resize(surfaces.size());
        triStamp.resize(surfaces.size());
        triNormal.resize(surfaces.size());
        triNormalStep.resize(surfaces.size());
        triSnapshot.resize(surfaces.size());
        triMargin.resize(surfaces.size(), 0.0);
        triBox.resize(surfaces.size(), {Vec3::Zero(), Vec3::Zero()});
        triCache.resize(surfaces.size());
        triBuild.resize(surfaces.size(), 0);
        for (auto& c : triCache) c.resize(pieces.size());
        for (int sidx = 0; sidx < int(surfaces.size()); ++sidx) {
            const auto& ref = surfaces[sidx];
            if (!ref.collide || !ref.positions || !ref.triangles) continue;
            const auto& P = *ref.positions;
            const auto& T = *ref.triangles;
            auto& snap = triSnapshot[sidx];
            if (snap.size() == P.size() && triStamp[sidx].size() == T.size()) {
                // A vessel the tissue stage did not solve this step (most steps) has
                // not changed a bit: one memcmp instead of a distance per node.
                if (std::memcmp(P.data(), snap.data(), P.size() * sizeof(Vec3)) == 0) continue;
                const double m2 = triMargin[sidx] * triMargin[sidx];
                bool moved = false;
                for (std::size_t k = 0; k < P.size() && !moved; ++k) moved = (P[k] - snap[k]).squaredNorm() > m2;
                if (!moved) continue;
            }
            double mean = 0.0;
            for (const auto& t : T) mean += (P[t[1]] - P[t[0]]).norm();
            mean = T.empty() ? 1.0 : mean / double(T.size());
            const double cell = std::max(mean, 4.0 * def.diameter_mm);
            triMargin[sidx] = 0.1 * cell;
            const Vec3 pad = Vec3::Constant(triMargin[sidx]);
            triHash[sidx].reset(cell, 2 * T.size());
            ++triBuild[sidx];
            triStamp[sidx].assign(T.size(), 0);
            triNormal[sidx].assign(T.size(), Vec3::UnitZ());
            triNormalStep[sidx].assign(T.size(), 0);
            snap = P;
            Vec3 slo = Vec3::Constant(1e300), shi = Vec3::Constant(-1e300);
            for (int t = 0; t < int(T.size()); ++t) {
                const Vec3 lo = P[T[t][0]].cwiseMin(P[T[t][1]]).cwiseMin(P[T[t][2]]);
                const Vec3 hi = P[T[t][0]].cwiseMax(P[T[t][1]]).cwiseMax(P[T[t][2]]);
                triHash[sidx].insert(t, lo - pad, hi + pad);
                slo = slo.cwiseMin(lo - pad), shi = shi.cwiseMax(hi + pad);
            }
            triBox[sidx] = {slo, shi};
        }
    }

    // Edge-edge at the thread diameter, position-based (mass-weighted by the
    // closest points' barycentric weights), so that loops and knots hold. A pair
    // whose separating direction at the previous step has reversed has passed
    // through each other within the step: it is pushed back along the old
    // direction, not the new one.
    //
    // Broad phase: a Verlet list. The candidate pairs are the edges whose boxes,
    // grown by the margin, overlap at the last build; while no node has moved
    // further than the margin from where it was then, every pair that can come
    // within a diameter (now or at the previous step) is in the list, so the
    // hash is rebuilt only when the thread has moved that far, not in every
    // contact pass of every step.
    bool selfListValid() const
    {
        if (selfLo.size() != pieces.size()) return false;
        for (std::size_t p = 0; p < pieces.size(); ++p) {
            const auto& pc = pieces[p];
            const auto& lo = selfLo[p];
            const auto& hi = selfHi[p];
            if (lo.size() != pc.x.size()) return false;
            for (std::size_t i = 0; i < lo.size(); ++i) {
                const Vec3 a = pc.x[i].cwiseMin(pc.xOld[i]), b = pc.x[i].cwiseMax(pc.xOld[i]);
                if ((a.array() < lo[i].array()).any() || (b.array() > hi[i].array()).any()) return false;
            }
        }
        return true;
    }

    void buildSelfList()
    {
        const double dia = def.diameter_mm;
        double maxEdge = 0.0;
        std::size_t total = 0;
        for (const auto& pc : pieces) {
            total += pc.rest.size();
            for (double l : pc.rest) maxEdge = std::max(maxEdge, l);
        }
        const double margin = dia;
        const Vec3 grow = Vec3::Constant(margin), pad = Vec3::Constant(0.5 * dia);
        edgeHash.reset(maxEdge + dia + 2.0 * margin, 2 * total);
        edgeIds.clear();
        edgeBoxes.clear();
        selfLo.resize(pieces.size());
        selfHi.resize(pieces.size());
        for (int p = 0; p < int(pieces.size()); ++p) {
            const auto& pc = pieces[p];
            auto& lo = selfLo[p];
            auto& hi = selfHi[p];
            lo.resize(pc.x.size());
            hi.resize(pc.x.size());
            // Each node's box: where it is and was, grown by the margin.
            for (std::size_t i = 0; i < pc.x.size(); ++i) {
                lo[i] = pc.x[i].cwiseMin(pc.xOld[i]) - grow;
                hi[i] = pc.x[i].cwiseMax(pc.xOld[i]) + grow;
            }
            for (int e = 0; e < int(pc.rest.size()); ++e) {
                const Vec3 blo = lo[e].cwiseMin(lo[e + 1]) - pad, bhi = hi[e].cwiseMax(hi[e + 1]) + pad;
                edgeHash.insert(std::int32_t(edgeIds.size()), blo, bhi);
                edgeIds.push_back({p, e});
                edgeBoxes.push_back({blo, bhi});
            }
        }
        edgeStamp.assign(edgeIds.size(), -1);
        selfPairs.clear();
        for (int id = 0; id < int(edgeIds.size()); ++id) {
            const auto [p, e] = edgeIds[id];
            const Piece& pa = pieces[p];
            edgeHash.query(edgeBoxes[id][0], edgeBoxes[id][1], [&](std::int32_t other) {
                if (other <= id || edgeStamp[other] == id) return;
                edgeStamp[other] = id;
                const auto& bo = edgeBoxes[other];
                const auto& bi = edgeBoxes[id];
                if ((bo[0].array() > bi[1].array()).any() || (bi[0].array() > bo[1].array()).any()) return;
                const auto [q, f] = edgeIds[other];
                if (q == p && std::abs(f - e) < 2) return;
                if (q == p && pa.needle && e < pa.needleEdges && f < pa.needleEdges) return;
                selfPairs.push_back({p, e, q, f});
            });
        }
    }

    void selfContacts()
    {
        if (!selfListValid()) buildSelfList();
        const double dia = def.diameter_mm;
        const Vec3 pad = Vec3::Constant(0.5 * dia);
        for (const auto& [p, e, q, f] : selfPairs) {
            Piece& pa = pieces[p];
            Piece& pb = pieces[q];
            // Swept boxes (previous and current end points) must meet.
            const Vec3 loA = pa.x[e].cwiseMin(pa.x[e + 1]).cwiseMin(pa.xOld[e]).cwiseMin(pa.xOld[e + 1]) - pad;
            const Vec3 hiA = pa.x[e].cwiseMax(pa.x[e + 1]).cwiseMax(pa.xOld[e]).cwiseMax(pa.xOld[e + 1]) + pad;
            const Vec3 loB = pb.x[f].cwiseMin(pb.x[f + 1]).cwiseMin(pb.xOld[f]).cwiseMin(pb.xOld[f + 1]) - pad;
            const Vec3 hiB = pb.x[f].cwiseMax(pb.x[f + 1]).cwiseMax(pb.xOld[f]).cwiseMax(pb.xOld[f + 1]) + pad;
            if ((loB.array() > hiA.array()).any() || (loA.array() > hiB.array()).any()) continue;
            edgePair(pa, e, pb, f, dia);
        }
    }

    void edgePair(Piece& pa, int e, Piece& pb, int f, double dia)
    {
        const auto r = closestSegmentSegment(pa.x[e], pa.x[e + 1], pb.x[f], pb.x[f + 1]);
        const auto r0 = closestSegmentSegment(pa.xOld[e], pa.xOld[e + 1], pb.xOld[f], pb.xOld[f + 1]);
        Vec3 nrm;
        double depth;
        const Vec3 gapNow = r.onP - r.onQ;
        if (r0.distance > 1e-9) {
            const Vec3 n0 = (r0.onP - r0.onQ) / r0.distance;
            const double g = gapNow.dot(n0);
            const double motion = std::max({(pa.x[e] - pa.xOld[e]).norm(), (pa.x[e + 1] - pa.xOld[e + 1]).norm(),
                                            (pb.x[f] - pb.xOld[f]).norm(), (pb.x[f + 1] - pb.xOld[f + 1]).norm()});
            // A pair can only have passed through each other by as much as
            // its nodes moved; a teleport (a constraint jumping far in one step)
            // is left to the proximity test.
            if (g < 0 && -g <= 2.0 * motion && motion < 4.0 * std::max(pa.rest[e], pb.rest[f]) && r.distance < dia + 2.0 * motion) {
                nrm = n0;  // passed through: back along the old separation
                depth = dia - g;
            } else if (r.distance < dia) {
                nrm = r.distance > 1e-12 ? Vec3(gapNow / r.distance) : n0;
                depth = dia - r.distance;
            } else {
                return;
            }
        } else {
            if (r.distance >= dia) return;
            nrm = r.distance > 1e-12 ? Vec3(gapNow / r.distance)
                                     : unitOr((pa.x[e + 1] - pa.x[e]).cross(pb.x[f + 1] - pb.x[f]), Vec3::UnitZ());
            depth = dia - r.distance;
        }
        const double wa0 = pa.pinned[e] ? 0 : pa.baseInvMass[e], wa1 = pa.pinned[e + 1] ? 0 : pa.baseInvMass[e + 1];
        const double wb0 = pb.pinned[f] ? 0 : pb.baseInvMass[f], wb1 = pb.pinned[f + 1] ? 0 : pb.baseInvMass[f + 1];
        const double a0 = 1 - r.s, a1 = r.s, b0 = 1 - r.t, b1 = r.t;
        const double den = wa0 * a0 * a0 + wa1 * a1 * a1 + wb0 * b0 * b0 + wb1 * b1 * b1;
        if (den <= 0) return;
        const double lam = depth / den;
        pa.x[e] += wa0 * a0 * lam * nrm;
        pa.x[e + 1] += wa1 * a1 * lam * nrm;
        pb.x[f] -= wb0 * b0 * lam * nrm;
        pb.x[f + 1] -= wb1 * b1 * lam * nrm;
        pa.contact[e] |= wa0 > 0;
        pa.contact[e + 1] |= wa1 > 0;
        pb.contact[f] |= wb0 > 0;
        pb.contact[f + 1] |= wb1 > 0;
        if (&pa == &pb) {
            // The projections keep the pair where this pass put it (the latest pass's
            // normal and weights replace an earlier one of the step).
            detail::PairRows::Row row;
            row.node = {e, e + 1, f, f + 1};
            row.w = {a0, a1, -b0, -b1};
            row.n = nrm;
            row.target = dia;
            auto& rows = pa.pairRows.rows;
            auto same = std::find_if(rows.begin(), rows.end(), [&](const auto& r) { return r.node[0] == e && r.node[2] == f; });
            if (same != rows.end()) *same = row;
            else rows.push_back(row);
        }
    }

    bool anyContact() const { return selfContact || !capsules.empty() || !planes.empty() || !surfaces.empty(); }

    // A bridge of at most kBridgeNodes free nodes between two anchors (pinned or
    // contact-weighted nodes) pulled nearly straight (the anchors at least kBridgeTaut
    // of its rest length apart) takes the contact weight too. Typically these are the
    // nodes exempt from tissue contact next to a pierce, between the pinned hole and
    // the thread that a contact pass has pushed out onto the wall, a little further
    // than the bridge reaches. With light nodes between heavy anchors, Newton's linear
    // model bends the bridge sideways, which shortens it only to second order, and
    // stalls: about four times a step in the benchmark's `full` scene before session
    // 11, each time sending the run through the fallback sweeps. Weighted alike, the
    // bridge and its anchors share the correction. Slack or longer bridges keep their
    // light weight: weighting them too changed how knots tie (tst_knot_motion) and
    // sag (tst_suture_gravity).
    static constexpr int kBridgeNodes = 5;
    static constexpr double kBridgeTaut = 0.99;
    static void weighTautBridges(Piece& pc, double factor)
    {
        int prev = -1;
        double reach = 0.0;  // rest length from the last anchor
        for (int i = 0; i < pc.nodeCount(); ++i) {
            if (i > 0) reach += pc.rest[i - 1];
            if (!(pc.pinned[i] || pc.contact[i])) continue;
            if (prev >= 0 && i - prev - 1 <= kBridgeNodes && (pc.x[i] - pc.x[prev]).norm() >= kBridgeTaut * reach)
                for (int j = prev + 1; j < i; ++j) pc.invMass[j] = pc.baseInvMass[j] * factor;
            prev = i;
            reach = 0.0;
        }
    }

    // Nodes in contact weigh more in the length projection, so that it restores
    // the edges mostly by moving the free nodes and leaves contacts nearly as
    // the contact pass set them.
    void projectAll(bool weighContacts, double factor = kContactInvMassFactor, double tolerance = kProjectionTolerance)
    {
        for (int p = 0; p < int(pieces.size()); ++p) {
            auto& pc = pieces[p];
            setInvMass(pc);
            if (weighContacts) {
                for (int i = 0; i < pc.nodeCount(); ++i)
                    if (pc.contact[i]) pc.invMass[i] *= factor;
                weighTautBridges(pc, factor);
            }
            // Nodes a contact pass put against an obstacle slide over it but are not
            // pressed back in (NormalLocks), and strands it put against each other are
            // kept apart (PairRows: without them the projections pulled touching strands
            // back into each other until they crossed, session 13). The locks and rows
            // can leave the edges no placement at all: a thread pulled tight round a jaw
            // between two pins is only shortened by a way into the jaw. Then the plain
            // projection, as before the locks: the next contact pass puts it back out.
            const double err = detail::projectChainLengths(pc.x, pc.rest, pc.invMass, 0, pc.nodeCount() - 1, work, 30, tolerance,
                                                           weighContacts ? &pc.locks : nullptr, weighContacts ? &pc.pairRows : nullptr);
            if (weighContacts && err >= tolerance)
                detail::projectChainLengths(pc.x, pc.rest, pc.invMass, 0, pc.nodeCount() - 1, work, 30, tolerance);
            if (!needleHeld(p)) rigidifyNeedle(pc);
        }
    }

    // Free stretches: position-based dynamics with the exact chain projection;
    // velocity is only what this stage adds (the kinematic leader motion carries
    // no momentum: the paper's thread is quasi-static).
    void dynamics(double dt)
    {
        if (!gravity && !anyContact()) {
            for (auto& pc : pieces) pc.vel.assign(pc.x.size(), Vec3::Zero());
            return;
        }
        // In a liquid the thread is overdamped: it sinks at its drag-limited
        // speed and carries no momentum from one step to the next.
        const bool liquid = def.sinkSpeed_mm_per_s > 0.0;
        const Vec3 sink = def.gravity_mm_per_s2.squaredNorm() > 0 ? Vec3(def.gravity_mm_per_s2.normalized() * (def.sinkSpeed_mm_per_s * dt)) : Vec3::Zero();
        const Vec3 g = !gravity ? Vec3::Zero() : liquid ? sink : Vec3(def.gravity_mm_per_s2 * dt * dt);
        const double keep = liquid ? 0.0 : 1.0 - def.velocityDamping;
        for (auto& pc : pieces) {
            pc.start = pc.x;
            pc.contact.assign(pc.x.size(), 0);
            pc.locks.reset(pc.x.size());
            pc.pairRows.rows.clear();
            for (int i = 0; i < pc.nodeCount(); ++i)
                if (!pc.pinned[i]) pc.x[i] += keep * pc.vel[i] + g;
        }
        if (!surfaces.empty()) buildTriangleHashes();
        ++contactStep;  // the triangle normals are this step's
        // Contact passes alternate with length projections, the nodes a pass touched
        // weighted (kContactInvMassFactor) and locked along their obstacles' normals.
        // Those between the passes stop at kBetweenPassesTolerance: another pass and
        // projection follow, and the last projection converges to kProjectionTolerance.
        // With the locks the second pass rarely has anything left to move (kSettled).
        for (int it = 0; it < def.contactIterations; ++it) {
            projectAll(it > 0, kContactInvMassFactor, kBetweenPassesTolerance);
            if (!anyContact()) break;
            for (auto& pc : pieces) pc.start2 = pc.x;
            contacts();
            // A contact pass that moved nothing leaves the projection nothing to undo.
            double moved = 0.0;
            for (auto& pc : pieces)
                for (int i = 0; i < pc.nodeCount(); ++i) moved = std::max(moved, (pc.x[i] - pc.start2[i]).squaredNorm());
            if (moved <= kSettled * kSettled * def.diameter_mm * def.diameter_mm) break;
        }
        projectAll(true, kFinalContactInvMassFactor);
        for (auto& pc : pieces)
            for (int i = 0; i < pc.nodeCount(); ++i) pc.vel[i] = pc.pinned[i] ? Vec3::Zero() : Vec3(pc.x[i] - pc.start[i]);
    }
    void drapeRelease()
    {
        for (int id = 0; id < int(cons.size()); ++id) {
            auto& c = cons[id];
            if (!c.active || c.kind != ConstraintKind::Drape) continue;
            const Piece& pc = pieces[c.piece];
            const int e = pc.edgeAt(c.s);
            const int n = pc.nodeCount();
            const Vec3 before = pc.x[std::max(e - 2, 0)], after = pc.x[std::min(e + 3, n - 1)];
            const Vec3 pull = unitOr(before - c.point, Vec3::Zero()) + unitOr(after - c.point, Vec3::Zero());
            if (pull.dot(c.normal) > def.drapeReleaseCosine) {
                c.active = false;
                SutureEvent ev;
                ev.kind = SutureEvent::Kind::DrapeReleased;
                ev.time_s = time;
                ev.position = c.point;
                ev.piece = c.piece;
                ev.constraint = id;
                events.push_back(ev);
            }
        }
    }

    // The thread pulls each constraint toward its neighbours along the stretch.
    void computeForces()
    {
        for (int p = 0; p < int(pieces.size()); ++p)
            for (const auto& st : stretches[p])
                if (st.tension > 0)
                for (std::size_t k = 0; k < st.ids.size(); ++k) {
                    auto& c = cons[st.ids[k]];
                    Vec3 f = Vec3::Zero();
                    if (k > 0) f += st.tension * unitOr(cons[st.ids[k - 1]].point - c.point, Vec3::Zero());
                    if (k + 1 < st.ids.size()) f += st.tension * unitOr(cons[st.ids[k + 1]].point - c.point, Vec3::Zero());
                    c.force_uN = f;
                    if (c.kind == ConstraintKind::Pierce)
                        for (int j = 0; j < 3; ++j)
                            forces.push_back({c.anchor.surface, c.anchor.nodes[j], c.anchor.barycentric[j] * f});
                }
    }
};

// -------------------------------------------------------------------- public

Suture::Suture(const SutureDef& def, const Vec3& swage, const Vec3& direction, const Vec3& needleSide)
    : d(std::make_unique<Impl>())
{
    validate(def);
    d->def = def;
    const double R = needleRadius(def);
    const double theta = 2.0 * std::numbers::pi * def.needleArcFraction;
    const int nn = def.needleEdges;
    for (int k = 0; k <= nn; ++k) {
        const double phi = theta * k / nn;
        d->needleLocal.emplace_back(R * std::cos(phi), R * std::sin(phi), 0.0);
    }
    // Frame: the thread leaves the swage along the arc's tangent; the arc's
    // centre lies toward needleSide.
    const Vec3 tLocal(-std::sin(theta), std::cos(theta), 0.0);
    const Vec3 inLocal(-std::cos(theta), -std::sin(theta), 0.0);
    const Vec3 A = unitOr(direction, Vec3::UnitX());
    Vec3 B = needleSide - A * A.dot(needleSide);
    B = unitOr(B, unitOr(A.unitOrthogonal(), Vec3::UnitY()));
    Eigen::Matrix3d world, local;
    world << A, B, A.cross(B);
    local << tLocal, inLocal, tLocal.cross(inLocal);
    const Quat q(Eigen::Matrix3d(world * local.transpose()));
    NeedlePose pose{swage + R * B, q};

    Piece pc;
    pc.needle = true;
    pc.needleEdges = nn;
    pc.needlePose = pose;
    for (int k = 0; k <= nn; ++k) pc.x.push_back(d->posed(pose, k));
    const int nt = std::max(1, int(std::lround(def.length_mm / def.segmentLength_mm)));
    const double seg = def.length_mm / nt;
    for (int k = 1; k <= nt; ++k) pc.x.push_back(swage + A * (seg * k));
    for (int k = 0; k + 1 < int(pc.x.size()); ++k) pc.rest.push_back((pc.x[k + 1] - pc.x[k]).norm());
    // Equal weights in the length projection: with the needle's physical mass
    // (600 times a thread node) Newton's basin shrinks so much that it needs
    // the slow fallback nearly every step. The needle's inertia is not modelled.
    const double area = std::numbers::pi * 0.25 * def.diameter_mm * def.diameter_mm;
    const double threadNode = def.density_g_per_mm3 * area * seg;
    pc.baseInvMass.assign(pc.x.size(), 1.0 / threadNode);
    pc.vel.assign(pc.x.size(), Vec3::Zero());
    pc.pinned.assign(pc.x.size(), 0);
    d->rebuildArc(pc);
    d->pieces.push_back(std::move(pc));
    d->stretches.resize(1);
}

Suture::~Suture() = default;

Suture::Suture(Suture&&) noexcept = default;
Suture& Suture::operator=(Suture&&) noexcept = default;
Suture::Suture(const Suture& other) : d(other.d ? std::make_unique<Impl>(*other.d) : nullptr) {}
Suture& Suture::operator=(const Suture& other)
{
    if (this == &other) return *this;
    if (!other.d) d.reset();
    else if (d) *d = *other.d;  // reuses this copy's buffers: cheap when done every step
    else d = std::make_unique<Impl>(*other.d);
    return *this;
}

const SutureDef& Suture::def() const { return d->def; }
int Suture::pieceCount() const { return int(d->pieces.size()); }
const std::vector<Vec3>& Suture::positions(int piece) const { return d->pieces.at(piece).x; }
const std::vector<double>& Suture::restLengths(int piece) const { return d->pieces.at(piece).rest; }
double Suture::pieceLength(int piece) const { return d->pieces.at(piece).length(); }
bool Suture::hasNeedle(int piece) const { return d->pieces.at(piece).needle; }
int Suture::needleEdgeCount(int piece) const { return d->pieces.at(piece).needle ? d->pieces.at(piece).needleEdges : 0; }
double Suture::swageArc(int piece) const { return d->pieces.at(piece).swageArc(); }
Vec3 Suture::pointAt(int piece, double s) const { return d->pointAt(d->pieces.at(piece), s); }
NeedlePose Suture::needlePose(int piece) const
{
    const auto& pc = d->pieces.at(piece);
    if (!pc.needle) throw DefinitionError("Suture.needlePose", "piece " + std::to_string(piece) + " has no needle");
    return pc.needlePose;
}

void Suture::setPositions(int piece, const std::vector<Vec3>& x)
{
    auto& pc = d->pieces.at(piece);
    if (x.size() != pc.x.size())
        throw DefinitionError("Suture.setPositions", "needs " + std::to_string(pc.x.size()) + " nodes, got " + std::to_string(x.size()));
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        const double l = (x[i + 1] - x[i]).norm();
        if (std::abs(l / pc.rest[i] - 1.0) > 1e-9)
            throw DefinitionError("Suture.setPositions", "edge " + std::to_string(i) + " has length " + std::to_string(l)
                                                             + ", rest " + std::to_string(pc.rest[i]));
    }
    pc.x = x;
    pc.vel.assign(x.size(), Vec3::Zero());
    d->rigidifyNeedle(pc, false);
}

namespace {
void checkArc(const Piece& pc, double s)
{
    if (!(s >= 0.0 && s <= pc.length()))
        throw DefinitionError("Suture constraint s", "must be in [0, " + std::to_string(pc.length()) + "], got " + std::to_string(s));
}
}  // namespace

int Suture::grasp(int piece, double s, const Vec3& point, const Vec3& jawAxis)
{
    checkArc(d->pieces.at(piece), s);
    ConstraintState c;
    c.kind = ConstraintKind::Hard;
    c.active = true;
    c.piece = piece;
    c.s = s;
    c.point = point;
    c.direction = jawAxis;
    d->cons.push_back(c);
    return int(d->cons.size()) - 1;
}

int Suture::graspNeedle(const NeedlePose& pose)
{
    ConstraintState c;
    c.kind = ConstraintKind::Hard;
    c.active = true;
    c.onNeedle = true;
    c.piece = 0;
    for (int p = 0; p < pieceCount(); ++p)
        if (d->pieces[p].needle) c.piece = p;
    c.needlePose = pose;
    c.s = d->pieces[c.piece].swageArc();
    c.point = d->posed(pose, d->pieces[c.piece].needleEdges);
    d->cons.push_back(c);
    return int(d->cons.size()) - 1;
}

int Suture::pierce(int piece, double s, const SurfaceAnchor& anchor)
{
    checkArc(d->pieces.at(piece), s);
    if (anchor.surface < 0 || anchor.surface >= int(d->surfaces.size()) || !d->surfaces[anchor.surface].positions)
        throw DefinitionError("SurfaceAnchor.surface", "no surface " + std::to_string(anchor.surface) + " was set");
    ConstraintState c;
    c.kind = ConstraintKind::Pierce;
    c.active = true;
    c.piece = piece;
    c.s = s;
    c.anchor = anchor;
    const auto& p = *d->surfaces[anchor.surface].positions;
    c.point = anchor.barycentric[0] * p.at(anchor.nodes[0]) + anchor.barycentric[1] * p.at(anchor.nodes[1])
              + anchor.barycentric[2] * p.at(anchor.nodes[2]);
    d->cons.push_back(c);
    return int(d->cons.size()) - 1;
}

int Suture::drape(int piece, double s, const Vec3& point, const Vec3& outwardNormal)
{
    checkArc(d->pieces.at(piece), s);
    ConstraintState c;
    c.kind = ConstraintKind::Drape;
    c.active = true;
    c.piece = piece;
    c.s = s;
    c.point = point;
    c.normal = unitOr(outwardNormal, Vec3::UnitZ());
    d->cons.push_back(c);
    return int(d->cons.size()) - 1;
}

void Suture::moveHard(int id, const Vec3& point, const Vec3& jawAxis)
{
    auto& c = d->cons.at(id);
    c.point = point;
    c.direction = jawAxis;
}
void Suture::moveNeedle(int id, const NeedlePose& pose) { d->cons.at(id).needlePose = pose; }
void Suture::moveDrape(int id, const Vec3& point, const Vec3& outwardNormal)
{
    auto& c = d->cons.at(id);
    c.point = point;
    c.normal = unitOr(outwardNormal, Vec3::UnitZ());
}
void Suture::release(int id) { d->cons.at(id).active = false; }
const ConstraintState& Suture::constraint(int id) const { return d->cons.at(id); }
int Suture::constraintCount() const { return int(d->cons.size()); }

void Suture::setSurface(int surface, const SurfaceRef& ref)
{
    if (surface < 0) throw DefinitionError("Suture.setSurface", "surface index must be >= 0");
    if (int(d->surfaces.size()) <= surface) d->surfaces.resize(surface + 1);
    d->surfaces[surface] = ref;
    // Another mesh (or the same one moved) gets its hash, and the candidate lists taken
    // from the old one, rebuilt at the next contact pass.
    if (surface < int(d->triSnapshot.size())) d->triSnapshot[surface].clear();
}
void Suture::addCapsule(const CapsuleObstacle& c) { d->capsules.push_back(c); }
void Suture::addPlane(const PlaneObstacle& p)
{
    PlaneObstacle q = p;
    q.normal = unitOr(p.normal, Vec3::UnitZ());
    d->planes.push_back(q);
}
void Suture::clearObstacles()
{
    d->capsules.clear();
    d->planes.clear();
}
void Suture::setGravityEnabled(bool on) { d->gravity = on; }
void Suture::setSelfContactEnabled(bool on) { d->selfContact = on; }

void Suture::step(double dt)
{
    d->events.clear();
    d->forces.clear();
    d->time += dt;
    d->updateTargets();
    for (auto& s : d->stretches) s.clear();
    for (int p = 0; p < int(d->pieces.size()); ++p)
        while (!d->resolve(p)) {}
    for (int p = 0; p < int(d->pieces.size()); ++p) d->kinematic(p);
    d->dynamics(dt);
    d->drapeRelease();
    d->computeForces();
}

double Suture::time() const { return d->time; }
const std::vector<SutureEvent>& Suture::events() const { return d->events; }
const std::vector<TissueForce>& Suture::tissueForces() const { return d->forces; }

double Suture::maxEdgeStrain() const
{
    double m = 0.0;
    for (const auto& pc : d->pieces)
        for (std::size_t i = 0; i < pc.rest.size(); ++i) m = std::max(m, std::abs((pc.x[i + 1] - pc.x[i]).norm() / pc.rest[i] - 1.0));
    return m;
}

std::vector<Vec3> threadAlongPath(std::vector<Vec3> x, const std::vector<double>& rest, int from, const std::vector<Vec3>& path)
{
    std::vector<Vec3> pts{x[from]};
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (!path[i].allFinite()) throw DefinitionError("path_mm[" + std::to_string(i) + "]", "must be finite");
        if ((path[i] - pts.back()).norm() < 1e-9)
            throw DefinitionError("path_mm[" + std::to_string(i) + "]", "repeats the point before it (or the first node)");
        pts.push_back(path[i]);
    }
    std::size_t seg = 0;
    double t = 0.0;
    for (int k = from + 1; k < static_cast<int>(x.size()); ++k) {
        const Vec3 c = x[k - 1];
        const double r = rest[k - 1];
        bool placed = false;
        while (seg + 1 < pts.size()) {
            const Vec3 a = pts[seg], ab = pts[seg + 1] - pts[seg];
            // |a + s ab - c| = r: the far root, if it lies ahead of t on this segment.
            const double A = ab.squaredNorm(), B = 2.0 * ab.dot(a - c), C = (a - c).squaredNorm() - r * r;
            const double disc = B * B - 4.0 * A * C;
            if (disc >= 0.0) {
                const double sRoot = (-B + std::sqrt(disc)) / (2.0 * A);
                if (sRoot >= t && sRoot <= 1.0) {
                    t = sRoot;
                    x[k] = a + sRoot * ab;
                    placed = true;
                    break;
                }
            }
            ++seg;
            t = 0.0;
        }
        if (!placed) {
            const Vec3 dir = pts.size() > 1 ? Vec3((pts.back() - pts[pts.size() - 2]).normalized()) : Vec3((x[k] - c).normalized());
            x[k] = c + r * dir;
            seg = pts.size();
        }
    }
    return x;
}

}  // namespace simcore
