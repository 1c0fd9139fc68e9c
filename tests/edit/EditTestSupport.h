#pragma once
// Checks and inputs shared by the surface editing tests.

#include "../support/TestMeshes.h"

#include <bimesh/core/Progress.h>
#include <bimesh/geometry/SelfIntersection.h>
#include <bimesh/geometry/SurfaceDistance.h>
#include <bimesh/io/MeshIO.h>
#include <bimesh/quality/Quality.h>

#include <gtest/gtest.h>

#include <functional>
#include <memory>

namespace bimesh::test {

// The quality of the mesh as stored, after asserting it is a valid, consistently oriented
// manifold (closed when asked).
inline SurfaceQuality expectValid(const SurfaceMesh& mesh, bool closed) {
  const TriangleArrays a = toArrays(mesh, true);
  const SurfaceQuality q = analyzeSurface(a.points, a.triangles);
  EXPECT_TRUE(q.manifold) << q.nonManifoldEdges << " non-manifold edges, " << q.nonManifoldVertices << " vertices";
  EXPECT_TRUE(q.consistentlyOriented) << q.inconsistentEdges << " inconsistent edges";
  EXPECT_EQ(q.degenerateTriangles, 0u);
  if (closed) {
    EXPECT_TRUE(q.closed) << q.boundaryEdges << " border edges";
  }
  for (auto v : mesh.vertices()) EXPECT_FALSE(mesh.is_isolated(v)) << "vertex " << v.idx() << " has no face";
  return q;
}

// The triangles of `a` for which `drop` is false, with the vertices they use.
inline TriangleArrays withoutFaces(const TriangleArrays& a, const std::function<bool(const Vec3& centre)>& drop) {
  TriangleArrays out;
  out.points = a.points;
  for (const Triangle& t : a.triangles)
    if (!drop((a.points[t[0]] + a.points[t[1]] + a.points[t[2]]) / 3.0)) out.triangles.push_back(t);
  std::vector<std::int32_t> index(out.points.size(), -1);
  TriangleArrays compact;
  for (Triangle& t : out.triangles)
    for (std::int32_t& v : t) {
      if (index[v] < 0) {
        index[v] = std::int32_t(compact.points.size());
        compact.points.push_back(out.points[v]);
      }
      v = index[v];
    }
  compact.triangles = out.triangles;
  return compact;
}

inline double minAngleOfFaces(const TriangleArrays& a, const std::vector<std::size_t>& faces) {
  double lo = 180;
  for (std::size_t f : faces) {
    const Triangle& t = a.triangles[f];
    const auto ang = triangleAngles(a.points[t[0]], a.points[t[1]], a.points[t[2]]);
    lo = std::min({lo, ang[0], ang[1], ang[2]});
  }
  return lo;
}

// A surface from shared/data (e.g. "surface-bio/gamer_single-TT.off"), or null when the folder
// is absent (the caller skips).
inline std::shared_ptr<const SurfaceMesh> sharedSurface(const std::string& relative) {
  const std::filesystem::path dir = sharedData();
  if (dir.empty() || !std::filesystem::exists(dir / relative)) return nullptr;
  return readFile(dir / relative).data.get<SurfaceMesh>();
}

#define BIMESH_SHARED_SURFACE(var, relative)                                    \
  const auto var = ::bimesh::test::sharedSurface(relative);                    \
  if (!var) GTEST_SKIP() << relative << " is not in shared/data"

// The two-sided Hausdorff distance between the surfaces as stored, over their diagonal.
inline double relativeHausdorff(const SurfaceMesh& a, const SurfaceMesh& b, std::size_t samples = 20000) {
  const TriangleArrays x = toArrays(a, false), y = toArrays(b, false);
  return surfaceDistance(x, y, samples).hausdorff / a.bounds().diagonal();
}

// A cube whose triangles each have their own three points (a triangle soup), moved by `jitter`.
inline TriangleArrays cubeSoup(double jitter) {
  const TriangleArrays cube = cubeSurface();
  TriangleArrays soup;
  int k = 0;
  for (const Triangle& t : cube.triangles) {
    Triangle u;
    for (int c = 0; c < 3; ++c) {
      u[c] = std::int32_t(soup.points.size());
      soup.points.push_back(cube.points[t[c]] + jitter * Vec3(std::sin(k), std::cos(3 * k), std::sin(7 * k)));
      ++k;
    }
    soup.triangles.push_back(u);
  }
  return soup;
}

inline Progress quietProgress() {
  static ProgressSink sink;
  return Progress(sink);
}

}  // namespace bimesh::test
