#include "viewport/Picking.h"

#include <cmath>
#include <limits>

namespace bimesh::studio {

namespace {

struct FaceGeometry {
  Vec3 a, b, c;
};

FaceGeometry corners(const SurfaceMesh& mesh, SurfaceMesh::FaceHandle f) {
  FaceGeometry g;
  Vec3* out[3] = {&g.a, &g.b, &g.c};
  int k = 0;
  for (auto v : mesh.fv_range(f))
    if (k < 3) *out[k++] = mesh.position(v);
  return g;
}

bool facesEye(const FaceGeometry& g, const Vec3& eye) {
  const Vec3 n = (g.b - g.a).cross(g.c - g.a);
  return n.dot(eye - (g.a + g.b + g.c) / 3.0) > 0;
}

}  // namespace

int pickFace(const SurfaceMesh& mesh, const Ray& ray, double* distance) {
  int best = -1;
  double bestT = std::numeric_limits<double>::infinity();
  for (auto f : mesh.faces()) {
    const FaceGeometry g = corners(mesh, f);
    // Moeller-Trumbore, both sides.
    const Vec3 e1 = g.b - g.a, e2 = g.c - g.a;
    const Vec3 p = ray.direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-300) continue;
    const double inv = 1.0 / det;
    const Vec3 s = ray.origin - g.a;
    const double u = s.dot(p) * inv;
    if (u < 0 || u > 1) continue;
    const Vec3 q = s.cross(e1);
    const double v = ray.direction.dot(q) * inv;
    if (v < 0 || u + v > 1) continue;
    const double t = e2.dot(q) * inv;
    if (t > 0 && t < bestT) {
      bestT = t;
      best = f.idx();
    }
  }
  if (distance) *distance = bestT;
  return best;
}

std::vector<std::int32_t> facesInRect(const SurfaceMesh& mesh, const QMatrix4x4& viewProjection, QSize viewport,
                                      const QRectF& rect, const Vec3& eye) {
  std::vector<std::int32_t> out;
  for (auto f : mesh.faces()) {
    const FaceGeometry g = corners(mesh, f);
    if (!facesEye(g, eye)) continue;
    const auto px = projectToPixel(viewProjection, (g.a + g.b + g.c) / 3.0, viewport);
    if (px && rect.contains(*px)) out.push_back(f.idx());
  }
  return out;
}

std::vector<std::int32_t> facesInSphere(const SurfaceMesh& mesh, const Vec3& center, double radius, const Vec3& eye) {
  std::vector<std::int32_t> out;
  const double r2 = radius * radius;
  for (auto f : mesh.faces()) {
    const FaceGeometry g = corners(mesh, f);
    if ((((g.a + g.b + g.c) / 3.0) - center).squaredNorm() > r2 || !facesEye(g, eye)) continue;
    out.push_back(f.idx());
  }
  return out;
}

}  // namespace bimesh::studio
