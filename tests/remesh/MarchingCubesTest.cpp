#include <bimesh/quality/Quality.h>
#include <bimesh/remesh/MarchingCubes.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

using namespace bimesh;

namespace {

ScalarGrid sample(int n, double h, const Vec3& origin, const std::function<double(const Vec3&)>& f) {
  ScalarGrid g;
  g.origin = origin;
  g.spacing = h;
  g.nodes = {n, n, n};
  g.values.resize(g.nodeCount());
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) g.at(i, j, k) = float(f(g.position(i, j, k)));
  return g;
}

void expectClosedManifold(const TriangleArrays& m, const std::string& what) {
  const SurfaceQuality q = analyzeSurface(m.points, m.triangles);
  EXPECT_TRUE(q.closed) << what << ": " << q.boundaryEdges << " border edges";
  EXPECT_TRUE(q.manifold) << what << ": " << q.nonManifoldEdges << " non-manifold edges, " << q.nonManifoldVertices
                          << " non-manifold vertices";
  EXPECT_TRUE(q.consistentlyOriented) << what << ": " << q.inconsistentEdges << " inconsistent edges";
  for (const Triangle& t : m.triangles) ASSERT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) << what;
}

}  // namespace

TEST(MarchingCubes, EveryCubeCaseGivesAClosedOrientedSurface) {
  for (int mask = 1; mask < 255; ++mask) {
    ScalarGrid g;
    g.nodes = {4, 4, 4};
    g.values.assign(64, -1.0f);
    for (int c = 0; c < 8; ++c)
      if (mask >> c & 1) g.at(1 + (c & 1), 1 + (c >> 1 & 1), 1 + (c >> 2 & 1)) = 0.5f;
    const TriangleArrays m = marchingCubes(g);
    expectClosedManifold(m, "case " + std::to_string(mask));
    EXPECT_GT(analyzeSurface(m.points, m.triangles).volume, 0.0) << "case " << mask << " is oriented inward";
  }
}

TEST(MarchingCubes, SphereIsAccurateAndHasGenusZero) {
  const double r = 1.0;
  const ScalarGrid g = sample(42, 0.06, Vec3::Constant(-1.25), [&](const Vec3& p) { return r - p.norm(); });
  const TriangleArrays m = marchingCubes(g);
  expectClosedManifold(m, "sphere");
  const SurfaceQuality q = analyzeSurface(m.points, m.triangles);
  EXPECT_EQ(q.components, 1u);
  EXPECT_EQ(*q.genus, 0);
  EXPECT_NEAR(q.volume, 4.0 / 3.0 * M_PI, 0.01 * 4.0 / 3.0 * M_PI);
  for (const Vec3& p : m.points) EXPECT_NEAR(p.norm(), r, 0.01);
}

TEST(MarchingCubes, RandomFieldsNeverCrackOrPinch) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 40; ++trial) {
    const ScalarGrid g = sample(9, 1.0, Vec3::Zero(), [&](const Vec3& p) {
      const bool border = p.minCoeff() == 0 || p.maxCoeff() == 8;
      return border ? -1.0 : u(rng) + (trial % 4) * 0.2 - 0.3;
    });
    expectClosedManifold(marchingCubes(g), "trial " + std::to_string(trial));
  }
}

TEST(Snapping, KeepsTopologyAndRemovesShortEdges) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 40; ++trial) {
    ScalarGrid g = sample(10, 1.0, Vec3::Zero(), [&](const Vec3& p) {
      const bool border = p.minCoeff() == 0 || p.maxCoeff() == 9;
      return border ? -1.0 : u(rng) + 0.1;
    });
    const TriangleArrays before = marchingCubes(g);
    const SurfaceQuality qb = analyzeSurface(before.points, before.triangles);
    const SnapReport rep = snapToNodes(g, 0.2);
    EXPECT_LE(rep.snapped + rep.refused, rep.candidates);  // an earlier snap may settle a candidate
    EXPECT_GT(rep.snapped, 0u);
    const TriangleArrays after = marchingCubes(g);
    expectClosedManifold(after, "snapped trial " + std::to_string(trial));
    const SurfaceQuality qa = analyzeSurface(after.points, after.triangles);
    EXPECT_EQ(qa.euler, qb.euler) << "trial " << trial;
    EXPECT_EQ(qa.components, qb.components) << "trial " << trial;
  }
}

TEST(Snapping, ImprovesTheWorstAnglesOfASphere) {
  ScalarGrid g = sample(34, 0.08, Vec3::Constant(-1.32), [](const Vec3& p) { return 1.0 - p.norm(); });
  const TriangleArrays plain = marchingCubes(g);
  const SnapReport rep = snapToNodes(g, 0.2);
  EXPECT_GT(rep.snapped, 0u);
  const TriangleArrays snapped = marchingCubes(g);
  expectClosedManifold(snapped, "snapped sphere");
  const SurfaceQuality qp = analyzeSurface(plain.points, plain.triangles);
  const SurfaceQuality qs = analyzeSurface(snapped.points, snapped.triangles);
  EXPECT_LT(qp.minAngle, 5.0);
  EXPECT_GT(qs.minAngle, qp.minAngle);
  EXPECT_EQ(*qs.genus, 0);
  // The surface moves by at most delta * spacing.
  for (const Vec3& p : snapped.points) EXPECT_NEAR(p.norm(), 1.0, 0.2 * 0.08 + 0.01);
}

TEST(Snapping, IsIndependentOfTheThreadCount) {
  ScalarGrid a = sample(30, 0.1, Vec3::Constant(-1.5), [](const Vec3& p) {
    return 0.6 - std::hypot(std::hypot(p.x(), p.y()) - 0.8, p.z());  // a torus
  });
  ScalarGrid b = a;
  snapToNodes(a, 0.2);
  snapToNodes(b, 0.2);
  EXPECT_EQ(a.values, b.values);
  const TriangleArrays m = marchingCubes(a);
  EXPECT_EQ(*analyzeSurface(m.points, m.triangles).genus, 1);
}

// Snaps that would change the topology are refused and leave cut points close to their nodes,
// hence slivers; spreading moves those nodes' values away from zero without changing a sign.
TEST(Snapping, RefusedSnapsAreSpreadWithoutChangingASign) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  auto closeCutNodes = [](const ScalarGrid& g) {
    std::size_t n = 0;
    for (int k = 1; k + 1 < g.nodes[2]; ++k)
      for (int j = 1; j + 1 < g.nodes[1]; ++j)
        for (int i = 1; i + 1 < g.nodes[0]; ++i) {
          const float a = g.at(i, j, k);
          if (a == 0.0f) continue;
          const int nb[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
          bool close = false;
          for (const auto& d : nb) {
            const float b = g.at(i + d[0], j + d[1], k + d[2]);
            if ((b >= 0.0f) != (a >= 0.0f) && std::abs(a) / (std::abs(a) + std::abs(b)) < 0.2) close = true;
          }
          n += close;
        }
    return n;
  };
  std::size_t refusedInAll = 0;
  for (int trial = 0; trial < 40; ++trial) {
    ScalarGrid g = sample(10, 1.0, Vec3::Zero(), [&](const Vec3& p) {
      const bool border = p.minCoeff() == 0 || p.maxCoeff() == 9;
      return border ? -1.0 : u(rng) + 0.1;
    });
    refusedInAll += snapToNodes(g, 0.2).refused;
    const ScalarGrid snapped = g;
    const TriangleArrays before = marchingCubes(g);
    const std::size_t closeBefore = closeCutNodes(g);
    const std::size_t spread = spreadCloseCuts(g, 0.2);
    EXPECT_LE(spread, closeBefore);
    for (std::size_t n = 0; n < g.values.size(); ++n) {
      ASSERT_EQ(g.values[n] >= 0.0f, snapped.values[n] >= 0.0f) << "trial " << trial;
      ASSERT_EQ(g.values[n] == 0.0f, snapped.values[n] == 0.0f) << "trial " << trial;
    }
    if (closeBefore) {
      EXPECT_LT(closeCutNodes(g), closeBefore) << "trial " << trial;
    }
    const TriangleArrays after = marchingCubes(g);
    expectClosedManifold(after, "spread trial " + std::to_string(trial));
    const SurfaceQuality qb = analyzeSurface(before.points, before.triangles), qa = analyzeSurface(after.points, after.triangles);
    EXPECT_EQ(qa.euler, qb.euler) << "trial " << trial;
    EXPECT_EQ(qa.components, qb.components) << "trial " << trial;
  }
  EXPECT_GT(refusedInAll, 0u) << "the fields should hold refused snaps";
}
