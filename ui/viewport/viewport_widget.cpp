#include "viewport_widget.h"

#include "surface_mesh.h"

#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <Qt3DExtras/QForwardRenderer>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QDirectionalLight>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSettings>

#include <QMatrix4x4>
#include <QVBoxLayout>

#include <cmath>
#include <map>
#include <memory>

namespace ui {

using viewport::SurfaceMesh;

namespace {
// A camera that frames the whole field from above (the microscope looks down −z).
constexpr float kFieldOfViewDeg = 20.f;

struct DrawnObject {
    std::uint64_t topologyRevision = ~std::uint64_t(0);
    std::vector<std::unique_ptr<SurfaceMesh>> surfaces;
};
}  // namespace

struct ViewportWidget::Impl {
    Qt3DExtras::Qt3DWindow* window = nullptr;
    QWidget* container = nullptr;
    Qt3DCore::QEntity* root = nullptr;
    Qt3DRender::QRenderCapture* capture = nullptr;
    std::map<simcore::SurfaceTag, Qt3DExtras::QDiffuseSpecularMaterial*> materials;
    std::map<std::string, DrawnObject> objects;
    Eigen::AlignedBox3d bounds;

    Qt3DExtras::QDiffuseSpecularMaterial* material(simcore::SurfaceTag tag)
    {
        auto& m = materials[tag];
        if (!m) {
            m = new Qt3DExtras::QDiffuseSpecularMaterial(root);
            const QColor c = ViewportWidget::colourFor(tag);
            m->setDiffuse(c);
            m->setAmbient(c.darker(300));
            m->setSpecular(QColor(35, 35, 35));
            m->setShininess(30.f);
        }
        return m;
    }
};

ViewportWidget::ViewportWidget(QWidget* parent) : QWidget(parent), d(std::make_unique<Impl>())
{
    setObjectName(QStringLiteral("viewport"));
    d->window = new Qt3DExtras::Qt3DWindow();
    d->window->defaultFrameGraph()->setClearColor(backgroundColour());
    // The display draws as fast as the screen allows, never waiting on the simulation.
    d->window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::Always);

    d->capture = new Qt3DRender::QRenderCapture();
    d->window->activeFrameGraph()->setParent(d->capture);
    d->window->setActiveFrameGraph(d->capture);

    d->root = new Qt3DCore::QEntity();
    auto* lightEntity = new Qt3DCore::QEntity(d->root);
    auto* light = new Qt3DRender::QDirectionalLight(lightEntity);
    light->setWorldDirection(QVector3D(0.3f, 0.4f, -1.f).normalized());
    light->setIntensity(1.0f);
    lightEntity->addComponent(light);
    d->window->setRootEntity(d->root);

    d->container = QWidget::createWindowContainer(d->window, this);
    d->container->setObjectName(QStringLiteral("viewportContainer"));
    d->container->setMinimumSize(320, 240);
    d->container->setFocusPolicy(Qt::StrongFocus);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(d->container);
    resetView();
}

ViewportWidget::~ViewportWidget()
{
    d->objects.clear();  // entities go before the root they hang from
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

void ViewportWidget::showSnapshot(const simcore::RenderSnapshot& snapshot)
{
    const bool firstContent = d->objects.empty();
    for (const simcore::RenderObject& o : snapshot.objects) {
        DrawnObject& drawn = d->objects[o.name];
        if (drawn.topologyRevision != o.topologyRevision || drawn.surfaces.size() != o.surfaces.size()) {
            drawn.surfaces.clear();
            for (const simcore::RenderSurface& s : o.surfaces) {
                auto mesh = std::make_unique<SurfaceMesh>(d->root, d->material(s.tag));
                mesh->setTopology(s.indices);
                drawn.surfaces.push_back(std::move(mesh));
            }
            drawn.topologyRevision = o.topologyRevision;
        }
        for (auto& s : drawn.surfaces) s->setPositions(o.positions);
        for (std::size_t i = 0; i + 2 < o.positions.size(); i += 3)
            d->bounds.extend(Eigen::Vector3d(o.positions[i], o.positions[i + 1], o.positions[i + 2]));
    }
    if (firstContent) resetView();
}

void ViewportWidget::resetView()
{
    Qt3DRender::QCamera* cam = d->window->camera();
    const float aspect = d->container->height() > 0 ? float(d->container->width()) / float(d->container->height()) : 4.f / 3.f;
    cam->lens()->setPerspectiveProjection(kFieldOfViewDeg, aspect, 1.f, 2000.f);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius = 5.0;
    if (!d->bounds.isEmpty()) {
        centre = d->bounds.center();
        radius = std::max(0.5 * d->bounds.diagonal().norm(), 0.5);
    }
    const double halfFov = 0.5 * kFieldOfViewDeg * M_PI / 180.0;
    const double distance = 1.15 * radius / std::sin(halfFov) / std::min<double>(1.0, aspect);
    cam->setUpVector(QVector3D(0, 1, 0));
    cam->setViewCenter(QVector3D(float(centre.x()), float(centre.y()), float(centre.z())));
    cam->setPosition(QVector3D(float(centre.x()), float(centre.y()), float(centre.z() + distance)));
}

QPointF ViewportWidget::projectToPixel(const simcore::Vec3& p) const
{
    Qt3DRender::QCamera* cam = d->window->camera();
    const QMatrix4x4 m = cam->projectionMatrix() * cam->viewMatrix();
    const QVector4D clip = m * QVector4D(float(p.x()), float(p.y()), float(p.z()), 1.f);
    const QVector3D ndc = clip.toVector3DAffine();
    const qreal dpr = d->window->devicePixelRatio();
    const qreal w = d->window->width() * dpr, h = d->window->height() * dpr;
    return {(ndc.x() + 1.0) * 0.5 * w, (1.0 - ndc.y()) * 0.5 * h};
}

void ViewportWidget::requestCapture()
{
    Qt3DRender::QRenderCaptureReply* reply = d->capture->requestCapture();
    connect(reply, &Qt3DRender::QRenderCaptureReply::completed, this, [this, reply] {
        emit captured(reply->image());
        reply->deleteLater();
    });
}

void ViewportWidget::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    Qt3DRender::QCamera* cam = d->window->camera();
    if (d->container->height() > 0)
        cam->lens()->setAspectRatio(float(d->container->width()) / float(d->container->height()));
}

}  // namespace ui
