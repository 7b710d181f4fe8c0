#include "bench_collision_recorded.h"

#include <curriculum/autopilot_loader.h>
#include <curriculum/scene_loader.h>
#include <simcore/runtime/autopilot.h>
#include <simcore/runtime/simulation.h>
#include <simcore/suture/suture.h>
#include <simcore/tissue/vessel_builder.h>

#include <cmath>
#include <stdexcept>

namespace microsim::bench::collision {

RecordedRun recordRun(const QString& sceneName, const QString& autopilot, double from_s, int steps, int vesselNodes)
{
    simcore::SceneDef scene = curriculum::loadScene(sceneName).def;
    if (scene.vessels.size() != 2 || !scene.suture) throw std::runtime_error("the scene needs two vessels and a suture");
    if (vesselNodes > 0)
        for (auto& v : scene.vessels) {
            const double f = std::sqrt(double(vesselNodes) / (2.0 * v.vessel.rings * v.vessel.nodesPerRing));
            v.vessel.rings = int(std::lround(v.vessel.rings * f));
            v.vessel.nodesPerRing = int(std::lround(v.vessel.nodesPerRing * f));
        }
    RecordedRun out;
    out.triangles = simcore::buildVessel(scene.vessels[0].vessel).mesh.triangles;
    const simcore::SutureObjectDef& sd = *scene.suture;
    const int needleEdges = simcore::Suture(sd.suture, sd.swage_mm, sd.direction, sd.needleSide).needleEdgeCount(0);
    std::array<simcore::Pose, 2> rest{};
    for (const auto& i : scene.instruments) rest[static_cast<int>(i.hand)] = i.restPose;

    curriculum::LoadedAutopilot pilot = curriculum::loadAutopilot(autopilot);
    simcore::AutopilotFeed feed(*pilot.pilot);
    simcore::SimulationOptions o;
    o.loop.duration_s = from_s + steps * 1e-3;
    simcore::Simulation sim(scene, o, feed);
    feed.attach(sim);
    const auto first = static_cast<std::uint64_t>(std::llround(from_s / 1e-3));
    sim.setEventSink([&](const simcore::StepContext& ctx, std::span<const simcore::SimEvent>) {
        if (ctx.step < first) return;
        RecordedFrame f;
        for (const simcore::ObjectNodes& n : sim.objectNodes()) {
            if (n.name == scene.vessels[0].name) f.a = n.positions;
            else if (n.name == scene.vessels[1].name) f.b = n.positions;
            else if (n.name == sd.name) {
                f.needle.assign(n.positions.begin(), n.positions.begin() + needleEdges + 1);
                f.thread.assign(n.positions.begin() + needleEdges, n.positions.end());
            }
        }
        for (int h = 0; h < 2; ++h) {
            const simcore::InstrumentState& st = ctx.instruments[h];
            f.pose[h] = st.present ? st.pose : rest[h];
            f.jaw[h] = st.present ? st.jaw : 1.0;
        }
        out.frames.push_back(std::move(f));
    });
    sim.run();
    if (out.frames.empty()) throw std::runtime_error("the run ended before the recorded window");
    out.description = QStringLiteral("%1 (%2 nodes per vessel) with %3, steps from %4 s")
                          .arg(sceneName)
                          .arg(out.frames.front().a.size())
                          .arg(autopilot)
                          .arg(from_s);
    return out;
}

}  // namespace microsim::bench::collision
