// An attempt that lagged behind the wall clock, lost a tracker or needed a
// numerical recovery is unfit for assessment, and says why.
#include <simcore/runtime/sample_feed.h>
#include <simcore/runtime/simulation.h>
#include <simcore/tracker/scripted_source.h>

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

using namespace simcore;

namespace {

const Quat kTipDown(std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0);

SceneDef oneVessel()
{
    SceneDef s;
    s.name = "validity";
    VesselDef v = defaultVesselDef();
    v.length_mm = 3.0;
    v.rings = 12;
    v.nodesPerRing = 16;
    v.origin = Vec3(-3.0, 0.0, 0.0);
    s.vessels.push_back({"vessel_a", v});
    InstrumentObjectDef f;
    f.name = "forceps_left";
    f.hand = Instrument::Left;
    f.tool = defaultForcepsDef();
    f.restPose = {Vec3(-1.0, -2.0, 2.0), kTipDown};
    s.instruments.push_back(f);
    s.interactions = {{"forceps_left", "vessel_a"}};
    return s;
}

Keyframe key(double t, const Vec3& p, double jaw) { return Keyframe{t, Pose{p, kTipDown}, jaw}; }

// A feed that takes 3 ms to deliver each 1 ms step's samples (a stalled
// tracker thread): the run falls behind the wall clock by 2 ms per step.
class SlowFeed final : public SampleFeed {
public:
    void start(SourceClock) override {}
    void stop() override {}
    void samplesFor(std::uint64_t, double, std::vector<TrackerSample>&) override
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(3));
    }
    double end_s() const override { return 0.0; }
    bool live() const override { return false; }
};

bool has(const std::vector<std::string>& v, const char* s) { return std::find(v.begin(), v.end(), s) != v.end(); }

}  // namespace

class TstAttemptValidity : public QObject {
    Q_OBJECT
private slots:
    void cleanRunIsValid();
    void lagBeyondTheLimitInvalidates();
    void numericalRecoveryInvalidatesAndKeepsTheShapeFinite();
    void threadRecoveryInvalidatesAndKeepsTheLastGoodThread();
};

void TstAttemptValidity::cleanRunIsValid()
{
    SourceFeed feed({});
    SimulationOptions o;
    o.loop.duration_s = 0.05;
    Simulation sim(oneVessel(), o, feed);
    sim.run();
    QVERIFY(sim.valid());
    QVERIFY(sim.invalidReasons().empty());
}

void TstAttemptValidity::lagBeyondTheLimitInvalidates()
{
    SlowFeed feed;
    SimulationOptions o;
    o.loop.duration_s = 0.1;  // 100 steps: about 200 ms behind at the end, the limit is 50 ms
    o.loop.realtime = true;
    QCOMPARE(o.loop.lagThreshold_s, 0.05);  // the documented limit
    Simulation sim(oneVessel(), o, feed);
    const LoopStats st = sim.run();
    QVERIFY2(st.maxLag_s > 0.1, qPrintable(QString::number(st.maxLag_s)));
    QVERIFY(st.lagSteps > 0);
    QVERIFY(!sim.valid());
    QVERIFY(has(sim.invalidReasons(), "lag"));
    const auto lag = std::find_if(sim.events().begin(), sim.events().end(), [](const SimEvent& e) { return e.type == "lag"; });
    QVERIFY(lag != sim.events().end());
    QVERIFY(lag->number("lag_s") > 0.05);
}

void TstAttemptValidity::numericalRecoveryInvalidatesAndKeepsTheShapeFinite()
{
    // A glitch upstream of the tracker checks: the forceps holding the wall is
    // reported at an infinite position. The solve that follows is not finite;
    // the stage keeps the last good shape.
    const double kInf = std::numeric_limits<double>::infinity();
    ScriptDef script;
    const double top = 0.5 - 0.05;
    script.instruments.push_back({Instrument::Left,
                                  {key(0, {-1.0, 0, 1.0}, 1), key(0.2, {-1.0, 0, top}, 1), key(0.3, {-1.0, 0, top}, 0),
                                   key(0.4, {-1.0, 0, top + 0.1}, 0), key(0.401, {-1.0, 0, kInf}, 0), key(0.5, {-1.0, 0, kInf}, 0)}});
    ScriptedSource source(script);
    SourceFeed feed({&source});
    SimulationOptions o;
    Simulation sim(oneVessel(), o, feed);
    sim.run();
    QVERIFY(std::any_of(sim.events().begin(), sim.events().end(), [](const SimEvent& e) { return e.type == "grasp"; }));
    QVERIFY(std::any_of(sim.events().begin(), sim.events().end(), [](const SimEvent& e) { return e.type == "numerical_recovery"; }));
    QVERIFY(!sim.valid());
    QVERIFY(has(sim.invalidReasons(), "numerical_recovery"));
    QVERIFY(!has(sim.invalidReasons(), "lag"));
    for (const ObjectNodes& o : sim.objectNodes())
        for (const Vec3& x : o.positions) QVERIFY(x.allFinite());
}

void TstAttemptValidity::threadRecoveryInvalidatesAndKeepsTheLastGoodThread()
{
    // The needle holder holding the loaded needle is reported at a NaN position
    // from 0.2 s on: the thread follows the needle there, the suture stage undoes
    // each such step and keeps the thread it had before.
    SceneDef scene = oneVessel();
    InstrumentObjectDef h;
    h.name = "needle_holder_right";
    h.hand = Instrument::Right;
    h.tool = defaultNeedleHolderDef();
    h.tool.name = h.name;
    h.restPose = {Vec3(0.3, 1.4, 1.5), kTipDown};
    scene.instruments.push_back(h);
    SutureObjectDef sd;
    sd.suture.length_mm = 20.0;
    sd.swage_mm = Vec3(0.3, 1.4, 1.5);
    sd.direction = Vec3(0.0, 1.0, 0.0);
    sd.needleSide = Vec3(-1.0, 0.0, -1.0);
    sd.heldBy = h.name;
    scene.suture = sd;
    scene.interactions.push_back({"needle_holder_right", "suture"});
    const double kNaN = std::numeric_limits<double>::quiet_NaN();
    const Pose rest = h.restPose;
    ScriptDef script;
    script.instruments.push_back({Instrument::Right,
                                  {Keyframe{0.0, rest, 0.0}, Keyframe{0.2, rest, 0.0}, Keyframe{0.201, Pose{Vec3(kNaN, 1.4, 1.5), kTipDown}, 0.0},
                                   Keyframe{0.3, Pose{Vec3(kNaN, 1.4, 1.5), kTipDown}, 0.0}}});
    ScriptedSource source(script);
    SourceFeed feed({&source});
    SimulationOptions o;
    Simulation sim(scene, o, feed);
    auto needleNodes = [&] {
        for (const ObjectNodes& n : sim.objectNodes())
            if (n.name == "suture") return std::vector<Vec3>(n.positions.begin(), n.positions.begin() + sd.suture.needleEdges + 1);
        return std::vector<Vec3>{};
    };
    const std::vector<Vec3> before = needleNodes();
    QCOMPARE(before.size(), std::size_t(sd.suture.needleEdges + 1));
    int firstRecoveryStep = -1;
    sim.setEventSink([&](const StepContext& ctx, std::span<const SimEvent> added) {
        for (const SimEvent& e : added)
            if (e.type == "numerical_recovery" && firstRecoveryStep < 0) firstRecoveryStep = int(ctx.step);
    });
    sim.run();
    // The first bad sample is the first recovery (not a later step's fallout), and it is the thread's.
    const auto rec = std::find_if(sim.events().begin(), sim.events().end(), [](const SimEvent& e) { return e.type == "numerical_recovery"; });
    QVERIFY(rec != sim.events().end());
    QCOMPARE(rec->text("object"), std::string("suture"));
    QVERIFY2(rec->t > 0.2 - 1e-9 && rec->t < 0.203, qPrintable(QString::number(rec->t)));
    QVERIFY(!sim.valid());
    QVERIFY(has(sim.invalidReasons(), "numerical_recovery"));
    for (const ObjectNodes& n : sim.objectNodes())
        for (const Vec3& x : n.positions) QVERIFY2(x.allFinite(), n.name.c_str());
    // The needle is rigid in the holder that stood still until the glitch: it is
    // still where the holder held it, to rounding.
    const std::vector<Vec3> after = needleNodes();
    for (std::size_t i = 0; i < before.size(); ++i)
        QVERIFY2((after[i] - before[i]).norm() < 1e-6, qPrintable(QString("needle node %1 moved %2 mm").arg(i).arg((after[i] - before[i]).norm())));
}

QTEST_GUILESS_MAIN(TstAttemptValidity)
#include "tst_attempt_validity.moc"
