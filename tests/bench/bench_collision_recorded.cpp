#include "bench_collision_recorded.h"

#include <curriculum/autopilot_loader.h>
#include <curriculum/scene_loader.h>
#include <simcore/runtime/autopilot.h>
#include <simcore/runtime/simulation.h>
#include <simcore/runtime/stitch_autopilot.h>
#include <simcore/suture/suture.h>
#include <simcore/tissue/vessel_builder.h>

#include <QStringList>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace microsim::bench::collision {

namespace {

const char* stitchPhaseName(simcore::StitchAutopilot::Phase p)
{
    using P = simcore::StitchAutopilot::Phase;
    switch (p) {
    case P::HandBack: return "hand-back";
    case P::Approach: return "approach";
    case P::Drive: return "drive";
    case P::Catch: return "catch";
    case P::Extract: return "extract";
    case P::Pull: return "pull";
    case P::Break: return "break";
    case P::Ready: return "ready";
    case P::Done: return "done";
    }
    return "?";
}

}  // namespace

RecordedRun recordRun(const QString& sceneName, const QString& autopilot, const std::vector<RecordWindow>& windows,
                      int vesselNodes)
{
    simcore::SceneDef scene = curriculum::loadScene(sceneName).def;
    if (scene.vessels.size() != 2 || !scene.suture) throw std::runtime_error("the scene needs two vessels and a suture");
    if (windows.empty()) throw std::runtime_error("no recording window");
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

    // Window w covers steps [lead, last]: the lead step (untimed) and its timed steps.
    struct Span {
        std::uint64_t lead, last;
    };
    std::vector<Span> spans;
    for (const RecordWindow& w : windows) {
        const auto first = static_cast<std::uint64_t>(std::llround(w.from_s / 1e-3));
        if (first < 1 || w.steps < 1) throw std::runtime_error("a recording window needs from_s >= 1 ms and steps >= 1");
        spans.push_back({first - 1, first + std::uint64_t(w.steps) - 1});
    }
    std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.lead < b.lead; });
    for (std::size_t i = 1; i < spans.size(); ++i)
        if (spans[i].lead <= spans[i - 1].last) throw std::runtime_error("recording windows overlap");

    curriculum::LoadedAutopilot pilot = curriculum::loadAutopilot(autopilot);
    const auto* stitch = dynamic_cast<const simcore::StitchAutopilot*>(pilot.pilot.get());
    simcore::AutopilotFeed feed(*pilot.pilot);
    simcore::SimulationOptions o;
    o.loop.duration_s = double(spans.back().last + 1) * 1e-3;
    simcore::Simulation sim(scene, o, feed);
    feed.attach(sim);
    QStringList labels;
    std::size_t span = 0;
    sim.setEventSink([&](const simcore::StepContext& ctx, std::span<const simcore::SimEvent>) {
        while (span < spans.size() && ctx.step > spans[span].last) ++span;
        if (span == spans.size() || ctx.step < spans[span].lead) return;
        RecordedFrame f;
        f.lead = ctx.step == spans[span].lead;
        if (f.lead) {
            QString label = QStringLiteral("%1 steps from %2 s").arg(spans[span].last - spans[span].lead).arg((ctx.step + 1) * 1e-3);
            if (stitch)
                label += QStringLiteral(" (stitch %1, %2)").arg(stitch->stitch() + 1).arg(QLatin1String(stitchPhaseName(stitch->phase())));
            labels << label;
        }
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
    if (stitch && !stitch->history().empty()) {
        QStringList phases;
        for (const auto& h : stitch->history())
            phases << QStringLiteral("%1/%2 %3 s").arg(h.stitch + 1).arg(QLatin1String(stitchPhaseName(h.phase))).arg(h.t_s, 0, 'f', 3);
        labels << QStringLiteral("phases started: ") + phases.join(QStringLiteral(", "));
    }
    out.description = QStringLiteral("%1 (%2 nodes per vessel) with %3: %4")
                          .arg(sceneName)
                          .arg(out.frames.front().a.size())
                          .arg(autopilot)
                          .arg(labels.join(QStringLiteral("; ")));
    return out;
}

}  // namespace microsim::bench::collision
