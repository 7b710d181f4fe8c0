#include "stereo_frame_graph.h"

#include "scene_effect.h"

#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QFilterKey>
#include <Qt3DRender/QNoDraw>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderPassFilter>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QRenderTarget>
#include <Qt3DRender/QRenderTargetOutput>
#include <Qt3DRender/QRenderTargetSelector>
#include <Qt3DRender/QTechniqueFilter>
#include <Qt3DRender/QTexture>
#include <Qt3DRender/QViewport>

namespace ui::viewport {

namespace {

// The window's depth buffer is 24-bit depth + 8-bit stencil in one word. Nothing
// uses the stencil, but clearing the depth alone makes llvmpipe keep the stencil
// byte of every pixel (a read-modify-write loop: a quarter of a mono frame's CPU,
// measured); clearing both is one plain fill of the words.
constexpr auto kDepthClear = Qt3DRender::QClearBuffers::DepthStencilBuffer;

Qt3DRender::QFrameGraphNode* passFilter(const QString& pass, Qt3DRender::QFrameGraphNode* parent)
{
    auto* f = new Qt3DRender::QRenderPassFilter(parent);
    auto* key = new Qt3DRender::QFilterKey(f);
    key->setName(QStringLiteral("pass"));
    key->setValue(pass);
    f->addMatch(key);
    return f;
}

// viewport rect -> [depth clear] -> camera -> pass filter
void eyeBranch(Qt3DRender::QFrameGraphNode* parent, const QRectF& rect, Qt3DRender::QCamera* camera, const QString& pass,
               bool clearDepth)
{
    auto* vp = new Qt3DRender::QViewport(parent);
    vp->setNormalizedRect(rect);
    Qt3DRender::QFrameGraphNode* at = vp;
    if (clearDepth) {
        auto* clear = new Qt3DRender::QClearBuffers(at);
        clear->setBuffers(kDepthClear);
        at = clear;
    }
    auto* sel = new Qt3DRender::QCameraSelector(at);
    sel->setCamera(camera);
    passFilter(pass, sel);
}

}  // namespace

StereoFrameGraph::StereoFrameGraph(QObject* surface, const EyeCameras& cameras, const QColor& clearColour,
                                   Qt3DCore::QNode* sceneRoot, bool withShadowMap)
    : cameras_(cameras)
{
    auto* surfaceSel = new Qt3DRender::QRenderSurfaceSelector();
    surfaceSel->setSurface(surface);
    root_ = surfaceSel;
    // Only our own technique (renderingStyle = forward) is drawn.
    auto* techniques = new Qt3DRender::QTechniqueFilter(surfaceSel);
    auto* forward = new Qt3DRender::QFilterKey(techniques);
    forward->setName(QStringLiteral("renderingStyle"));
    forward->setValue(QStringLiteral("forward"));
    techniques->addMatch(forward);

    // 0. The shadow map: the casters' depth from the light, into a comparison texture
    // (a fetch is one texel comparison: nearest filtering; linear's four comparisons
    // cost llvmpipe about 3 ms per anaglyph frame at 1024², measured).
    if (withShadowMap) buildShadowMap(techniques, cameras.light, sceneRoot);

    // 1. One clear of the window for all eyes.
    auto* clearVp = new Qt3DRender::QViewport(techniques);
    clearVp->setNormalizedRect(QRectF(0, 0, 1, 1));
    clear_ = new Qt3DRender::QClearBuffers(clearVp);
    clear_->setBuffers(Qt3DRender::QClearBuffers::ColorDepthStencilBuffer);
    clear_->setClearColor(clearColour);
    auto* clearCam = new Qt3DRender::QCameraSelector(clear_);
    clearCam->setCamera(cameras.centre);
    new Qt3DRender::QNoDraw(clearCam);  // no render commands are gathered for it

    // 2. Eye branches (replaced by setMode).
    eyesSlot_ = new Qt3DRender::QFrameGraphNode(techniques);

    // 3. The capture, after everything, on a branch that draws nothing.
    capture_ = new Qt3DRender::QRenderCapture(techniques);
    auto* captureVp = new Qt3DRender::QViewport(capture_);
    captureVp->setNormalizedRect(QRectF(0, 0, 1, 1));
    auto* captureCam = new Qt3DRender::QCameraSelector(captureVp);
    captureCam->setCamera(cameras.centre);
    new Qt3DRender::QNoDraw(captureCam);

    setMode(StereoMode::Mono);
}

void StereoFrameGraph::buildShadowMap(Qt3DRender::QFrameGraphNode* parent, Qt3DRender::QCamera* light,
                                      Qt3DCore::QNode* sceneRoot)
{
    auto* map = new Qt3DRender::QTexture2D(sceneRoot);
    map->setSize(kShadowMapSize, kShadowMapSize);
    map->setFormat(Qt3DRender::QAbstractTexture::D24);
    map->setGenerateMipMaps(false);
    map->setMagnificationFilter(Qt3DRender::QAbstractTexture::Nearest);
    map->setMinificationFilter(Qt3DRender::QAbstractTexture::Nearest);
    map->wrapMode()->setX(Qt3DRender::QTextureWrapMode::ClampToEdge);
    map->wrapMode()->setY(Qt3DRender::QTextureWrapMode::ClampToEdge);
    map->setComparisonFunction(Qt3DRender::QAbstractTexture::CompareLessEqual);
    map->setComparisonMode(Qt3DRender::QAbstractTexture::CompareRefToTexture);
    shadowMap_ = map;
    auto* target = new Qt3DRender::QRenderTarget(sceneRoot);
    auto* depthOut = new Qt3DRender::QRenderTargetOutput(target);
    depthOut->setAttachmentPoint(Qt3DRender::QRenderTargetOutput::Depth);
    depthOut->setTexture(map);
    target->addOutput(depthOut);
    auto* mapSel = new Qt3DRender::QRenderTargetSelector(parent);
    mapSel->setTarget(target);
    auto* mapVp = new Qt3DRender::QViewport(mapSel);
    mapVp->setNormalizedRect(QRectF(0, 0, 1, 1));
    auto* mapClear = new Qt3DRender::QClearBuffers(mapVp);
    mapClear->setBuffers(Qt3DRender::QClearBuffers::DepthBuffer);
    auto* lightSel = new Qt3DRender::QCameraSelector(mapClear);
    lightSel->setCamera(light);
    passFilter(QString::fromLatin1(SceneEffect::kCasterPass), lightSel);
}

void StereoFrameGraph::setClearColour(const QColor& c)
{
    if (clear_->clearColor() != c) clear_->setClearColor(c);
}

void StereoFrameGraph::setMode(StereoMode mode)
{
    delete eyes_;  // immediately: the whole old branch, so nothing accumulates
    eyes_ = new Qt3DRender::QFrameGraphNode(eyesSlot_);
    const QString colour = QStringLiteral("colour");
    switch (mode) {
    case StereoMode::Mono: eyeBranch(eyes_, QRectF(0, 0, 1, 1), cameras_.centre, colour, false); break;
    case StereoMode::SideBySide:
        eyeBranch(eyes_, QRectF(0, 0, 0.5, 1), cameras_.left, colour, false);
        eyeBranch(eyes_, QRectF(0.5, 0, 0.5, 1), cameras_.right, colour, false);
        break;
    case StereoMode::CrossEyed:
        eyeBranch(eyes_, QRectF(0, 0, 0.5, 1), cameras_.right, colour, false);
        eyeBranch(eyes_, QRectF(0.5, 0, 0.5, 1), cameras_.left, colour, false);
        break;
    case StereoMode::Anaglyph:
        eyeBranch(eyes_, QRectF(0, 0, 1, 1), cameras_.left, QStringLiteral("left"), false);
        // No depth clear between the eyes: their passes use disjoint depth ranges.
        eyeBranch(eyes_, QRectF(0, 0, 1, 1), cameras_.right, QStringLiteral("right"), false);
        break;
    case StereoMode::QuadBuffer:
        // Qt3D 6.4 has no frame-graph node that selects GL_BACK_LEFT / GL_BACK_RIGHT,
        // so even a stereo context is drawn as mono; the widget says so.
        eyeBranch(eyes_, QRectF(0, 0, 1, 1), cameras_.centre, colour, false);
        break;
    }
    mode_ = mode;
}

}  // namespace ui::viewport
