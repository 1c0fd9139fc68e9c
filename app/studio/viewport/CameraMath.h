#pragma once
// Camera placement and mouse navigation as plain math (ParaView/MeshLab style: orbit about the
// view centre, pan in the view plane, dolly towards the centre), and the mapping between
// pixels and rays that picking needs.

#include <bimesh/core/Geometry.h>

#include <QMatrix4x4>
#include <QPointF>
#include <QRectF>
#include <QSize>

#include <optional>

namespace bimesh::studio {

struct CameraState {
  Vec3 position{0, 0, 5};
  Vec3 center{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fovDegrees = 30.0;

  Vec3 forward() const { return (center - position).normalized(); }
  Vec3 right() const { return forward().cross(up).normalized(); }
  double distance() const { return (center - position).norm(); }
};

struct Ray {
  Vec3 origin, direction;  // direction has unit length
};

// Looks at the box from `direction` (pointing from the scene towards the camera), with `up`.
CameraState lookAtBox(const BoundingBox& box, const Vec3& direction, const Vec3& up, double fovDegrees, double aspect);
// Keeps the direction, re-centres and sets the distance so the box fills the view.
CameraState fitBox(const CameraState& camera, const BoundingBox& box, double aspect);
CameraState orbit(const CameraState& camera, double dxPixels, double dyPixels);
CameraState pan(const CameraState& camera, double dxPixels, double dyPixels, int viewportHeight);
CameraState dolly(const CameraState& camera, double factor);
// Zooms onto a rectangle of the viewport (pixels, y down).
CameraState zoomToRect(const CameraState& camera, const QRectF& rect, QSize viewport);
// Near and far planes that hold the box without wasting depth precision.
std::pair<double, double> clipRange(const CameraState& camera, const BoundingBox& box);

// Pixels are in the widget's coordinates (y down); viewProjection = projection * view.
Ray rayThrough(const QMatrix4x4& viewProjection, const QPointF& pixel, QSize viewport);
std::optional<QPointF> projectToPixel(const QMatrix4x4& viewProjection, const Vec3& p, QSize viewport);

}  // namespace bimesh::studio
