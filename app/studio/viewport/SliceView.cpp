#include "viewport/SliceView.h"

#include "viewport/SceneMaterials.h"

#include <bimesh/image/ImageVolume.h>

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QPaintedTextureImage>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QTexture>

#include <QPainter>

#include <cstring>

namespace bimesh::studio {

using Qt3DCore::QAttribute;

namespace {

// A texture image painted from a QImage: row 0 of the image is texture coordinate t = 0.
class GreyTextureImage : public Qt3DRender::QPaintedTextureImage {
public:
  using QPaintedTextureImage::QPaintedTextureImage;
  void setImage(const QImage& image) {
    image_ = image;
    setSize(image.size());
    update();
  }

protected:
  void paint(QPainter* painter) override { painter->drawImage(0, 0, image_); }

private:
  QImage image_;
};

}  // namespace

// One slice: a quad (4 vertices of position and texture coordinate) and its texture. Like the
// other pieces of the view, its geometry is made once and hidden by drawing nothing.
struct SliceView::Quad {
  Qt3DCore::QEntity* entity;
  Qt3DRender::QGeometryRenderer* renderer;
  Qt3DCore::QBuffer* vertices;
  QAttribute* position;
  QAttribute* texCoord;
  QAttribute* index;
  GreyTextureImage* texture;
  bool visible = false;

  Quad(Qt3DCore::QEntity* root, SceneMaterials& materials) {
    entity = new Qt3DCore::QEntity(root);
    renderer = new Qt3DRender::QGeometryRenderer(entity);
    auto* g = new Qt3DCore::QGeometry(renderer);
    vertices = new Qt3DCore::QBuffer(g);
    auto attribute = [&](const QString& name, uint size, uint offset) {
      auto* a = new QAttribute(g);
      a->setName(name);
      a->setAttributeType(QAttribute::VertexAttribute);
      a->setVertexBaseType(QAttribute::Float);
      a->setVertexSize(size);
      a->setBuffer(vertices);
      a->setByteOffset(offset);
      a->setByteStride(5 * sizeof(float));
      a->setCount(0);
      g->addAttribute(a);
      return a;
    };
    position = attribute(QAttribute::defaultPositionAttributeName(), 3, 0);
    texCoord = attribute(QAttribute::defaultTextureCoordinateAttributeName(), 2, 3 * sizeof(float));
    g->setBoundingVolumePositionAttribute(position);
    auto* indices = new Qt3DCore::QBuffer(g);
    const quint32 triangles[6] = {0, 1, 2, 0, 2, 3};
    indices->setData(QByteArray(reinterpret_cast<const char*>(triangles), sizeof(triangles)));
    index = new QAttribute(g);
    index->setAttributeType(QAttribute::IndexAttribute);
    index->setVertexBaseType(QAttribute::UnsignedInt);
    index->setBuffer(indices);
    index->setCount(0);
    g->addAttribute(index);
    renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    renderer->setVertexCount(0);
    renderer->setGeometry(g);

    Qt3DRender::QMaterial* material = materials.create(SceneMaterials::Kind::Slice, Qt::white, entity);
    auto* tex = new Qt3DRender::QTexture2D(material);
    tex->setFormat(Qt3DRender::QAbstractTexture::RGBA8_UNorm);
    tex->setMinificationFilter(Qt3DRender::QAbstractTexture::Linear);
    tex->setMagnificationFilter(Qt3DRender::QAbstractTexture::Linear);
    tex->wrapMode()->setX(Qt3DRender::QTextureWrapMode::ClampToEdge);
    tex->wrapMode()->setY(Qt3DRender::QTextureWrapMode::ClampToEdge);
    texture = new GreyTextureImage(tex);
    texture->setSize(QSize(1, 1));
    tex->addTextureImage(texture);
    material->addParameter(new Qt3DRender::QParameter(QStringLiteral("sliceTexture"), tex, material));
    entity->addComponent(renderer);
    entity->addComponent(material);
  }

  void set(const ImageVolume& image, int axis, int slice, const GreyWindow& window) {
    const QImage grey = sliceImage(image, axis, slice, window);
    if (grey.isNull()) return setVisible(false);
    const std::array<Vec3, 4> corners = sliceCorners(image, axis, slice);
    // Texture coordinates at the centres of the corner texels, where the corner voxels are.
    const float s0 = 0.5f / float(grey.width()), s1 = 1.0f - s0;
    const float t0 = 0.5f / float(grey.height()), t1 = 1.0f - t0;
    const float st[4][2] = {{s0, t0}, {s1, t0}, {s1, t1}, {s0, t1}};
    QByteArray data(int(4 * 5 * sizeof(float)), Qt::Uninitialized);
    auto* f = reinterpret_cast<float*>(data.data());
    for (int c = 0; c < 4; ++c) {
      const float v[5] = {float(corners[c].x()), float(corners[c].y()), float(corners[c].z()), st[c][0], st[c][1]};
      std::memcpy(f + 5 * c, v, sizeof(v));
    }
    vertices->setData(data);
    texture->setImage(grey.convertToFormat(QImage::Format_RGBA8888));
  }

  void setVisible(bool on) {
    visible = on;
    position->setCount(on ? 4 : 0);
    texCoord->setCount(on ? 4 : 0);
    index->setCount(on ? 6 : 0);
    renderer->setVertexCount(on ? 6 : 0);
  }
};

SliceView::SliceView(Qt3DCore::QEntity* root, SceneMaterials& materials) {
  for (auto& q : quads_) q = std::make_unique<Quad>(root, materials);
}

SliceView::~SliceView() = default;  // the entities go with their root

void SliceView::update(std::shared_ptr<const ImageVolume> image, const ImageSlices& slices, bool visible) {
  const bool newData = image != image_;
  if (newData) {
    image_ = std::move(image);
    if (image_) window_ = greyWindow(*image_);
  }
  const bool show = visible && slices.visible && image_ && image_->voxelCount() > 0;
  const ImageSlices want = image_ ? resolvedSlices(*image_, slices) : slices;
  for (int a = 0; a < 3; ++a) {
    Quad& q = *quads_[a];
    if (show && (newData || !q.visible || want.index[std::size_t(a)] != shown_.index[std::size_t(a)]))
      q.set(*image_, a, want.index[std::size_t(a)], window_);
    if (q.visible != show) q.setVisible(show);
  }
  shown_ = want;
}

}  // namespace bimesh::studio
