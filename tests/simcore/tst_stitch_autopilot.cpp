// The stitch autopilot drives the needle through real physics on two vessel ends
// built like the end-to-end-1mm scene (shorter vessels, so the run fits a test):
// the needle crossings it causes, read from the events, are the stitch it was
// asked for (perpendicular entry into A's outer wall at the bite, out of A's
// lumen, into B's lumen, out of B's outer wall at the bite, no second wall),
// the forceps takes the needle and the thread is pulled through to a short
// tail; the novices make exactly their error; moved and turned vessel ends are
// still stitched at the bite.
#include <simcore/definition_error.h>
#include <simcore/runtime/autopilot.h>
#include <simcore/runtime/simulation.h>
#include <simcore/runtime/stitch_autopilot.h>
#include <simcore/tools/tool_actions.h>

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace simcore;

namespace {

struct EndPlacement {
    Vec3 shift = Vec3::Zero();  // of the cut end's centre, mm
    double turnZ_deg = 0.0;     // axis turned about the cut end's centre, about z, deg
    double turnY_deg = 0.0;     // and about y, deg
};

// The scene's ends are 6 mm long with 58 rings of 26 nodes; smaller keeps the test short.
struct Resolution {
    double length_mm = 2.4;
    int rings = 24, nodesPerRing = 20;
};

VesselDef vesselEnd(double side, const EndPlacement& j, const Resolution& res)
{
    VesselDef v = defaultVesselDef();
    v.outerRadius_mm = 0.5;
    v.wallThickness_mm = 0.125;
    v.length_mm = res.length_mm;
    v.rings = res.rings;
    v.nodesPerRing = res.nodesPerRing;
    const Vec3 axis0(-side, 0.0, 0.0);  // clamp to cut, toward the gap
    const Vec3 cut0(0.1 * side, 0.0, 0.0);
    const Eigen::Matrix3d turn = (Eigen::AngleAxisd(j.turnZ_deg * M_PI / 180.0, Vec3::UnitZ())
                                  * Eigen::AngleAxisd(j.turnY_deg * M_PI / 180.0, Vec3::UnitY())).toRotationMatrix();
    v.axis = turn * axis0;
    v.origin = cut0 + j.shift - v.length_mm * v.axis;
    return v;
}

SceneDef endToEnd(const EndPlacement& a = {}, const EndPlacement& b = {}, const Resolution& res = {})
{
    SceneDef s;
    s.name = "test-end-to-end";
    s.vessels.push_back({"vessel_a", vesselEnd(-1.0, a, res)});
    s.vessels.push_back({"vessel_b", vesselEnd(+1.0, b, res)});
    SutureObjectDef sd;
    sd.suture.length_mm = 20.0;
    sd.swage_mm = Vec3(1.2, 3.0, 1.6);
    sd.direction = Vec3(0.0, 1.0, 0.0);
    sd.needleSide = Vec3(-1.0, 0.0, -1.0);
    sd.heldBy = "needle_holder_right";
    s.suture = sd;
    InstrumentObjectDef f;
    f.name = "forceps_left";
    f.hand = Instrument::Left;
    f.tool = defaultForcepsDef();
    f.tool.name = f.name;
    f.restPose = {Vec3(-1.5, -2.5, 2.0), Quat(std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0)};
    InstrumentObjectDef h;
    h.name = "needle_holder_right";
    h.hand = Instrument::Right;
    h.tool = defaultNeedleHolderDef();
    h.tool.name = h.name;
    h.restPose = {Vec3(0.3326, 1.3886, 0.7326), Quat(0.51328, -0.31819, -0.212608, 0.768178).normalized()};
    s.instruments = {f, h};
    s.interactions = {{"forceps_left", "vessel_a"},       {"forceps_left", "vessel_b"},      {"needle_holder_right", "vessel_a"},
                      {"needle_holder_right", "vessel_b"}, {"forceps_left", "suture"},        {"needle_holder_right", "suture"},
                      {"suture", "vessel_a"},              {"suture", "vessel_b"},            {"forceps_left", "needle_holder_right"}};
    s.floorZ_mm = -1.0;
    return s;
}

// Faster tools than the shipped expert (same path): keeps the test's simulated time short.
StitchDef quick(StitchDef d)
{
    d.moveSpeed_mm_per_s = 12.0;
    d.driveSpeed_mm_per_s = 1.5;
    d.turnSpeed_deg_per_s = 300.0;
    d.extractSpeed_mm_per_s = 6.0;
    d.pullSpeed_mm_per_s = 12.0;
    d.jaw_s = 0.15;
    d.readyHold_s = 0.2;
    d.stitch_s = 14.0;
    return d;
}

struct Run {
    std::vector<SimEvent> events;
    std::vector<StitchAutopilot::PhaseStart> history;
    std::vector<ObjectNodes> nodes;
    std::vector<std::string> invalid;
    double t = 0.0;
};

using Watch = std::function<void(const StepContext&, const Simulation&, const StitchAutopilot&)>;

// stopAt: the run ends when the autopilot reaches this phase (Done: its end);
// watch, if given, sees every step.
Run run(const SceneDef& scene, const StitchDef& def, StitchAutopilot::Phase stopAt = StitchAutopilot::Phase::Done,
        const Watch& watch = {})
{
    StitchAutopilot pilot(def);
    AutopilotFeed feed(pilot);
    SimulationOptions o;
    Simulation sim(scene, o, feed);
    feed.attach(sim);
    const bool debug = qEnvironmentVariableIsSet("STITCH_DEBUG");
    QElapsedTimer wall;
    wall.start();
    sim.setEventSink([&](const StepContext& ctx, std::span<const SimEvent> added) {
        if (stopAt != StitchAutopilot::Phase::Done && pilot.phase() == stopAt) sim.loop().stop();
        if (watch) watch(ctx, sim, pilot);
        if (!debug) return;
        if (ctx.step % 500 == 0) qDebug("t %.3f s stitch %d phase %d, wall %lld ms", ctx.time_s, pilot.stitch(), int(pilot.phase()), wall.elapsed());
        static bool reported = false;
        if (!reported && ctx.step % 10 == 0)
            for (const ObjectNodes& o : sim.objectNodes())
                for (const Vec3& p : o.positions)
                    if (!reported && !p.allFinite()) {
                        reported = true;
                        qDebug("non-finite node in %s at %.3f s", o.name.c_str(), ctx.time_s);
                    }
        for (const SimEvent& e : added) {
            qDebug("  %.3f %s %s %s %.1f", e.t, e.type.c_str(), e.text("object").c_str(), e.text("face").c_str(), e.number("angle_error_deg"));
            if (e.type == "tissue_tear" || e.type == "instrument_collision")
                for (const InstrumentState& s : ctx.instruments)
                    qDebug("    instrument at (%.3f %.3f %.3f) q (%.3f %.3f %.3f %.3f) jaw %.2f", s.pose.position_mm.x(), s.pose.position_mm.y(),
                           s.pose.position_mm.z(), s.pose.orientation.w(), s.pose.orientation.x(), s.pose.orientation.y(),
                           s.pose.orientation.z(), s.jaw);
        }
    });
    const LoopStats st = sim.run();
    Run r;
    r.events = sim.events();
    r.history = pilot.history();
    r.nodes = sim.objectNodes();
    r.invalid = sim.invalidReasons();
    r.t = st.time_s;
    if (qEnvironmentVariableIsSet("STITCH_DEBUG")) {
        for (const auto& h : r.history) qDebug("phase %d of stitch %d at %.3f s", int(h.phase), h.stitch, h.t_s);
        for (const SimEvent& e : r.events) {
            QString s = QString("%1 %2").arg(e.t, 0, 'f', 3).arg(QString::fromStdString(e.type));
            for (const auto& f : e.fields) {
                s += " " + QString::fromStdString(f.key) + "=";
                if (std::holds_alternative<double>(f.value)) s += QString::number(std::get<double>(f.value));
                else if (std::holds_alternative<std::string>(f.value)) s += QString::fromStdString(std::get<std::string>(f.value));
                else {
                    const Vec3 v = std::get<Vec3>(f.value);
                    s += QString("(%1,%2,%3)").arg(v.x(), 0, 'f', 3).arg(v.y(), 0, 'f', 3).arg(v.z(), 0, 'f', 3);
                }
            }
            qDebug("%s", qPrintable(s));
        }
    }
    return r;
}

struct Crossing {
    std::string type, object, face;
    Vec3 point;
    double angle;
    double t;
};

// Needle entries and exits of stitch k (between its first phase and the next stitch's).
std::vector<Crossing> crossings(const Run& r, int k)
{
    double from = -1.0, to = 1e300;
    for (const auto& h : r.history) {
        if (h.stitch == k && from < 0.0) from = h.t_s;
        if (h.stitch == k + 1) {
            to = h.t_s;
            break;
        }
    }
    std::vector<Crossing> out;
    for (const SimEvent& e : r.events)
        if ((e.type == "needle_entry" || e.type == "needle_exit") && e.t >= from && e.t < to)
            out.push_back({e.type, e.text("object"), e.text("face"), std::get<Vec3>(e.field("point_mm")->value),
                           e.number("angle_error_deg"), e.t});
    return out;
}

QString describe(const std::vector<Crossing>& c)
{
    QStringList s;
    for (const auto& x : c)
        s << QString("%1 %2 %3 (%4 deg)").arg(QString::fromStdString(x.type), QString::fromStdString(x.object),
                                               QString::fromStdString(x.face)).arg(x.angle, 0, 'f', 1);
    return s.join("; ");
}

// Distance of a point from a vessel end's cut plane, from the definition (the
// settled end lies within a few micrometres of it).
double fromCut(const VesselDef& v, const Vec3& p) { return (v.origin + v.length_mm * v.axis - p).dot(v.axis.normalized()); }

int countType(const std::vector<SimEvent>& ev, const std::string& type, const std::string& key = {}, const std::string& value = {})
{
    int n = 0;
    for (const SimEvent& e : ev) n += e.type == type && (key.empty() || e.text(key) == value) ? 1 : 0;
    return n;
}

// The stitch as the expert must make it: four crossings in order, entry perpendicular, both bites.
void checkStitch(const std::vector<Crossing>& c, const SceneDef& scene, double bite, double maxAngle)
{
    const std::vector<std::array<std::string, 3>> want{{"needle_entry", "vessel_a", "outer"}, {"needle_exit", "vessel_a", "lumen"},
                                                       {"needle_entry", "vessel_b", "lumen"}, {"needle_exit", "vessel_b", "outer"}};
    QVERIFY2(c.size() == want.size(), qPrintable(describe(c)));
    for (std::size_t i = 0; i < want.size(); ++i) {
        QVERIFY2(c[i].type == want[i][0] && c[i].object == want[i][1] && c[i].face == want[i][2], qPrintable(describe(c)));
        if (i > 0) QVERIFY(c[i].t >= c[i - 1].t);
    }
    QVERIFY2(c[0].angle < maxAngle, qPrintable(describe(c)));
    const double biteA = fromCut(scene.vessels[0].vessel, c[0].point), biteB = fromCut(scene.vessels[1].vessel, c[3].point);
    QVERIFY2(std::abs(biteA - bite) < 0.05, qPrintable(QString("bite at A %1 mm, asked %2").arg(biteA).arg(bite)));
    QVERIFY2(std::abs(biteB - bite) < 0.05, qPrintable(QString("bite at B %1 mm, asked %2").arg(biteB).arg(bite)));
}

double tailBehind(const Run& r, const Vec3& hole)
{
    for (const ObjectNodes& o : r.nodes) {
        if (o.name != "suture") continue;
        const auto& x = o.positions;
        std::size_t best = 0;
        for (std::size_t i = 0; i < x.size(); ++i)
            if ((x[i] - hole).norm() < (x[best] - hole).norm()) best = i;
        double arc = 0.0;
        for (std::size_t i = best; i + 1 < x.size(); ++i) arc += (x[i + 1] - x[i]).norm();
        return arc;
    }
    return -1.0;
}

}  // namespace

class TstStitchAutopilot : public QObject {
    Q_OBJECT
private slots:
    void badDefinitionsAreRefused();
    void expertStitchesAtThreeAngles();
    void jitteredEndsAreStillStitchedAtTheBite();
    void catchingForcepsStaysOutOfTheVessels();
    void pullLeavesTheTail();
    void obliqueNoviceEntersAtItsAngle();
    void bigBiteNoviceBitesWide();
    void backWallNoviceCatchesTheFarWall();
    void breakNoviceBreaksTheThreadBetweenTheHands();
};

void TstStitchAutopilot::badDefinitionsAreRefused()
{
    StitchDef d;
    d.angles_deg.clear();
    QVERIFY_THROWS_EXCEPTION(DefinitionError, StitchAutopilot{d});
    d = StitchDef{};
    d.catcher = d.driver;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, StitchAutopilot{d});
    d = StitchDef{};
    d.catchFromTip_mm = d.emerge_mm + 0.1;
    QVERIFY_THROWS_EXCEPTION(DefinitionError, StitchAutopilot{d});
    d = StitchDef{};
    d.angles_deg = {120.0};
    QVERIFY_THROWS_EXCEPTION(DefinitionError, StitchAutopilot{d});
}

void TstStitchAutopilot::expertStitchesAtThreeAngles()
{
    // The three stitches of the expert file, each on fresh vessel ends (one run
    // of all three in a row costs too long for a test: the pull is slow), up to
    // the moment the needle is out of B and the pull starts.
    const SceneDef scene = endToEnd();
    const StitchDef expert = quick(StitchDef{});
    const double bite = expert.biteWalls * 0.125;
    for (double theta : expert.angles_deg) {
        StitchDef def = expert;
        def.angles_deg = {theta};
        const Run r = run(scene, def, StitchAutopilot::Phase::Pull);
        const std::vector<Crossing> c = crossings(r, 0);
        checkStitch(c, scene, bite, 10.0);
        if (QTest::currentTestFailed()) qFatal("stitch at %g deg: %s", theta, qPrintable(describe(c)));
        // The stitch lies at its angle around the axis: 0 is the top, positive toward +y.
        const Vec3 p = c[0].point;
        const double angle = std::atan2(p.y(), p.z()) * 180.0 / M_PI;
        QVERIFY2(std::abs(angle - theta) < 3.0, qPrintable(QString("stitch at %1 deg, asked %2").arg(angle).arg(theta)));
        // The forceps took the needle as it came out of B (a hand-over, not a drop)
        // and drew it out: the needle is free of both walls, the thread through them.
        QCOMPARE(countType(r.events, "grasp", "instrument", "forceps_left"), 1);
        QCOMPARE(countType(r.events, "needle_drop"), 0);
        QCOMPARE(countType(r.events, "thread_break"), 0);
        QCOMPARE(countType(r.events, "thread_slid_out"), 0);
        QCOMPARE(countType(r.events, "tissue_tear"), 0);
        // The two instruments' shafts stay apart (a never-event of the exercise).
        QCOMPARE(countType(r.events, "instrument_collision"), 0);
        QVERIFY(r.invalid.empty());
    }
}

void TstStitchAutopilot::jitteredEndsAreStillStitchedAtTheBite()
{
    // Each end moved by 0.2 mm and turned by 5 deg about its cut end, the two in opposite senses.
    EndPlacement a, b;
    a.shift = Vec3(0.0, 0.2 * std::sqrt(0.5), 0.2 * std::sqrt(0.5));
    a.turnZ_deg = 5.0;
    b.shift = Vec3(0.0, -0.2, 0.0);
    b.turnY_deg = 5.0;
    const SceneDef scene = endToEnd(a, b);
    StitchDef def = quick(StitchDef{});
    def.angles_deg = {60.0};
    const Run r = run(scene, def, StitchAutopilot::Phase::Pull);
    checkStitch(crossings(r, 0), scene, def.biteWalls * 0.125, 10.0);
    QCOMPARE(countType(r.events, "grasp", "instrument", "forceps_left"), 1);
    QCOMPARE(countType(r.events, "tissue_tear"), 0);
}

void TstStitchAutopilot::catchingForcepsStaysOutOfTheVessels()
{
    // The scene's full 6 mm ends (coarser rings: only where the tools go matters
    // here). Drawing the needle out along its arc turns the catching forceps
    // about the needle's centre by about 130 deg; with its jaws along the arc's
    // tangent they swung down into B 5 mm from the stitch, by its clamp, and
    // tore it there (issue 7). The 2.4 mm ends of the other cases end before that.
    const SceneDef scene = endToEnd({}, {}, Resolution{6.0, 30, 20});
    const ToolDef& forceps = scene.instruments[0].tool;
    for (double theta : StitchDef{}.angles_deg) {
        StitchDef def = quick(StitchDef{});
        def.angles_deg = {theta};
        int inside = 0, steps = 0;
        double worstAt = -1.0;
        const Run r = run(scene, def, StitchAutopilot::Phase::Pull, [&](const StepContext& ctx, const Simulation& sim, const StitchAutopilot& pilot) {
            if (pilot.phase() != StitchAutopilot::Phase::Catch && pilot.phase() != StitchAutopilot::Phase::Extract) return;
            if (ctx.step % 4 != 0) return;
            ++steps;
            const InstrumentState& f = ctx.instruments[int(Instrument::Left)];
            for (const ObjectNodes& o : sim.objectNodes()) {
                if (o.name != "vessel_a" && o.name != "vessel_b") continue;
                const int n = int(pokeNodes(forceps, f.pose, f.jaw, o.positions).size());
                if (n > inside) inside = n, worstAt = ctx.time_s;
            }
        });
        QVERIFY(steps > 100);  // the catch and the extraction were watched
        QVERIFY2(inside == 0, qPrintable(QString("stitch at %1 deg: %2 wall nodes inside the forceps' jaws at %3 s").arg(theta).arg(inside).arg(worstAt)));
        QCOMPARE(countType(r.events, "grasp", "instrument", "forceps_left"), 1);
        QCOMPARE(countType(r.events, "tissue_tear"), 0);
        QCOMPARE(countType(r.events, "tissue_over_strain"), 0);
        QCOMPARE(countType(r.events, "instrument_collision"), 0);
    }
}

void TstStitchAutopilot::pullLeavesTheTail()
{
    // Finer ends and slower tools than the other cases. This pull once made the
    // thread non-finite (a singular step of the suture's length projection); the
    // finite check below is what found it.
    const SceneDef scene = endToEnd({}, {}, Resolution{3.0, 30, 26});
    StitchDef def = quick(StitchDef{});
    def.moveSpeed_mm_per_s = 8.0;
    def.driveSpeed_mm_per_s = 1.0;
    def.turnSpeed_deg_per_s = 200.0;
    def.extractSpeed_mm_per_s = 4.0;
    def.pullSpeed_mm_per_s = 10.0;
    def.angles_deg = {qEnvironmentVariableIsSet("STITCH_ONLY") ? qEnvironmentVariable("STITCH_ONLY").toDouble() : 0.0};
    const Run r = run(scene, def, StitchAutopilot::Phase::Ready);
    const std::vector<Crossing> c = crossings(r, 0);
    QVERIFY2(c.size() == 4, qPrintable(describe(c)));
    for (const ObjectNodes& o : r.nodes)
        for (const Vec3& p : o.positions) QVERIFY2(p.allFinite(), o.name.c_str());
    // The pull stopped with the tail it was asked for, the thread through A's hole.
    const double tail = tailBehind(r, c[0].point);
    QVERIFY2(std::abs(tail - def.tail_mm) < 0.5, qPrintable(QString("tail %1 mm").arg(tail)));
    QCOMPARE(countType(r.events, "thread_slid_out"), 0);
}

void TstStitchAutopilot::obliqueNoviceEntersAtItsAngle()
{
    const SceneDef scene = endToEnd();
    StitchDef def = quick(StitchDef{});
    def.angles_deg = {0.0};
    def.entryError_deg = 30.0;
    const Run r = run(scene, def, StitchAutopilot::Phase::Catch);
    const std::vector<Crossing> c = crossings(r, 0);
    QVERIFY2(!c.empty() && c[0].type == "needle_entry" && c[0].face == "outer", qPrintable(describe(c)));
    QVERIFY2(std::abs(c[0].angle - 30.0) < 3.0, qPrintable(describe(c)));
    // Only the angle is wrong: the bite and the passage are the expert's.
    checkStitch(c, scene, def.biteWalls * 0.125, 90.0);
}

void TstStitchAutopilot::bigBiteNoviceBitesWide()
{
    const SceneDef scene = endToEnd();
    StitchDef def = quick(StitchDef{});
    def.angles_deg = {0.0};
    def.biteWalls = 4.5;  // 0.56 mm: 1.8 times the expert's
    const Run r = run(scene, def, StitchAutopilot::Phase::Catch);
    checkStitch(crossings(r, 0), scene, 4.5 * 0.125, 10.0);
}

void TstStitchAutopilot::backWallNoviceCatchesTheFarWall()
{
    const SceneDef scene = endToEnd();
    StitchDef def = quick(StitchDef{});
    def.angles_deg = {0.0};
    def.backWall = true;
    const Run r = run(scene, def, StitchAutopilot::Phase::Catch);
    const std::vector<Crossing> c = crossings(r, 0);
    const std::vector<std::array<std::string, 3>> want{{"needle_entry", "vessel_a", "outer"}, {"needle_exit", "vessel_a", "lumen"},
                                                       {"needle_entry", "vessel_a", "lumen"}, {"needle_exit", "vessel_a", "outer"},
                                                       {"needle_entry", "vessel_b", "lumen"}, {"needle_exit", "vessel_b", "outer"}};
    QVERIFY2(c.size() == want.size(), qPrintable(describe(c)));
    for (std::size_t i = 0; i < want.size(); ++i)
        QVERIFY2(c[i].type == want[i][0] && c[i].object == want[i][1] && c[i].face == want[i][2], qPrintable(describe(c)));
    QVERIFY2(c[0].angle < 10.0, qPrintable(describe(c)));
    // The far wall is the opposite side of A: its crossings lie below the axis.
    QVERIFY(c[2].point.z() < -0.3 && c[3].point.z() < -0.4);
}

void TstStitchAutopilot::breakNoviceBreaksTheThreadBetweenTheHands()
{
    // The expert's stitch and pull, then the needle holder takes the thread
    // breakGrasp_mm behind the swage and the hands pull apart: 10-0 nylon breaks
    // at 25 % stretch of that span, i.e. at the knot-pull strength, 0.235 N.
    const SceneDef scene = endToEnd();
    StitchDef def = quick(StitchDef{});
    def.angles_deg = {0.0};
    def.breakThread = true;
    const Run r = run(scene, def, StitchAutopilot::Phase::Ready);
    QVERIFY(std::any_of(r.history.begin(), r.history.end(), [](const auto& h) { return h.phase == StitchAutopilot::Phase::Break; }));
    checkStitch(crossings(r, 0), scene, def.biteWalls * 0.125, 10.0);
    QCOMPARE(countType(r.events, "thread_break"), 1);
    const auto brk = std::find_if(r.events.begin(), r.events.end(), [](const SimEvent& e) { return e.type == "thread_break"; });
    // The rule fires in the first step beyond the strength: at 6 mm/s apart on a
    // 4 mm span the stretch grows by 0.15 % (1.4 mN) per 1 ms step.
    const double strength_n = scene.suture->suture.breakingTension_uN * 1e-6;
    QVERIFY2(brk->number("tension_n") >= strength_n && brk->number("tension_n") < strength_n + 0.003,
             qPrintable(QString("break at %1 N").arg(brk->number("tension_n"))));
    // It broke between the two hands, after the holder took the thread (not the needle).
    QCOMPARE(countType(r.events, "grasp", "instrument", "needle_holder_right"), 1);
    const auto grasp = std::find_if(r.events.begin(), r.events.end(), [](const SimEvent& e) {
        return e.type == "grasp" && e.text("instrument") == "needle_holder_right";
    });
    QCOMPARE(grasp->text("object"), std::string("suture"));
    QVERIFY(grasp->t < brk->t);
    // No other never-event: the needle stays in the forceps, the tissue whole, the shafts apart.
    QCOMPARE(countType(r.events, "needle_drop"), 0);
    QCOMPARE(countType(r.events, "tissue_tear"), 0);
    QCOMPARE(countType(r.events, "thread_slid_out"), 0);
    QCOMPARE(countType(r.events, "instrument_collision"), 0);
    QCOMPARE(countType(r.events, "grasp", "instrument", "forceps_left"), 1);
    QVERIFY(r.invalid.empty());
}

QTEST_GUILESS_MAIN(TstStitchAutopilot)
#include "tst_stitch_autopilot.moc"
