#pragma once
// The viewport's shaders and materials (Qt3D, OpenGL 3.3 core): lit triangles with headlight,
// two-sided lighting, flat shading per pixel and a clip plane; unlit lines and points; textured
// grey slices; the gradient background. Included only by the viewport's sources.

#include "viewport/ViewOptions.h"

#include <QColor>
#include <QList>
#include <QPointer>
#include <QSet>

namespace Qt3DCore {
class QNode;
}
#include <Qt3DRender/QMaterial>

namespace Qt3DRender {
class QEffect;
class QParameter;
}  // namespace Qt3DRender

namespace bimesh::studio {

class SceneMaterials {
public:
  // Slice: unlit grey from a texture (the slices through an image), clipped like the rest.
  enum class Kind { Surface, Overlay, Lines, Points, Background, Slice };
  enum ColorMode { Base = 0, Tinted = 1, PerVertex = 2 };
  explicit SceneMaterials(Qt3DCore::QNode* parent);

  // `soup`: for per-corner geometry without normals (always flat, colours per vertex).
  Qt3DRender::QMaterial* create(Kind kind, const QColor& color, Qt3DCore::QNode* parent, bool soup = false);
  static void setColor(Qt3DRender::QMaterial* material, const QColor& color);
  static void setColorMode(Qt3DRender::QMaterial* material, ColorMode mode);
  // Tet meshes cut into cells must not be clipped again by the shader.
  void setClipExempt(Qt3DRender::QMaterial* material, bool exempt);

  void setClipPlane(const ClipPlane& clip);
  void setFlatShading(bool flat);
  void setBackground(const QColor& top, const QColor& bottom);

private:
  Qt3DRender::QEffect* effects_[6];
  QList<Qt3DRender::QParameter*> clipPlane_, flat_;
  QList<QPointer<Qt3DRender::QMaterial>> materials_;
  QSet<Qt3DRender::QMaterial*> exempt_;
  ClipPlane clip_;
  Qt3DRender::QParameter* top_;
  Qt3DRender::QParameter* bottom_;
};

}  // namespace bimesh::studio
