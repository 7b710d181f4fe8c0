// The Simulation built from a SceneDef: only the stages a scene needs, tools
// acting on tissue and needle through real physics, bit-identical results in
// lockstep, threaded and loaded runs, exact replay from a recording, and
// validity of an attempt.
#include <simcore/runtime/sample_feed.h>
#include <simcore/runtime/simulation.h>
#include <simcore/suture/suture.h>
#include <simcore/tracker/scripted_source.h>

#include <QtTest>

#include <atomic>
#include <cmath>
#include <thread>

using namespace simcore;

namespace {

const Quat kTipDown(std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0);  // tool +x (towards the tips) pointing along scene -z

VesselDef smallVessel()
{
    VesselDef v = defaultVesselDef();
    v.length_mm = 3.0;
    v.rings = 14;
    v.nodesPerRing = 16;
    v.origin = Vec3(-3.0, 0.0, 0.0);
    return v;
}

InstrumentObjectDef forceps(const std::string& name, Instrument hand, double y)
{
    InstrumentObjectDef f;
    f.name = name;
    f.hand = hand;
    f.tool = defaultForcepsDef();
    f.tool.name = name;
    f.restPose.position_mm = Vec3(-1.5, y, 2.0);
    f.restPose.orientation = kTipDown;
    return f;
}

SceneDef handlingScene()
{
    SceneDef s;
    s.name = "test-handling";
    s.vessels.push_back({"vessel_a", smallVessel()});
    s.instruments.push_back(forceps("forceps_left", Instrument::Left, -2.0));
    s.instruments.push_back(forceps("forceps_right", Instrument::Right, 2.0));
    s.interactions = {{"forceps_left", "vessel_a"}, {"forceps_right", "vessel_a"}, {"forceps_left", "forceps_right"}};
    return s;
}

Keyframe key(double t, const Vec3& p, double jaw, const Quat& q = kTipDown) { return Keyframe{t, Pose{p, q}, jaw}; }

// Left forceps takes the top of the wall near the cut end, lifts it 0.6 mm and
// lets go; the right forceps pokes the wall further back. 10 s.
ScriptDef grabLiftPoke()
{
    ScriptDef s;
    const double top = 0.5 - 0.05;
    s.instruments.push_back({Instrument::Left,
                             {key(0, {-0.8, -2, 2}, 1), key(1, {-0.8, 0, 1.2}, 1), key(2, {-0.8, 0, top}, 1),
                              key(2.5, {-0.8, 0, top}, 0), key(4, {-0.8, 0, top + 0.6}, 0), key(6, {-0.8, 0, top + 0.6}, 0),
                              key(6.5, {-0.8, 0, top + 0.6}, 1), key(7.5, {-0.8, -2, 2}, 1), key(10, {-0.8, -2, 2}, 1)}});
    s.instruments.push_back({Instrument::Right,
                             {key(0, {-1.5, 2, 2}, 1), key(3, {-1.5, 2, 2}, 1), key(5, {-2.2, 0.3, 0.9}, 1),
                              key(6, {-2.2, 0.3, 0.6}, 0.6), key(7, {-2.2, 0.3, 0.9}, 0.6), key(8.5, {-1.5, 2, 2}, 1),
                              key(10, {-1.5, 2, 2}, 1)}});
    return s;
}

struct RunResult {
    std::string hash;
    std::vector<SimEvent> events;
    std::vector<MetricValue> metrics;
    std::vector<ObjectNodes> nodes;
    std::vector<std::string> stages;
    std::vector<std::string> invalid;
    LoopStats stats;
};

RunResult runScript(const SceneDef& scene, const ScriptDef& script, StageMode mode, RecordingWriter* rec = nullptr,
                    double seconds = 0.0, const Simulation::EventSink& sink = {})
{
    ScriptedSource source(script);
    SourceFeed feed({&source});
    SimulationOptions o;
    o.mode = mode;
    o.loop.duration_s = seconds;
    Simulation sim(scene, o, feed, rec);
    if (sink) sim.setEventSink(sink);
    RunResult r;
    r.stats = sim.run();
    r.hash = sim.stateHash();
    r.events = sim.events();
    r.metrics = sim.metrics();
    r.nodes = sim.objectNodes();
    r.stages = sim.stageNames();
    r.invalid = sim.invalidReasons();
    return r;
}

bool sameMetrics(const std::vector<MetricValue>& a, const std::vector<MetricValue>& b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].name != b[i].name || a[i].value != b[i].value) return false;
    return true;
}

bool sameEvents(const std::vector<SimEvent>& a, const std::vector<SimEvent>& b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].t != b[i].t || a[i].type != b[i].type || a[i].fields.size() != b[i].fields.size()) return false;
        for (std::size_t k = 0; k < a[i].fields.size(); ++k)
            if (a[i].fields[k].key != b[i].fields[k].key || a[i].fields[k].value != b[i].fields[k].value) return false;
    }
    return true;
}

int count(const std::vector<SimEvent>& ev, const std::string& type)
{
    return int(std::count_if(ev.begin(), ev.end(), [&](const SimEvent& e) { return e.type == type; }));
}

const MetricValue& metric(const std::vector<MetricValue>& m, const std::string& name)
{
    for (const auto& v : m)
        if (v.name == name) return v;
    qFatal("no metric %s", name.c_str());
}

// Circumcentre of three points (the needle arc's centre).
Vec3 circumcentre(const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 ab = b - a, ac = c - a, n = ab.cross(ac);
    return a + (n.cross(ab) * ac.squaredNorm() + ac.cross(n) * ab.squaredNorm()) / (2.0 * n.squaredNorm());
}

}  // namespace

class TstSimulation : public QObject {
    Q_OBJECT
private slots:
    void startsOnlyTheStagesTheSceneNeeds();
    void graspedWallFollowsTheForcepsAndReturnsOnRelease();
    void lockstepThreadedAndLoadedRunsAreIdentical();
    void replayOfARecordingIsIdentical();
    void restartGivesTheSameAttempt();
    void dropoutMakesTheAttemptInvalid();
    void needleHolderDrivesTheNeedleThroughTheWall();
};

void TstSimulation::startsOnlyTheStagesTheSceneNeeds()
{
    ScriptDef idle;
    idle.instruments.push_back({Instrument::Left, {key(0, {-1, -2, 2}, 1), key(0.05, {-1, -2, 2}, 1)}});

    SceneDef vesselOnly;
    vesselOnly.name = "vessel-only";
    vesselOnly.vessels.push_back({"vessel_a", smallVessel()});
    QCOMPARE(runScript(vesselOnly, idle, StageMode::Threaded).stages, (std::vector<std::string>{"tissue"}));

    QCOMPARE(runScript(handlingScene(), idle, StageMode::Lockstep).stages, (std::vector<std::string>{"tissue", "collision"}));

    SceneDef threadOnly;
    threadOnly.name = "thread-only";
    threadOnly.suture = SutureObjectDef{};
    threadOnly.instruments.push_back(forceps("forceps_left", Instrument::Left, -2.0));
    threadOnly.interactions = {{"forceps_left", "suture"}};
    QCOMPARE(runScript(threadOnly, idle, StageMode::Lockstep).stages, (std::vector<std::string>{"suture"}));
}

void TstSimulation::graspedWallFollowsTheForcepsAndReturnsOnRelease()
{
    const SceneDef scene = handlingScene();
    const ScriptDef script = grabLiftPoke();
    // Sample the vessel at 5.9 s (held, lifted) and at the end (released, settled).
    std::vector<Vec3> lifted;
    double liftedTipZ = 0.0;
    Simulation* simPtr = nullptr;
    ScriptedSource source(script);
    SourceFeed feed({&source});
    SimulationOptions o;
    Simulation sim(scene, o, feed);
    simPtr = &sim;
    sim.setEventSink([&](const StepContext& ctx, std::span<const SimEvent>) {
        if (ctx.step == 5899) {
            lifted = simPtr->objectNodes()[0].positions;
            liftedTipZ = ctx.instruments[0].pose.position_mm.z();
        }
    });
    sim.run();
    const auto& ev = sim.events();
    QCOMPARE(count(ev, "grasp"), 1);
    QCOMPARE(count(ev, "release"), 1);
    const auto grasp = std::find_if(ev.begin(), ev.end(), [](const SimEvent& e) { return e.type == "grasp"; });
    QCOMPARE(grasp->text("instrument"), std::string("forceps_left"));
    QCOMPARE(grasp->text("object"), std::string("vessel_a"));
    QVERIFY(grasp->t > 2.0 && grasp->t < 2.5);

    // Held nodes sit on the jaws' mid-plane at the tip: the highest node of the
    // lifted wall is where the closed tip is, to the jaw contact's depth.
    QVERIFY(!lifted.empty());
    double topZ = -1e9;
    for (const Vec3& p : lifted) topZ = std::max(topZ, p.z());
    QVERIFY2(std::abs(topZ - liftedTipZ) < 0.1, qPrintable(QString("top %1 tip %2").arg(topZ).arg(liftedTipZ)));
    QVERIFY2(topZ > 0.5 + 0.45, qPrintable(QString("the wall was lifted to %1 mm only").arg(topZ)));

    // Released and left alone for 3.5 s: back to the settled shape.
    ScriptDef none;
    none.instruments.push_back({Instrument::Left, {key(0, {-0.8, -2, 2}, 1), key(0.01, {-0.8, -2, 2}, 1)}});
    const RunResult rest = runScript(scene, none, StageMode::Lockstep);
    const std::vector<Vec3> end = sim.objectNodes()[0].positions;
    double worst = 0.0;
    for (std::size_t i = 0; i < end.size(); ++i) worst = std::max(worst, (end[i] - rest.nodes[0].positions[i]).norm());
    QVERIFY2(worst < 1e-3, qPrintable(QString("released wall is %1 mm from its rest shape").arg(worst)));
    // The poke pushed the wall down without grasping it: strain rose, no second grasp.
    QVERIFY(std::get<double>(metric(sim.metrics(), "max_tissue_strain").value) > 0.01);
}

void TstSimulation::lockstepThreadedAndLoadedRunsAreIdentical()
{
    const SceneDef scene = handlingScene();
    const ScriptDef script = grabLiftPoke();
    const RunResult a = runScript(scene, script, StageMode::Lockstep);
    const RunResult b = runScript(scene, script, StageMode::Threaded);
    std::atomic<bool> stop{false};
    std::vector<std::jthread> burners;
    for (int k = 0; k < 3; ++k)
        burners.emplace_back([&] {
            volatile double x = 1.0;
            while (!stop.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
        });
    const RunResult c = runScript(scene, script, StageMode::Threaded);
    stop = true;
    burners.clear();
    QCOMPARE(a.stats.steps, std::uint64_t(10000));
    QVERIFY(count(a.events, "grasp") == 1);
    QCOMPARE(b.hash, a.hash);
    QCOMPARE(c.hash, a.hash);
    QVERIFY(sameEvents(a.events, b.events));
    QVERIFY(sameEvents(a.events, c.events));
    QVERIFY(sameMetrics(a.metrics, b.metrics));
    QVERIFY(sameMetrics(a.metrics, c.metrics));
}

void TstSimulation::replayOfARecordingIsIdentical()
{
    const SceneDef scene = handlingScene();
    MemorySink sink;
    RecordingHeader header;
    header.sceneName = scene.name;
    RecordingWriter writer(sink, header, 4096);
    const RunResult live = runScript(scene, grabLiftPoke(), StageMode::Threaded, &writer);
    const Recording rec = readRecording(sink.data);
    QVERIFY(rec.finished);
    QCOMPARE(rec.totalSteps, live.stats.steps);
    QCOMPARE(rec.finalStateHash, live.hash);

    ReplayFeed feed(rec);
    SimulationOptions o;
    o.loop.duration_s = double(rec.totalSteps) * rec.header.dt_s;
    Simulation sim(scene, o, feed);
    const LoopStats stats = sim.run();
    QCOMPARE(stats.steps, live.stats.steps);
    QCOMPARE(sim.stateHash(), live.hash);
    QVERIFY(sameEvents(sim.events(), live.events));
    QVERIFY(sameMetrics(sim.metrics(), live.metrics));
}

void TstSimulation::restartGivesTheSameAttempt()
{
    const SceneDef scene = handlingScene();
    const RunResult once = runScript(scene, grabLiftPoke(), StageMode::Lockstep, nullptr, 4.0);
    ScriptedSource source(grabLiftPoke());
    SourceFeed feed({&source});
    SimulationOptions o;
    o.loop.duration_s = 4.0;
    Simulation sim(scene, o, feed);
    bool restarted = false;
    sim.setEventSink([&](const StepContext& ctx, std::span<const SimEvent>) {
        if (!restarted && ctx.step == 2999) {  // mid-grasp
            restarted = true;
            sim.loop().restart();
        }
    });
    sim.run();
    QVERIFY(restarted);
    QCOMPARE(sim.stateHash(), once.hash);
    QVERIFY(sameEvents(sim.events(), once.events));
    QVERIFY(sameMetrics(sim.metrics(), once.metrics));
}

void TstSimulation::dropoutMakesTheAttemptInvalid()
{
    ScriptDef shortScript;
    shortScript.instruments.push_back({Instrument::Left, {key(0, {-0.8, -2, 2}, 1), key(1.0, {-0.8, -1, 2}, 1)}});
    const RunResult complete = runScript(handlingScene(), shortScript, StageMode::Lockstep);
    QVERIFY(complete.invalid.empty());
    // The tracker falls silent at 1 s but the attempt goes on to 2 s.
    const RunResult r = runScript(handlingScene(), shortScript, StageMode::Lockstep, nullptr, 2.0);
    QCOMPARE(r.stats.steps, std::uint64_t(2000));
    QCOMPARE(count(r.events, "tracker_dropout"), 1);
    const auto it = std::find_if(r.events.begin(), r.events.end(), [](const SimEvent& e) { return e.type == "tracker_dropout"; });
    QCOMPARE(it->text("instrument"), std::string("forceps_left"));
    QVERIFY(it->t > 1.0 && it->t <= 1.0 + 0.1 + 0.011);
    QCOMPARE(r.invalid, (std::vector<std::string>{"tracker_dropout"}));
}

void TstSimulation::needleHolderDrivesTheNeedleThroughTheWall()
{
    // The needle as the scene lays it out, read from a suture built the same way.
    SutureObjectDef sd;
    sd.swage_mm = Vec3(-1.0, 3.0, 2.5);
    sd.direction = Vec3(0.0, 1.0, 0.0);
    sd.needleSide = Vec3(0.0, 0.0, -1.0);
    const Suture probe(sd.suture, sd.swage_mm, sd.direction, sd.needleSide);
    const std::vector<Vec3>& x = probe.positions(0);
    const int ne = probe.needleEdgeCount(0);
    const Vec3 c = circumcentre(x[0], x[ne / 2], x[ne]);
    const double R = (x[0] - c).norm();
    const Vec3 n = (x[1] - c).cross(x[0] - c).normalized();  // rotating about +n drives the tip forward
    // The needle holder takes the needle at the middle of its arc, jaws across it.
    const Vec3 mid = x[ne / 2], tangent = (x[ne / 2 - 1] - x[ne / 2 + 1]).normalized();
    Eigen::Matrix3d toolAxes;
    toolAxes.col(1) = tangent;
    toolAxes.col(2) = n;
    toolAxes.col(0) = tangent.cross(n);
    const Quat q0(toolAxes);
    const Vec3 tip0 = mid + 0.15 * toolAxes.col(0);
    // The wall is placed where the tip arrives after turning by phiEntry, facing
    // the tip's travel, so the needle meets it perpendicularly.
    const double phiEntry = 0.3;
    const Vec3 entry = c + Eigen::AngleAxisd(phiEntry, n) * (x[0] - c);
    const Vec3 travel = n.cross(entry - c).normalized();
    const double through = 0.3 / R;  // 0.3 mm of arc past the outer surface: through the 0.125 mm wall
    SceneDef scene;
    scene.name = "test-pierce";
    VesselDef v = defaultVesselDef();
    v.length_mm = 3.0;
    v.rings = 20;
    v.nodesPerRing = 24;
    const Vec3 axisCentre = entry + v.outerRadius_mm * travel;
    v.origin = axisCentre - Vec3(1.5, 0.0, 0.0);
    scene.vessels.push_back({"vessel_a", v});
    sd.heldBy = "needle_holder";
    scene.suture = sd;
    InstrumentObjectDef holder;
    holder.name = "needle_holder";
    holder.hand = Instrument::Right;
    holder.tool = defaultNeedleHolderDef();
    holder.restPose = {tip0, q0};
    scene.instruments.push_back(holder);
    scene.interactions = {{"needle_holder", "suture"}, {"suture", "vessel_a"}};
    scene.floorZ_mm = -2.0;

    ScriptDef script;
    InstrumentScript hs{Instrument::Right, {}};
    hs.keyframes.push_back(key(0.0, tip0, 0.0, q0));
    const int frames = 60;
    for (int k = 0; k <= frames; ++k) {
        const double phi = (phiEntry + through) * k / frames;
        const Eigen::AngleAxisd rot(phi, n);
        hs.keyframes.push_back(key(0.5 + 3.0 * k / frames, c + rot * (tip0 - c), 0.0, Quat(rot * q0)));
    }
    hs.keyframes.push_back(key(4.0, hs.keyframes.back().pose.position_mm, 0.0, hs.keyframes.back().pose.orientation));
    script.instruments.push_back(hs);

    const RunResult r = runScript(scene, script, StageMode::Threaded);
    QCOMPARE(r.stages, (std::vector<std::string>{"tissue", "suture", "collision"}));
    QCOMPARE(count(r.events, "release"), 0);  // loaded in the holder, kept there
    QCOMPARE(count(r.events, "needle_entry"), 1);
    QCOMPARE(count(r.events, "needle_exit"), 1);
    const auto in = std::find_if(r.events.begin(), r.events.end(), [](const SimEvent& e) { return e.type == "needle_entry"; });
    const auto out = std::find_if(r.events.begin(), r.events.end(), [](const SimEvent& e) { return e.type == "needle_exit"; });
    QCOMPARE(in->text("face"), std::string("outer"));
    QCOMPARE(out->text("face"), std::string("lumen"));
    QVERIFY(in->t < out->t);
    // Perpendicular by construction; the smooth normal of a 24-sided wall is within a degree of the cylinder's.
    QVERIFY2(in->number("angle_error_deg") < 2.0, qPrintable(QString::number(in->number("angle_error_deg"))));
    const Vec3 p = std::get<Vec3>(in->field("point_mm")->value);
    QVERIFY2((p - entry).norm() < 0.05, qPrintable(QString("entry %1 mm from the aimed point").arg((p - entry).norm())));
    // One wall went through, outside in: a full-thickness pass whose bite is the
    // entry's distance from the cut end (the vessel's far end, 1.5 mm along x).
    QCOMPARE(count(r.events, "full_thickness_pass"), 1);
    QCOMPARE(count(r.events, "stitch_complete"), 0);  // one vessel: half a stitch
    const auto pass = std::find_if(r.events.begin(), r.events.end(), [](const SimEvent& e) { return e.type == "full_thickness_pass"; });
    QCOMPARE(pass->text("direction"), std::string("inward"));
    const double bite = v.origin.x() + v.length_mm - p.x();
    QVERIFY2(std::abs(pass->number("bite_mm") - bite) < 0.01, qPrintable(QString("bite %1, from the point %2").arg(pass->number("bite_mm")).arg(bite)));
    QVERIFY(std::abs(bite - 1.5) < 0.05);
    // The needle went on 0.3 mm of arc past the outer surface and stopped: the
    // entry hole slid 0.3 mm along it, the exit hole (one wall thickness on) less.
    std::vector<double> slid;
    for (const SimEvent& e : r.events)
        if (e.type == "thread_slide") slid.push_back(e.number("slid_mm"));
    QCOMPARE(slid.size(), std::size_t(2));
    std::sort(slid.begin(), slid.end());
    QVERIFY2(std::abs(slid[1] - 0.3) < 0.03, qPrintable(QString::number(slid[1])));
    QVERIFY2(slid[0] > 0.1 && slid[0] < slid[1] - 0.1, qPrintable(QString::number(slid[0])));
    // The needle tip ended inside the lumen, 0.3 mm of arc past the outer surface.
    const Vec3 tip = r.nodes[1].positions[0];
    const double radial = Vec2(tip.y() - axisCentre.y(), tip.z() - axisCentre.z()).norm();
    QVERIFY2(radial < v.outerRadius_mm - v.wallThickness_mm, qPrintable(QString("tip at radius %1").arg(radial)));
    QVERIFY(r.invalid.empty());
}

QTEST_GUILESS_MAIN(TstSimulation)
#include "tst_simulation.moc"
