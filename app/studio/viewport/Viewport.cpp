#include "viewport/Viewport.h"

#include "document/Document.h"
#include "quality/QualityCache.h"
#include "viewport/CameraMath.h"
#include "viewport/ModelView.h"
#include "viewport/Picking.h"
#include "viewport/SceneMaterials.h"

#include <bimesh/mesh/SurfaceMesh.h>

#include <Qt3DCore/QEntity>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraLens>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QLayerFilter>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QNoDraw>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSettings>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QViewport>

#include <QEventLoop>
#include <QMouseEvent>
#include <QRubberBand>
#include <QThread>
#include <QMimeData>
#include <QDropEvent>
#include <QThreadPool>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <array>
#include <cmath>
#include <map>
#include <set>

namespace bimesh::studio {

using namespace Qt3DRender;
using Qt3DCore::QEntity;

namespace {

QVector3D q(const Vec3& v) { return QVector3D(float(v.x()), float(v.y()), float(v.z())); }

QLayer* addLayer(QEntity* e) {
  auto* layer = new QLayer(e);
  layer->setRecursive(true);
  e->addComponent(layer);
  return layer;
}

SelectMode modeFor(Qt::KeyboardModifiers mods, SelectMode plain) {
  if (mods & Qt::ControlModifier) return SelectMode::Remove;
  if (mods & Qt::ShiftModifier) return SelectMode::Add;
  return plain;
}

}  // namespace

struct Viewport::Private {
  Viewport* self;
  Document& doc;
  QualityCache& quality;
  Qt3DExtras::Qt3DWindow* window = nullptr;
  QWidget* container = nullptr;
  QEntity* root = nullptr;
  QEntity* sceneRoot = nullptr;
  QEntity* overlayRoot = nullptr;
  QRenderCapture* capture = nullptr;
  std::unique_ptr<SceneMaterials> materials;
  QThreadPool* pool = nullptr;
  std::map<ModelId, ModelView*> views;
  QGeometryRenderer* planeRenderer = nullptr;
  std::unique_ptr<GpuGeometry> planeGpu, backgroundGpu;
  QEntity* planeEntity = nullptr;

  DisplayMode mode = DisplayMode::Faces;
  Shading shading = Shading::Flat;
  bool boundingBox = false;
  bool qualityColors = false;
  ClipPlane clip;
  ModelId highlightModel = 0;
  std::vector<std::int32_t> highlight;
  std::map<ModelId, ImageSlices> slices;

  CameraState camera;
  bool cameraPlaced = false;

  Tool tool = Tool::Navigate;
  ModelId selectionTarget = 0;
  int brushRadius = 24;
  std::set<std::int32_t> brushed;
  Qt::MouseButton dragButton = Qt::NoButton;
  Qt::KeyboardModifiers dragModifiers;
  QPoint pressPos, lastPos;
  bool dragged = false;
  QRubberBand* band = nullptr;

  Private(Viewport* v, Document& d, QualityCache& qc) : self(v), doc(d), quality(qc) {}

  QSize size() const { return container->size(); }
  double aspect() const { return double(std::max(1, size().width())) / double(std::max(1, size().height())); }

  void buildScene() {
    window = new Qt3DExtras::Qt3DWindow;
    container = QWidget::createWindowContainer(window, self);
    container->setFocusPolicy(Qt::StrongFocus);
    container->setMinimumSize(200, 150);
    auto* layout = new QVBoxLayout(self);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(container);
    window->renderSettings()->setRenderPolicy(QRenderSettings::OnDemand);

    root = new QEntity;
    materials = std::make_unique<SceneMaterials>(root);
    auto* background = new QEntity(root);
    QLayer* backgroundLayer = addLayer(background);
    sceneRoot = new QEntity(root);
    QLayer* sceneLayer = addLayer(sceneRoot);
    overlayRoot = new QEntity(root);
    QLayer* overlayLayer = addLayer(overlayRoot);

    // A full-screen pair of triangles behind everything: the gradient.
    {
      auto* renderer = new QGeometryRenderer(background);
      backgroundGpu = std::make_unique<GpuGeometry>(renderer, GpuGeometry::Layout::Soup);
      backgroundGpu->upload(screenQuad());
      background->addComponent(renderer);
      background->addComponent(materials->create(SceneMaterials::Kind::Background, Qt::black, background));
    }
    // The clip plane's frame.
    planeEntity = new QEntity(sceneRoot);
    planeRenderer = new QGeometryRenderer(planeEntity);
    planeGpu = std::make_unique<GpuGeometry>(planeRenderer, GpuGeometry::Layout::Lines);
    QMaterial* planeMaterial = materials->create(SceneMaterials::Kind::Lines, QColor(0xc9, 0xa8, 0x4c), planeEntity);
    materials->setClipExempt(planeMaterial, true);
    planeEntity->addComponent(planeRenderer);
    planeEntity->addComponent(planeMaterial);
    planeGpu->setVisible(false);

    // Frame graph: clear, background, scene, then (after clearing depth) the highlight on top.
    // The capture sits on the last branch: it reads the frame after every pass has drawn.
    auto* surface = new QRenderSurfaceSelector;
    surface->setSurface(window);
    auto* viewport = new QViewport(surface);
    auto* cameraSelector = new QCameraSelector(viewport);
    cameraSelector->setCamera(window->camera());
    auto* clear = new QClearBuffers(cameraSelector);
    clear->setBuffers(QClearBuffers::ColorDepthBuffer);
    clear->setClearColor(QColor(0x1f, 0x23, 0x2d));
    new QNoDraw(clear);
    (new QLayerFilter(cameraSelector))->addLayer(backgroundLayer);
    (new QLayerFilter(cameraSelector))->addLayer(sceneLayer);
    auto* clearDepth = new QClearBuffers(cameraSelector);
    clearDepth->setBuffers(QClearBuffers::DepthBuffer);
    new QNoDraw(clearDepth);
    capture = new QRenderCapture(cameraSelector);
    (new QLayerFilter(capture))->addLayer(overlayLayer);
    window->setActiveFrameGraph(surface);
    window->setRootEntity(root);

    window->installEventFilter(self);
    pool = new QThreadPool(self);
    pool->setMaxThreadCount(std::max(1, QThread::idealThreadCount() - 1));
    camera = lookAtBox({}, Vec3(1, 1, 1), Vec3(0, 0, 1), 30.0, aspect());
    applyCamera();
  }

  BoundingBox sceneBounds() const {
    BoundingBox b = doc.bounds(true);
    if (b.empty()) b = doc.bounds(false);
    return b;
  }

  void applyCamera() {
    QCamera* c = window->camera();
    c->setPosition(q(camera.position));
    c->setViewCenter(q(camera.center));
    c->setUpVector(q(camera.up));
    const auto [nearPlane, farPlane] = clipRange(camera, sceneBounds());
    c->lens()->setPerspectiveProjection(float(camera.fovDegrees), float(aspect()), float(nearPlane), float(farPlane));
  }

  QMatrix4x4 viewProjection() const {
    QMatrix4x4 view, proj;
    view.lookAt(q(camera.position), q(camera.center), q(camera.up));
    const auto [nearPlane, farPlane] = clipRange(camera, sceneBounds());
    proj.perspective(float(camera.fovDegrees), float(aspect()), float(nearPlane), float(farPlane));
    return proj * view;
  }

  ModelView::State stateFor(const Model& m) {
    ModelView::State s;
    s.data = m.data;
    s.color = m.color;
    s.visible = m.visible;
    s.mode = mode;
    s.boundingBox = boundingBox;
    s.clip = clip;
    s.qualityColors = qualityColors;
    if (qualityColors) s.quality = quality.request(m.data);
    for (ModelId c : doc.children(m.id))
      if (const Model* cm = doc.model(c); cm && cm->data.kind() == DataKind::Selection) s.selection = cm->data;
    if (m.id == selectionTarget) s.preview.assign(brushed.begin(), brushed.end());
    if (m.id == highlightModel) s.highlight = highlight;
    if (auto it = slices.find(m.id); it != slices.end()) s.slices = it->second;
    return s;
  }

  void refresh(ModelId id) {
    const Model* m = doc.model(id);
    if (!m) return;
    if (m->data.kind() == DataKind::Selection) {
      refresh(m->source);
      return;
    }
    auto it = views.find(id);
    if (it == views.end()) {
      auto* view = new ModelView(sceneRoot, overlayRoot, *materials, pool, self);
      QObject::connect(view, &ModelView::built, self, [this] {
        if (!self->isBusy()) emit self->geometryReady();
      });
      it = views.emplace(id, view).first;
    }
    it->second->update(stateFor(*m));
    window->requestUpdate();
  }

  void refreshAll() {
    for (const Model& m : doc.models())
      if (m.data.kind() != DataKind::Selection) refresh(m.id);
    updatePlaneFrame();
  }

  void remove(ModelId id) {
    auto it = views.find(id);
    if (it != views.end()) {
      delete it->second;
      views.erase(it);
    }
    if (id == highlightModel) {
      highlightModel = 0;
      highlight.clear();
    }
  }

  void updatePlaneFrame() {
    const BoundingBox b = sceneBounds();
    const bool on = clip.enabled && !b.empty();
    planeGpu->setVisible(on && planeGpu->upload(planeFrame(clip.normal, clip.offset, b.center(), 0.7 * b.diagonal())));
  }

  // The first visible surface under the pixel: its model, face and the point hit.
  bool pickSurface(const QPoint& pixel, ModelId only, ModelId* model, int* face, Vec3* point) {
    const Ray ray = rayThrough(viewProjection(), pixel, size());
    double best = std::numeric_limits<double>::infinity();
    for (const Model& m : doc.models()) {
      if ((only && m.id != only) || (!only && !m.visible)) continue;
      auto mesh = m.data.get<SurfaceMesh>();
      if (!mesh) continue;
      double t = 0;
      const int f = pickFace(*mesh, ray, &t);
      if (f >= 0 && t < best && (!clip.enabled || clip.keeps(ray.origin + t * ray.direction))) {
        best = t;
        *model = m.id;
        *face = f;
        *point = ray.origin + t * ray.direction;
      }
    }
    return std::isfinite(best);
  }

  std::shared_ptr<const SurfaceMesh> targetMesh() const {
    const Model* m = doc.model(selectionTarget);
    return m ? m->data.get<SurfaceMesh>() : nullptr;
  }

  void brushAt(const QPoint& pixel) {
    auto mesh = targetMesh();
    ModelId model = 0;
    int face = -1;
    Vec3 hit;
    if (!mesh || !pickSurface(pixel, selectionTarget, &model, &face, &hit)) return;
    const double depth = (hit - camera.position).norm();
    const double perPixel = 2.0 * depth * std::tan(0.5 * camera.fovDegrees * M_PI / 180.0) / std::max(1, size().height());
    for (std::int32_t f : facesInSphere(*mesh, hit, brushRadius * perPixel, camera.position)) brushed.insert(f);
    refresh(selectionTarget);
  }

  void showBand(const QPoint& a, const QPoint& b) {
    if (!band) band = new QRubberBand(QRubberBand::Rectangle);
    const QRect r = QRect(a, b).normalized();
    band->setGeometry(QRect(container->mapToGlobal(r.topLeft()), r.size()));
    band->show();
  }

  void hideBand() {
    if (band) band->hide();
  }

  void finishSelection(const QPoint& pos) {
    auto mesh = targetMesh();
    if (!mesh) {
      emit self->message(tr("Choose a surface in the models list to select its faces"));
      return;
    }
    std::vector<std::int32_t> faces;
    SelectMode m = SelectMode::Replace;
    if (tool == Tool::PickFaces || (tool == Tool::RectangleSelect && !dragged)) {
      ModelId model = 0;
      int face = -1;
      Vec3 hit;
      if (pickSurface(pos, selectionTarget, &model, &face, &hit)) faces.push_back(face);
      m = modeFor(dragModifiers, SelectMode::Replace);
    } else if (tool == Tool::RectangleSelect) {
      faces = facesInRect(*mesh, viewProjection(), size(), QRectF(QRect(pressPos, pos).normalized()), camera.position);
      m = modeFor(dragModifiers, SelectMode::Replace);
    } else if (tool == Tool::BrushSelect) {
      faces.assign(brushed.begin(), brushed.end());
      brushed.clear();
      m = (dragModifiers & Qt::ControlModifier) ? SelectMode::Remove : SelectMode::Add;
      refresh(selectionTarget);
    }
    emit self->selectionRequested(selectionTarget, faces, m);
  }

  static QString tr(const char* s) { return Viewport::tr(s); }
};

Viewport::Viewport(Document& doc, QualityCache& quality, QWidget* parent)
    : QWidget(parent), d(std::make_unique<Private>(this, doc, quality)) {
  d->buildScene();
  connect(&doc, &Document::modelAdded, this, [this](ModelId id) {
    const bool first = !d->cameraPlaced && !d->sceneBounds().empty();
    d->refresh(id);
    if (first) {
      d->cameraPlaced = true;
      setStandardView(StandardView::Isometric);
    }
    d->updatePlaneFrame();
  });
  connect(&doc, &Document::modelAboutToBeRemoved, this, [this](ModelId id) { d->remove(id); });
  connect(&doc, &Document::modelRemoved, this, [this](ModelId) {
    d->refreshAll();  // a removed selection changes its surface's overlay
  });
  connect(&doc, &Document::modelChanged, this, [this](ModelId id, int) {
    d->refresh(id);
    d->updatePlaneFrame();
  });
  connect(&doc, &Document::cleared, this, [this] {
    for (auto& [id, v] : d->views) delete v;
    d->views.clear();
    d->slices.clear();
    d->cameraPlaced = false;
  });
  connect(&quality, &QualityCache::ready, this, [this] {
    if (d->qualityColors) d->refreshAll();
  });
  for (const Model& m : doc.models()) d->refresh(m.id);
}

Viewport::~Viewport() {
  delete d->band;
  for (auto& [id, v] : d->views) delete v;
  d->views.clear();
  d->pool->waitForDone();
}

DisplayMode Viewport::displayMode() const { return d->mode; }
void Viewport::setDisplayMode(DisplayMode mode) {
  d->mode = mode;
  d->refreshAll();
}
Shading Viewport::shading() const { return d->shading; }
void Viewport::setShading(Shading shading) {
  d->shading = shading;
  d->materials->setFlatShading(shading == Shading::Flat);
  d->window->requestUpdate();
}
bool Viewport::boundingBoxVisible() const { return d->boundingBox; }
void Viewport::setBoundingBoxVisible(bool on) {
  d->boundingBox = on;
  d->refreshAll();
}
bool Viewport::qualityColors() const { return d->qualityColors; }
void Viewport::setQualityColors(bool on) {
  d->qualityColors = on;
  d->refreshAll();
}
ClipPlane Viewport::clipPlane() const { return d->clip; }
void Viewport::setClipPlane(const ClipPlane& clip) {
  if (clip == d->clip) return;
  d->clip = clip;
  d->materials->setClipPlane(clip);
  d->refreshAll();
}

void Viewport::setStandardView(StandardView view) {
  Vec3 dir(1, 1, 1), up(0, 0, 1);
  switch (view) {
    case StandardView::PlusX: dir = Vec3(1, 0, 0); break;
    case StandardView::MinusX: dir = Vec3(-1, 0, 0); break;
    case StandardView::PlusY: dir = Vec3(0, 1, 0); break;
    case StandardView::MinusY: dir = Vec3(0, -1, 0); break;
    case StandardView::PlusZ: dir = Vec3(0, 0, 1), up = Vec3(0, 1, 0); break;
    case StandardView::MinusZ: dir = Vec3(0, 0, -1), up = Vec3(0, 1, 0); break;
    case StandardView::Isometric: dir = Vec3(1, -1, 0.8); break;
  }
  d->camera = lookAtBox(d->sceneBounds(), dir, up, d->camera.fovDegrees, d->aspect());
  d->applyCamera();
}

Vec3 Viewport::viewDirection() const { return d->camera.forward(); }
Vec3 Viewport::viewCenter() const { return d->camera.center; }

void Viewport::lookAlong(const Vec3& forward) {
  if (forward.norm() == 0) return;
  const Vec3 f = forward.normalized();
  // Z up as in the standard views, Y when looking nearly along Z.
  const Vec3 up = std::abs(f.z()) > 0.9 ? Vec3::UnitY() : Vec3::UnitZ();
  d->camera = lookAtBox(d->sceneBounds(), -f, up, d->camera.fovDegrees, d->aspect());
  d->applyCamera();
}

void Viewport::rotateView(double degreesRight, double degreesUp) {
  d->camera = orbit(d->camera, degreesRight / 0.4, degreesUp / 0.4);  // orbit() turns 0.4° per pixel
  d->applyCamera();
}

void Viewport::zoomView(double factor) {
  d->camera = dolly(d->camera, factor);
  d->applyCamera();
}

void Viewport::fitToView() {
  d->camera = fitBox(d->camera, d->sceneBounds(), d->aspect());
  d->applyCamera();
}

ImageSlices Viewport::imageSlices(ModelId image) const {
  auto it = d->slices.find(image);
  return it == d->slices.end() ? ImageSlices{} : it->second;
}

void Viewport::setImageSlices(ModelId image, const ImageSlices& slices) {
  if (imageSlices(image) == slices) return;
  d->slices[image] = slices;
  d->refresh(image);
}

void Viewport::setHighlight(ModelId model, std::vector<std::int32_t> elements) {
  const ModelId old = d->highlightModel;
  d->highlightModel = model;
  d->highlight = std::move(elements);
  if (old && old != model) d->refresh(old);
  d->refresh(model);
}

void Viewport::clearHighlight() {
  const ModelId old = d->highlightModel;
  d->highlightModel = 0;
  d->highlight.clear();
  if (old) d->refresh(old);
}

Viewport::Tool Viewport::tool() const { return d->tool; }
void Viewport::setTool(Tool tool) {
  d->tool = tool;
  d->container->setCursor(tool == Tool::Navigate ? Qt::ArrowCursor : Qt::CrossCursor);
}
void Viewport::setSelectionTarget(ModelId surface) { d->selectionTarget = surface; }
void Viewport::setBrushRadius(int pixels) { d->brushRadius = std::max(1, pixels); }

QWindow* Viewport::renderWindow() const { return d->window; }

bool Viewport::isBusy() const {
  for (const auto& [id, v] : d->views)
    if (v->building()) return true;
  // Quality colours wait for the reports.
  if (d->qualityColors)
    for (const Model& m : d->doc.models())
      if (m.visible && (m.data.kind() == DataKind::Surface || m.data.kind() == DataKind::TetMesh) && !d->quality.find(m.data.identity()))
        return true;
  return false;
}

QImage Viewport::grabFrame(int timeoutMs) {
  // Render continuously while capturing, or the capture may wait for a frame that never comes.
  QRenderSettings* settings = d->window->renderSettings();
  const auto policy = settings->renderPolicy();
  settings->setRenderPolicy(QRenderSettings::Always);
  QImage image;
  QRenderCaptureReply* reply = d->capture->requestCapture();
  QEventLoop loop;
  connect(reply, &QRenderCaptureReply::completed, &loop, &QEventLoop::quit);
  QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
  if (!reply->isComplete()) loop.exec();
  if (reply->isComplete()) image = reply->image();
  delete reply;
  settings->setRenderPolicy(policy);
  return image;
}

bool Viewport::eventFilter(QObject* watched, QEvent* event) {
  if (watched != d->window) return QWidget::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::Resize:
      QTimer::singleShot(0, this, [this] { d->applyCamera(); });
      break;
    case QEvent::MouseButtonPress: {
      auto* e = static_cast<QMouseEvent*>(event);
      d->dragButton = e->button();
      d->dragModifiers = e->modifiers();
      d->pressPos = d->lastPos = e->position().toPoint();
      d->dragged = false;
      if (d->dragButton == Qt::LeftButton && d->tool == Tool::BrushSelect) {
        d->brushed.clear();
        d->brushAt(d->pressPos);
      }
      return true;
    }
    case QEvent::MouseMove: {
      auto* e = static_cast<QMouseEvent*>(event);
      const QPoint pos = e->position().toPoint();
      const QPoint delta = pos - d->lastPos;
      if (d->dragButton == Qt::NoButton) return false;
      if ((pos - d->pressPos).manhattanLength() > 3) d->dragged = true;
      d->lastPos = pos;
      const bool selecting = d->tool != Tool::Navigate;
      if (d->dragButton == Qt::LeftButton) {
        if (selecting && d->tool == Tool::BrushSelect) d->brushAt(pos);
        else if ((selecting && d->tool != Tool::PickFaces) || (d->dragModifiers & Qt::ControlModifier)) d->showBand(d->pressPos, pos);
        else if (d->dragModifiers & Qt::ShiftModifier) d->camera = pan(d->camera, delta.x(), delta.y(), d->size().height());
        else if (!selecting) d->camera = orbit(d->camera, delta.x(), delta.y());
      } else if (d->dragButton == Qt::MiddleButton) {
        d->camera = pan(d->camera, delta.x(), delta.y(), d->size().height());
      } else if (d->dragButton == Qt::RightButton) {
        if (selecting) d->camera = orbit(d->camera, delta.x(), delta.y());
        else d->camera = dolly(d->camera, std::pow(1.01, delta.y()));
      }
      d->applyCamera();
      return true;
    }
    case QEvent::MouseButtonRelease: {
      auto* e = static_cast<QMouseEvent*>(event);
      const QPoint pos = e->position().toPoint();
      d->hideBand();
      if (e->button() == Qt::LeftButton) {
        const bool zoomBox = d->tool == Tool::ZoomToRegion || (d->tool == Tool::Navigate && (d->dragModifiers & Qt::ControlModifier));
        if (zoomBox && d->dragged) {
          d->camera = zoomToRect(d->camera, QRectF(QRect(d->pressPos, pos).normalized()), d->size());
          d->applyCamera();
        } else if (d->tool == Tool::PickFaces || d->tool == Tool::RectangleSelect || d->tool == Tool::BrushSelect) {
          d->finishSelection(pos);
        }
      }
      d->dragButton = Qt::NoButton;
      return true;
    }
    case QEvent::MouseButtonDblClick: {
      auto* e = static_cast<QMouseEvent*>(event);
      ModelId model = 0;
      int face = -1;
      Vec3 hit;
      if (d->tool == Tool::Navigate && d->pickSurface(e->position().toPoint(), 0, &model, &face, &hit)) {
        const Vec3 shift = hit - d->camera.center;
        d->camera.center += shift;
        d->camera.position += shift;
        d->applyCamera();
        emit message(tr("Rotating about the picked point"));
      }
      return true;
    }
    case QEvent::Wheel: {
      auto* e = static_cast<QWheelEvent*>(event);
      d->camera = dolly(d->camera, std::pow(0.999, e->angleDelta().y()));
      d->applyCamera();
      return true;
    }
    case QEvent::DragEnter: {
      auto* e = static_cast<QDragEnterEvent*>(event);
      if (e->mimeData()->hasUrls()) e->acceptProposedAction();
      return true;
    }
    case QEvent::Drop: {
      auto* e = static_cast<QDropEvent*>(event);
      QStringList paths;
      for (const QUrl& url : e->mimeData()->urls())
        if (url.isLocalFile()) paths << url.toLocalFile();
      if (!paths.isEmpty()) emit filesDropped(paths);
      e->acceptProposedAction();
      return true;
    }
    default: break;
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace bimesh::studio
