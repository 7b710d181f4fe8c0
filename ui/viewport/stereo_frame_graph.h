#pragma once
// The frame graph: one clear (its colour is the mat's: see scene_effect.h), the eye
// branches of the current stereo mode, and a last empty branch that carries the
// render capture (so a capture sees the whole frame, not the first eye). Before them
// the shadow map: the casters' pass (SceneEffect::kCasterPass, the instruments) drawn
// depth-only from the light camera into a kShadowMapSize² depth texture. The planar
// shadows on the mat are drawn by the eyes' own passes. Switching the mode replaces
// only the eye branches; everything else is built once.
#include "stereo_mode.h"

#include <Qt3DRender/QFrameGraphNode>

#include <QColor>

namespace Qt3DCore {
class QNode;
}
namespace Qt3DRender {
class QAbstractTexture;
class QCamera;
class QClearBuffers;
class QRenderCapture;
}  // namespace Qt3DRender
class QObject;

namespace ui::viewport {

struct EyeCameras {
    Qt3DRender::QCamera* centre = nullptr;
    Qt3DRender::QCamera* left = nullptr;
    Qt3DRender::QCamera* right = nullptr;
    Qt3DRender::QCamera* light = nullptr;  // orthographic, along the lamp: the shadow map's
};

class StereoFrameGraph {
public:
    // Texels per side of the shadow map: over the light's field (the vessels' and
    // tips' bounds, ~20 mm) 0.04 mm, a 0.7 mm shaft is 18 texels wide. 1024 cost
    // llvmpipe about 1 ms more per frame (its clear and fill), measured.
    static constexpr int kShadowMapSize = 512;
    // sceneRoot owns the shadow map's texture and render target; withShadowMap
    // false: no map branch and shadowMap() is null (for comparisons).
    StereoFrameGraph(QObject* surface, const EyeCameras& cameras, const QColor& clearColour, Qt3DCore::QNode* sceneRoot,
                     bool withShadowMap = true);

    Qt3DRender::QFrameGraphNode* root() const { return root_; }
    Qt3DRender::QRenderCapture* capture() const { return capture_; }
    // The casters' depth from the light camera (D24, compare mode LessEqual); or null.
    Qt3DRender::QAbstractTexture* shadowMap() const { return shadowMap_; }
    void setClearColour(const QColor& c);

    // Rebuilds the eye branches. QuadBuffer draws the centre eye: Qt3D 6.4 cannot
    // address the left and right back buffers (the widget reports the fallback).
    void setMode(StereoMode mode);
    StereoMode mode() const { return mode_; }

private:
    void buildShadowMap(Qt3DRender::QFrameGraphNode* parent, Qt3DRender::QCamera* light, Qt3DCore::QNode* sceneRoot);
    Qt3DRender::QFrameGraphNode* root_;
    Qt3DRender::QFrameGraphNode* eyes_ = nullptr;  // parent of the current eye branches
    Qt3DRender::QFrameGraphNode* eyesSlot_;        // where eyes_ hangs (keeps branch order)
    Qt3DRender::QRenderCapture* capture_;
    Qt3DRender::QClearBuffers* clear_;
    Qt3DRender::QAbstractTexture* shadowMap_ = nullptr;
    EyeCameras cameras_;
    StereoMode mode_ = StereoMode::Mono;
};

}  // namespace ui::viewport
