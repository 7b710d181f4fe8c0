#include "scene_effect.h"

#include <Qt3DRender/QColorMask>
#include <Qt3DRender/QCullFace>
#include <Qt3DRender/QDepthRange>
#include <Qt3DRender/QDepthTest>
#include <Qt3DRender/QFilterKey>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>

#include <algorithm>
#include <cmath>

namespace ui::viewport {

namespace {

// Light terms (fractions of the diffuse colour); shade() repeats them on the CPU.
// The microscope's coaxial illumination lights what the eye sees (the cut face, the
// lumen); the oblique lamp gives the shadows that cue depth.
const char* const kShadingVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 modelMatrix;
uniform mat3 modelNormalMatrix;
uniform mat4 modelViewProjection;
uniform vec3 eyePosition;
uniform vec3 lightDirection;
uniform vec3 kd;
uniform float lampVisibility;
out vec3 colour;
void main()
{
    vec3 world = (modelMatrix * vec4(vertexPosition, 1.0)).xyz;
    vec3 n = normalize(modelNormalMatrix * vertexNormal);
    vec3 v = normalize(eyePosition - world);
    float coaxial = max(dot(n, v), 0.0);
    float diffuse = max(dot(n, lightDirection), 0.0) * lampVisibility;
    float specular = pow(max(dot(n, normalize(lightDirection + v)), 0.0), 40.0) * 0.12 * lampVisibility;
    colour = clamp(kd * (0.18 + 0.55 * diffuse + 0.35 * coaxial) + vec3(specular), 0.0, 1.0);
    gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
}
)";

const char* const kShadingFragment = R"(#version 330 core
in vec3 colour;
out vec4 fragColor;
void main() { fragColor = vec4(colour, 1.0); }
)";

// A receiver of the instruments' shadow map: the vertex computes the colour lit by
// the lamp and the colour with the lamp's share at shadowLamp, the fragment only
// picks between them by one comparison fetch. The receivers are not in the map, so
// there is no self-shadowing acne to bias against; the small bias only keeps a
// caster touching the tissue from shadowing the very contact texel.
const char* const kReceiverVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 modelMatrix;
uniform mat3 modelNormalMatrix;
uniform mat4 modelViewProjection;
uniform mat4 lightViewProjection;
uniform vec3 eyePosition;
uniform vec3 lightDirection;
uniform vec3 kd;
uniform float lampVisibility;
uniform float shadowLamp;
out vec3 litColour;
out vec3 shadowedColour;
out vec3 shadowCoord;
vec3 shade(vec3 n, vec3 v, float lamp)
{
    float coaxial = max(dot(n, v), 0.0);
    float diffuse = max(dot(n, lightDirection), 0.0) * lamp;
    float specular = pow(max(dot(n, normalize(lightDirection + v)), 0.0), 40.0) * 0.12 * lamp;
    return clamp(kd * (0.18 + 0.55 * diffuse + 0.35 * coaxial) + vec3(specular), 0.0, 1.0);
}
void main()
{
    vec4 world = modelMatrix * vec4(vertexPosition, 1.0);
    vec3 n = normalize(modelNormalMatrix * vertexNormal);
    vec3 v = normalize(eyePosition - world.xyz);
    litColour = shade(n, v, lampVisibility);
    shadowedColour = shade(n, v, lampVisibility * shadowLamp);
    vec4 l = lightViewProjection * world;  // orthographic: w = 1
    shadowCoord = 0.5 * l.xyz / l.w + 0.5;
    gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
}
)";

const char* const kReceiverFragment = R"(#version 330 core
in vec3 litColour;
in vec3 shadowedColour;
in vec3 shadowCoord;
uniform sampler2DShadow shadowMap;
out vec4 fragColor;
void main()
{
    float lit = texture(shadowMap, vec3(shadowCoord.xy, shadowCoord.z - 0.0005));
    fragColor = vec4(mix(shadowedColour, litColour, lit), 1.0);
}
)";

// Depth only, from the light camera (its modelViewProjection).
const char* const kCasterVertex = R"(#version 330 core
in vec3 vertexPosition;
uniform mat4 modelViewProjection;
void main() { gl_Position = modelViewProjection * vec4(vertexPosition, 1.0); }
)";

const char* const kCasterFragment = R"(#version 330 core
void main() {}
)";

// Flattens the object along the light onto z = shadowPlaneZ.
const char* const kPlanarShadowVertex = R"(#version 330 core
in vec3 vertexPosition;
uniform mat4 modelMatrix;
uniform mat4 viewProjectionMatrix;
uniform vec3 lightDirection;
uniform float shadowPlaneZ;
void main()
{
    vec3 w = (modelMatrix * vec4(vertexPosition, 1.0)).xyz;
    float t = max(w.z - shadowPlaneZ, 0.0) / max(lightDirection.z, 1e-3);
    vec3 p = vec3(w.xy - lightDirection.xy * t, shadowPlaneZ);
    gl_Position = viewProjectionMatrix * vec4(p, 1.0);
}
)";

const char* const kPlanarShadowFragment = R"(#version 330 core
uniform vec3 shadowColour;
out vec4 fragColor;
void main() { fragColor = vec4(shadowColour, 1.0); }
)";

Qt3DRender::QRenderPass* makePass(const QString& name, Qt3DRender::QShaderProgram* program, Qt3DCore::QNode* parent)
{
    auto* pass = new Qt3DRender::QRenderPass(parent);
    pass->setShaderProgram(program);
    auto* key = new Qt3DRender::QFilterKey(pass);
    key->setName(QStringLiteral("pass"));
    key->setValue(name);
    pass->addFilterKey(key);
    auto* depth = new Qt3DRender::QDepthTest(pass);
    depth->setDepthFunction(Qt3DRender::QDepthTest::LessOrEqual);
    pass->addRenderState(depth);
    return pass;
}

void addMask(Qt3DRender::QRenderPass* pass, bool red, bool greenBlue)
{
    auto* mask = new Qt3DRender::QColorMask(pass);
    mask->setRedMasked(red);
    mask->setGreenMasked(greenBlue);
    mask->setBlueMasked(greenBlue);
    mask->setAlphaMasked(true);
    pass->addRenderState(mask);
}

QVector3D rgb(const QColor& c) { return {float(c.redF()), float(c.greenF()), float(c.blueF())}; }

}  // namespace

SceneEffect::SceneEffect(Shadow shadow, Qt3DCore::QNode* parent, bool shaded, const MapRole& map)
    : Qt3DRender::QEffect(parent)
{
    auto* technique = new Qt3DRender::QTechnique(this);
    technique->graphicsApiFilter()->setApi(Qt3DRender::QGraphicsApiFilter::OpenGL);
    technique->graphicsApiFilter()->setProfile(Qt3DRender::QGraphicsApiFilter::CoreProfile);
    technique->graphicsApiFilter()->setMajorVersion(3);
    technique->graphicsApiFilter()->setMinorVersion(3);
    auto* forward = new Qt3DRender::QFilterKey(technique);
    forward->setName(QStringLiteral("renderingStyle"));
    forward->setValue(QStringLiteral("forward"));
    technique->addFilterKey(forward);

    auto* shading = new Qt3DRender::QShaderProgram(this);
    shading->setVertexShaderCode(map.receivedFrom ? kReceiverVertex : kShadingVertex);
    shading->setFragmentShaderCode(map.receivedFrom ? kReceiverFragment : kShadingFragment);
    auto* planar = new Qt3DRender::QShaderProgram(this);
    planar->setVertexShaderCode(kPlanarShadowVertex);
    planar->setFragmentShaderCode(kPlanarShadowFragment);

    struct Eye {
        const char* name;
        bool red, greenBlue;
    };
    for (const Eye& e : {Eye{"colour", true, true}, Eye{"left", true, false}, Eye{"right", false, true}}) {
        for (Qt3DRender::QShaderProgram* program : {shading, planar}) {
            if (program == planar && shadow == Shadow::None) continue;
            if (program == shading && !shaded) continue;
            Qt3DRender::QRenderPass* pass = makePass(QString::fromLatin1(e.name), program, technique);
            if (!(e.red && e.greenBlue)) {
                addMask(pass, e.red, e.greenBlue);
                // Anaglyph: each eye keeps to its own half of the depth range, the right
                // eye's nearer, so the right eye's fragments always pass the left eye's
                // depths and test only against their own: no full-screen depth clear is
                // needed between the eyes.
                auto* range = new Qt3DRender::QDepthRange(pass);
                range->setNearValue(e.red ? 0.5 : 0.0);
                range->setFarValue(e.red ? 1.0 : 0.5);
                pass->addRenderState(range);
            }
            // Shading: every surface is wound counter-clockwise seen from outside its
            // material (simcore's vessels and instruments, our tubes), so faces turned
            // away are always hidden behind others; the lumen, seen from the cavity,
            // faces the eye. Planar shadow: a closed, consistently wound surface covers
            // its shadow once with each winding, so one of them is enough.
            if (program == shading || shadow == Shadow::ClosedSurface) {
                auto* cull = new Qt3DRender::QCullFace(pass);
                cull->setMode(Qt3DRender::QCullFace::Back);
                pass->addRenderState(cull);
            }
            technique->addRenderPass(pass);
        }
    }
    if (map.caster) {
        auto* caster = new Qt3DRender::QShaderProgram(this);
        caster->setVertexShaderCode(kCasterVertex);
        caster->setFragmentShaderCode(kCasterFragment);
        // Both windings: an instrument's thin jaw seen edge-on from the lamp still counts.
        technique->addRenderPass(makePass(QString::fromLatin1(kCasterPass), caster, technique));
    }
    addTechnique(technique);

    lightDir_ = new Qt3DRender::QParameter(QStringLiteral("lightDirection"), QVector3D(0, 0, 1), this);
    shadowZ_ = new Qt3DRender::QParameter(QStringLiteral("shadowPlaneZ"), -1.0f, this);
    shadowColour_ = new Qt3DRender::QParameter(QStringLiteral("shadowColour"), QVector3D(0, 0, 0), this);
    addParameter(lightDir_);
    addParameter(shadowZ_);
    addParameter(shadowColour_);
    if (map.receivedFrom) {
        lightViewProjection_ = new Qt3DRender::QParameter(QStringLiteral("lightViewProjection"), QMatrix4x4(), this);
        addParameter(lightViewProjection_);
        addParameter(new Qt3DRender::QParameter(QStringLiteral("shadowMap"), map.receivedFrom, this));
        addParameter(new Qt3DRender::QParameter(QStringLiteral("shadowLamp"), kShadowLamp, this));
    }
}

void SceneEffect::setLightViewProjection(const QMatrix4x4& m)
{
    if (lightViewProjection_) lightViewProjection_->setValue(m);
}

void SceneEffect::setLight(const QVector3D& towardsLight) { lightDir_->setValue(towardsLight.normalized()); }

void SceneEffect::setShadowPlane(float z_mm, const QColor& shadowColour)
{
    shadowZ_->setValue(z_mm);
    shadowColour_->setValue(rgb(shadowColour));
}

Qt3DRender::QMaterial* SceneEffect::createMaterial(const QColor& diffuse, float lampVisibility, Qt3DCore::QNode* parent)
{
    auto* m = new Qt3DRender::QMaterial(parent);
    m->setEffect(this);
    m->addParameter(new Qt3DRender::QParameter(QStringLiteral("kd"), rgb(diffuse), m));
    m->addParameter(new Qt3DRender::QParameter(QStringLiteral("lampVisibility"), lampVisibility, m));
    return m;
}

QColor SceneEffect::shade(const QColor& diffuse, const QVector3D& normal, const QVector3D& towardsEye,
                          const QVector3D& towardsLight, float lampVisibility)
{
    const QVector3D n = normal.normalized(), v = towardsEye.normalized(), l = towardsLight.normalized();
    const float coaxial = std::max(QVector3D::dotProduct(n, v), 0.f);
    const float lamp = std::max(QVector3D::dotProduct(n, l), 0.f) * lampVisibility;
    const float specular =
        std::pow(std::max(QVector3D::dotProduct(n, (l + v).normalized()), 0.f), 40.f) * 0.12f * lampVisibility;
    const QVector3D c = rgb(diffuse) * (0.18f + 0.55f * lamp + 0.35f * coaxial) + QVector3D(specular, specular, specular);
    auto channel = [](float x) { return std::clamp(x, 0.f, 1.f); };
    return QColor::fromRgbF(channel(c.x()), channel(c.y()), channel(c.z()));
}

}  // namespace ui::viewport
