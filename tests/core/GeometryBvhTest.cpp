#include "../support/TestMeshes.h"

#include <bimesh/core/Error.h>
#include <bimesh/geometry/TriangleBvh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

using namespace bimesh;

namespace {

// A sphere with every vertex moved radially by up to 5%, so no two distances tie by symmetry.
TriangleArrays bumpySphere(int levels, std::uint64_t seed) {
  TriangleArrays a = test::icosphere(levels);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> bump(0.95, 1.05);
  for (Vec3& p : a.points) p *= bump(rng);
  return a;
}

Vec3 randomPoint(std::mt19937_64& rng, const BoundingBox& box, double margin) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 lo = box.min - Vec3::Constant(margin), size = box.size() + Vec3::Constant(2 * margin);
  return lo + Vec3(u(rng) * size.x(), u(rng) * size.y(), u(rng) * size.z());
}

struct BruteClosest {
  double distanceSquared = std::numeric_limits<double>::infinity();
  std::int32_t triangle = -1;
};

BruteClosest bruteClosest(const TriangleArrays& a, const Vec3& q) {
  BruteClosest best;
  for (std::size_t t = 0; t < a.triangles.size(); ++t) {
    const Triangle& tr = a.triangles[t];
    const double d2 = (closestPointOnTriangle(q, a.points[tr[0]], a.points[tr[1]], a.points[tr[2]]) - q).squaredNorm();
    if (d2 < best.distanceSquared) best = {d2, std::int32_t(t)};
  }
  return best;
}

BoundingBox boxOf(const TriangleArrays& a) {
  BoundingBox box;
  for (const Vec3& p : a.points) box.extend(p);
  return box;
}

}  // namespace

TEST(TriangleBvh, ClosestPointOnTriangleInEveryRegion) {
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  EXPECT_EQ(closestPointOnTriangle(Vec3(-1, -1, 3), a, b, c), a);
  EXPECT_EQ(closestPointOnTriangle(Vec3(3, -1, 0), a, b, c), b);
  EXPECT_EQ(closestPointOnTriangle(Vec3(-1, 5, 1), a, b, c), c);
  EXPECT_TRUE(closestPointOnTriangle(Vec3(1, -2, 1), a, b, c).isApprox(Vec3(1, 0, 0)));
  EXPECT_TRUE(closestPointOnTriangle(Vec3(-3, 1, 0), a, b, c).isApprox(Vec3(0, 1, 0)));
  EXPECT_TRUE(closestPointOnTriangle(Vec3(2, 2, -1), a, b, c).isApprox(Vec3(1, 1, 0)));
  EXPECT_TRUE(closestPointOnTriangle(Vec3(0.5, 0.5, 7), a, b, c).isApprox(Vec3(0.5, 0.5, 0)));
}

TEST(TriangleBvh, ZeroAreaTrianglesGiveTheNearestPointOfTheirEdges) {
  const Vec3 a(0, 0, 0), b(1, 1, 1), c(3, 3, 3);  // collinear
  const Vec3 queries[] = {Vec3(2, 2, 2), Vec3(-1, 0, 0), Vec3(1, 2, 3), Vec3(5, 5, 4), Vec3(0.5, 0.5, 0.5)};
  for (const Vec3& q : queries) {
    for (const auto& t : {std::array{a, b, c}, std::array{b, c, a}, std::array{c, a, b}, std::array{a, a, c}}) {
      const Vec3 p = closestPointOnTriangle(q, t[0], t[1], t[2]);
      ASSERT_TRUE(p.allFinite());
      const double along = std::clamp(q.dot(Vec3(1, 1, 1)) / 3.0, 0.0, 3.0);
      EXPECT_NEAR((p - q).norm(), (Vec3::Constant(along) - q).norm(), 1e-12);
    }
    const Vec3 p = closestPointOnTriangle(q, b, b, b);
    EXPECT_EQ(p, b);
  }
}

TEST(TriangleBvh, ClosestAgreesWithBruteForceOnThousandsOfQueries) {
  for (const TriangleArrays& mesh : {bumpySphere(3, 1), test::torus(2.0, 0.5, 48, 24)}) {
    const TriangleBvh tree(mesh.points, mesh.triangles);
    ASSERT_EQ(tree.triangleCount(), mesh.triangles.size());
    const BoundingBox box = boxOf(mesh);
    EXPECT_EQ(tree.bounds().min, box.min);
    EXPECT_EQ(tree.bounds().max, box.max);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> jitter(0.0, 0.01);
    for (int i = 0; i < 3000; ++i) {
      // Half far and spread out, half hugging the surface (including exactly on a vertex).
      Vec3 q = randomPoint(rng, box, 0.5 * box.diagonal());
      if (i % 2) {
        const Vec3& v = mesh.points[std::size_t(i) % mesh.points.size()];
        q = i % 10 == 1 ? v : Vec3(v + Vec3(jitter(rng), jitter(rng), jitter(rng)));
      }
      const BruteClosest expected = bruteClosest(mesh, q);
      const TriangleBvh::ClosestHit hit = tree.closest(q);
      ASSERT_GE(hit.triangle, 0);
      EXPECT_NEAR(hit.distanceSquared, expected.distanceSquared, 1e-12 * expected.distanceSquared) << i;
      EXPECT_EQ(hit.distanceSquared, (hit.point - q).squaredNorm());
      const Triangle& t = mesh.triangles[hit.triangle];
      EXPECT_EQ(hit.point, closestPointOnTriangle(q, mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]));
    }
  }
}

TEST(TriangleBvh, ClosestWithinAMaximumDistance) {
  const TriangleArrays mesh = test::icosphere(2);
  const TriangleBvh tree(mesh.points, mesh.triangles);
  const Vec3 q(0, 0, 3);
  const double d2 = tree.closest(q).distanceSquared;
  EXPECT_NEAR(std::sqrt(d2), 2.0, 1e-12);
  EXPECT_EQ(tree.closest(q, 0.99 * d2).triangle, -1);
  EXPECT_EQ(tree.closest(q, d2).distanceSquared, d2);
  // Ties go to the lowest index: a vertex is the nearest point of all its triangles.
  const Vec3 vertex = mesh.points[0];
  std::int32_t lowest = std::numeric_limits<std::int32_t>::max();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::int32_t v : mesh.triangles[t])
      if (v == 0) lowest = std::min(lowest, std::int32_t(t));
  EXPECT_EQ(tree.closest(vertex * 1.5).triangle, lowest);
}

TEST(TriangleBvh, BoxQueryFindsExactlyTheOverlappingTriangles) {
  const TriangleArrays mesh = test::torus(2.0, 0.5, 40, 20);
  const TriangleBvh tree(mesh.points, mesh.triangles);
  std::mt19937_64 rng(3);
  for (int i = 0; i < 200; ++i) {
    BoundingBox query;
    query.extend(randomPoint(rng, boxOf(mesh), 0.2));
    query.extend(query.min + Vec3::Constant(0.05 + 0.01 * (i % 50)));
    std::set<std::int32_t> expected, found;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      BoundingBox b;
      for (std::int32_t v : mesh.triangles[t]) b.extend(mesh.points[v]);
      if ((b.min.array() <= query.max.array()).all() && (b.max.array() >= query.min.array()).all())
        expected.insert(std::int32_t(t));
    }
    tree.forEachInBox(query, [&](std::int32_t t) { EXPECT_TRUE(found.insert(t).second) << "reported twice"; });
    EXPECT_EQ(found, expected);
  }
}

TEST(TriangleBvh, RaysThroughVerticesAndEdgesAlwaysHit) {
  const TriangleArrays mesh = bumpySphere(3, 5);
  const TriangleBvh tree(mesh.points, mesh.triangles);
  const Vec3 origin(0.01, -0.02, 0.015);
  std::vector<Vec3> targets = mesh.points;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) targets.push_back(0.5 * (mesh.points[t[k]] + mesh.points[t[(k + 1) % 3]]));
  for (const Vec3& target : targets) {
    const TriangleBvh::RayHit hit = tree.firstHit(origin, target - origin);
    ASSERT_GE(hit.triangle, 0) << target.transpose();
    EXPECT_NEAR(hit.t, 1.0, 1e-9);
  }
  // Segments that stop short of the surface, and rays pointing away from it, miss.
  EXPECT_EQ(tree.firstHit(origin, targets[0] - origin, 0.9).triangle, -1);
  EXPECT_EQ(tree.firstHit(Vec3(0, 0, 3), Vec3(0, 0, 1)).triangle, -1);
  EXPECT_EQ(tree.firstHit(origin, Vec3::Zero()).triangle, -1);
  // From outside, the first of the two crossings.
  const TriangleBvh::RayHit through = tree.firstHit(Vec3(0, 0, -3), Vec3(0, 0, 2));
  ASSERT_GE(through.triangle, 0);
  EXPECT_GT(through.t, 0.9);
  EXPECT_LT(through.t, 1.1);
  // Axis-parallel directions have zero components, which the box test must handle.
  const TriangleBvh::RayHit axis = tree.firstHit(Vec3(0, 0, 0), Vec3(1, 0, 0));
  ASSERT_GE(axis.triangle, 0);
  EXPECT_NEAR(axis.t, 1.0, 0.06);
}

TEST(TriangleBvh, SameTreeOnEveryBuild) {
  // 81920 triangles: the top of the tree is built in parallel, in whatever order threads take it.
  const TriangleArrays mesh = bumpySphere(6, 11);
  const TriangleBvh one(mesh.points, mesh.triangles), other(mesh.points, mesh.triangles);
  ASSERT_EQ(one.nodes().size(), other.nodes().size());
  for (std::size_t i = 0; i < one.nodes().size(); ++i) {
    const auto &a = one.nodes()[i], &b = other.nodes()[i];
    ASSERT_TRUE(a.first == b.first && a.count == b.count && a.lo == b.lo && a.hi == b.hi) << i;
  }
  for (std::int32_t s = 0; s < std::int32_t(mesh.triangles.size()); ++s) ASSERT_EQ(one.triangleAt(s), other.triangleAt(s));
  // Leaves are small and every triangle sits in exactly one.
  std::vector<int> seen(mesh.triangles.size(), 0);
  for (const auto& node : one.nodes())
    if (node.isLeaf()) {
      EXPECT_LE(node.count, 8);
      for (std::int32_t s = node.first; s < node.first + node.count; ++s) ++seen[one.triangleAt(s)];
    }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
}

TEST(TriangleBvh, EmptyInputsAndBadIndices) {
  const TriangleBvh empty({}, {});
  EXPECT_TRUE(empty.empty());
  EXPECT_TRUE(empty.bounds().empty());
  EXPECT_EQ(empty.closest(Vec3::Zero()).triangle, -1);
  EXPECT_EQ(empty.firstHit(Vec3::Zero(), Vec3(1, 0, 0)).triangle, -1);
  int calls = 0;
  empty.forEachInBox(BoundingBox{Vec3::Constant(-1), Vec3::Constant(1)}, [&](std::int32_t) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_THROW(TriangleBvh({Vec3::Zero()}, {Triangle{0, 0, 1}}), InputError);
  // Many copies of one triangle (no way to split by position) still make a shallow tree.
  const TriangleBvh copies({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, std::vector<Triangle>(1000, Triangle{0, 1, 2}));
  EXPECT_EQ(copies.closest(Vec3(0.2, 0.2, 1)).triangle, 0);
  EXPECT_NEAR(copies.closest(Vec3(0.2, 0.2, 1)).distanceSquared, 1.0, 1e-15);
}
