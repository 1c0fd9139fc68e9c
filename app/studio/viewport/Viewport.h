#pragma once
// The central 3D view (Qt3D in a window container): every visible model, in points / edges /
// faces / faces+edges, flat or smooth, with bounding boxes, a cross-section, quality colours,
// histogram highlights and face selections, images as three orthogonal grey slices; standard views, fit, and ParaView-like mouse
// navigation (left: rotate, middle or Shift+left: pan, right or wheel: zoom, Ctrl+left: zoom to
// a rectangle, double-click: centre on the point). Qt3D stays inside the .cpp files.

#include "document/Model.h"
#include "selection/FaceSelectionOps.h"
#include "viewport/ViewOptions.h"

#include <QImage>
#include <QWindow>
#include <QWidget>

#include <memory>
#include <vector>

namespace bimesh::studio {

class Document;
class QualityCache;

class Viewport : public QWidget {
  Q_OBJECT
public:
  enum class StandardView { PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ, Isometric };
  enum class Tool { Navigate, PickFaces, RectangleSelect, BrushSelect, ZoomToRegion };

  Viewport(Document& doc, QualityCache& quality, QWidget* parent = nullptr);
  ~Viewport() override;

  DisplayMode displayMode() const;
  void setDisplayMode(DisplayMode mode);
  Shading shading() const;
  void setShading(Shading shading);
  bool boundingBoxVisible() const;
  void setBoundingBoxVisible(bool on);
  bool qualityColors() const;
  void setQualityColors(bool on);
  ClipPlane clipPlane() const;
  void setClipPlane(const ClipPlane& clip);

  void setStandardView(StandardView view);
  void fitToView();
  // Turns the camera about the view centre, as a mouse drag would.
  void rotateView(double degreesRight, double degreesUp);
  // Moves the camera towards the view centre (factor < 1) or away from it.
  void zoomView(double factor);
  // Where the camera looks (unit vector), for a cross-section facing the viewer.
  Vec3 viewDirection() const;
  // The point the camera looks at and turns about.
  Vec3 viewCenter() const;
  // Looks along a direction at the whole scene, e.g. straight at a cross-section's cut face.
  void lookAlong(const Vec3& forward);

  // Where an image model is sliced (three orthogonal slices, through its middle at first).
  ImageSlices imageSlices(ModelId image) const;
  void setImageSlices(ModelId image, const ImageSlices& slices);

  // Elements (faces or tets) of a model drawn on top in a highlight colour.
  void setHighlight(ModelId model, std::vector<std::int32_t> elements);
  void clearHighlight();

  Tool tool() const;
  void setTool(Tool tool);
  // The surface that the selection tools pick faces of.
  void setSelectionTarget(ModelId surface);
  void setBrushRadius(int pixels);

  // The Qt3D window inside the container, which gets the mouse events.
  QWindow* renderWindow() const;
  // True while geometry is still being built in the background.
  bool isBusy() const;
  // The next rendered frame (render capture), null when none came within the timeout.
  QImage grabFrame(int timeoutMs = 10000);

signals:
  void selectionRequested(bimesh::studio::ModelId surface, const std::vector<std::int32_t>& faces,
                          bimesh::studio::SelectMode mode);
  void geometryReady();
  void message(const QString& text);
  // Files dropped onto the 3D view (the window container does not pass them on).
  void filesDropped(const QStringList& paths);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  struct Private;
  std::unique_ptr<Private> d;
};

}  // namespace bimesh::studio
