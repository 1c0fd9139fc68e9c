#include "viewport/CameraMath.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace bimesh::studio {

namespace {

double radiusOf(const BoundingBox& box) { return box.empty() ? 1.0 : std::max(0.5 * box.diagonal(), 1e-9); }

double fitDistance(double radius, double fovDegrees, double aspect) {
  const double half = 0.5 * fovDegrees * M_PI / 180.0;
  const double horizontal = std::atan(std::tan(half) * std::max(aspect, 1e-3));
  return radius / std::sin(std::min(half, horizontal)) * 1.05;
}

Vec3 orthogonalUp(const Vec3& forward, const Vec3& up) {
  Vec3 u = up - up.dot(forward) * forward;
  if (u.norm() < 1e-9) u = forward.unitOrthogonal();
  return u.normalized();
}

}  // namespace

CameraState lookAtBox(const BoundingBox& box, const Vec3& direction, const Vec3& up, double fovDegrees, double aspect) {
  CameraState c;
  c.fovDegrees = fovDegrees;
  c.center = box.empty() ? Vec3::Zero() : box.center();
  const Vec3 d = direction.normalized();
  c.position = c.center + d * fitDistance(radiusOf(box), fovDegrees, aspect);
  c.up = orthogonalUp(-d, up);
  return c;
}

CameraState fitBox(const CameraState& camera, const BoundingBox& box, double aspect) {
  CameraState c = camera;
  const Vec3 back = -camera.forward();
  c.center = box.empty() ? Vec3::Zero() : box.center();
  c.position = c.center + back * fitDistance(radiusOf(box), c.fovDegrees, aspect);
  return c;
}

CameraState orbit(const CameraState& camera, double dx, double dy) {
  // Dragging right turns the scene right; dragging up tilts it away, about the view centre.
  constexpr double kDegreesPerPixel = 0.4;
  const double k = kDegreesPerPixel * M_PI / 180.0;
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(-dx * k, camera.up.normalized()) * Eigen::AngleAxisd(-dy * k, camera.right())).toRotationMatrix();
  CameraState c = camera;
  c.position = camera.center + r * (camera.position - camera.center);
  c.up = orthogonalUp((c.center - c.position).normalized(), r * camera.up);
  return c;
}

CameraState pan(const CameraState& camera, double dx, double dy, int height) {
  const double perPixel = 2.0 * camera.distance() * std::tan(0.5 * camera.fovDegrees * M_PI / 180.0) / std::max(1, height);
  const Vec3 shift = (-dx * camera.right() + dy * camera.up.normalized()) * perPixel;
  CameraState c = camera;
  c.position += shift;
  c.center += shift;
  return c;
}

CameraState dolly(const CameraState& camera, double factor) {
  CameraState c = camera;
  const double d = std::max(camera.distance() * factor, 1e-9);
  c.position = camera.center - camera.forward() * d;
  return c;
}

CameraState zoomToRect(const CameraState& camera, const QRectF& rect, QSize viewport) {
  if (rect.width() < 4 || rect.height() < 4 || viewport.isEmpty()) return camera;
  // Move the centre to the rectangle's centre in the view plane, then dolly in.
  const QPointF mid(0.5 * viewport.width(), 0.5 * viewport.height());
  CameraState c = pan(camera, -(rect.center().x() - mid.x()), -(rect.center().y() - mid.y()), viewport.height());
  const double scale = std::max(rect.width() / viewport.width(), rect.height() / viewport.height());
  return dolly(c, std::clamp(scale, 1e-4, 1.0));
}

std::pair<double, double> clipRange(const CameraState& camera, const BoundingBox& box) {
  const double r = radiusOf(box);
  const Vec3 center = box.empty() ? camera.center : box.center();
  const double toScene = (center - camera.position).dot(camera.forward());
  const double farPlane = std::max(toScene + 1.5 * r, 1e-6);
  const double nearPlane = std::max(toScene - 1.5 * r, farPlane * 1e-4);
  return {nearPlane, farPlane};
}

Ray rayThrough(const QMatrix4x4& viewProjection, const QPointF& pixel, QSize viewport) {
  const QMatrix4x4 inv = viewProjection.inverted();
  const float x = float(2.0 * pixel.x() / std::max(1, viewport.width()) - 1.0);
  const float y = float(1.0 - 2.0 * pixel.y() / std::max(1, viewport.height()));
  const QVector4D n = inv * QVector4D(x, y, -1.f, 1.f);
  const QVector4D f = inv * QVector4D(x, y, 1.f, 1.f);
  const Vec3 a(n.x() / n.w(), n.y() / n.w(), n.z() / n.w());
  const Vec3 b(f.x() / f.w(), f.y() / f.w(), f.z() / f.w());
  return {a, (b - a).normalized()};
}

std::optional<QPointF> projectToPixel(const QMatrix4x4& viewProjection, const Vec3& p, QSize viewport) {
  const QVector4D c = viewProjection * QVector4D(float(p.x()), float(p.y()), float(p.z()), 1.f);
  if (c.w() <= 0) return std::nullopt;
  return QPointF((c.x() / c.w() + 1.0) * 0.5 * viewport.width(), (1.0 - c.y() / c.w()) * 0.5 * viewport.height());
}

}  // namespace bimesh::studio
