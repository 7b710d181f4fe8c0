#pragma once
// The one shading effect every drawn surface uses (Qt3D OpenGL renderer, GLSL 3.30),
// built to be cheap in a software rasteriser (Mesa llvmpipe), where the frame is
// bound by per-pixel work:
// - lighting is evaluated per vertex (ambient, oblique lamp, coaxial microscope
//   light, a small specular) and the fragment shader only writes the interpolated
//   colour; faces turned away from the eye are culled (all meshes are wound
//   counter-clockwise seen from outside their material);
// - the instruments' shadows on the vessels come from a shadow map: the instruments
//   (only they) are drawn depth-only from an orthographic light camera (pass
//   kCasterPass) into a depth texture, and the vessels' shading compares against it,
//   dropping the lamp's share to kShadowLamp where it is covered;
// - the shadows on the mat are planar: every object is drawn a second time flattened along the
//   light onto the mat's plane, in the mat's shadowed colour: they need neither the
//   map nor a pass of their own; the mat itself is the clear colour (a flat,
//   uniformly lit plane seen by a near-orthographic microscope has one colour).
//
// Render passes are told apart by the filter key "pass": "colour" (all channels),
// "left" (red only), "right" (green and blue only). Each value has two passes, the
// shading and the planar shadow, so one QRenderPassFilter per eye draws both. The
// colour masks sit on the passes because a QColorMask in a frame-graph state set is
// ignored by 6.4's RHI renderer (../shared/DESIGN.md).
#include <Qt3DRender/QEffect>

#include <QColor>
#include <QMatrix4x4>
#include <QVector3D>

namespace Qt3DRender {
class QAbstractTexture;
class QMaterial;
class QParameter;
}  // namespace Qt3DRender

namespace ui::viewport {

// An effect's part in the shadow map: casters are drawn into it (pass
// SceneEffect::kCasterPass); receivers (receivedFrom: the map's depth texture, compare
// mode on) are darkened where it covers them. Neither by default.
struct ShadowMapRole {
    bool caster = false;
    Qt3DRender::QAbstractTexture* receivedFrom = nullptr;
};

class SceneEffect : public Qt3DRender::QEffect {
public:
    // How an object of this effect casts its planar shadow. Every shadow fragment
    // costs (llvmpipe spends about as long on the shadows as on the shading), so
    // surfaces inside another's shadow (lumen, cut and clamped ends) cast none, and
    // closed surfaces draw only one winding of it. A vessel's outer wall is closed
    // for this purpose by shadow-only caps over its open ends (shadow_cap.h).
    enum class Shadow { None, OpenSurface, ClosedSurface };
    using MapRole = ShadowMapRole;
    static constexpr const char* kCasterPass = "caster";
    // shaded false: the effect draws only the planar shadow (the caps).
    SceneEffect(Shadow shadow, Qt3DCore::QNode* parent, bool shaded = true, const MapRole& map = {});
    // World to the light camera's clip space (receivers only; the map's camera).
    void setLightViewProjection(const QMatrix4x4& m);

    // Unit vector towards the lamp.
    void setLight(const QVector3D& towardsLight);
    // The plane (z, mm) shadows fall on and the colour they have there.
    void setShadowPlane(float z_mm, const QColor& shadowColour);
    // A material of this effect with its own diffuse colour. lampVisibility is the
    // share of the oblique lamp the surface gets: 1, or 0 for the lumen, which lies
    // inside the tube where the lamp cannot reach (there is no self-shadowing; the
    // coaxial light still enters).
    Qt3DRender::QMaterial* createMaterial(const QColor& diffuse, float lampVisibility, Qt3DCore::QNode* parent);

    // The vertex shader's lighting on the CPU (for the mat's clear colour and its
    // shadow). lampVisibility: 1 lit, kShadowLamp in shadow.
    static QColor shade(const QColor& diffuse, const QVector3D& normal, const QVector3D& towardsEye,
                        const QVector3D& towardsLight, float lampVisibility);
    // What is left of the lamp's light in a shadow (the rest is ambient and coaxial).
    static constexpr float kShadowLamp = 0.3f;

private:
    Qt3DRender::QParameter* lightDir_;
    Qt3DRender::QParameter* shadowZ_;
    Qt3DRender::QParameter* shadowColour_;
    Qt3DRender::QParameter* lightViewProjection_ = nullptr;
};

}  // namespace ui::viewport
