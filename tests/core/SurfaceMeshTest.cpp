#include "../support/TestMeshes.h"

#include <bimesh/quality/Quality.h>

#include <gtest/gtest.h>

using namespace bimesh;

TEST(SurfaceMesh, BuildsAClosedManifoldWithoutCopies) {
  SurfaceBuildReport rep;
  SurfaceMesh m = buildSurfaceMesh(test::icosphere(2), &rep);
  EXPECT_EQ(m.n_faces(), 320u);
  EXPECT_EQ(m.n_vertices(), 162u);
  EXPECT_EQ(rep.duplicatedVertices, 0u);
  EXPECT_EQ(rep.flippedFaces, 0u);
  for (auto h : m.halfedges()) EXPECT_FALSE(m.is_boundary(h));
}

TEST(SurfaceMesh, InconsistentOrientationIsFixedInsideAndKeptForTheFile) {
  TriangleArrays a = test::icosphere(1);
  for (std::size_t f = 0; f < a.triangles.size(); f += 4) std::swap(a.triangles[f][1], a.triangles[f][2]);
  SurfaceBuildReport rep;
  SurfaceMesh m = buildSurfaceMesh(a, &rep);
  EXPECT_EQ(rep.flippedFaces, 20u);  // the minority was turned
  EXPECT_EQ(rep.duplicatedVertices, 0u);
  const TriangleArrays stored = toArrays(m, false);
  SurfaceQuality inside = analyzeSurface(stored.points, stored.triangles);
  EXPECT_TRUE(inside.consistentlyOriented);
  EXPECT_TRUE(inside.closed);
  const TriangleArrays asRead = toArrays(m, true);
  EXPECT_EQ(asRead.triangles, a.triangles) << "the file's triangles come back unchanged";
}

TEST(SurfaceMesh, NonManifoldFacesAreKeptWithVertexCopiesAndWeldedBack) {
  TriangleArrays a = test::cubeSurface();
  a.points.push_back(Vec3(0.5, -1, 0));
  a.triangles.push_back({0, 1, 8});  // a fin: edge 0-1 gets three faces
  a.triangles.push_back({0, 2, 3});  // a repeated face
  SurfaceBuildReport rep;
  SurfaceMesh m = buildSurfaceMesh(a, &rep);
  EXPECT_EQ(m.n_faces(), 14u);
  EXPECT_GT(rep.duplicatedVertices, 0u);
  const TriangleArrays back = toArrays(m, true);
  EXPECT_EQ(back.points.size(), 9u);
  SurfaceQuality q = analyzeSurface(back.points, back.triangles);
  SurfaceQuality direct = analyzeSurface(a.points, a.triangles);
  EXPECT_EQ(q.nonManifoldEdges, direct.nonManifoldEdges);
  EXPECT_EQ(q.euler, direct.euler);
  EXPECT_EQ(q.triangles, 14u);
}

TEST(SurfaceMesh, DegenerateIndexTriplesAreDroppedAndCounted) {
  TriangleArrays a = test::cubeSurface();
  a.triangles.push_back({1, 1, 2});
  SurfaceBuildReport rep;
  SurfaceMesh m = buildSurfaceMesh(a, &rep);
  EXPECT_EQ(rep.droppedDegenerate, 1u);
  EXPECT_EQ(m.n_faces(), 12u);
}

TEST(SurfaceMesh, OutOfRangeIndicesThrow) {
  TriangleArrays a = test::cubeSurface();
  a.triangles.push_back({1, 2, 99});
  EXPECT_THROW(buildSurfaceMesh(a), InputError);
}
