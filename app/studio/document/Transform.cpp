#include "document/Transform.h"

#include <bimesh/core/Error.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/mesh/TetMesh.h>

#include <Eigen/Geometry>

#include <cmath>

namespace bimesh::studio {

namespace {
Vec3 apply(const Eigen::Matrix4d& m, const Vec3& p) { return (m * p.homogeneous()).hnormalized(); }
}  // namespace

Data transformData(const Data& data, const Eigen::Matrix4d& m) {
  const bool mirror = m.topLeftCorner<3, 3>().determinant() < 0;
  if (auto surface = data.get<SurfaceMesh>()) {
    if (!mirror) {
      // A copy keeps the halfedge structure and what the file held (split vertices, flips).
      auto out = std::make_shared<SurfaceMesh>(*surface);
      for (auto v : out->vertices()) out->set_point(v, SurfaceMesh::toPoint(apply(m, out->position(v))));
      return Data(std::shared_ptr<const SurfaceMesh>(std::move(out)));
    }
    TriangleArrays arrays = toArrays(*surface, true);
    for (Vec3& p : arrays.points) p = apply(m, p);
    for (Triangle& t : arrays.triangles) std::swap(t[1], t[2]);
    return Data(std::shared_ptr<const SurfaceMesh>(std::make_shared<SurfaceMesh>(buildSurfaceMesh(arrays))));
  }
  if (auto tets = data.get<TetMesh>()) {
    auto out = std::make_shared<TetMesh>(*tets);
    for (Vec3& p : out->points) p = apply(m, p);
    if (mirror) {
      for (Tet& t : out->tets) std::swap(t[2], t[3]);
      for (TetFace& f : out->faces) std::swap(f[1], f[2]);
    }
    return Data(std::shared_ptr<const TetMesh>(std::move(out)));
  }
  throw InputError(std::string("a ") + toString(data.kind()) + " cannot be transformed");
}

Eigen::Matrix4d makeTransform(const Eigen::Vector3d& t, const Eigen::Vector3d& rotDeg, const Eigen::Vector3d& s,
                              const Eigen::Vector3d& c) {
  const double k = M_PI / 180.0;
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(rotDeg.z() * k, Vec3::UnitZ()) * Eigen::AngleAxisd(rotDeg.y() * k, Vec3::UnitY()) *
                             Eigen::AngleAxisd(rotDeg.x() * k, Vec3::UnitX()))
                                .toRotationMatrix();
  Eigen::Affine3d a = Eigen::Translation3d(t + c) * Eigen::Affine3d(r) * Eigen::Scaling(s) * Eigen::Translation3d(-c);
  return a.matrix();
}

}  // namespace bimesh::studio
