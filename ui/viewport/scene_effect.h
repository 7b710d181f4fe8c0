#pragma once
// The one shading effect every drawn surface uses (Qt3D OpenGL renderer, GLSL 3.30):
// Blinn-Phong with two-sided lighting and a shadow map lookup. It has four render
// passes told apart by the filter key "pass": "shadow" (depth only, from the
// light), "colour" (all channels), "left" (red only) and "right" (green and blue
// only). The frame graph picks passes per eye with QRenderPassFilter: colour masks
// live on the passes because a QColorMask in a frame-graph state set is ignored by
// 6.4's RHI renderer (../shared/DESIGN.md), and so it works in either renderer.
#include <Qt3DRender/QEffect>

#include <QColor>
#include <QMatrix4x4>
#include <QVector3D>

namespace Qt3DRender {
class QMaterial;
class QParameter;
class QAbstractTexture;
}  // namespace Qt3DRender

namespace ui::viewport {

class SceneEffect : public Qt3DRender::QEffect {
public:
    // castsShadows = false leaves out the shadow pass: for the mat, which only receives.
    SceneEffect(Qt3DRender::QAbstractTexture* shadowMap, bool castsShadows, Qt3DCore::QNode* parent);

    void setLight(const QVector3D& directionTowardsLight, const QMatrix4x4& lightViewProjection);
    // A material of this effect with its own diffuse colour.
    Qt3DRender::QMaterial* createMaterial(const QColor& diffuse, Qt3DCore::QNode* parent);

private:
    Qt3DRender::QParameter* lightDir_;
    Qt3DRender::QParameter* lightViewProjection_;
};

}  // namespace ui::viewport
