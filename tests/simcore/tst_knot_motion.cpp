// A throw tied by scripted motion of two grasps: the needle holder holds the
// needle and winds the long end once around the short strand, whose end the
// other hand holds up; the hands then cross and pull apart along the stitch
// line. The stitch is pinned under a floor, as tissue holds it. Everything else
// is the suture's physics (follow-the-leader, self-contact, the stretch rule).
// The motion ties a `single` of either hand with gravity off while tying; the
// throw then holds under gravity, in air and in saline. It is not a robust
// motion: any sinking while tying (0.01 mm/s is enough) or a second throw
// leaves no knot (docs/suture.md, Knot tying, session 7).
// Each case runs the motion from 20 starts (the laid one and 19 with the short end's
// hand moved by a nanometre) and asks for the throw from at least 15, never a wrong
// label (session 11: one start alone is decided by round-off one time in twenty).
// Every run counts the times the thread passes through itself (thread_crossings.h):
// since session 13 it is known that each tied run does, so the throw is not yet a
// throw made by motion alone (an expected failure, docs/suture.md, Known defects).
// Exploration (the `explore` case, skipped unless KM_SET is set):
//   KM_SET="key=value,..."  other knobs (keys and defaults: knobs() below; `jitter`
//                           and `seed` move the short end's hand's start by round-off-sized amounts)
//   KM_TRACE                phase reports, KM_WIND the paper crossing while
//                           circling, KM_GAP the closest edges of the two strands,
//                           KM_EVERY=N closures every N steps of a move
//   KM_DUMP=file            the thread every KM_DUMP_EVERY (50) steps, "F t.." and
//                           "P x y z" lines, for /work/tools/dumpviz.py
#include <simcore/math/closest_points.h>
#include <simcore/suture/knot.h>
#include <simcore/suture/suture.h>

#include <QtTest>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <random>
#include <string>

#include "knot_rig_util.h"
#include "suture_test_util.h"
#include "thread_crossings.h"

using namespace simcore;

namespace {

using test::closuresOfDeterminant;
using test::Knobs;
using test::turnAtRate;

// The tuned motion (lengths mm, durations s).
Knobs knobs(const char* set = nullptr)
{
    const Knobs p{
        {"long", 6.0},   {"short", 3.0},  {"lift", 2.5},   {"lean", 0.5},  {"coil_f", 0.3},     {"coil_r", 0.3},
        {"slack", 0.3},  {"pull_h", 0.3}, {"wind", -1},    {"wind2", -1},  {"coil_s", 1.0},     {"move_s", 0.5},
        {"pull_s", 1.0}, {"settle", 1.0}, {"grav", 0},     {"throws", 1},  {"wraps", 1},        {"wraps2", 1},
        {"knot_h", 0.15}, {"hold", 0.2},  {"pre_x", 1.5},  {"pre_z", 1.5}, {"mirror", 0},       {"sink", 0.0},
        {"grav_after", 0}, {"jitter", 0},   {"seed", 1},     {"crossings", 0}};
    return test::withKnobs(p, set);
}

Quat turnFromTo(const Vec3& a, const Vec3& b) { return Quat::FromTwoVectors(a, b); }

struct TieOutcome {
    double maxEdgeError = 0;              // over every step, relative
    std::map<std::string, int> views;     // "label throws handedness" over 200 random views
    int trefoilClosures = 0;              // of 676, swage to short end
    double loop_mm = 0;                   // the recogniser's loop (the 11 mm stitch under the floor included)
    int crossings = -1;                   // times the thread passed through itself (-1: not counted)
};

TieOutcome tie(Knobs P)
{
    const bool trace = std::getenv("KM_TRACE") != nullptr;
    SutureDef def;
    def.length_mm = 20.0;
    def.sinkSpeed_mm_per_s = P["sink"];
    const double a = 0.45;
    const Vec3 L(a, 0, 0), S(-a, 0, 0);
    const double my = P["mirror"] > 0 ? -1.0 : 1.0;  // the whole motion mirrored in y
    test::PinnedStitch st = test::pinnedStitch(def, a, P["long"], P["short"], my);
    Suture& s = st.suture;
    const int first = st.first, iL = st.holeLong, iS = st.holeShort;
    const std::vector<double>& arc = st.arc;
    const std::vector<Vec3>& x0 = st.laid;
    s.setGravityEnabled(P["grav"] > 0);
    const int iShort = st.end;  // the short end's last node
    if (trace) std::printf("holes %d %d (arc %.2f..%.2f), short grasp %d, nodes %d\n", iL, iS, arc[iL], arc[iS], iShort, int(x0.size()));

    const NeedlePose pose0 = s.needlePose(0);
    const int hn = s.graspNeedle(pose0);
    const int hs = s.grasp(0, arc[iShort], x0[iShort] + Vec3(0.3, 0, 0));  // slack: a taut grasp at a corner is a stretch
    const Vec3 swageOff = pose0.orientation.conjugate() * (x0[first] - pose0.position);  // local
    const Vec3 tipDir0 = (x0[0] - x0[first]).normalized();                                 // swage to tip, world
    Vec3 swage = x0[first], shortHand = x0[iShort] + Vec3(0.3, 0, 0), tipDir = tipDir0;
    if (P["jitter"] > 0) {
        // A round-off-sized difference of where the short end's hand starts (`jitter` mm
        // per coordinate, normal, seeded by `seed`): how much the outcome depends on it.
        std::mt19937_64 rng{static_cast<std::uint64_t>(P["seed"])};
        std::normal_distribution<double> g(0.0, P["jitter"]);
        shortHand += Vec3(g(rng), g(rng), g(rng));
    }
    double maxEdge = 0;
    double t = 0;
    auto place = [&] {
        NeedlePose p;
        p.orientation = turnFromTo(tipDir0, tipDir) * pose0.orientation;
        p.position = swage - p.orientation * swageOff;
        s.moveNeedle(hn, p);
        s.moveHard(hs, shortHand);
    };
    FILE* dump = std::getenv("KM_DUMP") ? std::fopen(std::getenv("KM_DUMP"), "w") : nullptr;
    int stepNo = 0;
    double prevEdge = 0;
    // Counting crossings costs a pair search a step: only where asked (`crossings`).
    const bool countCrossings = P["crossings"] > 0;
    test::ThreadCrossings crossings(def.diameter_mm);
    if (countCrossings) crossings.update(s.positions(0));
    auto after = [&] {
        t += 1e-3;
        if (countCrossings) crossings.update(s.positions(0), t, trace);
        maxEdge = std::max(maxEdge, test::maxRelativeEdgeError(s));
        if (trace && maxEdge > 1e-6 && prevEdge <= 1e-6) std::printf("  edge error %.1e first at t=%.3f\n", maxEdge, t);
        prevEdge = maxEdge;
        if (dump && ++stepNo % std::atoi(std::getenv("KM_DUMP_EVERY") ? std::getenv("KM_DUMP_EVERY") : "50") == 0) {
            std::fprintf(dump, "F t%.3f\n", t);
            for (const Vec3& q : s.positions(0)) std::fprintf(dump, "P %.5f %.5f %.5f\n", q.x(), q.y(), q.z());
        }
    };
    auto stepTo = [&] {
        place();
        s.step(1e-3);
        after();
    };
    // Straight-line moves of both hands over `dur` seconds.
    auto move = [&](double dur, const Vec3& sw, const Vec3& sh, const Vec3& dir) {
        const Vec3 sw0 = swage, sh0 = shortHand, d0 = tipDir;
        const int n = std::max(1, int(std::lround(dur / 1e-3)));
        for (int k = 1; k <= n; ++k) {
            const double f = double(k) / n;
            swage = sw0 + f * (sw - sw0);
            shortHand = sh0 + f * (sh - sh0);
            // Turned on the great circle (through +z when reversed): a linear
            // blend would flip the needle through the knot in one step.
            tipDir = turnAtRate(d0, dir, f);
            stepTo();
            if (std::getenv("KM_EVERY") && k % std::atoi(std::getenv("KM_EVERY")) == 0) {
                const auto& x = s.positions(0);
                double minD = 1e9;
                int mi = 0, mj = 0;
                for (int i = first; i <= iL; ++i)
                    for (int j = iS; j <= iShort; ++j)
                        if ((x[i] - x[j]).norm() < minD) minD = (x[i] - x[j]).norm(), mi = i, mj = j;
                std::printf("   t=%.3f closures %d, strands closest %.3f mm at nodes %d (%.2f %.2f %.2f) / %d\n", t,
                            closuresOfDeterminant(std::vector<Vec3>(x.begin() + first, x.end()), 3), minD, mi, x[mi].x(), x[mi].y(), x[mi].z(), mj);
            }
        }
    };
    auto report = [&](const char* what) {
        if (!trace) return;
        const auto& x = s.positions(0);
        std::vector<Vec3> core(x.begin() + first, x.begin() + iShort + 1);
        const KnotResult k = recogniseKnot(x, Vec3(0.3, 0.2, 1.0));
        std::printf("[%s] t=%.2f core closures det3 %d det5 %d det9 %d, whole det %lld %s throws %d loop %.2f, edge %.1e, strain %.1e\n", what, t,
                    closuresOfDeterminant(core, 3), closuresOfDeterminant(core, 5), closuresOfDeterminant(core, 9), k.determinant, k.label.c_str(), k.throws,
                    k.loopLength_mm, maxEdge, s.maxEdgeStrain());
    };
    for (int k = 0; k < 100; ++k) stepTo();
    report("settled");

    Vec3 knot(0, 0, P["knot_h"]);
    const int throws = int(P["throws"]);
    for (int th = 0; th < throws; ++th) {
        const double side = th % 2 == 0 ? 1.0 : -1.0;  // the needle hand starts on the long end's side (+x) for the first throw
        const int wraps = int(th == 0 ? P["wraps"] : P["wraps2"]);
        const double wind = my * (th == 0 ? P["wind"] : P["wind2"] * P["wind"]);
        const Vec3 exitS = th == 0 ? S : knot;
        const Vec3 qS = exitS + Vec3(-side * P["lean"], 0, P["lift"]);
        const Vec3 axis = (qS - exitS).normalized();
        const Vec3 c = exitS + P["coil_f"] * (qS - exitS);
        Vec3 e1 = Vec3(side, 0, 0) - Vec3(side, 0, 0).dot(axis) * axis;
        e1.normalize();
        const Vec3 e2 = axis.cross(e1);
        const double R = P["coil_r"];
        // The needle, rigid and held, points away from the short strand
        // while the hand circles it.
        if (th == 0) move(P["move_s"], L + Vec3(P["pre_x"], 0, P["pre_z"]), qS, tipDir);
        move(P["move_s"], c + (R + 0.5) * e1, qS, e1);
        move(0.3 * P["move_s"], c + R * e1, qS, e1);
        report("at coil");
        // The wrap, seen through a crossing done on paper: the needle end led
        // off past the short strand in front (+y) or behind (-y) and far to
        // the short end's side, the short end led up and far to the other.
        auto paper = [&] {
            const auto& x = s.positions(0);
            std::string out;
            for (const double yv : {10.0, -10.0}) {
                std::vector<Vec3> cl(x.begin() + first, x.end());
                const Vec3 hA = cl.front(), hB = cl.back();
                cl.insert(cl.begin(), {Vec3(-side * 60, yv, hA.z()), Vec3(hA.x(), yv, hA.z())});
                cl.push_back(Vec3(hB.x(), hB.y(), hB.z() + 30));
                cl.push_back(Vec3(side * 60, 0, hB.z() + 30));
                out += std::string(yv > 0 ? "front " : " back ") + std::to_string(knotDeterminant(cl, Vec3(0.31, 0.17, 0.93)));
            }
            return out;
        };
        const int n = int(std::lround(P["coil_s"] * wraps / 1e-3));
        for (int k = 1; k <= n; ++k) {
            if (std::getenv("KM_GAP")) {
                const auto& x = s.positions(0);
                double g = 1e9;
                int gi = 0, gj = 0;
                for (int i = first; i < iL - 3; ++i)
                    for (int j = iS + 3; j < iShort; ++j) {
                        const double dd = closestSegmentSegment(x[i], x[i + 1], x[j], x[j + 1]).distance;
                        if (dd < g) g = dd, gi = i, gj = j;
                    }
                if (k % 100 == 0) std::printf("   coil %d: closest edges %d/%d at %.4f mm\n", k, gi, gj, g);
            }
            if (std::getenv("KM_WIND") && k % 50 == 0) std::printf("   coil %d/%d paper crossing %s\n", k, n, paper().c_str());
            const double phi = wind * 2.0 * M_PI * wraps * k / n;
            const Vec3 radial = std::cos(phi) * e1 + std::sin(phi) * e2;
            swage = c + R * radial;
            tipDir = radial;
            stepTo();
        }
        report("coiled");
        if (trace) std::printf("  paper crossing: %s\n", paper().c_str());
        // Cross and pull apart along the stitch line, each span left `slack`
        // short of straight through the knot point.
        const double lenN = arc[iL] - arc[first], lenS = arc[iShort] - arc[iS];
        auto reach = [&](double len, const Vec3& hole, double dirX) -> Vec3 {
            double lo = 0, hi = 20;
            for (int it = 0; it < 60; ++it) {
                const double m = 0.5 * (lo + hi);
                const Vec3 h = knot + Vec3(dirX * m, 0, P["pull_h"]);
                ((hole - knot).norm() + (h - knot).norm() < len - P["slack"] ? lo : hi) = m;
            }
            return knot + Vec3(dirX * lo, 0, P["pull_h"]);
        };
        const Vec3 nTarget = reach(th == 0 ? lenN : lenN, L, -side), sTarget = reach(lenS, S, side);
        move(P["pull_s"], nTarget, sTarget, Vec3(-side, 0, 0));
        report("pulled");
        move(P["hold"], swage, shortHand, tipDir);
        report("held");
    }
    s.release(hn);
    s.release(hs);
    if (P["grav_after"] > 0) s.setGravityEnabled(true);
    for (int k = 0; k < int(P["settle"] / 1e-3); ++k) {
        s.step(1e-3);
        after();
    }
    if (dump) std::fclose(dump);
    report("released");
    const auto& x = s.positions(0);
    TieOutcome out;
    out.maxEdgeError = maxEdge;
    out.crossings = countCrossings ? crossings.total() : -1;
    out.trefoilClosures = closuresOfDeterminant(std::vector<Vec3>(x.begin() + first, x.end()), 3);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int k = 0; k < 200; ++k) {
        const Vec3 dir = Vec3(g(rng), g(rng), g(rng)).normalized();
        const KnotResult kr = recogniseKnot(x, dir);
        const std::string hands = test::throwHands(kr);
        out.views[kr.label + (kr.recognised ? "" : "?") + " " + std::to_string(kr.throws) + hands]++;
        out.loop_mm = kr.loopLength_mm;
    }
    return out;
}

void print(const TieOutcome& o)
{
    for (const auto& [l, n] : o.views) qInfo("  %s: %d/200", l.c_str(), n);
    qInfo("  trefoil closures %d/676, loop %.2f mm, edge error %.1e", o.trefoilClosures, o.loop_mm, o.maxEdgeError);
    if (o.crossings >= 0) qInfo("  the thread passed through itself %d times", o.crossings);
}

// The motion from the start as laid and from kStarts - 1 starts whose short-end hand
// is moved by a nanometre (`jitter`): round-off-sized differences decide some runs
// (measured, session 11: 156 of 160 such starts tie), so one start alone says little
// about the motion, and a change of round-off alone could fail or pass it.
constexpr int kStarts = 20;
constexpr int kMustTie = 15;  // of kStarts: a regression (0-50 %) fails, one unlucky start does not

struct StartsOutcome {
    int withLabel = 0;            // runs whose 200 views all gave the expected label
    int none = 0;                 // runs whose 200 views all gave "none 0"
    int other = 0;                // anything else: a mislabel or views that disagree
    double maxEdgeError = 0;      // over every step of every run
    int minTrefoilClosures = 676; // over the runs with the expected label
    int maxTrefoilClosures = 0;   // over all runs
    int crossed = 0;              // runs in which the thread passed through itself
    int labelledAndCrossed = 0;   // of those, runs with the expected label
};

StartsOutcome tieFromStarts(Knobs P, const QString& expected)
{
    StartsOutcome out;
    for (int k = 0; k < kStarts; ++k) {
        P["jitter"] = k == 0 ? 0.0 : 1e-6;
        P["seed"] = k;
        P["crossings"] = 1;
        const TieOutcome o = tie(P);
        out.crossed += o.crossings > 0;
        out.maxEdgeError = std::max(out.maxEdgeError, o.maxEdgeError);
        out.maxTrefoilClosures = std::max(out.maxTrefoilClosures, o.trefoilClosures);
        const QString label = o.views.size() == 1 ? QString::fromStdString(o.views.begin()->first) : QString();
        if (label == expected) {
            ++out.withLabel;
            out.labelledAndCrossed += o.crossings > 0;
            out.minTrefoilClosures = std::min(out.minTrefoilClosures, o.trefoilClosures);
        } else if (label == "none 0") {
            ++out.none;
        } else {
            ++out.other;
            print(o);
        }
    }
    qInfo("  %d of %d starts '%s', %d 'none 0', %d other; edge error %.1e; trefoil closures: fewest of a run with the "
          "label %d, most of any run %d (of 676); the thread passed through itself in %d runs, %d of them with the label",
          out.withLabel, kStarts, qPrintable(expected), out.none, out.other, out.maxEdgeError, out.minTrefoilClosures,
          out.maxTrefoilClosures, out.crossed, out.labelledAndCrossed);
    return out;
}

}  // namespace

class TstKnotMotion : public QObject {
    Q_OBJECT
private slots:
    void tiesASingleThrowOfEitherHand_data();
    void tiesASingleThrowOfEitherHand();
    void theThrowHoldsUnderGravity_data();
    void theThrowHoldsUnderGravity();
    void explore();
};

void TstKnotMotion::tiesASingleThrowOfEitherHand_data()
{
    QTest::addColumn<int>("mirror");
    QTest::addColumn<int>("wraps");
    QTest::addColumn<QString>("expected");
    QTest::newRow("as tuned") << 0 << 1 << "single 1 +1";
    QTest::newRow("mirrored") << 1 << 1 << "single 1 -1";
    QTest::newRow("control: no turn") << 0 << 0 << "none 0";
}

void TstKnotMotion::tiesASingleThrowOfEitherHand()
{
    QFETCH(int, mirror);
    QFETCH(int, wraps);
    QFETCH(QString, expected);
    Knobs P = knobs();
    P["mirror"] = mirror;
    P["wraps"] = wraps;
    const StartsOutcome o = tieFromStarts(P, expected);
    QVERIFY2(o.maxEdgeError < 1e-6, qPrintable(QString("edge error %1").arg(o.maxEdgeError)));
    // Never a wrong label: each run is the expected throw or no knot, from all 200
    // views (measured: the mirrored motion gives the mirrored throw).
    QCOMPARE(o.other, 0);
    if (wraps == 0) {
        // The control ties nothing from any start. Its loose strands make a trefoil
        // for a few closures (26 of 676 measured): under 5 %.
        QCOMPARE(o.withLabel, kStarts);
        QVERIFY(o.maxTrefoilClosures < 34);
    } else {
        QVERIFY2(o.withLabel >= kMustTie, qPrintable(QString("%1 of %2 starts tied").arg(o.withLabel).arg(kStarts)));
        QVERIFY(o.minTrefoilClosures >= 600);
        // A throw must come from the motion, not from the thread passing through
        // itself. Measured (session 13): in every tied run the needle, turned on its
        // great circle during the pull, passes through the long end (t = 2.76 s);
        // without that crossing the motion ties nothing.
        QEXPECT_FAIL("", "the needle passes through the long end during the pull (docs/suture.md, Known defects)", Continue);
        QCOMPARE(o.labelledAndCrossed, 0);
    }
}

void TstKnotMotion::theThrowHoldsUnderGravity_data()
{
    QTest::addColumn<double>("sink");
    QTest::newRow("air") << 0.0;
    QTest::newRow("saline") << 0.24;
}

void TstKnotMotion::theThrowHoldsUnderGravity()
{
    // Gravity comes on when both hands let go, for 3 s: the tied throw holds
    // (measured loop 10.7 mm in air, 10.9 in saline, against 11.6 held still).
    QFETCH(double, sink);
    Knobs P = knobs();
    P["grav_after"] = 1;
    P["settle"] = 3.0;
    P["sink"] = sink;
    const StartsOutcome o = tieFromStarts(P, "single 1 +1");
    QVERIFY(o.maxEdgeError < 1e-6);
    QCOMPARE(o.other, 0);
    QVERIFY2(o.withLabel >= kMustTie, qPrintable(QString("%1 of %2 starts held").arg(o.withLabel).arg(kStarts)));
    QEXPECT_FAIL("", "the needle passes through the long end during the pull (docs/suture.md, Known defects)", Continue);
    QCOMPARE(o.labelledAndCrossed, 0);
}

void TstKnotMotion::explore()
{
    const char* set = std::getenv("KM_SET");
    if (!set) QSKIP("KM_SET=\"key=value,...\" runs the motion with other knobs");
    print(tie(knobs(set)));
}

QTEST_GUILESS_MAIN(TstKnotMotion)
#include "tst_knot_motion.moc"
