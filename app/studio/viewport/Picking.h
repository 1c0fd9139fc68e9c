#pragma once
// Which faces of a surface the mouse picks: by a click (the first face the ray hits), a
// rectangle or a brush (faces facing the camera whose centre is inside).

#include "viewport/CameraMath.h"

#include <bimesh/mesh/SurfaceMesh.h>

#include <QRectF>

#include <cstdint>
#include <vector>

namespace bimesh::studio {

// -1 when the ray misses; *distance is where along the ray it hits.
int pickFace(const SurfaceMesh& mesh, const Ray& ray, double* distance = nullptr);
std::vector<std::int32_t> facesInRect(const SurfaceMesh& mesh, const QMatrix4x4& viewProjection, QSize viewport,
                                      const QRectF& rect, const Vec3& eye);
std::vector<std::int32_t> facesInSphere(const SurfaceMesh& mesh, const Vec3& center, double radius, const Vec3& eye);

}  // namespace bimesh::studio
