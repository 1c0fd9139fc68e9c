#include "viewport/ModelView.h"

#include "quality/ColorMap.h"
#include "quality/QualityReport.h"
#include "viewport/SceneMaterials.h"
#include "viewport/SliceView.h"

#include <bimesh/image/ImageVolume.h>

#include <bimesh/mesh/SurfaceMesh.h>

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QMaterial>

#include <QPointer>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

namespace bimesh::studio {

using Qt3DCore::QAttribute;
using Qt3DCore::QEntity;
using Qt3DRender::QGeometryRenderer;
using Kind = SceneMaterials::Kind;

namespace {

QColor darker(const QColor& c) { return QColor::fromRgbF(c.redF() * 0.45f, c.greenF() * 0.45f, c.blueF() * 0.45f); }

const QColor kSelectionColor(0xe5, 0x39, 0x35);
const QColor kPreviewColor(0xff, 0x8a, 0x65);
const QColor kHighlightColor(0xff, 0x40, 0xff);
const QColor kBoxColor(0xe0, 0xe0, 0xe0);

}  // namespace

ModelView::ModelView(QEntity* sceneRoot, QEntity* overlayRoot, SceneMaterials& materials, QThreadPool* pool, QObject* parent)
    : QObject(parent), materials_(materials), pool_(pool) {
  root_ = new QEntity(sceneRoot);
  overlayRoot_ = new QEntity(overlayRoot);
  using L = GpuGeometry::Layout;
  faces_ = makePiece(root_, int(Kind::Surface), Qt::white, L::Triangles);
  soup_ = makePiece(root_, int(Kind::Surface), Qt::white, L::Soup);
  edges_ = makePiece(root_, int(Kind::Lines), Qt::black, L::Lines);
  points_ = makePiece(root_, int(Kind::Points), Qt::white, L::Points);
  selection_ = makePiece(root_, int(Kind::Overlay), kSelectionColor, L::Soup);
  preview_ = makePiece(root_, int(Kind::Overlay), kPreviewColor, L::Soup);
  highlight_ = makePiece(overlayRoot_, int(Kind::Overlay), kHighlightColor, L::Soup);
  box_ = makePiece(root_, int(Kind::Lines), kBoxColor, L::Lines);
  for (Piece* p : {&edges_, &points_, &box_}) materials_.setClipExempt(p->material, p == &box_);
  refreshVisibility();
}

ModelView::~ModelView() {
  // Running builds hold only copies of immutable data; their results are dropped.
  delete root_;
  delete overlayRoot_;
}

ModelView::Piece ModelView::makePiece(QEntity* root, int kind, const QColor& color, GpuGeometry::Layout layout) {
  Piece p;
  p.entity = new QEntity(root);
  p.renderer = new QGeometryRenderer(p.entity);
  p.gpu = std::make_shared<GpuGeometry>(p.renderer, layout);
  p.material = materials_.create(Kind(kind), color, p.entity, layout == GpuGeometry::Layout::Soup);
  p.entity->addComponent(p.renderer);
  p.entity->addComponent(p.material);
  return p;
}

void ModelView::update(const State& s) {
  const State old = state_;
  state_ = s;
  const bool isTets = s.data.kind() == DataKind::TetMesh;
  const bool needsEdges = s.mode == DisplayMode::Edges || s.mode == DisplayMode::FacesAndEdges;
  const bool dataChanged = first_ || old.data.identity() != s.data.identity();
  first_ = false;
  const bool qualityChanged = old.qualityColors != s.qualityColors || old.quality != s.quality;
  const bool cutChanged = isTets && !(old.clip == s.clip) &&
                          ((old.clip.enabled && old.clip.cells) || (s.clip.enabled && s.clip.cells));
  if (dataChanged || qualityChanged || cutChanged || (needsEdges && !haveEdges_)) buildMain();
  if (dataChanged || old.selection.identity() != s.selection.identity()) {
    std::vector<std::int32_t> faces;
    if (auto sel = s.selection.get<FaceSelection>()) faces = sel->faces;
    buildOverlay(selection_, std::move(faces), selectionGeneration_);
  }
  if (dataChanged || old.preview != s.preview) buildOverlay(preview_, s.preview, previewGeneration_);
  if (dataChanged || old.highlight != s.highlight) buildOverlay(highlight_, s.highlight, highlightGeneration_);
  if (dataChanged) setLines(box_, boxLines(s.data.bounds()));
  if (auto image = s.data.get<ImageVolume>()) {
    if (!slices_) slices_ = std::make_unique<SliceView>(root_, materials_);
    slices_->update(std::move(image), s.slices, s.visible);
  } else if (slices_) {
    slices_->update(nullptr, s.slices, false);
  }

  SceneMaterials::setColor(faces_.material, s.color);
  SceneMaterials::setColor(soup_.material, s.color);
  SceneMaterials::setColor(points_.material, s.color);
  SceneMaterials::setColor(edges_.material, s.mode == DisplayMode::Edges ? s.color : darker(s.color));
  materials_.setClipExempt(faces_.material, isTets && s.clip.cells);
  materials_.setClipExempt(soup_.material, isTets && s.clip.cells);
  materials_.setClipExempt(edges_.material, isTets && s.clip.cells);
  refreshVisibility();
}

void ModelView::refreshVisibility() {
  const DisplayMode m = state_.mode;
  const bool v = state_.visible;
  const bool molecule = state_.data.kind() == DataKind::Molecule;
  const bool faces = m == DisplayMode::Faces || m == DisplayMode::FacesAndEdges;
  faces_.gpu->setVisible(v && faces_.hasGeometry && faces);
  soup_.gpu->setVisible(v && soup_.hasGeometry && faces);
  edges_.gpu->setVisible(v && edges_.hasGeometry && (m == DisplayMode::Edges || m == DisplayMode::FacesAndEdges));
  points_.gpu->setVisible(v && points_.hasGeometry && (m == DisplayMode::Points || molecule));
  selection_.gpu->setVisible(v && selection_.hasGeometry);
  preview_.gpu->setVisible(v && preview_.hasGeometry);
  highlight_.gpu->setVisible(v && highlight_.hasGeometry);
  box_.gpu->setVisible(v && box_.hasGeometry && (state_.boundingBox || state_.data.kind() == DataKind::Image));
}

void ModelView::finishedOne() {
  --pending_;
  refreshVisibility();
  emit built();
}

void ModelView::buildMain() {
  const int generation = ++mainGeneration_;
  const Data data = state_.data;
  const bool wantEdges = true;  // cheap next to the rest, and switching modes then needs no rebuild
  const auto quality = state_.qualityColors ? state_.quality : nullptr;
  const ClipPlane clip = state_.clip;
  auto neighbors = neighborsOf_ == data.identity() ? neighbors_ : nullptr;
  ++pending_;
  auto* watcher = new QFutureWatcher<Built>(this);
  connect(watcher, &QFutureWatcher<Built>::finished, this, [this, watcher, generation, data] {
    watcher->deleteLater();
    if (generation == mainGeneration_) {
      Built b = watcher->result();
      if (b.neighbors) {
        neighbors_ = b.neighbors;
        neighborsOf_ = data.identity();
      }
      setTriangles(faces_, b.arrays);
      setSoup(soup_, b.arrays);
      setLines(edges_, b.arrays);
      setPoints(points_, b.arrays);
      haveEdges_ = wantEdges;
    }
    finishedOne();
  });
  watcher->setFuture(QtConcurrent::run(pool_, [data, quality, clip, neighbors, wantEdges]() mutable {
    Built b;
    DisplayTriangles dt;
    if (auto s = data.get<SurfaceMesh>()) {
      dt = surfaceTriangles(*s, quality.get());
    } else if (auto t = data.get<TetMesh>()) {
      if (!neighbors) neighbors = std::make_shared<const TetAdjacency>(tetNeighbors(*t));
      b.neighbors = neighbors;
      dt = tetTriangles(*t, *neighbors, clip, quality.get());
    } else {
      b.arrays = pointArrays(dataPoints(data));
      return b;
    }
    RenderStyle style;
    style.qualityColors = quality != nullptr;
    const QualityScale scale = qualityScaleFor(data.kind());
    style.qualityLo = scale.lo;
    style.qualityHi = scale.hi;
    style.edges = wantEdges;
    b.arrays = buildRenderArrays(dt, style);
    return b;
  }));
}

void ModelView::buildOverlay(Piece& piece, std::vector<std::int32_t> elements, int& generationRef) {
  const int generation = ++generationRef;
  if (elements.empty()) {
    piece.hasGeometry = false;
    piece.gpu->upload(RenderArrays{});
    refreshVisibility();
    return;
  }
  const Data data = state_.data;
  ++pending_;
  auto* watcher = new QFutureWatcher<RenderArrays>(this);
  Piece* target = &piece;
  int* counter = &generationRef;
  connect(watcher, &QFutureWatcher<RenderArrays>::finished, this, [this, watcher, generation, target, counter] {
    watcher->deleteLater();
    if (generation == *counter) setSoup(*target, watcher->result());
    finishedOne();
  });
  watcher->setFuture(QtConcurrent::run(pool_, [data, elements = std::move(elements)] {
    RenderStyle style;
    style.edges = false;
    style.soup = true;
    return buildRenderArrays(elementTriangles(data, elements), style);
  }));
}

GpuGeometry::GpuGeometry(QGeometryRenderer* renderer, Layout layout) : renderer_(renderer), layout_(layout) {
  auto* g = new Qt3DCore::QGeometry(renderer);
  vertices_ = new Qt3DCore::QBuffer(g);
  auto attribute = [&](const QString& name, QAttribute::VertexBaseType type, uint size, uint offset, uint stride) {
    auto* a = new QAttribute(g);
    a->setName(name);
    a->setAttributeType(QAttribute::VertexAttribute);
    a->setVertexBaseType(type);  // integer types reach the shader normalized to [0, 1]
    a->setVertexSize(size);
    a->setBuffer(vertices_);
    a->setByteOffset(offset);
    a->setByteStride(stride);
    a->setCount(0);
    g->addAttribute(a);
    vertexAttributes_.push_back(a);
    return a;
  };
  const QString position = QAttribute::defaultPositionAttributeName();
  switch (layout) {
    case Layout::Triangles:
      g->setBoundingVolumePositionAttribute(attribute(position, QAttribute::Float, 3, 0, RenderArrays::kIndexedStride));
      attribute(QAttribute::defaultNormalAttributeName(), QAttribute::Float, 3, 12, RenderArrays::kIndexedStride);
      break;
    case Layout::Soup:
      g->setBoundingVolumePositionAttribute(attribute(position, QAttribute::Float, 3, 0, RenderArrays::kSoupStride));
      attribute(QAttribute::defaultColorAttributeName(), QAttribute::UnsignedByte, 4, 12, RenderArrays::kSoupStride);
      break;
    case Layout::Lines:
    case Layout::Points: g->setBoundingVolumePositionAttribute(attribute(position, QAttribute::Float, 3, 0, 12)); break;
  }
  if (layout == Layout::Triangles || layout == Layout::Lines) {
    indices_ = new Qt3DCore::QBuffer(g);
    index_ = new QAttribute(g);
    index_->setAttributeType(QAttribute::IndexAttribute);
    index_->setVertexBaseType(QAttribute::UnsignedInt);
    index_->setBuffer(indices_);
    index_->setCount(0);
    g->addAttribute(index_);
  }
  renderer->setPrimitiveType(layout == Layout::Lines    ? QGeometryRenderer::Lines
                             : layout == Layout::Points ? QGeometryRenderer::Points
                                                        : QGeometryRenderer::Triangles);
  renderer->setVertexCount(0);
  renderer->setGeometry(g);
}

bool GpuGeometry::upload(const RenderArrays& a) {
  uint vertexCount = 0, drawCount = 0;
  switch (layout_) {
    case Layout::Triangles:
      vertexCount = a.vertexCount;
      drawCount = a.indexCount;
      vertices_->setData(a.vertices);
      indices_->setData(a.indices);
      break;
    case Layout::Soup:
      vertexCount = drawCount = a.soupVertexCount;
      vertices_->setData(a.soup);
      break;
    case Layout::Lines:
      vertexCount = a.pointCount;
      drawCount = a.edgeIndexCount;
      vertices_->setData(a.points);
      indices_->setData(a.edges);
      break;
    case Layout::Points:
      vertexCount = drawCount = a.pointCount;
      vertices_->setData(a.points);
      break;
  }
  vertexCount_ = vertexCount;
  drawCount_ = drawCount;
  applyCounts();
  return drawCount > 0;
}

void GpuGeometry::setVisible(bool visible) {
  if (visible == visible_) return;
  visible_ = visible;
  applyCounts();
}

void GpuGeometry::applyCounts() {
  // A vertex count of 0 means "count from the attributes" to Qt3D, so hiding empties them all.
  for (QAttribute* attr : vertexAttributes_) attr->setCount(visible_ ? vertexCount_ : 0);
  if (index_) index_->setCount(visible_ ? drawCount_ : 0);
  renderer_->setVertexCount(visible_ ? int(drawCount_) : 0);
}

void ModelView::setTriangles(Piece& p, const RenderArrays& a) { p.hasGeometry = p.gpu->upload(a); }

void ModelView::setSoup(Piece& p, const RenderArrays& a) {
  p.hasGeometry = p.gpu->upload(a);
  if (&p == &soup_)
    SceneMaterials::setColorMode(p.material, state_.qualityColors && state_.quality ? SceneMaterials::PerVertex : SceneMaterials::Tinted);
}

void ModelView::setLines(Piece& p, const RenderArrays& a) { p.hasGeometry = p.gpu->upload(a); }
void ModelView::setPoints(Piece& p, const RenderArrays& a) { p.hasGeometry = p.gpu->upload(a); }

}  // namespace bimesh::studio
