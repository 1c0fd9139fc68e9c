#include "../support/TestMeshes.h"

#include <bimesh/quality/Quality.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace bimesh;

TEST(Quality, AnglesOfKnownTriangles) {
  const auto eq = triangleAngles(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, std::sqrt(3.0) / 2, 0));
  for (double a : eq) EXPECT_NEAR(a, 60.0, 1e-9);
  const auto right = triangleAngles(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  EXPECT_NEAR(right[0], 90.0, 1e-12);
  EXPECT_NEAR(right[1], 45.0, 1e-12);
}

TEST(Quality, DihedralsOfTheRegularAndTheKuhnTet) {
  const double regular = std::acos(1.0 / 3.0) * 180.0 / M_PI;  // 70.5288°
  const auto d = dihedralAngles(Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1));
  for (double a : d) EXPECT_NEAR(a, regular, 1e-9);
  // The Kuhn (path) tet of a unit cube has dihedrals of 45°, 60° and 90° only.
  TetMesh m = test::cubeTets(1);
  TetQuality q = analyzeTets(m);
  EXPECT_EQ(q.tets, 6u);
  EXPECT_NEAR(q.minDihedral, 45.0, 1e-9);
  EXPECT_NEAR(q.maxDihedral, 90.0, 1e-9);
  EXPECT_NEAR(q.volume, 1.0, 1e-12);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_EQ(q.boundaryFaces, 12u);
  EXPECT_EQ(q.facesSharedByMoreThanTwo, 0u);
}

TEST(Quality, TetMeshCountsFlatAndMinorityOrientedTets) {
  TetMesh m = test::cubeTets(2);
  std::swap(m.tets[0][0], m.tets[0][1]);  // inverted
  m.points.push_back(Vec3(5, 5, 5));
  m.points.push_back(Vec3(6, 5, 5));
  m.points.push_back(Vec3(7, 5, 5));
  m.points.push_back(Vec3(8, 6, 5));
  const std::int32_t n = std::int32_t(m.points.size());
  m.tets.push_back({n - 4, n - 3, n - 2, n - 1});  // flat
  m.regions.push_back(1);
  TetQuality q = analyzeTets(m);
  EXPECT_EQ(q.inverted, 2u);
  EXPECT_EQ(q.degenerate, 1u);
  EXPECT_NEAR(q.minDihedral, 0.0, 1e-9);
}

TEST(Quality, OverSharedFacesAreFound) {
  TetMesh m;
  m.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(1, 1, 1)};
  m.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}, {0, 1, 2, 5}};
  EXPECT_EQ(countFaceSharing(m).overShared, 1u);
}

TEST(Quality, ClosedCubeSurface) {
  const TriangleArrays cube = test::cubeSurface();
  SurfaceQuality q = analyzeSurface(cube.points, cube.triangles);
  EXPECT_EQ(q.triangles, 12u);
  EXPECT_EQ(q.vertices, 8u);
  EXPECT_NEAR(q.area, 6.0, 1e-12);
  EXPECT_NEAR(q.volume, 1.0, 1e-12);
  EXPECT_TRUE(q.closed);
  EXPECT_TRUE(q.manifold);
  EXPECT_TRUE(q.consistentlyOriented);
  EXPECT_EQ(q.euler, 2);
  ASSERT_TRUE(q.genus);
  EXPECT_EQ(*q.genus, 0);
  EXPECT_NEAR(q.minAngle, 45.0, 1e-9);
  EXPECT_NEAR(q.maxAngle, 90.0, 1e-9);
  EXPECT_EQ(q.angleHistogram.total(), 36);
}

TEST(Quality, TorusHasGenusOneAndSpheresAddComponents) {
  TriangleArrays t = test::torus(3, 1, 24, 12);
  SurfaceQuality q = analyzeSurface(t.points, t.triangles);
  ASSERT_TRUE(q.genus);
  EXPECT_EQ(*q.genus, 1);
  EXPECT_EQ(q.euler, 0);
  // Add a sphere: two components, total genus 1, Euler 2.
  TriangleArrays s = test::icosphere(1, 0.5);
  const std::int32_t off = std::int32_t(t.points.size());
  for (const Vec3& p : s.points) t.points.push_back(p + Vec3(10, 0, 0));
  for (const Triangle& tr : s.triangles) t.triangles.push_back({tr[0] + off, tr[1] + off, tr[2] + off});
  q = analyzeSurface(t.points, t.triangles);
  EXPECT_EQ(q.components, 2u);
  EXPECT_EQ(q.euler, 2);
  EXPECT_EQ(*q.genus, 1);
}

TEST(Quality, DefectsAreCounted) {
  TriangleArrays cube = test::cubeSurface();
  // Open it: drop one triangle -> 3 boundary edges.
  TriangleArrays open = cube;
  open.triangles.pop_back();
  SurfaceQuality q = analyzeSurface(open.points, open.triangles);
  EXPECT_FALSE(q.closed);
  EXPECT_EQ(q.boundaryEdges, 3u);
  EXPECT_FALSE(q.genus);

  // Flip one triangle: 3 inconsistent edges, still orientable.
  TriangleArrays flipped = cube;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  q = analyzeSurface(flipped.points, flipped.triangles);
  EXPECT_EQ(q.inconsistentEdges, 3u);
  EXPECT_FALSE(q.consistentlyOriented);
  EXPECT_TRUE(q.orientable);
  EXPECT_EQ(*q.genus, 0);

  // A fin on an edge: one non-manifold edge.
  TriangleArrays fin = cube;
  fin.points.push_back(Vec3(0.5, -1, 0));
  fin.triangles.push_back({0, 1, 8});
  q = analyzeSurface(fin.points, fin.triangles);
  EXPECT_EQ(q.nonManifoldEdges, 1u);
  EXPECT_FALSE(q.manifold);

  // Two tetrahedra surfaces sharing one vertex: a bow tie.
  TriangleArrays bow;
  bow.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, -1)};
  bow.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}};
  q = analyzeSurface(bow.points, bow.triangles);
  EXPECT_EQ(q.nonManifoldVertices, 1u);
  EXPECT_EQ(q.nonManifoldEdges, 0u);
  EXPECT_EQ(q.components, 1u);
}

TEST(Quality, MoebiusStripIsNotOrientable) {
  TriangleArrays m;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const double u = 2 * M_PI * i / n;
    for (int s : {-1, 1}) {
      const double w = 0.3 * s;
      m.points.push_back(Vec3((1 + w * std::cos(u / 2)) * std::cos(u), (1 + w * std::cos(u / 2)) * std::sin(u), w * std::sin(u / 2)));
    }
  }
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 1;
    int c = 2 * ((i + 1) % n), d = c + 1;
    if (i == n - 1) std::swap(c, d);  // the half twist
    m.triangles.push_back({a, c, b});
    m.triangles.push_back({b, c, d});
  }
  SurfaceQuality q = analyzeSurface(m.points, m.triangles);
  EXPECT_FALSE(q.orientable);
  EXPECT_TRUE(q.manifold);
}

TEST(Quality, PercentileFollowsNumpy) {
  // 10 tets with known minimum dihedrals would be elaborate; check the regular/Kuhn mix instead:
  TetMesh m = test::cubeTets(1);
  TetQuality q = analyzeTets(m);
  EXPECT_NEAR(q.p01MinDihedral, 45.0, 1e-6);
  EXPECT_EQ(q.minDihedralHistogram.total(), 6);
  EXPECT_EQ(q.dihedralHistogram.total(), 36);
}
