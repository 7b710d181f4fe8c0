#include "scene_effect.h"

#include <Qt3DRender/QAbstractTexture>
#include <Qt3DRender/QColorMask>
#include <Qt3DRender/QDepthTest>
#include <Qt3DRender/QFilterKey>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QPolygonOffset>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>

namespace ui::viewport {

namespace {

const char* const kVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 modelMatrix;
uniform mat3 modelNormalMatrix;
uniform mat4 modelViewProjection;
uniform mat4 lightViewProjection;
out vec3 worldPosition;
out vec3 worldNormal;
out vec4 shadowCoord;
void main()
{
    vec4 world = modelMatrix * vec4(vertexPosition, 1.0);
    worldPosition = world.xyz;
    worldNormal = modelNormalMatrix * vertexNormal;
    vec4 l = lightViewProjection * world;
    shadowCoord = vec4(0.5 * (l.xyz + l.w), l.w);
    gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
}
)";

const char* const kFragment = R"(#version 330 core
in vec3 worldPosition;
in vec3 worldNormal;
in vec4 shadowCoord;
uniform vec3 kd;
uniform vec3 lightDirection;
uniform vec3 eyePosition;
uniform sampler2DShadow shadowMap;
out vec4 fragColor;
void main()
{
    vec3 n = normalize(worldNormal);
    vec3 v = normalize(eyePosition - worldPosition);
    if (dot(n, v) < 0.0) n = -n;  // two-sided: the lumen is seen from inside
    vec3 s = shadowCoord.xyz / shadowCoord.w;
    float lit = 1.0;
    if (all(greaterThan(s, vec3(0.0))) && all(lessThan(s, vec3(1.0)))) {
        s.z -= 0.0015;  // depth bias against self-shadowing acne
        lit = texture(shadowMap, s);
    }
    lit = mix(0.45, 1.0, lit);  // shadows darken, they do not black out (ambient light)
    float diffuse = max(dot(n, lightDirection), 0.0);
    vec3 h = normalize(lightDirection + v);
    float specular = pow(max(dot(n, h), 0.0), 40.0) * 0.12;
    // The microscope's coaxial illumination lights what the eye sees (the cut face,
    // the lumen); the oblique lamp gives the shadows that cue depth.
    float coaxial = max(dot(n, v), 0.0);
    vec3 c = kd * (0.18 + 0.55 * diffuse * lit + 0.35 * coaxial) + vec3(specular * lit);
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
)";

const char* const kDepthVertex = R"(#version 330 core
in vec3 vertexPosition;
uniform mat4 modelMatrix;
uniform mat4 lightViewProjection;
void main() { gl_Position = lightViewProjection * modelMatrix * vec4(vertexPosition, 1.0); }
)";

const char* const kDepthFragment = R"(#version 330 core
void main() {}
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

}  // namespace

SceneEffect::SceneEffect(Qt3DRender::QAbstractTexture* shadowMap, bool castsShadows, Qt3DCore::QNode* parent)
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
    shading->setVertexShaderCode(kVertex);
    shading->setFragmentShaderCode(kFragment);
    auto* depthOnly = new Qt3DRender::QShaderProgram(this);
    depthOnly->setVertexShaderCode(kDepthVertex);
    depthOnly->setFragmentShaderCode(kDepthFragment);

    if (castsShadows) {
        Qt3DRender::QRenderPass* shadow = makePass(QStringLiteral("shadow"), depthOnly, technique);
        auto* offset = new Qt3DRender::QPolygonOffset(shadow);
        offset->setScaleFactor(2.f);
        offset->setDepthSteps(4.f);
        shadow->addRenderState(offset);
        technique->addRenderPass(shadow);
    }
    technique->addRenderPass(makePass(QStringLiteral("colour"), shading, technique));
    for (bool left : {true, false}) {
        Qt3DRender::QRenderPass* eye = makePass(left ? QStringLiteral("left") : QStringLiteral("right"), shading, technique);
        auto* mask = new Qt3DRender::QColorMask(eye);
        mask->setRedMasked(left);
        mask->setGreenMasked(!left);
        mask->setBlueMasked(!left);
        mask->setAlphaMasked(true);
        eye->addRenderState(mask);
        technique->addRenderPass(eye);
    }
    addTechnique(technique);

    lightDir_ = new Qt3DRender::QParameter(QStringLiteral("lightDirection"), QVector3D(0, 0, 1), this);
    lightViewProjection_ = new Qt3DRender::QParameter(QStringLiteral("lightViewProjection"), QMatrix4x4(), this);
    addParameter(lightDir_);
    addParameter(lightViewProjection_);
    addParameter(new Qt3DRender::QParameter(QStringLiteral("shadowMap"), shadowMap, this));
}

void SceneEffect::setLight(const QVector3D& directionTowardsLight, const QMatrix4x4& lightViewProjection)
{
    lightDir_->setValue(directionTowardsLight.normalized());
    lightViewProjection_->setValue(lightViewProjection);
}

Qt3DRender::QMaterial* SceneEffect::createMaterial(const QColor& diffuse, Qt3DCore::QNode* parent)
{
    auto* m = new Qt3DRender::QMaterial(parent);
    m->setEffect(this);
    m->addParameter(new Qt3DRender::QParameter(
        QStringLiteral("kd"), QVector3D(float(diffuse.redF()), float(diffuse.greenF()), float(diffuse.blueF())), m));
    return m;
}

}  // namespace ui::viewport
