// Knots tied by scripted motion of two hands, as a hand tie ties them: the hands
// cross the two strands over the stitch, and the short end is passed through the
// loop that the stitch and the two strands below the crossing close (a circle of
// its hand round the long strand below the crossing), once for a single throw,
// twice for a double; the hands then pull the strands apart along the stitch line
// and the throw runs down onto the stitch. Further throws are tied the same way
// on top, the hands crossing back each time, with two fingers holding the strands
// apart beside the throw below as the holes hold them for the first. The stitch is
// pinned under a floor, as tissue holds it; the hands are hard constraints (the long
// end's holds the needle); everything else is the suture's physics (follow-the-
// leader, self-contact with its pair rows, the stretch rule). Gravity is off while
// tying (quasi-static, as the paper's thread) and on once the hands let go.
// Exploration (the `explore` case, skipped unless HT_THROWS is set):
//   HT_THROWS="wraps:hand,..."  the program, e.g. "2:1,1:-1,1:1"
//   HT_SET="key=value,..."      other knobs (keys and defaults: knobs() below)
//   HT_TRACE                    phase reports; HT_DUMP=file the thread every 20 steps
#include <simcore/suture/knot.h>
#include <simcore/suture/suture.h>

#include <QtTest>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>

#include "knot_rig_util.h"
#include "suture_test_util.h"
#include "thread_crossings.h"

using namespace simcore;

namespace {

using test::Knobs;
using test::turnAtRate;

// The tuned motion (lengths mm, durations s, angles degrees).
Knobs knobs(const char* set = nullptr)
{
    const Knobs p{{"long", 5.0},  {"short", 6.0},  {"lift_slack", 0.4}, {"spread", 40}, {"pass_f", 0.5}, {"pass_pitch", 0.35}, {"cross_y", 0.6}, 
            {"pass_r", 0.35}, {"pass_s", 1.0}, {"move_s", 0.5}, {"pull_s", 1.0}, {"pull_h", 0.2}, {"slack", 0.6},
            {"finger_d", 0.5}, {"fingers", 1}, {"jaw_r", 0}, {"jaw_len", 3.0},  {"hold", 0.2},   {"settle", 1.0}, {"crossings", 1}, {"grav", 0}, {"grav_after", 1}, {"sink", 0}, {"jitter", 0}, {"seed", 1}};
    return test::withKnobs(p, set);
}

struct Outcome {
    double maxEdgeError = 0;           // over every step, relative
    std::map<std::string, int> views;  // "label throws hands" over 200 random views
    int crossings = 0;                 // times the thread passed through itself
    double loop_mm = 0;                // the recogniser's loop (the stitch under the floor included)
    long long determinant = 1;
    int closuresAgreeing = 0;          // of 676 closures far outside, those with that determinant
    bool slipped = false;              // while resting after the hands let go
    std::string restLabel;             // the label when the hands let go
    int labelsWhileResting = 0;        // recognitions while resting with another label
    std::vector<Vec3> thread;
};

// One throw of a hand tie: the short end passed once (single) or twice (double)
// through the loop, tying a throw of handedness `hand` (+1 or -1, the sign of the
// recogniser's writhe).
struct HandThrow {
    int wraps = 1;
    int hand = 1;
};

Outcome tie(Knobs P, const std::vector<HandThrow>& program)
{
    const bool trace = std::getenv("HT_TRACE") != nullptr;
    SutureDef def;
    def.length_mm = 20.0;
    def.sinkSpeed_mm_per_s = P["sink"];  // > 0: in saline (SutureDef)
    const double a = 0.45;
    const Vec3 L(a, 0, 0), S(-a, 0, 0);
    test::PinnedStitch st = test::pinnedStitch(def, a, P["long"], P["short"]);
    Suture& s = st.suture;
    const int first = st.first, iL = st.holeLong, iS = st.holeShort, iEnd = st.end;
    const std::vector<double>& arc = st.arc;
    const std::vector<Vec3>& x0 = st.laid;
    s.setGravityEnabled(P["grav"] > 0);

    const NeedlePose pose0 = s.needlePose(0);
    const int hn = s.graspNeedle(pose0);
    const int hs = s.grasp(0, arc[iEnd], x0[iEnd] + Vec3(0.3, 0, 0));  // slack: a taut grasp at a corner is a stretch
    const Vec3 swageOff = pose0.orientation.conjugate() * (x0[first] - pose0.position);
    const Vec3 tipDir0 = (x0[0] - x0[first]).normalized();
    Vec3 longHand = x0[first], shortHand = x0[iEnd] + Vec3(0.3, 0, 0), tipDir = tipDir0;
    if (P["jitter"] > 0) {
        // A round-off-sized difference of where the short end's hand starts (`jitter` mm
        // per coordinate, normal, seeded by `seed`): how much the outcome depends on it.
        std::mt19937_64 rng{static_cast<std::uint64_t>(P["seed"])};
        std::normal_distribution<double> g(0.0, P["jitter"]);
        shortHand += Vec3(g(rng), g(rng), g(rng));
    }
    double maxEdge = 0, t = 0;
    test::ThreadCrossings crossings(def.diameter_mm);
    int crossed = 0;
    const bool count = P["crossings"] > 0;
    if (count) crossings.update(s.positions(0));
    FILE* dump = std::getenv("HT_DUMP") ? std::fopen(std::getenv("HT_DUMP"), "w") : nullptr;
    int stepNo = 0;
    auto stepTo = [&] {
        NeedlePose p;
        p.orientation = Quat::FromTwoVectors(tipDir0, tipDir) * pose0.orientation;
        p.position = longHand - p.orientation * swageOff;
        s.moveNeedle(hn, p);
        s.moveHard(hs, shortHand);
        if (P["jaw_r"] > 0) {
            // Exploration: the short end's hand given a body, a forceps' closed jaws
            // (a capsule of radius jaw_r, jaw_len long) leaning up and away from the
            // stitch from just beyond the end it holds. Nothing ties then: a body that
            // circles a strand held at both ends drags it round (docs/suture.md).
            s.clearObstacles();
            s.addPlane({Vec3(0, 0, 0), Vec3::UnitZ()});
            Vec3 away(shortHand.x(), shortHand.y(), 0.0);
            const Vec3 dir = (Vec3::UnitZ() + 0.5 * (away.norm() > 1e-9 ? Vec3(away.normalized()) : Vec3::Zero())).normalized();
            s.addCapsule({shortHand + (P["jaw_r"] + def.diameter_mm) * dir, shortHand + P["jaw_len"] * dir, P["jaw_r"]});
        }
        s.step(1e-3);
        t += 1e-3;
        if (count) crossed += crossings.update(s.positions(0), t, trace);
        const double before = maxEdge;
        maxEdge = std::max(maxEdge, test::maxRelativeEdgeError(s));
        if (trace && maxEdge > 1e-6 && before <= 1e-6) std::printf("  edge error %.1e first at t=%.3f\n", maxEdge, t);
        if (dump && ++stepNo % 20 == 0) {
            std::fprintf(dump, "F t%.3f\n", t);
            for (const Vec3& q : s.positions(0)) std::fprintf(dump, "P %.5f %.5f %.5f\n", q.x(), q.y(), q.z());
        }
    };
    // Both hands along straight lines (the needle turned on the great circle).
    auto move = [&](double dur, const Vec3& lh, const Vec3& sh, const Vec3& dir) {
        const Vec3 l0 = longHand, s0 = shortHand, d0 = tipDir;
        const int n = std::max(1, int(std::lround(dur / 1e-3)));
        for (int k = 1; k <= n; ++k) {
            const double f = double(k) / n;
            longHand = l0 + f * (lh - l0);
            shortHand = s0 + f * (sh - s0);
            tipDir = turnAtRate(d0, dir, f);
            stepTo();
        }
    };
    auto report = [&](const char* what) {
        if (!trace) return;
        const KnotResult k = recogniseKnot(s.positions(0), Vec3(0.3, 0.2, 1.0));
        const std::string hands = test::throwHands(k);
        std::printf("[%s] t=%.2f det %lld %s%s throws %d%s loop %.2f edge %.1e crossings %d\n", what, t, k.determinant, k.label.c_str(),
                    k.recognised ? "" : "?", k.throws, hands.c_str(), k.loopLength_mm, maxEdge, crossed);
    };
    for (int k = 0; k < 50; ++k) stepTo();

    Vec3 knot(0, 0, 0);  // where the throw below lies (the stitch for the first)
    int knotLong = iL, knotShort = iS;  // the nodes where the strands leave it
    for (std::size_t th = 0; th < program.size(); ++th) {
        // The short end starts on side `side` (-x for the first throw) and ends on the other.
        const double side = th % 2 == 0 ? -1.0 : 1.0;
        // Which way the hand crosses and circles: the crossing's half-turn and the
        // circle's full turns must twist the strands the same way, or they undo each
        // other; the sign of that twist is the throw's handedness.
        const double fy = -program[th].hand * side;
        const double sense = fy * side;
        const int wraps = program[th].wraps;
        // The loop's base: the holes for the first throw; for a later one two fingers
        // take the strands `finger_d` beyond the throw below, where the pull laid them
        // to each side of it, and hold them there as the holes hold the first
        // (`fingers=0`: not held; the later throws tie too, but the surgeon's square
        // is then misread in 2 of 5 starts, docs/suture.md).
        Vec3 baseLong = L, baseShort = S;
        int fingerLong = -1, fingerShort = -1, baseLongNode = iL, baseShortNode = iS;
        if (th > 0) {
            const double seg = s.restLengths(0)[knotLong];
            baseLongNode = std::max(first + 1, knotLong - int(std::lround(P["finger_d"] / seg)));
            baseShortNode = std::min(iEnd - 1, knotShort + int(std::lround(P["finger_d"] / seg)));
            const auto& xc = s.positions(0);
            if (P["fingers"] > 0) {
                fingerLong = s.grasp(0, arc[baseLongNode], xc[baseLongNode]);
                fingerShort = s.grasp(0, arc[baseShortNode], xc[baseShortNode]);
            }
            // Where they are: moving a finger along a taut span would stretch it.
            baseLong = xc[baseLongNode];
            baseShort = xc[baseShortNode];
            report("fingers");
        }
        const Vec3 mid = 0.5 * (baseLong + baseShort);
        // Lift: the strands up from the base, apart, each `lift_slack` short of straight.
        const double th0 = P["spread"] * M_PI / 180.0;
        auto at = [&](double rho, double sx) { return Vec3(mid + rho * Vec3(sx * std::sin(th0), 0, std::cos(th0))); };
        // How far from the middle a hand may go so that on either side its span from the
        // base is `lift_slack` short of the thread it has.
        auto radius = [&](double len, const Vec3& base) {
            double lo = 0, hi = len;
            for (int it = 0; it < 60; ++it) {
                const double m = 0.5 * (lo + hi);
                (std::max((at(m, 1) - base).norm(), (at(m, -1) - base).norm()) < len - P["lift_slack"] ? lo : hi) = m;
            }
            return lo;
        };
        const double rl = radius(arc[baseLongNode] - arc[first], baseLong), rs = radius(arc[iEnd] - arc[baseShortNode], baseShort);
        move(P["move_s"], at(rl, -side), at(rs, side), Vec3(-side, 0, 0));
        report("lifted");
        // Cross: the short end's hand in front of (+y) or behind the long end's, to the other side.
        move(P["move_s"], Vec3(mid + Vec3(0, 0, rl * std::cos(th0))), Vec3(mid + Vec3(0, fy * P["cross_y"], rs * std::cos(th0))), Vec3(0, 0, 1));
        move(P["move_s"], at(rl, side), at(rs, -side), Vec3(side, 0, 0));
        report("crossed");
        // Pass: the short end's hand circles the long strand below the crossing (where
        // the short strand crosses it, seen from the front), `pass_f` of the way from
        // the base to it, about the strand's tangent there.
        int ib = baseLongNode;
        {
            const auto& xc = s.positions(0);
            // Seen from the front (along y): the first long edge from the base that a short edge crosses.
            auto crossXZ = [](const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
                const double d1x = p1.x() - p0.x(), d1z = p1.z() - p0.z(), d2x = q1.x() - q0.x(), d2z = q1.z() - q0.z();
                const double den = d1x * d2z - d1z * d2x;
                if (std::abs(den) < 1e-15) return false;
                const double ex = q0.x() - p0.x(), ez = q0.z() - p0.z();
                const double u = (ex * d2z - ez * d2x) / den, v = (ex * d1z - ez * d1x) / den;
                return u >= 0 && u <= 1 && v >= 0 && v <= 1;
            };
            int xi = -1, xj = -1;
            for (int i = baseLongNode - 1; i > first && xi < 0; --i)
                for (int j = baseShortNode; j + 1 <= iEnd; ++j)
                    if (crossXZ(xc[i], xc[i - 1], xc[j], xc[j + 1])) {
                        xi = i, xj = j;
                        break;
                    }
            if (xi < 0) xi = baseLongNode - 10;  // none seen: as if a millimetre up
            ib = baseLongNode - std::max(1, int(std::lround(P["pass_f"] * (baseLongNode - xi))));
            if (trace) std::printf("  crossing at long node %d / short node %d, circling node %d\n", xi, xj, ib);
        }
        const Vec3 axis = (s.positions(0)[ib - 1] - s.positions(0)[ib + 1]).normalized();
        const Vec3 c = s.positions(0)[ib];
        Vec3 e1 = Vec3(-side, 0, 0) - Vec3(-side, 0, 0).dot(axis) * axis;
        e1.normalize();
        const Vec3 e2 = axis.cross(e1);
        const double R = P["pass_r"];
        move(P["move_s"], longHand, c + R * e1, tipDir);
        const int n = int(std::lround(P["pass_s"] * wraps / 1e-3));
        for (int k = 1; k <= n; ++k) {
            const double phi = sense * 2.0 * M_PI * wraps * k / n;
            // A double's turns `pass_pitch` apart down the strand, toward the base, so
            // that the short end meets the long strand in a twist's order. Turned up the
            // strand the double ties nothing; with the circle farther up (the motion's
            // first version) turns in one place tied the 5_2 knot (determinant 7): the
            // second turn above the first twisted the loop instead (docs/suture.md).
            const double down = wraps > 1 ? P["pass_pitch"] * wraps * double(k) / n : 0.0;
            shortHand = c + R * (std::cos(phi) * e1 + std::sin(phi) * e2) - down * axis;
            stepTo();
        }
        report("passed");
        if (fingerLong >= 0) {
            s.release(fingerLong);
            s.release(fingerShort);
        }
        // Pull apart along the stitch line, each span `slack` short of straight from
        // the throw below (the holes for the first) through the knot point.
        auto reach = [&](double len, const Vec3& from, double dirX) -> Vec3 {
            double lo = 0, hi = 20;
            for (int it = 0; it < 60; ++it) {
                const double m = 0.5 * (lo + hi);
                const Vec3 h = knot + Vec3(dirX * m, 0, P["pull_h"]);
                ((from - knot).norm() + (h - knot).norm() < len - P["slack"] ? lo : hi) = m;
            }
            return knot + Vec3(dirX * lo, 0, P["pull_h"]);
        };
        const Vec3 fromLong = th == 0 ? L : knot, fromShort = th == 0 ? S : knot;
        move(P["pull_s"], reach(arc[knotLong] - arc[first], fromLong, side), reach(arc[iEnd] - arc[knotShort], fromShort, -side), Vec3(side, 0, 0));
        report("pulled");
        move(P["hold"], longHand, shortHand, tipDir);
        // The next throw goes on top of this one: where each strand, followed in from
        // its hand along the straight tail, first comes within five diameters of the
        // other strand.
        {
            const auto& xc = s.positions(0);
            auto nearOther = [&](int i, int lo, int hi) {
                for (int j = lo; j <= hi; ++j)
                    if ((xc[i] - xc[j]).norm() < 5.0 * def.diameter_mm) return true;
                return false;
            };
            int bi = first + 1, bj = iEnd - 1;
            while (bi < iL && !nearOther(bi, iS, iEnd)) ++bi;
            while (bj > iS && !nearOther(bj, first, iL)) --bj;
            knot = 0.5 * (xc[bi] + xc[bj]);
            knotLong = bi, knotShort = bj;
            if (trace) std::printf("  knot at (%.3f %.3f %.3f), nodes %d %d\n", knot.x(), knot.y(), knot.z(), bi, bj);
        }
    }
    s.release(hn);
    s.release(hs);
    // Let go: the knot rests `settle` seconds, under gravity (`grav_after`) on the
    // floor, watched for slipping or coming undone every 20 steps.
    s.setGravityEnabled(P["grav_after"] > 0);
    KnotMonitor monitor;
    Outcome out;
    for (int k = 0; k < int(P["settle"] / 1e-3); ++k) {
        s.step(1e-3);
        t += 1e-3;
        if (count) crossed += crossings.update(s.positions(0), t, trace);
        maxEdge = std::max(maxEdge, test::maxRelativeEdgeError(s));
        if (k % 20 == 0) {
            const KnotResult kr = recogniseKnot(s.positions(0), Vec3(0.3, 0.2, 1.0));
            monitor.update(kr);
            out.labelsWhileResting += kr.label == out.restLabel || out.restLabel.empty() ? 0 : 1;
            if (out.restLabel.empty()) out.restLabel = kr.label;
        }
    }
    if (dump) std::fclose(dump);
    report("released");
    out.slipped = monitor.slipped();
    out.maxEdgeError = maxEdge;
    out.crossings = crossed;
    out.thread = s.positions(0);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int k = 0; k < 200; ++k) {
        const KnotResult kr = recogniseKnot(out.thread, Vec3(g(rng), g(rng), g(rng)).normalized());
        const std::string hands = test::throwHands(kr);
        out.views[kr.label + (kr.recognised ? "" : "?") + " " + std::to_string(kr.throws) + hands]++;
        out.loop_mm = kr.loopLength_mm;
        out.determinant = kr.determinant;
    }
    // The knot where it is, whatever lies far off: the thread from the swage to the short end.
    out.closuresAgreeing = test::closuresOfDeterminant(std::vector<Vec3>(out.thread.begin() + first, out.thread.end()), out.determinant);
    return out;
}

void print(const Outcome& o)
{
    for (const auto& [l, n] : o.views) qInfo("  %s: %d/200", l.c_str(), n);
    qInfo("  loop %.2f mm, edge error %.1e, the thread passed through itself %d times; %d of 676 closures det %lld; %s, %d other labels while resting",
          o.loop_mm, o.maxEdgeError, o.crossings, o.closuresAgreeing, o.determinant, o.slipped ? "slipped" : "held", o.labelsWhileResting);
}

std::vector<HandThrow> parseProgram(const QString& spec)
{
    std::vector<HandThrow> program;
    for (const QString& t : spec.split(u',', Qt::SkipEmptyParts)) {
        const QStringList wh = t.split(u':');
        if (wh.size() == 2) program.push_back({wh[0].toInt(), wh[1].toInt()});
    }
    return program;
}

// The motion from the start as laid and from kStarts - 1 starts whose short end's hand
// is moved by a nanometre, so that no one round-off decides the test. Measured in
// session 14 (explore, `jitter=1e-6,seed=1..10`): 90 of 90 starts of the nine programs
// below, let go in saline, and 120 of 120 starts of twelve programs (these and their
// mirror images) let go with gravity off, tie what they should.
constexpr int kStarts = 3;

}  // namespace

class TstKnotHandTie : public QObject {
    Q_OBJECT
private slots:
    void tiesEachKnotType_data();
    void tiesEachKnotType();
    void explore();
};

void TstKnotHandTie::tiesEachKnotType_data()
{
    QTest::addColumn<QString>("program");  // wraps:hand per throw
    QTest::addColumn<QString>("expected"); // label, throws, then each throw's hand (2: double) from the stitch up
    QTest::newRow("single, right-handed") << "1:1" << "single 1 +1";
    QTest::newRow("single, left-handed") << "1:-1" << "single 1 -1";
    QTest::newRow("surgeons") << "2:1" << "surgeons 1 +2";
    QTest::newRow("square") << "1:1,1:-1" << "square 2 +1 -1";
    QTest::newRow("granny") << "1:1,1:1" << "granny 2 +1 +1";
    QTest::newRow("square on a surgeon's throw") << "2:1,1:-1" << "square 2 +2 -1";
    QTest::newRow("granny on a surgeon's throw") << "2:1,1:1" << "granny 2 +2 +1";
    QTest::newRow("square of three singles") << "1:1,1:-1,1:1" << "square 3 +1 -1 +1";
    QTest::newRow("surgeon's square of three throws") << "2:1,1:-1,1:1" << "square 3 +2 -1 +1";
}

// Each program ties its knot type, recognised as that type (with its throws and
// their hands) from 200 random views, without the thread passing through itself
// and with every edge at its length; let go in saline it sinks onto the floor for a
// second, neither slipping nor coming undone, and the knot is where it lies: closed
// through nearly every pair of 26 directions far outside it gives the same
// determinant (a loose tangle that a far closure decides would not).
void TstKnotHandTie::tiesEachKnotType()
{
    QFETCH(QString, program);
    QFETCH(QString, expected);
    Knobs P = knobs();
    P["sink"] = 0.24;  // 10-0 nylon across saline (SutureDef::sinkSpeed_mm_per_s)
    for (int k = 0; k < kStarts; ++k) {
        P["jitter"] = k == 0 ? 0.0 : 1e-6;
        P["seed"] = k;
        const Outcome o = tie(P, parseProgram(program));
        print(o);
        const QString label = o.views.size() == 1 ? QString::fromStdString(o.views.begin()->first) : QString();
        QCOMPARE(label, expected);
        QCOMPARE(o.views.begin()->second, 200);
        QCOMPARE(o.crossings, 0);
        QVERIFY2(o.maxEdgeError < 1e-6, qPrintable(QString("edge error %1").arg(o.maxEdgeError)));
        QVERIFY(!o.slipped);
        QCOMPARE(o.labelsWhileResting, 0);
        QVERIFY2(o.closuresAgreeing >= 600, qPrintable(QString("%1 of 676 closures").arg(o.closuresAgreeing)));
    }
}

// HT_SET="key=value,..." and HT_THROWS="wraps:hand,..." (e.g. "2:1,1:-1,1:1").
void TstKnotHandTie::explore()
{
    const char* w = std::getenv("HT_THROWS");
    if (!w) QSKIP("HT_THROWS=\"wraps:hand,...\" ties that program");
    const std::vector<HandThrow> program = parseProgram(QString::fromLatin1(w));
    const Outcome o = tie(knobs(std::getenv("HT_SET")), program);
    print(o);
    if (std::getenv("HT_TRACE"))
        for (double cd : {0.05, 0.1, 0.15, 0.2, 0.3}) {
            KnotParams kp;
            kp.contactDistance_mm = cd;
            const KnotResult k = recogniseKnot(o.thread, Vec3(0.3, 0.2, 1.0), kp);
            std::printf("contact %.2f: %s throws %d det %lld rec %d loop %.3f:", cd, k.label.c_str(), k.throws, k.determinant, int(k.recognised), k.loopLength_mm);
            for (const auto& t : k.throwList) std::printf(" [%s%d writhe %.2f at %.2f]", t.isDouble ? "double " : "", t.handedness, t.writhe, t.sInner);
            std::printf("\n");
        }
}

QTEST_GUILESS_MAIN(TstKnotHandTie)
#include "tst_knot_hand_tie.moc"
