#include "../support/TestMeshes.h"

#include <bimesh/core/Error.h>
#include <bimesh/geometry/Predicates.h>
#include <bimesh/geometry/SelfIntersection.h>
#include <bimesh/io/MeshIO.h>

#include <gtest/gtest.h>

#include <cstdio>

using namespace bimesh;

namespace {

using Pairs = std::vector<std::pair<std::int32_t, std::int32_t>>;

Pairs intersectionsOf(const std::vector<std::array<Vec3, 3>>& soup) {
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
  for (const auto& t : soup) {
    const std::int32_t n = std::int32_t(points.size());
    points.insert(points.end(), t.begin(), t.end());
    triangles.push_back({n, n + 1, n + 2});
  }
  return findSelfIntersections(points, triangles);
}

bool intersect(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b) {
  const bool ab = trianglesIntersect(a, b), ba = trianglesIntersect(b, a);
  EXPECT_EQ(ab, ba) << "the test must be symmetric";
  return ab;
}

TriangleArrays readSurface(const std::filesystem::path& path) {
  return toArrays(*readFile(path).data.get<SurfaceMesh>());
}

}  // namespace

TEST(Predicates, ExactSignsWhereRoundingWouldLie) {
  EXPECT_EQ(orient3d(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)), 1);
  EXPECT_EQ(orient3d(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1)), -1);
  EXPECT_EQ(orient3d(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(5, 7, 0)), 0);
  // Points on a line with coordinates that do not round exactly: collinear in exact arithmetic
  // only when they really are.
  const double e = 0x1p-52;
  EXPECT_EQ(orient2d(0.5, 0.5, 12, 12, 24, 24), 0);
  EXPECT_EQ(orient2d(0.5, 0.5, 12, 12, 24, 24 + 24 * e), 1);
  EXPECT_EQ(orient2d(0.5, 0.5, 12, 12, 24, 24 - 24 * e), -1);
  // A point a tiny step off a plane through far away, awkward coordinates.
  const Vec3 a(0.1, 0.2, 0.3), b(1e3 + 0.1, 0.2, 0.3), c(0.1, 1e3 + 0.2, 0.3);
  EXPECT_EQ(orient3d(a, b, c, Vec3(17.3, 42.9, 0.3)), 0);
  EXPECT_EQ(orient3d(a, b, c, Vec3(17.3, 42.9, std::nextafter(0.3, 1.0))), 1);
  EXPECT_EQ(orient3d(a, b, c, Vec3(17.3, 42.9, std::nextafter(0.3, 0.0))), -1);
}

TEST(SelfIntersection, PairsOfTrianglesInEveryConfiguration) {
  using T = std::array<Vec3, 3>;
  const T base{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)};
  // Crossing through the interior, and merely touching it with a corner.
  EXPECT_TRUE(intersect(base, T{Vec3(0.5, 0.5, -1), Vec3(0.5, 0.5, 1), Vec3(1.5, -1, 0.5)}));
  EXPECT_TRUE(intersect(base, T{Vec3(0.5, 0.5, 0), Vec3(0.5, 3, 1), Vec3(3, 0.5, 1)}));
  EXPECT_FALSE(intersect(base, T{Vec3(0.5, 0.5, 0.001), Vec3(0.5, 3, 1), Vec3(3, 0.5, 1)}));
  EXPECT_FALSE(intersect(base, T{Vec3(3, 3, -1), Vec3(3, 3, 1), Vec3(4, 3, 0)}));
  // Coplanar: overlapping, crossing as a hexagram (no corner inside the other), one inside the
  // other, apart, touching corner to edge.
  EXPECT_TRUE(intersect(base, T{Vec3(0.5, 0.5, 0), Vec3(3, 0.5, 0), Vec3(0.5, 3, 0)}));
  EXPECT_TRUE(intersect(T{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, 1.8, 0)}, T{Vec3(0, 1.2, 0), Vec3(2, 1.2, 0), Vec3(1, -0.6, 0)}));
  EXPECT_TRUE(intersect(base, T{Vec3(0.2, 0.2, 0), Vec3(0.5, 0.2, 0), Vec3(0.2, 0.5, 0)}));
  EXPECT_FALSE(intersect(base, T{Vec3(2, 2, 0), Vec3(4, 2, 0), Vec3(2, 4, 0)}));
  EXPECT_TRUE(intersect(base, T{Vec3(1, 1, 0), Vec3(3, 3, 0), Vec3(1, 3, 0)}));
  // Sharing an edge: a hinge touches only there; coplanar on the same side it overlaps.
  EXPECT_FALSE(intersect(base, T{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, -1, 1)}));
  EXPECT_FALSE(intersect(base, T{Vec3(2, 0, 0), Vec3(0, 0, 0), Vec3(1, -1, 0)}));
  EXPECT_TRUE(intersect(base, T{Vec3(2, 0, 0), Vec3(0, 0, 0), Vec3(1, 1, 0)}));
  EXPECT_TRUE(intersect(base, base));
  EXPECT_TRUE(intersect(base, T{base[2], base[1], base[0]}));
  // Sharing a vertex: a fan neighbour touches only there; a fold-over crosses the interior.
  EXPECT_FALSE(intersect(base, T{Vec3(0, 0, 0), Vec3(-1, 0, 1), Vec3(-1, -1, 0)}));
  EXPECT_TRUE(intersect(base, T{Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(1, 1, -1)}));
  EXPECT_TRUE(intersect(base, T{Vec3(0, 0, 0), Vec3(3, 1, 0), Vec3(1, 3, 0)}));
  EXPECT_FALSE(intersect(base, T{Vec3(0, 0, 0), Vec3(-3, 1, 0), Vec3(-1, -3, 0)}));
  // Zero-area triangles are never reported.
  EXPECT_FALSE(intersect(base, T{Vec3(0.5, 0.5, -1), Vec3(0.5, 0.5, 1), Vec3(0.5, 0.5, 0)}));
}

TEST(SelfIntersection, TwoCrossingTrianglesInASoup) {
  const Pairs found = intersectionsOf({{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)},
                                       {Vec3(5, 5, 5), Vec3(6, 5, 5), Vec3(5, 6, 5)},
                                       {Vec3(0.5, 0.5, -1), Vec3(0.5, 0.5, 1), Vec3(1.5, -1, 0.5)}});
  EXPECT_EQ(found, (Pairs{{0, 2}}));
}

TEST(SelfIntersection, ClosedSurfacesHaveNone) {
  for (const TriangleArrays& mesh : {test::icosphere(4), test::torus(2.0, 0.5, 64, 32), test::cubeSurface()})
    EXPECT_EQ(countSelfIntersections(mesh.points, mesh.triangles), 0u);
}

TEST(SelfIntersection, AVertexPushedThroughTheOppositeSide) {
  TriangleArrays sphere = test::icosphere(3);
  sphere.points[0] = -1.3 * sphere.points[0];
  const Pairs found = findSelfIntersections(sphere.points, sphere.triangles);
  ASSERT_FALSE(found.empty());
  // Every pair has one of the moved vertex's triangles.
  for (const auto& [i, j] : found) {
    auto moves = [&](std::int32_t t) {
      const Triangle& tr = sphere.triangles[t];
      return tr[0] == 0 || tr[1] == 0 || tr[2] == 0;
    };
    EXPECT_TRUE(moves(i) || moves(j)) << i << " " << j;
    EXPECT_LT(i, j);
  }
  EXPECT_TRUE(std::is_sorted(found.begin(), found.end()));
}

TEST(SelfIntersection, DuplicatedTrianglesAndCoplanarOverlaps) {
  TriangleArrays mesh = test::icosphere(2);
  const std::size_t n = mesh.triangles.size();
  mesh.triangles.push_back(mesh.triangles[5]);
  const Pairs found = findSelfIntersections(mesh.points, mesh.triangles);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], (std::pair<std::int32_t, std::int32_t>(5, std::int32_t(n))));
  EXPECT_EQ(intersectionsOf({{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)}, {Vec3(0.5, 0.5, 0), Vec3(3, 0.5, 0), Vec3(0.5, 3, 0)}}),
            (Pairs{{0, 1}}));
}

TEST(SelfIntersection, LimitKeepsTheFirstPairsOfTheSortedList) {
  TriangleArrays mesh = test::torus(2.0, 0.5, 200, 100);
  // A second torus, shifted through the first, crosses it along closed curves.
  TriangleArrays other = test::torus(2.0, 0.5, 150, 60);
  const std::int32_t offset = std::int32_t(mesh.points.size()), firstOfOther = std::int32_t(mesh.triangles.size());
  for (const Vec3& p : other.points) mesh.points.push_back(p + Vec3(0.4, 0.0, 0.1));
  for (const Triangle& t : other.triangles) mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  auto run = [&](std::size_t limit) { return findSelfIntersections(mesh.points, mesh.triangles, limit); };
  const Pairs all = run(std::numeric_limits<std::size_t>::max());
  ASSERT_GT(all.size(), 100u);
  EXPECT_EQ(run(std::numeric_limits<std::size_t>::max()), all);
  EXPECT_EQ(run(37), Pairs(all.begin(), all.begin() + 37));
  EXPECT_EQ(run(all.size() - 1), Pairs(all.begin(), all.end() - 1));
  EXPECT_TRUE(run(0).empty());
  EXPECT_EQ(countSelfIntersections(mesh.points, mesh.triangles), all.size());
  for (const auto& [i, j] : all) EXPECT_TRUE((i < firstOfOther) != (j < firstOfOther)) << "each torus alone is clean";
}

TEST(SelfIntersection, BadIndicesThrow) {
  EXPECT_THROW(findSelfIntersections({Vec3::Zero()}, {Triangle{0, 1, 2}}), InputError);
  EXPECT_TRUE(findSelfIntersections({}, {}).empty());
}

TEST(SelfIntersection, SharedDataSurfaces) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  const TriangleArrays bunny = readSurface(data / "surface-geom/pmp_bunny_adaptive.off");
  EXPECT_EQ(countSelfIntersections(bunny.points, bunny.triangles), 0u);
  // MANIFEST.md counts 100 with an approximate method that skips coplanar pairs and pairs that
  // share a vertex; the fold-overs around shared vertices come on top.
  const TriangleArrays dendrite = readSurface(data / "surface-bio/mesh_tools_d001_dendrite_volrover.obj");
  const Pairs pairs = findSelfIntersections(dendrite.points, dendrite.triangles);
  std::size_t apart = 0;
  for (const auto& [i, j] : pairs) {
    bool share = false;
    for (std::int32_t u : dendrite.triangles[i])
      for (std::int32_t v : dendrite.triangles[j]) share |= u == v;
    apart += !share;
  }
  std::printf("d001 dendrite: %zu self-intersecting pairs, %zu of them sharing no vertex (MANIFEST: about 100)\n",
              pairs.size(), apart);
  EXPECT_GE(apart, 80u);
  EXPECT_LE(apart, 120u);
  EXPECT_LE(pairs.size(), 3 * apart);
}
