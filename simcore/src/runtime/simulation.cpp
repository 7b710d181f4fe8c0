#include <simcore/runtime/simulation.h>

#include "collision_stage.h"
#include "hands.h"
#include "suture_stage.h"
#include "thread_watch.h"
#include "tissue_stage.h"

#include <simcore/definition_error.h>
#include <simcore/metrics/stitch_log.h>
#include <simcore/runtime/render_snapshot.h>

#include <cmath>
#include <numbers>

namespace simcore {

namespace {

// Render frame of an instrument (shaft along +z, jaws opening along x) in the
// tool frame of the tracked pose (+x from hinge to tips, jaws opening along z).
const Quat& renderInTool()
{
    static const Quat q = [] {
        Eigen::Matrix3d m;
        m.col(0) = Vec3(0, 0, 1);
        m.col(1) = Vec3(0, 1, 0);
        m.col(2) = Vec3(-1, 0, 0);
        return Quat(m);
    }();
    return q;
}

RenderPose renderPose(const Vec3& p, const Quat& q)
{
    RenderPose r;
    r.position_mm = {p.x(), p.y(), p.z()};
    r.orientation_wxyz = {q.w(), q.x(), q.y(), q.z()};
    return r;
}

void toFloats(const std::vector<Vec3>& x, std::vector<float>& out)
{
    out.resize(x.size() * 3);
    for (std::size_t i = 0; i < x.size(); ++i) {
        out[3 * i] = float(x[i].x());
        out[3 * i + 1] = float(x[i].y());
        out[3 * i + 2] = float(x[i].z());
    }
}

}  // namespace

struct Simulation::Impl {
    SceneDef scene;
    SimulationOptions options;
    Hands hands;
    std::unique_ptr<TissueStage> tissue;
    std::unique_ptr<SutureStage> suture;
    std::unique_ptr<CollisionStage> collision;
    StageRunner runner;
    std::unique_ptr<SimulationLoop> loop;
    std::vector<SimEvent> events;
    std::size_t runtimeEventsSeen = 0;
    RunMetrics metrics;
    StitchLog stitches;
    ThreadWatch threadWatch;
    double time_s = 0.0;
    EventSink sink;
    bool lagged = false;
    std::vector<RenderObject> vesselRender;
    std::array<std::vector<RenderPart>, kInstrumentCount> parts;

    void onBoundary(const StepContext& ctx);
    StitchLog stitchesMeasured() const;
    void snapshot(RenderSnapshot& s, const StepContext& ctx) const;
    std::string instrumentOf(Instrument hand) const
    {
        const Hand& h = hands[static_cast<int>(hand)];
        return h.def ? h.def->name : std::string(instrumentName(hand));
    }
};

Simulation::Simulation(const SceneDef& scene, const SimulationOptions& options, SampleFeed& feed, RecordingWriter* recorder)
    : d(std::make_unique<Impl>())
{
    validate(scene);
    d->scene = scene;
    d->options = options;
    d->metrics = RunMetrics(options.metrics);
    d->hands = handsOf(d->scene);
    d->runner.setMode(options.mode);
    if (!d->scene.vessels.empty()) d->tissue = std::make_unique<TissueStage>(d->scene, d->hands);
    if (d->scene.suture) d->suture = std::make_unique<SutureStage>(d->scene, d->hands, d->tissue.get());
    if (CollisionStage::needed(d->scene))
        d->collision = std::make_unique<CollisionStage>(d->scene, d->hands, d->tissue.get(), d->suture.get());
    if (d->tissue && d->suture) d->tissue->connect(&d->suture->output());
    if (d->tissue) {
        std::vector<StitchVessel> sv;
        for (int v = 0; v < d->tissue->vesselCount(); ++v) {
            const VesselDef& vd = d->tissue->vesselDef(v);
            const Vec3 axis = vd.axis.normalized();
            sv.push_back({d->tissue->vesselName(v), &d->tissue->mesh(v), vd.origin + axis * vd.length_mm, axis,
                          vd.outerRadius_mm, vd.wallThickness_mm, vd.shape == VesselShape::Sheet});
        }
        d->stitches = StitchLog(std::move(sv));
    }
    if (d->suture && d->collision) d->suture->connect(&d->collision->output());
    if (d->tissue) d->runner.add(*d->tissue);
    if (d->suture) d->runner.add(*d->suture);
    if (d->collision) d->runner.add(*d->collision);
    if (d->runner.stageCount() == 0)
        throw DefinitionError("SceneDef", "the scene has nothing to simulate (no vessel, no suture)");

    if (d->tissue)
        for (int v = 0; v < d->tissue->vesselCount(); ++v) {
            RenderObject o = renderObjectFor(d->tissue->vesselName(v), d->tissue->mesh(v), restState(d->tissue->mesh(v)));
            o.positions.clear();
            d->vesselRender.push_back(std::move(o));
        }
    for (int h = 0; h < kInstrumentCount; ++h)
        if (d->hands[h].def)
            d->parts[h] = instrumentParts(d->hands[h].def->tool.kind == ToolKind::NeedleHolder ? RenderInstrument::Kind::NeedleHolder
                                                                                                : RenderInstrument::Kind::Forceps);

    d->loop = std::make_unique<SimulationLoop>(options.loop, feed, d->runner, recorder);
    d->loop->setStepHook([this](const StepContext& ctx) { d->onBoundary(ctx); });
    d->loop->setSnapshotFn([this](RenderSnapshot& s, const StepContext& ctx) { d->snapshot(s, ctx); });
}

Simulation::~Simulation() = default;

void Simulation::Impl::onBoundary(const StepContext& ctx)
{
    if (ctx.step == 0) {  // a new attempt (the first, or after a restart)
        events.clear();
        runtimeEventsSeen = 0;
        metrics.reset();
        stitches.reset();
        threadWatch.reset();
        lagged = false;
    }
    const std::size_t before = events.size();
    const auto& rt = loop->events();
    for (; runtimeEventsSeen < rt.size(); ++runtimeEventsSeen) {
        const RuntimeEvent& e = rt[runtimeEventsSeen];
        SimEvent se{e.t, std::string(eventTypeName(e.type)), {}};
        if (e.type == RuntimeEvent::Type::Lag) {
            se.with("lag_s", e.value);
            lagged = true;
        } else {
            se.with("instrument", instrumentOf(e.instrument)).with("hand", std::string(instrumentName(e.instrument)));
        }
        events.push_back(std::move(se));
    }
    double strain = 0.0;
    if (tissue) {
        const TissueOutput& t = tissue->output().latest();
        events.insert(events.end(), t.events.begin(), t.events.end());
        strain = t.maxStrain;
    }
    if (suture) {
        const SutureOutput& s = suture->output().latest();
        events.insert(events.end(), s.events.begin(), s.events.end());
    }
    if (collision) {
        const CollisionOutput& c = collision->output().latest();
        events.insert(events.end(), c.events.begin(), c.events.end());
    }
    std::vector<SimEvent> derived;
    for (std::size_t k = before; k < events.size(); ++k) stitches.observe(events[k], derived);
    if (suture && tissue) threadWatch.observe(ctx.time_s, *suture, *tissue, stitches, derived);
    events.insert(events.end(), std::make_move_iterator(derived.begin()), std::make_move_iterator(derived.end()));
    time_s = ctx.time_s;
    metrics.observeStep(ctx.time_s, ctx.dt_s, ctx.instruments, strain);
    for (std::size_t k = before; k < events.size(); ++k) metrics.observeEvent(events[k]);
    if (sink) sink(ctx, std::span<const SimEvent>(events.data() + before, events.size() - before));
}

void Simulation::Impl::snapshot(RenderSnapshot& s, const StepContext& ctx) const
{
    s.objects.resize(vesselRender.size());
    if (tissue) {
        const TissueOutput& t = tissue->output().latest();
        for (std::size_t v = 0; v < vesselRender.size(); ++v) {
            RenderObject& o = s.objects[v];
            if (o.surfaces.empty()) {
                o.name = vesselRender[v].name;
                o.kind = vesselRender[v].kind;
                o.surfaces = vesselRender[v].surfaces;
            }
            toFloats(t.positions[v], o.positions);
        }
    }
    s.threads.clear();
    if (suture) {
        const SutureOutput& so = suture->output().latest();
        for (std::size_t p = 0; p < so.pieces.size(); ++p) {
            RenderThread th;
            th.name = p == 0 ? suture->def().name : suture->def().name + "_piece_" + std::to_string(p);
            toFloats(so.pieces[p], th.points);
            th.radius_mm = 0.5 * suture->def().suture.diameter_mm;
            if (p == 0 && so.needlePresent) {
                // Suture's needle arc runs from the tip (angle 0) to the swage; the
                // display's from the swage (angle 0) to the point: turn and mirror.
                const double theta = 2.0 * std::numbers::pi * suture->def().suture.needleArcFraction;
                const Quat flip = Quat(Eigen::AngleAxisd(theta, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()));
                RenderNeedle n;
                n.pose = renderPose(so.needlePose.position, (so.needlePose.orientation * flip).normalized());
                n.curveRadius_mm = needleRadius(suture->def().suture);
                n.arc_rad = theta;
                th.needle = n;
            }
            s.threads.push_back(std::move(th));
        }
    }
    s.instruments.resize(0);
    for (int h = 0; h < kInstrumentCount; ++h) {
        const Hand& hand = hands[h];
        if (!hand.def) continue;
        const InstrumentState& st = ctx.instruments[h];
        const Pose pose = st.present ? st.pose : hand.def->restPose;
        RenderInstrument ri;
        ri.name = hand.def->name;
        ri.kind = hand.def->tool.kind == ToolKind::NeedleHolder ? RenderInstrument::Kind::NeedleHolder : RenderInstrument::Kind::Forceps;
        ri.pose = renderPose(pose.position_mm, (pose.orientation * renderInTool()).normalized());
        ri.jawOpening_rad = (st.present ? st.jaw : 1.0) * hand.def->tool.maxOpening_deg * std::numbers::pi / 180.0;
        ri.parts = parts[h];
        s.instruments.push_back(std::move(ri));
    }
}

LoopStats Simulation::run() { return d->loop->run(); }
SimulationLoop& Simulation::loop() { return *d->loop; }
const SceneDef& Simulation::scene() const { return d->scene; }

std::vector<std::string> Simulation::stageNames() const
{
    std::vector<std::string> names;
    if (d->tissue) names.emplace_back(d->tissue->name());
    if (d->suture) names.emplace_back(d->suture->name());
    if (d->collision) names.emplace_back(d->collision->name());
    return names;
}

const std::vector<SimEvent>& Simulation::events() const { return d->events; }
StitchLog Simulation::Impl::stitchesMeasured() const
{
    StitchLog log = stitches;
    if (!suture || !tissue) return log;
    const std::vector<SutureStage::Pierce> pierces = suture->pierces();
    const TissueOutput& t = tissue->output().latest();
    int k = 0;
    for (const Stitch& st : stitches.stitches()) {
        if (!st.complete) continue;
        const KnotResult r = stitchKnot(st, pierces, suture->suture(), *tissue, ThreadWatchDef{}.knotReach_mm);
        log.setKnot(k, r.label, r.throws, r.loopLength_mm);
        // How far apart the two cut ends are where this stitch joins them.
        const int va = stitches.vesselIndex(st.passes.front().vessel), vb = stitches.vesselIndex(st.passes.back().vessel);
        if (va >= 0 && vb >= 0) {
            const int na = stitches.rimNode(va, st.passes.front().along_mm), nb = stitches.rimNode(vb, st.passes.front().along_mm);
            if (na >= 0 && nb >= 0) log.setEndGap(k, (t.positions[va][na] - t.positions[vb][nb]).norm());
        }
        ++k;
    }
    return log;
}

std::vector<MetricValue> Simulation::metrics() const
{
    std::vector<MetricValue> all = d->metrics.values();
    for (MetricValue& m : d->stitchesMeasured().values(d->time_s)) all.push_back(std::move(m));
    return all;
}

const StitchLog& Simulation::stitchLog() const { return d->stitches; }
std::string Simulation::stateHash() const { return hashHex(d->loop->stateHash()); }
void Simulation::setEventSink(EventSink sink) { d->sink = std::move(sink); }

std::vector<ObjectNodes> Simulation::objectNodes() const
{
    std::vector<ObjectNodes> out;
    if (d->tissue) {
        const TissueOutput& t = d->tissue->output().latest();
        for (int v = 0; v < d->tissue->vesselCount(); ++v) out.push_back({d->tissue->vesselName(v), t.positions[v]});
    }
    if (d->suture) {
        const SutureOutput& s = d->suture->output().latest();
        for (std::size_t p = 0; p < s.pieces.size(); ++p)
            out.push_back({p == 0 ? d->suture->def().name : d->suture->def().name + "_piece_" + std::to_string(p), s.pieces[p]});
    }
    return out;
}

std::vector<std::string> Simulation::invalidReasons() const
{
    std::vector<std::string> reasons;
    bool dropout = false, recovery = false;
    for (const SimEvent& e : d->events) {
        dropout = dropout || e.type == "tracker_dropout";
        recovery = recovery || e.type == "numerical_recovery";
    }
    if (d->lagged || d->loop->stats().lagSteps > 0) reasons.emplace_back("lag");
    if (dropout) reasons.emplace_back("tracker_dropout");
    if (recovery) reasons.emplace_back("numerical_recovery");
    return reasons;
}

bool Simulation::valid() const { return invalidReasons().empty(); }

}  // namespace simcore
