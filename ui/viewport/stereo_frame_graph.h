#pragma once
// The frame graph: one clear (its colour is the mat's: see scene_effect.h), the eye
// branches of the current stereo mode, and a last empty branch that carries the
// render capture (so a capture sees the whole frame, not the first eye). No shadow
// map pass: shadows are planar and drawn by the eyes' own passes. Switching the mode
// replaces only the eye branches; everything else is built once.
#include "stereo_mode.h"

#include <Qt3DRender/QFrameGraphNode>

#include <QColor>

namespace Qt3DRender {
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
};

class StereoFrameGraph {
public:
    StereoFrameGraph(QObject* surface, const EyeCameras& cameras, const QColor& clearColour);

    Qt3DRender::QFrameGraphNode* root() const { return root_; }
    Qt3DRender::QRenderCapture* capture() const { return capture_; }
    void setClearColour(const QColor& c);

    // Rebuilds the eye branches. QuadBuffer draws the centre eye: Qt3D 6.4 cannot
    // address the left and right back buffers (the widget reports the fallback).
    void setMode(StereoMode mode);
    StereoMode mode() const { return mode_; }

private:
    Qt3DRender::QFrameGraphNode* root_;
    Qt3DRender::QFrameGraphNode* eyes_ = nullptr;  // parent of the current eye branches
    Qt3DRender::QFrameGraphNode* eyesSlot_;        // where eyes_ hangs (keeps branch order)
    Qt3DRender::QRenderCapture* capture_;
    Qt3DRender::QClearBuffers* clear_;
    EyeCameras cameras_;
    StereoMode mode_ = StereoMode::Mono;
};

}  // namespace ui::viewport
