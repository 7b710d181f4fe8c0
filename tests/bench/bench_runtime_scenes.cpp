#include "bench_runtime_scenes.h"

#include <curriculum/autopilot_loader.h>
#include <curriculum/scene_loader.h>
#include <simcore/runtime/autopilot.h>
#include <simcore/runtime/simulation.h>

#include <QJsonObject>

#include <chrono>

namespace microsim::bench::runtime {

namespace {

struct SceneRun {
    double stepsPerS = 0.0;
    std::string hash;
};

SceneRun runOnce(const simcore::SceneDef& scene, const QString& pilotName, simcore::StageMode mode, double seconds)
{
    curriculum::LoadedAutopilot pilot = curriculum::loadAutopilot(pilotName);
    simcore::AutopilotFeed feed(*pilot.pilot);
    simcore::SimulationOptions o;
    o.mode = mode;
    o.loop.duration_s = seconds;
    simcore::Simulation sim(scene, o, feed);
    feed.attach(sim);
    const auto t0 = std::chrono::steady_clock::now();
    const simcore::LoopStats st = sim.run();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return {double(st.steps) / wall, sim.stateHash()};
}

}  // namespace

QJsonArray sceneThroughput(double seconds, bool* identical)
{
    // grasp-lift reaches the wall after 2.5 s: the window holds the grasp and the lift.
    struct Case {
        const char* scene;
        const char* pilot;
    };
    QJsonArray rows;
    for (const Case& c : {Case{"vessel-handling", "grasp-lift"}, Case{"end-to-end-1mm", "grasp-lift"}}) {
        const simcore::SceneDef scene = curriculum::loadScene(QString::fromLatin1(c.scene)).def;
        const SceneRun lock = runOnce(scene, QString::fromLatin1(c.pilot), simcore::StageMode::Lockstep, seconds);
        const SceneRun thr = runOnce(scene, QString::fromLatin1(c.pilot), simcore::StageMode::Threaded, seconds);
        if (lock.hash != thr.hash) *identical = false;
        rows.append(QJsonObject{{"scene", QString::fromLatin1(c.scene)},
                                {"autopilot", QString::fromLatin1(c.pilot)},
                                {"simulated_s", seconds},
                                {"lockstep_steps_per_s", lock.stepsPerS},
                                {"threaded_steps_per_s", thr.stepsPerS},
                                {"threaded_over_lockstep", thr.stepsPerS / lock.stepsPerS},
                                // Above 1 the scene keeps real time (1000 steps of 1 ms per second).
                                {"real_time_factor_threaded", thr.stepsPerS / 1000.0},
                                {"identical", lock.hash == thr.hash}});
    }
    return rows;
}

}  // namespace microsim::bench::runtime
