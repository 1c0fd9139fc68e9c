#pragma once
// The Qt3D entities of one model: faces, edges, points, its face selection, highlighted
// elements and bounding box; an image's slices. Geometry is built in a worker thread from immutable data; only
// the newest build is applied. Included only by the viewport's sources.

#include "document/Model.h"
#include "viewport/DisplayMesh.h"
#include "viewport/RenderArrays.h"
#include "viewport/ViewOptions.h"

#include <QFutureWatcher>
#include <QObject>

#include <memory>
#include <vector>

class QThreadPool;
namespace Qt3DCore {
class QAttribute;
class QBuffer;
class QEntity;
}
namespace Qt3DRender {
class QGeometryRenderer;
class QMaterial;
}  // namespace Qt3DRender

namespace bimesh::studio {

class SceneMaterials;
class SliceView;
struct QualityReport;

// The GPU side of one drawable: a geometry created once whose buffers are refilled. Geometry
// nodes are never swapped (Qt 6.4's Qt3D crashes when a geometry is replaced in the frame it was
// made in).
class GpuGeometry {
public:
  enum class Layout { Triangles, Soup, Lines, Points };
  GpuGeometry(Qt3DRender::QGeometryRenderer* renderer, Layout layout);
  // False when there is nothing to draw.
  bool upload(const RenderArrays& arrays);
  // Hidden pieces draw nothing. Entities are never disabled: Qt 6.4's Qt3D may not show an
  // entity again that was disabled when it was added.
  void setVisible(bool visible);

private:
  Qt3DRender::QGeometryRenderer* renderer_;
  Layout layout_;
  Qt3DCore::QBuffer* vertices_;
  Qt3DCore::QBuffer* indices_ = nullptr;
  std::vector<Qt3DCore::QAttribute*> vertexAttributes_;
  Qt3DCore::QAttribute* index_ = nullptr;
  void applyCounts();
  uint vertexCount_ = 0, drawCount_ = 0;
  bool visible_ = true;
};

class ModelView : public QObject {
  Q_OBJECT
public:
  struct State {
    Data data;
    QColor color;
    bool visible = true;
    DisplayMode mode = DisplayMode::FacesAndEdges;
    bool boundingBox = false;
    bool qualityColors = false;
    std::shared_ptr<const QualityReport> quality;  // when colouring by quality
    ClipPlane clip;
    Data selection;                                // a FaceSelection of this surface
    std::vector<std::int32_t> preview;             // faces being brushed, not yet selected
    std::vector<std::int32_t> highlight;           // elements picked in the histogram
    ImageSlices slices;                            // where an image is sliced
  };

  ModelView(Qt3DCore::QEntity* sceneRoot, Qt3DCore::QEntity* overlayRoot, SceneMaterials& materials,
            QThreadPool* pool, QObject* parent = nullptr);
  ~ModelView() override;

  void update(const State& state);
  bool building() const { return pending_ > 0; }
  const State& state() const { return state_; }

signals:
  void built();

private:
  struct Piece {
    Qt3DCore::QEntity* entity = nullptr;
    Qt3DRender::QGeometryRenderer* renderer = nullptr;
    Qt3DRender::QMaterial* material = nullptr;
    std::shared_ptr<GpuGeometry> gpu;
    bool hasGeometry = false;
  };
  struct Built {
    RenderArrays arrays;
    std::shared_ptr<const TetAdjacency> neighbors;
  };
  Piece makePiece(Qt3DCore::QEntity* root, int kind, const QColor& color, GpuGeometry::Layout layout);
  void setSoup(Piece& piece, const RenderArrays& a);
  void buildMain();
  void buildOverlay(Piece& piece, std::vector<std::int32_t> elements, int& generation);
  void setTriangles(Piece& piece, const RenderArrays& a);
  void setLines(Piece& piece, const RenderArrays& a);
  void setPoints(Piece& piece, const RenderArrays& a);
  void refreshVisibility();
  void finishedOne();

  SceneMaterials& materials_;
  QThreadPool* pool_;
  Qt3DCore::QEntity* root_;
  Qt3DCore::QEntity* overlayRoot_;
  Piece faces_, soup_, edges_, points_, selection_, preview_, highlight_, box_;
  std::unique_ptr<SliceView> slices_;  // made for images only
  State state_;
  bool haveEdges_ = false;
  bool first_ = true;
  std::shared_ptr<const TetAdjacency> neighbors_;
  const void* neighborsOf_ = nullptr;
  int mainGeneration_ = 0, selectionGeneration_ = 0, previewGeneration_ = 0, highlightGeneration_ = 0;
  int pending_ = 0;
};

}  // namespace bimesh::studio
