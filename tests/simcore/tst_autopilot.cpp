// Autopilots drive instruments from what they see, through the same samples a
// tracker would give: the grasp-lift autopilot finds a vessel wherever it lies,
// takes a bite and lifts it; its run records and replays exactly.
#include <simcore/runtime/grasp_lift_autopilot.h>
#include <simcore/runtime/sample_feed.h>

#include <QtTest>

#include <cmath>

using namespace simcore;

namespace {

SceneDef handling(const Vec3& shift, double yawDeg)
{
    SceneDef s;
    s.name = "autopilot-handling";
    VesselDef v = defaultVesselDef();
    v.length_mm = 3.0;
    v.rings = 14;
    v.nodesPerRing = 16;
    const Eigen::AngleAxisd yaw(yawDeg * M_PI / 180.0, Vec3::UnitZ());
    v.axis = yaw * Vec3::UnitX();
    v.origin = Vec3(0.0, 0.0, 0.0) - 3.0 * v.axis + shift;  // the cut end at the shifted gap
    s.vessels.push_back({"vessel_a", v});
    InstrumentObjectDef f;
    f.name = "forceps_left";
    f.hand = Instrument::Left;
    f.tool = defaultForcepsDef();
    f.restPose = {Vec3(-1.5, -2.0, 2.0), Quat(std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0)};
    s.instruments.push_back(f);
    s.interactions = {{"forceps_left", "vessel_a"}};
    return s;
}

struct Run {
    std::string hash;
    std::vector<SimEvent> events;
    double topBefore = 0, topHeld = 0;
    std::uint64_t steps = 0;
};

double topZ(const Simulation& sim)
{
    double z = -1e9;
    const std::vector<ObjectNodes> nodes = sim.objectNodes();  // a copy: the loop must not outlive it
    for (const Vec3& p : nodes[0].positions) z = std::max(z, p.z());
    return z;
}

Run runPilot(const SceneDef& scene, StageMode mode, RecordingWriter* rec = nullptr)
{
    GraspLiftAutopilot pilot(GraspLiftDef{});
    AutopilotFeed feed(pilot);
    SimulationOptions o;
    o.mode = mode;
    Simulation sim(scene, o, feed, rec);
    feed.attach(sim);
    Run r;
    r.topBefore = topZ(sim);
    const GraspLiftDef d;
    const double heldAt = d.approach_s + d.descend_s + d.jaw_s + d.lift_s + 0.5 * d.hold_s;
    sim.setEventSink([&](const StepContext& ctx, std::span<const SimEvent>) {
        if (std::abs(ctx.time_s - heldAt) < 0.5e-3) r.topHeld = topZ(sim);
    });
    r.steps = sim.run().steps;
    r.hash = sim.stateHash();
    r.events = sim.events();
    return r;
}

int count(const std::vector<SimEvent>& ev, const std::string& type)
{
    return int(std::count_if(ev.begin(), ev.end(), [&](const SimEvent& e) { return e.type == type; }));
}

}  // namespace

class TstAutopilot : public QObject {
    Q_OBJECT
private slots:
    void graspsAndLiftsWhereverTheVesselLies_data();
    void graspsAndLiftsWhereverTheVesselLies();
    void recordsAndReplaysExactly();
};

void TstAutopilot::graspsAndLiftsWhereverTheVesselLies_data()
{
    QTest::addColumn<double>("dy");
    QTest::addColumn<double>("dz");
    QTest::addColumn<double>("yaw");
    QTest::newRow("nominal") << 0.0 << 0.0 << 0.0;
    QTest::newRow("shifted 0.2 mm, turned 5 deg") << 0.2 << -0.1 << 5.0;
    QTest::newRow("shifted -0.2 mm, turned -5 deg") << -0.2 << 0.15 << -5.0;
}

void TstAutopilot::graspsAndLiftsWhereverTheVesselLies()
{
    QFETCH(double, dy);
    QFETCH(double, dz);
    QFETCH(double, yaw);
    const Run r = runPilot(handling(Vec3(0.0, dy, dz), yaw), StageMode::Lockstep);
    const GraspLiftDef d;
    QCOMPARE(r.steps, std::uint64_t(std::llround(
                          (d.approach_s + d.descend_s + 2 * d.jaw_s + d.lift_s + d.hold_s + d.withdraw_s) * 1000.0)));
    QCOMPARE(count(r.events, "grasp"), 1);
    QCOMPARE(count(r.events, "release"), 1);
    QCOMPARE(count(r.events, "tissue_tear"), 0);
    // The bite was lifted by the autopilot's lift, less what the jaws' grip gives.
    const double lifted = r.topHeld - r.topBefore;
    QVERIFY2(std::abs(lifted - d.lift_mm) < 0.1, qPrintable(QString("lifted %1 mm").arg(lifted)));
}

void TstAutopilot::recordsAndReplaysExactly()
{
    const SceneDef scene = handling(Vec3(0.0, 0.1, 0.0), 3.0);
    MemorySink sink;
    RecordingWriter writer(sink, RecordingHeader{}, 4096);
    const Run live = runPilot(scene, StageMode::Threaded, &writer);
    const Run again = runPilot(scene, StageMode::Lockstep);
    QCOMPARE(again.hash, live.hash);
    const Recording rec = readRecording(sink.data);
    ReplayFeed feed(rec);
    SimulationOptions o;
    o.loop.duration_s = double(rec.totalSteps) * rec.header.dt_s;
    Simulation sim(scene, o, feed);
    sim.run();
    QCOMPARE(sim.stateHash(), live.hash);
    QCOMPARE(sim.events().size(), live.events.size());
}

QTEST_GUILESS_MAIN(TstAutopilot)
#include "tst_autopilot.moc"
