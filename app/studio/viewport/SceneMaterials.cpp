#include "viewport/SceneMaterials.h"

#include <Qt3DRender/QCullFace>
#include <Qt3DRender/QDepthTest>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QNoDepthMask>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QPointSize>
#include <Qt3DRender/QPolygonOffset>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>

#include <QVector3D>
#include <QVector4D>

namespace bimesh::studio {

using namespace Qt3DRender;

namespace {

const char* const kLitVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec3 vertexNormal;
in vec4 vertexColor;
out vec3 worldPosition;
out vec3 worldNormal;
out vec3 color;
uniform mat4 modelMatrix;
uniform mat3 modelNormalMatrix;
uniform mat4 modelViewProjection;
uniform vec3 baseColor;
uniform float colorMode;  // 0: the model's colour, 1: tinted per vertex, 2: the vertex colour
void main() {
  worldPosition = (modelMatrix * vec4(vertexPosition, 1.0)).xyz;
  worldNormal = modelNormalMatrix * vertexNormal;
  color = colorMode > 1.5 ? vertexColor.rgb : colorMode > 0.5 ? baseColor * vertexColor.rgb : baseColor;
  gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
}
)";

const char* const kLitFragment = R"(#version 330 core
in vec3 worldPosition;
in vec3 worldNormal;
in vec3 color;
out vec4 fragColor;
uniform vec3 eyePosition;
uniform vec4 clipPlane;
uniform float clipEnabled;
uniform float flatShading;
void main() {
  if (clipEnabled > 0.5 && dot(clipPlane.xyz, worldPosition) < clipPlane.w) discard;
  vec3 n = flatShading > 0.5 ? cross(dFdx(worldPosition), dFdy(worldPosition)) : worldNormal;
  n = normalize(n);
  vec3 v = normalize(eyePosition - worldPosition);
  if (dot(n, v) < 0.0) n = -n;  // two-sided: open surfaces and cut cells show both sides
  float diffuse = max(dot(n, v), 0.0);
  float specular = pow(diffuse, 40.0) * 0.15;
  // Seen through a cut, the inside of a surface gets a cool tint so that it reads as inside.
  vec3 c = clipEnabled > 0.5 && !gl_FrontFacing ? mix(color, vec3(0.45, 0.55, 0.75), 0.7) : color;
  fragColor = vec4(c * (0.3 + 0.7 * diffuse) + vec3(specular), 1.0);
}
)";

const char* const kFlatVertex = R"(#version 330 core
in vec3 vertexPosition;
out vec3 worldPosition;
uniform mat4 modelMatrix;
uniform mat4 modelViewProjection;
void main() {
  worldPosition = (modelMatrix * vec4(vertexPosition, 1.0)).xyz;
  gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
}
)";

const char* const kFlatFragment = R"(#version 330 core
in vec3 worldPosition;
out vec4 fragColor;
uniform vec3 baseColor;
uniform vec4 clipPlane;
uniform float clipEnabled;
void main() {
  if (clipEnabled > 0.5 && dot(clipPlane.xyz, worldPosition) < clipPlane.w) discard;
  fragColor = vec4(baseColor, 1.0);
}
)";

const char* const kSliceVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec2 vertexTexCoord;
out vec3 worldPosition;
out vec2 texCoord;
uniform mat4 modelMatrix;
uniform mat4 modelViewProjection;
void main() {
  worldPosition = (modelMatrix * vec4(vertexPosition, 1.0)).xyz;
  texCoord = vertexTexCoord;
  gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
}
)";

const char* const kSliceFragment = R"(#version 330 core
in vec3 worldPosition;
in vec2 texCoord;
out vec4 fragColor;
uniform sampler2D sliceTexture;
uniform vec4 clipPlane;
uniform float clipEnabled;
void main() {
  if (clipEnabled > 0.5 && dot(clipPlane.xyz, worldPosition) < clipPlane.w) discard;
  fragColor = vec4(texture(sliceTexture, texCoord).rrr, 1.0);
}
)";

const char* const kBackgroundVertex = R"(#version 330 core
in vec3 vertexPosition;
out float height;
void main() {
  height = vertexPosition.y * 0.5 + 0.5;
  gl_Position = vec4(vertexPosition.xy, 0.999, 1.0);
}
)";

const char* const kBackgroundFragment = R"(#version 330 core
in float height;
out vec4 fragColor;
uniform vec3 topColor;
uniform vec3 bottomColor;
void main() { fragColor = vec4(mix(bottomColor, topColor, height), 1.0); }
)";

QVector3D rgb(const QColor& c) { return QVector3D(float(c.redF()), float(c.greenF()), float(c.blueF())); }

QEffect* makeEffect(Qt3DCore::QNode* parent, const char* vs, const char* fs, const QList<QRenderState*>& states) {
  auto* effect = new QEffect(parent);
  auto* technique = new QTechnique(effect);
  technique->graphicsApiFilter()->setApi(QGraphicsApiFilter::OpenGL);
  technique->graphicsApiFilter()->setProfile(QGraphicsApiFilter::CoreProfile);
  technique->graphicsApiFilter()->setMajorVersion(3);
  technique->graphicsApiFilter()->setMinorVersion(3);
  auto* pass = new QRenderPass(technique);
  auto* program = new QShaderProgram(pass);
  program->setVertexShaderCode(vs);
  program->setFragmentShaderCode(fs);
  pass->setShaderProgram(program);
  for (QRenderState* s : states) pass->addRenderState(s);
  technique->addRenderPass(pass);
  effect->addTechnique(technique);
  return effect;
}

QParameter* parameterNamed(QMaterial* m, const QString& name) {
  for (QParameter* p : m->parameters())
    if (p->name() == name) return p;
  return nullptr;
}

}  // namespace

SceneMaterials::SceneMaterials(Qt3DCore::QNode* parent) {
  auto depth = [](QDepthTest::DepthFunction f) {
    auto* d = new QDepthTest;
    d->setDepthFunction(f);
    return d;
  };
  // Faces are pushed back a little so that edges and selections on them win the depth test.
  auto* offset = new QPolygonOffset;
  offset->setScaleFactor(1.0f);
  offset->setDepthSteps(1.0f);
  auto* points = new QPointSize;
  points->setSizeMode(QPointSize::Fixed);
  points->setValue(3.0f);
  // Qt3D culls back faces unless told otherwise; a cut surface must show its inside.
  auto twoSided = [] {
    auto* c = new QCullFace;
    c->setMode(QCullFace::NoCulling);
    return c;
  };
  effects_[int(Kind::Surface)] = makeEffect(parent, kLitVertex, kLitFragment, {depth(QDepthTest::Less), offset, twoSided()});
  effects_[int(Kind::Overlay)] = makeEffect(parent, kLitVertex, kLitFragment, {depth(QDepthTest::LessOrEqual), twoSided()});
  effects_[int(Kind::Lines)] = makeEffect(parent, kFlatVertex, kFlatFragment, {depth(QDepthTest::LessOrEqual)});
  effects_[int(Kind::Points)] = makeEffect(parent, kFlatVertex, kFlatFragment, {depth(QDepthTest::LessOrEqual), points});
  effects_[int(Kind::Background)] = makeEffect(parent, kBackgroundVertex, kBackgroundFragment, {depth(QDepthTest::Always), new QNoDepthMask});
  effects_[int(Kind::Slice)] = makeEffect(parent, kSliceVertex, kSliceFragment, {depth(QDepthTest::Less), twoSided()});
  for (Kind k : {Kind::Surface, Kind::Overlay, Kind::Lines, Kind::Points, Kind::Slice}) {
    QEffect* e = effects_[int(k)];
    auto* plane = new QParameter(QStringLiteral("clipPlane"), QVector4D(1, 0, 0, 0), e);
    auto* flat = new QParameter(QStringLiteral("flatShading"), 1.0f, e);
    e->addParameter(plane);
    e->addParameter(flat);
    clipPlane_ << plane;
    flat_ << flat;
  }
  top_ = new QParameter(QStringLiteral("topColor"), QVector3D(), effects_[int(Kind::Background)]);
  bottom_ = new QParameter(QStringLiteral("bottomColor"), QVector3D(), effects_[int(Kind::Background)]);
  effects_[int(Kind::Background)]->addParameter(top_);
  effects_[int(Kind::Background)]->addParameter(bottom_);
  setBackground(QColor(0x5b, 0x63, 0x78), QColor(0x1f, 0x23, 0x2d));
}

QMaterial* SceneMaterials::create(Kind kind, const QColor& color, Qt3DCore::QNode* parent, bool soup) {
  // Every parameter a material needs exists from the start with a value; only values change.
  auto* m = new QMaterial(parent);
  m->setEffect(effects_[int(kind)]);
  if (kind != Kind::Background) {
    m->addParameter(new QParameter(QStringLiteral("baseColor"), rgb(color), m));
    m->addParameter(new QParameter(QStringLiteral("clipEnabled"), clip_.enabled ? 1.0f : 0.0f, m));
    if (kind == Kind::Surface || kind == Kind::Overlay)
      m->addParameter(new QParameter(QStringLiteral("colorMode"), float(soup && kind == Kind::Surface ? ColorMode::Tinted : ColorMode::Base), m));
    // A soup has no normals: always flat (overrides the effect's shading switch).
    if (soup) m->addParameter(new QParameter(QStringLiteral("flatShading"), 1.0f, m));
    materials_.removeAll(nullptr);  // materials of removed models
    materials_.append(m);
  }
  return m;
}

void SceneMaterials::setColor(QMaterial* m, const QColor& color) {
  if (QParameter* p = parameterNamed(m, QStringLiteral("baseColor"))) p->setValue(rgb(color));
}

void SceneMaterials::setColorMode(QMaterial* m, ColorMode mode) {
  if (QParameter* p = parameterNamed(m, QStringLiteral("colorMode"))) p->setValue(float(mode));
}

void SceneMaterials::setClipExempt(QMaterial* m, bool exempt) {
  if (exempt) exempt_.insert(m);
  else exempt_.remove(m);
  if (QParameter* p = parameterNamed(m, QStringLiteral("clipEnabled"))) p->setValue(clip_.enabled && !exempt ? 1.0f : 0.0f);
}

void SceneMaterials::setClipPlane(const ClipPlane& clip) {
  clip_ = clip;
  const Vec3 n = clip.normal.normalized();
  for (QParameter* p : clipPlane_) p->setValue(QVector4D(float(n.x()), float(n.y()), float(n.z()), float(clip.offset / clip.normal.norm())));
  for (const QPointer<QMaterial>& m : std::as_const(materials_))
    if (m)
      if (QParameter* p = parameterNamed(m, QStringLiteral("clipEnabled"))) p->setValue(clip.enabled && !exempt_.contains(m) ? 1.0f : 0.0f);
}

void SceneMaterials::setFlatShading(bool flat) {
  for (QParameter* p : flat_) p->setValue(flat ? 1.0f : 0.0f);
}

void SceneMaterials::setBackground(const QColor& top, const QColor& bottom) {
  top_->setValue(rgb(top));
  bottom_->setValue(rgb(bottom));
}

}  // namespace bimesh::studio
