#include "viewport_widget.h"

#include "instrument_input.h"
#include "scene_effect.h"
#include "shadow_cap.h"
#include "snapshot_source.h"
#include "stereo_frame_graph.h"
#include "surface_mesh.h"
#include "tube_geometry.h"
#include "vessel_lod.h"

#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DLogic/QFrameAction>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraLens>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSettings>

#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QQuaternion>
#include <QSurfaceFormat>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <cmath>
#include <map>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <memory>
#include <tuple>

namespace ui {

using viewport::SurfaceMesh;

namespace {

// The thread is 0.02 mm thick: 2 px at the strongest magnification (x25, 720 px
// high). Four sides look round at that size; six cost half as many triangles again.
constexpr int kThreadSides = 4;
// Thread vertices closer than this to the chord that skips them are not drawn
// (0.3 px at x25), fraction of the thread's radius.
constexpr float kThreadTolerance = 0.25f;
constexpr int kThreadMaxSpan = 16;
constexpr int kNeedleSegments = 24;
constexpr float kBackgroundDepth_mm = 1.0f;  // below the lowest vessel point
const QVector3D kTowardsLight = QVector3D(-0.3f, -0.4f, 1.f).normalized();
constexpr float kLightDistance_mm = 200.f;  // the shadow map's camera from the field's centre

QMatrix4x4 poseMatrix(const simcore::RenderPose& pose)
{
    QMatrix4x4 m;
    m.translate(float(pose.position_mm[0]), float(pose.position_mm[1]), float(pose.position_mm[2]));
    m.rotate(QQuaternion(float(pose.orientation_wxyz[0]), float(pose.orientation_wxyz[1]), float(pose.orientation_wxyz[2]),
                         float(pose.orientation_wxyz[3]))
                 .normalized());
    return m;
}

QColor toColour(const simcore::RenderColour& c) { return QColor::fromRgbF(c[0], c[1], c[2]); }

struct DrawnObject {
    std::uint64_t topologyRevision = ~std::uint64_t(0);
    std::optional<simcore::RenderColour> colour;
    std::vector<std::unique_ptr<SurfaceMesh>> surfaces;
    std::vector<std::unique_ptr<SurfaceMesh>> shadowCaps;  // over the open ends, shadow only
    // A vessel builder's tube is drawn from a subset of its rings, its lumen only as
    // deep as the eyes see into the open ends (vessel_lod.h); other meshes as given.
    std::optional<viewport::RingPlan> plan;
    viewport::LumenCut cut;
    SurfaceMesh* lumen = nullptr;  // in surfaces
    std::unique_ptr<SurfaceMesh> plugs;
};

struct DrawnThread {
    std::unique_ptr<SurfaceMesh> tube;
    std::size_t pointCount = 0;
    std::vector<float> points;
    std::unique_ptr<SurfaceMesh> needle;
    Qt3DCore::QTransform* needlePose = nullptr;
    simcore::RenderNeedle needleShape;
};

struct DrawnPart {
    std::unique_ptr<SurfaceMesh> mesh;
    Qt3DCore::QTransform* hinge = nullptr;  // jaws only
    simcore::RenderPart def;
};

struct DrawnInstrument {
    Qt3DCore::QEntity* entity = nullptr;
    Qt3DCore::QTransform* pose = nullptr;
    std::uint64_t partsRevision = ~std::uint64_t(0);
    std::vector<DrawnPart> parts;
    DrawnInstrument() = default;
    DrawnInstrument(const DrawnInstrument&) = delete;
    DrawnInstrument& operator=(const DrawnInstrument&) = delete;
    ~DrawnInstrument()
    {
        parts.clear();  // their entities hang from `entity`
        delete entity;
    }
};

}  // namespace

struct ViewportWidget::Impl {
    Qt3DExtras::Qt3DWindow* window = nullptr;
    QWidget* container = nullptr;
    Qt3DCore::QEntity* root = nullptr;
    viewport::EyeCameras cameras;
    std::unique_ptr<viewport::StereoFrameGraph> graph;
    // Lighting is the same in all; they differ in the planar shadow they cast and in
    // their part in the shadow map (the instruments cast into it, the rest receive).
    viewport::SceneEffect* instrumentEffect = nullptr;  // closed; the map's only casters
    viewport::SceneEffect* effect = nullptr;            // needle, thread, outer wall: closed or thin
    viewport::SceneEffect* innerEffect = nullptr;       // lumen, cut and clamped ends: inside the wall's shadow
    // The caps that close the outer wall's open ends for its shadow: no shading.
    viewport::SceneEffect* capEffect = nullptr;
    Qt3DRender::QMaterial* capMaterial = nullptr;
    std::map<std::tuple<viewport::SceneEffect*, QRgb, bool>, Qt3DRender::QMaterial*> materials;
    std::map<std::string, DrawnObject> objects;
    std::map<std::string, DrawnThread> threads;
    std::map<std::string, std::unique_ptr<DrawnInstrument>> instruments;
    // The mat: not geometry but the clear colour, with planar shadows on its plane.
    float matZ = 0.f;
    Eigen::AlignedBox3d bounds;  // of the vessels: what the default view frames
    MicroscopeCamera camera;
    std::optional<MicroscopeView> defaultView;
    InstrumentInput* input = nullptr;
    SnapshotSource* source = nullptr;
    simcore::RenderSnapshot shown;
    std::uint64_t lastCountedId = 0;
    bool pendingFresh = false;
    FrameStats stats;
    QElapsedTimer clock;
    QPoint lastMouse;
    Qt::MouseButtons dragButtons;

    bool viewMoved = false;  // since the lumens were last cut
    bool reduced = qEnvironmentVariable("MICROSIM_VIEWPORT_LOD") != QLatin1String("0");

    std::vector<Eigen::Vector3f> eyes() const
    {
        std::vector<Eigen::Vector3f> out;
        for (Eye e : {Eye::Centre, Eye::Left, Eye::Right}) {
            const QVector3D p = camera.eyePosition(e);
            out.emplace_back(p.x(), p.y(), p.z());
        }
        return out;
    }

    // Re-cuts the drawn lumen for the current eyes and node positions; uploads only
    // when the cut moved by a band.
    void cutLumen(DrawnObject& drawn, const std::vector<float>& positions, bool force = false)
    {
        if (!drawn.plan || !drawn.lumen) return;
        const viewport::LumenCut cut = viewport::lumenCut(positions, *drawn.plan, eyes());
        if (!force && cut == drawn.cut) return;
        drawn.cut = cut;
        drawn.lumen->setTopology(viewport::lumenTriangles(*drawn.plan, cut));
        const std::vector<std::uint32_t> plugs = viewport::lumenPlugs(*drawn.plan, cut);
        drawn.plugs->entity()->setEnabled(!plugs.empty());
        if (!plugs.empty()) drawn.plugs->setTopology(plugs);
        drawn.lumen->setPositions(positions);
        if (!plugs.empty()) drawn.plugs->setPositions(positions);
    }

    Qt3DRender::QMaterial* material(const QColor& c) { return material(effect, c, true); }
    Qt3DRender::QMaterial* material(viewport::SceneEffect* e, const QColor& c, bool lampLit)
    {
        auto& m = materials[{e, c.rgb(), lampLit}];
        if (!m) m = e->createMaterial(c, lampLit ? 1.f : 0.f, root);
        return m;
    }
    Qt3DRender::QMaterial* vesselMaterial(simcore::SurfaceTag tag, const std::optional<simcore::RenderColour>& colour)
    {
        const bool outer = tag == simcore::SurfaceTag::Outer;
        return material(outer ? effect : innerEffect, surfaceColour(tag, colour), tag != simcore::SurfaceTag::Lumen);
    }

    QColor surfaceColour(simcore::SurfaceTag tag, const std::optional<simcore::RenderColour>& override) const
    {
        if (!override) return ViewportWidget::colourFor(tag);
        const QColor base = toColour(*override);
        switch (tag) {
        case simcore::SurfaceTag::Lumen: return base.darker(150);
        case simcore::SurfaceTag::CutEnd: return base.lighter(125);
        default: return base;
        }
    }

    float aspect(Eye) const
    {
        const qreal w = std::max(1, window->width()), h = std::max(1, window->height());
        const StereoMode m = graph->mode();
        const bool halves = m == StereoMode::SideBySide || m == StereoMode::CrossEyed;
        return float((halves ? 0.5 * w : w) / h);
    }
};

ViewportWidget::ViewportWidget(QWidget* parent) : QWidget(parent), d(std::make_unique<Impl>())
{
    setObjectName(QStringLiteral("viewport"));
#if defined(__GLIBC__)
    // Qt3D and Mesa allocate and free a few MB per frame (render views, command
    // lists, buffer copies). With glibc's adaptive thresholds the heap top is trimmed
    // and grown again every frame, and each regrown page faults in zeroed: about a
    // quarter of the process's CPU per frame on end-to-end-1mm (measured, see
    // docs/viewport.md). Keep freed memory in the heap instead. Process-wide, set
    // once; MICROSIM_VIEWPORT_MALLOC=0 leaves glibc's defaults (for comparison).
    if (static bool tuned = false; !tuned && qEnvironmentVariable("MICROSIM_VIEWPORT_MALLOC") != QLatin1String("0")) {
        mallopt(M_MMAP_THRESHOLD, 16 * 1024 * 1024);
        mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
        mallopt(M_TOP_PAD, 16 * 1024 * 1024);
        tuned = true;
    }
#endif
    // The shading effect is GLSL 3.30 for Qt3D's OpenGL renderer (see scene_effect.h).
    qputenv("QT3D_RENDERER", "opengl");
    d->window = new Qt3DExtras::Qt3DWindow(nullptr, Qt3DRender::API::OpenGL);
    {
        // Qt3DWindow asks for 4x multisampling; a software rasteriser pays for every
        // sample of every clear, depth test and resolve. It also makes its format the
        // application's default, and Qt3D's renderer creates its OpenGL context from
        // the default: with the window's format alone the context, and with it Mesa's
        // drawable, stayed 4x, and every frame ended in a full-screen resolve (four
        // texel fetches per pixel, a third of a mono frame's CPU; measured). Both go.
        QSurfaceFormat f = d->window->requestedFormat();
        f.setSamples(qEnvironmentVariableIntValue("MICROSIM_VIEWPORT_SAMPLES"));
        d->window->setFormat(f);
        QSurfaceFormat::setDefaultFormat(f);
    }
    // The display draws as fast as the screen allows, never waiting on the simulation.
    d->window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::Always);

    d->root = new Qt3DCore::QEntity();
    for (Qt3DRender::QCamera** cam : {&d->cameras.centre, &d->cameras.left, &d->cameras.right, &d->cameras.light})
        *cam = new Qt3DRender::QCamera(d->root);
    // MICROSIM_VIEWPORT_SHADOWMAP=0: no shadow map, only the planar shadows (comparisons).
    d->graph = std::make_unique<viewport::StereoFrameGraph>(
        d->window, d->cameras, backgroundColour(), d->root,
        qEnvironmentVariable("MICROSIM_VIEWPORT_SHADOWMAP") != QLatin1String("0"));
    using Role = viewport::SceneEffect::MapRole;
    const Role receiver{false, d->graph->shadowMap()};
    d->instrumentEffect = new viewport::SceneEffect(viewport::SceneEffect::Shadow::ClosedSurface, d->root, true, Role{true, nullptr});
    d->effect = new viewport::SceneEffect(viewport::SceneEffect::Shadow::ClosedSurface, d->root, true, receiver);
    d->innerEffect = new viewport::SceneEffect(viewport::SceneEffect::Shadow::None, d->root, true, receiver);
    d->capEffect = new viewport::SceneEffect(viewport::SceneEffect::Shadow::ClosedSurface, d->root, false);
    d->capMaterial = d->capEffect->createMaterial(Qt::black, 0.f, d->root);
    d->window->setActiveFrameGraph(d->graph->root());

    auto* frame = new Qt3DLogic::QFrameAction(d->root);
    d->root->addComponent(frame);
    connect(frame, &Qt3DLogic::QFrameAction::triggered, this, [this](float) { onFrame(); });

    d->window->setRootEntity(d->root);

    d->container = QWidget::createWindowContainer(d->window, this);
    d->container->setObjectName(QStringLiteral("viewportContainer"));
    d->container->setMinimumSize(320, 240);
    d->container->setFocusPolicy(Qt::StrongFocus);
    d->window->installEventFilter(this);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(d->container);

    d->input = new InstrumentInput(this);
    d->clock.start();
    resetView();
}

ViewportWidget::~ViewportWidget()
{
    // Entities go before the root they hang from.
    d->instruments.clear();
    d->threads.clear();
    d->objects.clear();
}

QColor ViewportWidget::colourFor(simcore::SurfaceTag tag)
{
    switch (tag) {
    case simcore::SurfaceTag::Outer: return QColor(205, 92, 84);     // adventitia: pink-red
    case simcore::SurfaceTag::Lumen: return QColor(150, 40, 45);     // intima: darker
    case simcore::SurfaceTag::CutEnd: return QColor(230, 170, 150);  // cut media: pale, shows the wall
    case simcore::SurfaceTag::ClampedEnd: return QColor(120, 120, 125);
    }
    return QColor(Qt::magenta);
}

// The blue-green of a surgical background mat: contrasts with tissue colours.
QColor ViewportWidget::backgroundColour() { return QColor(38, 92, 102); }
// Blue-black 10-0 nylon.
QColor ViewportWidget::threadColour() { return QColor(25, 30, 60); }

QVector3D ViewportWidget::towardsLight() { return kTowardsLight; }
double ViewportWidget::backgroundZ() const { return double(d->matZ); }

void ViewportWidget::showSnapshot(const simcore::RenderSnapshot& snapshot)
{
    const bool firstContent = d->bounds.isEmpty();
    double lowest = 0.0;  // of the vessels: the mat lies below it
    for (const simcore::RenderObject& o : snapshot.objects) {
        DrawnObject& drawn = d->objects[o.name];
        if (drawn.topologyRevision != o.topologyRevision || drawn.surfaces.size() != o.surfaces.size() ||
            drawn.colour != o.colour) {
            drawn.surfaces.clear();
            drawn.shadowCaps.clear();
            drawn.lumen = nullptr;
            drawn.plugs.reset();
            drawn.plan.reset();
            if (d->reduced && viewport::isRingTube(o)) drawn.plan = viewport::planRings(o);
            for (const simcore::RenderSurface& s : o.surfaces) {
                auto mesh = std::make_unique<SurfaceMesh>(d->root, d->vesselMaterial(s.tag, o.colour));
                if (drawn.plan && s.tag == simcore::SurfaceTag::Outer)
                    mesh->setTopology(viewport::hullBands(*drawn.plan, 0, 0, int(drawn.plan->drawn.size()) - 1));
                else if (drawn.plan && s.tag == simcore::SurfaceTag::Lumen)
                    drawn.lumen = mesh.get();  // cut below
                else
                    mesh->setTopology(s.indices);
                drawn.surfaces.push_back(std::move(mesh));
                if (s.tag != simcore::SurfaceTag::CutEnd && s.tag != simcore::SurfaceTag::ClampedEnd) continue;
                const std::vector<std::uint32_t> caps = viewport::boundaryCaps(s.indices);
                if (caps.empty()) continue;
                auto cap = std::make_unique<SurfaceMesh>(d->root, d->capMaterial);
                cap->setTopology(caps);
                drawn.shadowCaps.push_back(std::move(cap));
            }
            if (drawn.lumen) {
                drawn.plugs = std::make_unique<SurfaceMesh>(d->root, d->vesselMaterial(simcore::SurfaceTag::Lumen, o.colour));
                d->cutLumen(drawn, o.positions, true);
            }
            drawn.topologyRevision = o.topologyRevision;
            drawn.colour = o.colour;
        } else {
            d->cutLumen(drawn, o.positions);
        }
        for (auto& s : drawn.surfaces) s->setPositions(o.positions);
        if (drawn.plugs && drawn.plugs->entity()->isEnabled()) drawn.plugs->setPositions(o.positions);
        for (auto& s : drawn.shadowCaps) s->setPositions(o.positions);
        if (firstContent)
            for (std::size_t i = 0; i + 2 < o.positions.size(); i += 3) {
                d->bounds.extend(Eigen::Vector3d(o.positions[i], o.positions[i + 1], o.positions[i + 2]));
                lowest = std::min(lowest, double(o.positions[i + 2]));
            }
    }
    for (auto it = d->objects.begin(); it != d->objects.end();) {
        const bool present = std::any_of(snapshot.objects.begin(), snapshot.objects.end(),
                                         [&](const simcore::RenderObject& o) { return o.name == it->first; });
        it = present ? std::next(it) : d->objects.erase(it);
    }

    for (const simcore::RenderThread& t : snapshot.threads) {
        DrawnThread& drawn = d->threads[t.name];
        if (!drawn.tube) drawn.tube = std::make_unique<SurfaceMesh>(d->root, d->material(t.colour ? toColour(*t.colour) : threadColour()));
        if (t.points != drawn.points) {
            const std::vector<float> line =
                viewport::simplifyPolyline(t.points, kThreadTolerance * float(t.radius_mm), kThreadMaxSpan);
            const viewport::TubeGeometry g = viewport::buildTube(line, float(t.radius_mm), kThreadSides);
            if (line.size() / 3 != drawn.pointCount) drawn.tube->setTopology(g.indices);
            drawn.tube->setPositions(g.positions);
            drawn.pointCount = line.size() / 3;
            drawn.points = t.points;
        }
        if (t.needle) {
            const simcore::RenderNeedle& nd = *t.needle;
            const bool reshape = !drawn.needle || nd.curveRadius_mm != drawn.needleShape.curveRadius_mm ||
                                 nd.arc_rad != drawn.needleShape.arc_rad || nd.wireRadius_mm != drawn.needleShape.wireRadius_mm;
            if (reshape) {
                drawn.needle = std::make_unique<SurfaceMesh>(d->root, d->material(QColor(200, 200, 210)));
                const viewport::TubeGeometry g = viewport::buildTube(
                    viewport::arcPoints(nd.curveRadius_mm, nd.arc_rad, kNeedleSegments), float(nd.wireRadius_mm), 8);
                drawn.needle->setTopology(g.indices);
                drawn.needle->setPositions(g.positions);
                drawn.needlePose = new Qt3DCore::QTransform(drawn.needle->entity());
                drawn.needle->entity()->addComponent(drawn.needlePose);
                drawn.needleShape = nd;
            }
            drawn.needlePose->setMatrix(poseMatrix(nd.pose));
        } else {
            drawn.needle.reset();
            drawn.needlePose = nullptr;
        }
    }
    for (auto it = d->threads.begin(); it != d->threads.end();) {
        const bool present = std::any_of(snapshot.threads.begin(), snapshot.threads.end(),
                                         [&](const simcore::RenderThread& t) { return t.name == it->first; });
        it = present ? std::next(it) : d->threads.erase(it);
    }

    for (const simcore::RenderInstrument& in : snapshot.instruments) {
        auto& slot = d->instruments[in.name];
        if (!slot || slot->partsRevision != in.partsRevision || slot->parts.size() != in.parts.size()) {
            slot = std::make_unique<DrawnInstrument>();
            slot->entity = new Qt3DCore::QEntity(d->root);
            slot->pose = new Qt3DCore::QTransform(slot->entity);
            slot->entity->addComponent(slot->pose);
            const QColor c = in.colour ? toColour(*in.colour) : QColor(180, 182, 190);
            for (const simcore::RenderPart& p : in.parts) {
                DrawnPart part;
                part.def = p;
                part.mesh = std::make_unique<SurfaceMesh>(slot->entity, d->material(d->instrumentEffect, c, true));
                part.mesh->setTopology(p.indices);
                part.mesh->setPositions(p.positions);
                if (p.role == simcore::RenderPart::Role::Jaw) {
                    part.hinge = new Qt3DCore::QTransform(part.mesh->entity());
                    part.mesh->entity()->addComponent(part.hinge);
                }
                slot->parts.push_back(std::move(part));
            }
            slot->partsRevision = in.partsRevision;
        }
        slot->pose->setMatrix(poseMatrix(in.pose));
        for (DrawnPart& p : slot->parts) {
            if (!p.hinge) continue;
            const QVector3D h(float(p.def.hinge_mm[0]), float(p.def.hinge_mm[1]), float(p.def.hinge_mm[2]));
            const QVector3D axis(float(p.def.hingeAxis[0]), float(p.def.hingeAxis[1]), float(p.def.hingeAxis[2]));
            QMatrix4x4 m;
            m.translate(h);
            m.rotate(float(qRadiansToDegrees(0.5 * p.def.openingSign * in.jawOpening_rad)), axis);
            m.translate(-h);
            p.hinge->setMatrix(m);
        }
    }
    for (auto it = d->instruments.begin(); it != d->instruments.end();) {
        const bool present = std::any_of(snapshot.instruments.begin(), snapshot.instruments.end(),
                                         [&](const simcore::RenderInstrument& i) { return i.name == it->first; });
        it = present ? std::next(it) : d->instruments.erase(it);
    }

    if (firstContent)  // the default view frames the instruments' tips too
        for (const simcore::RenderInstrument& in : snapshot.instruments)
            d->bounds.extend(Eigen::Vector3d(in.pose.position_mm[0], in.pose.position_mm[1], in.pose.position_mm[2]));
    if (&snapshot != &d->shown) d->shown = snapshot;
    if (snapshot.id != d->lastCountedId || firstContent) d->pendingFresh = true;
    if (firstContent && !d->bounds.isEmpty()) {
        d->matZ = float(lowest) - kBackgroundDepth_mm;
        resetView();
    }
}

void ViewportWidget::setSnapshotSource(SnapshotSource* source) { d->source = source; }

void ViewportWidget::setReducedVesselMesh(bool reduced)
{
    if (reduced == d->reduced) return;
    d->reduced = reduced;
    for (auto& [name, drawn] : d->objects) drawn.topologyRevision = ~std::uint64_t(0);  // rebuilt below
    showSnapshot(d->shown);
}

bool ViewportWidget::reducedVesselMesh() const { return d->reduced; }

int ViewportWidget::vesselTriangleCount() const
{
    int n = 0;
    for (const auto& [name, drawn] : d->objects) {
        for (const auto& s : drawn.surfaces) n += s->triangleCount();
        if (drawn.plugs && drawn.plugs->entity()->isEnabled()) n += drawn.plugs->triangleCount();
    }
    return n;
}
const simcore::RenderSnapshot& ViewportWidget::shownSnapshot() const { return d->shown; }

void ViewportWidget::onFrame()
{
    bool shownNew = false;
    if (d->source && d->source->newestId() != d->shown.id) {
        if (d->source->newest(d->shown)) {
            showSnapshot(d->shown);
            shownNew = true;
        }
    }
    if (d->viewMoved && !shownNew)  // the camera moved over a still scene: what the eyes see into changed
        for (const simcore::RenderObject& o : d->shown.objects)
            if (auto it = d->objects.find(o.name); it != d->objects.end()) d->cutLumen(it->second, o.positions);
    d->viewMoved = false;
    const bool fresh = d->pendingFresh;
    d->pendingFresh = false;
    d->lastCountedId = d->shown.id;
    d->stats.frame(double(d->clock.nsecsElapsed()) * 1e-9, fresh);
    emit frameDisplayed(fresh);
}

void ViewportWidget::setView(const MicroscopeView& view)
{
    d->camera.view = view;
    d->camera.setMagnification(view.magnification);
    updateCameras();
}

MicroscopeView ViewportWidget::view() const { return d->camera.view; }
void ViewportWidget::setDefaultView(const std::optional<MicroscopeView>& view) { d->defaultView = view; }

void ViewportWidget::resetView()
{
    if (d->defaultView) {
        setView(*d->defaultView);
        return;
    }
    MicroscopeView v;
    if (!d->bounds.isEmpty()) {
        const Eigen::Vector3d c = d->bounds.center(), e = d->bounds.sizes();
        v.focus_mm = QVector3D(float(c.x()), float(c.y()), float(d->bounds.max().z()));
        const float aspect = std::max(0.1f, d->aspect(Eye::Centre));
        const double shortSide = std::max(e.x() / std::max(1.0, double(aspect)), e.y()) * 1.25;
        v.magnification = MicroscopeCamera::kFieldAtUnitMagnification_mm / std::max(shortSide, 1e-3);
    }
    setView(v);
}

void ViewportWidget::setMagnification(double m)
{
    d->camera.setMagnification(m);
    updateCameras();
}

void ViewportWidget::orbit(double dAzimuth_deg, double dElevation_deg)
{
    d->camera.orbit(dAzimuth_deg, dElevation_deg);
    updateCameras();
}

void ViewportWidget::setStereoMode(StereoMode mode)
{
    if (mode == StereoMode::QuadBuffer) {
        emit stereoFallback(stereoBuffersAvailable()
                                ? tr("Quad-buffer stereo is not supported by this renderer; showing mono.")
                                : tr("This display offers no stereo buffers; showing mono."));
        mode = StereoMode::Mono;
    }
    if (mode != d->graph->mode()) d->graph->setMode(mode);
    updateCameras();
}

StereoMode ViewportWidget::stereoMode() const { return d->graph->mode(); }

void ViewportWidget::setEyeSeparation(double mm)
{
    d->camera.stereo.eyeSeparation_mm = std::max(0.0, mm);
    updateCameras();
}

void ViewportWidget::setConvergenceDistance(double mm)
{
    d->camera.stereo.convergence_mm = std::max(1.0, mm);
    updateCameras();
}

StereoGeometry ViewportWidget::stereoGeometry() const { return d->camera.stereo; }

bool ViewportWidget::stereoBuffersAvailable()
{
    QSurfaceFormat f = QSurfaceFormat::defaultFormat();
    f.setStereo(true);
    QOpenGLContext ctx;
    ctx.setFormat(f);
    return ctx.create() && ctx.format().stereo();
}

void ViewportWidget::updateCameras()
{
    const MicroscopeCamera& mc = d->camera;
    for (auto [cam, eye] : {std::pair{d->cameras.centre, Eye::Centre}, std::pair{d->cameras.left, Eye::Left},
                            std::pair{d->cameras.right, Eye::Right}}) {
        const QVector3D pos = mc.eyePosition(eye);
        cam->setPosition(pos);
        cam->setViewCenter(pos + mc.forward() * float(MicroscopeCamera::kWorkingDistance_mm));
        cam->setUpVector(mc.up());
        cam->lens()->setProjectionMatrix(mc.projectionMatrix(eye, d->aspect(eye)));
    }
    // The mat is a flat plane under a directional lamp, seen along the microscope's
    // axis: one colour, the clear colour; its shadows are the casters flattened onto it.
    const QVector3D up(0, 0, 1), towardsEye = -mc.forward();
    d->graph->setClearColour(viewport::SceneEffect::shade(backgroundColour(), up, towardsEye, kTowardsLight, 1.f));
    const QColor shadow =
        viewport::SceneEffect::shade(backgroundColour(), up, towardsEye, kTowardsLight, viewport::SceneEffect::kShadowLamp);
    for (viewport::SceneEffect* e : {d->instrumentEffect, d->effect, d->innerEffect, d->capEffect}) {
        e->setLight(kTowardsLight);
        e->setShadowPlane(d->matZ, shadow);
    }
    // The shadow map's camera: orthographic along the lamp over the vessels' bounds
    // (with the instruments' tips), so every receiver lies inside its field; casters
    // up to kLightDistance_mm above the field's centre along the lamp are seen.
    {
        const Eigen::Vector3d c = d->bounds.isEmpty() ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(d->bounds.center());
        const double half = d->bounds.isEmpty() ? 15.0 : 0.5 * d->bounds.diagonal().norm() + 2.0;
        const QVector3D centre(float(c.x()), float(c.y()), float(c.z()));
        const QVector3D pos = centre + kTowardsLight * kLightDistance_mm;
        const QVector3D lightUp(0, 1, 0);
        QMatrix4x4 view, proj;
        view.lookAt(pos, centre, lightUp);
        proj.ortho(-float(half), float(half), -float(half), float(half), 1.f, kLightDistance_mm + float(half) + 10.f);
        d->cameras.light->setPosition(pos);
        d->cameras.light->setViewCenter(centre);
        d->cameras.light->setUpVector(lightUp);
        d->cameras.light->lens()->setProjectionMatrix(proj);
        for (viewport::SceneEffect* e : {d->effect, d->innerEffect}) e->setLightViewProjection(proj * view);
    }
    d->input->setViewAxes(mc.right(), mc.up(), mc.forward());
    d->viewMoved = true;
    emit viewChanged();
}

QPointF ViewportWidget::projectToPixel(const simcore::Vec3& p, Eye eye) const
{
    const StereoMode mode = d->graph->mode();
    if (mode == StereoMode::Mono || mode == StereoMode::QuadBuffer) eye = Eye::Centre;
    else if (eye == Eye::Centre) eye = Eye::Left;
    const QMatrix4x4 m = d->camera.projectionMatrix(eye, d->aspect(eye)) * d->camera.viewMatrix(eye);
    const QVector3D ndc = (m * QVector4D(float(p.x()), float(p.y()), float(p.z()), 1.f)).toVector3DAffine();
    const qreal dpr = d->window->devicePixelRatio();
    const qreal w = d->window->width() * dpr, h = d->window->height() * dpr;
    const bool halves = mode == StereoMode::SideBySide || mode == StereoMode::CrossEyed;
    if (!halves) return {(ndc.x() + 1.0) * 0.5 * w, (1.0 - ndc.y()) * 0.5 * h};
    const bool leftHalf = (eye == Eye::Left) == (mode == StereoMode::SideBySide);
    return {(ndc.x() + 1.0) * 0.25 * w + (leftHalf ? 0.0 : 0.5 * w), (1.0 - ndc.y()) * 0.5 * h};
}

void ViewportWidget::requestCapture()
{
    Qt3DRender::QRenderCaptureReply* reply = d->graph->capture()->requestCapture();
    connect(reply, &Qt3DRender::QRenderCaptureReply::completed, this, [this, reply] {
        emit captured(reply->image());
        reply->deleteLater();
    });
}

InstrumentInput* ViewportWidget::instrumentInput() const { return d->input; }
FpsReport ViewportWidget::fpsReport() const { return d->stats.report(); }
double ViewportWidget::displayFps() const { return d->stats.displayFps(); }
double ViewportWidget::snapshotFps() const { return d->stats.snapshotFps(); }
void ViewportWidget::resetFrameStats() { d->stats.reset(); }

int ViewportWidget::sceneNodeCount() const
{
    return int(d->root->findChildren<Qt3DCore::QNode*>().size() + d->graph->root()->findChildren<Qt3DCore::QNode*>().size());
}

void ViewportWidget::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    updateCameras();
}

bool ViewportWidget::eventFilter(QObject* watched, QEvent* event)
{
    if (watched != d->window) return QWidget::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::Resize: updateCameras(); break;
    case QEvent::KeyPress: {
        const auto* k = static_cast<QKeyEvent*>(event);
        switch (k->key()) {
        case Qt::Key_R: resetView(); return true;
        case Qt::Key_Plus:
        case Qt::Key_Equal: setMagnification(d->camera.view.magnification * 1.1); return true;
        case Qt::Key_Minus: setMagnification(d->camera.view.magnification / 1.1); return true;
        case Qt::Key_F1:
        case Qt::Key_H: emit helpToggled(); return true;
        default: return d->input->handleKey(*k);
        }
    }
    case QEvent::MouseButtonPress: {
        const auto* m = static_cast<QMouseEvent*>(event);
        d->lastMouse = m->position().toPoint();
        d->dragButtons = m->buttons();
        return true;
    }
    case QEvent::MouseButtonRelease: d->dragButtons = static_cast<QMouseEvent*>(event)->buttons(); return true;
    case QEvent::MouseMove: {
        const auto* m = static_cast<QMouseEvent*>(event);
        const QPoint delta = m->position().toPoint() - d->lastMouse;
        d->lastMouse = m->position().toPoint();
        const double pixels = std::max(1, std::min(d->window->width(), d->window->height()));
        if (m->buttons() & Qt::LeftButton) {
            d->input->drag(delta.x(), delta.y(), d->camera.fieldOfView_mm() / pixels, m->modifiers() & Qt::ControlModifier);
        } else if (m->buttons() & Qt::RightButton) {
            orbit(-0.4 * delta.x(), 0.4 * delta.y());
        } else if (m->buttons() & Qt::MiddleButton) {
            d->camera.panByField(-delta.x() / pixels, delta.y() / pixels);
            updateCameras();
        }
        return true;
    }
    case QEvent::Wheel: {
        const auto* w = static_cast<QWheelEvent*>(event);
        setMagnification(d->camera.view.magnification * std::pow(1.1, w->angleDelta().y() / 120.0));
        return true;
    }
    default: break;
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace ui
