#include "../support/TestMeshes.h"

#include <bimesh/geometry/TriangleBvh.h>
#include <bimesh/geometry/WindingNumber.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace bimesh;

namespace {

BoundingBox boxOf(const TriangleArrays& a) {
  BoundingBox box;
  for (const Vec3& p : a.points) box.extend(p);
  return box;
}

std::vector<Vec3> randomPoints(const BoundingBox& box, double margin, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 lo = box.min - Vec3::Constant(margin), size = box.size() + Vec3::Constant(2 * margin);
  std::vector<Vec3> out;
  for (int i = 0; i < count; ++i) out.push_back(lo + Vec3(u(rng) * size.x(), u(rng) * size.y(), u(rng) * size.z()));
  return out;
}

// Points close to the surface, as grid nodes of a narrow band are: vertices and face centres
// pushed off by 1e-5 to 2 edge lengths (log-uniform) along a random direction.
std::vector<Vec3> nearSurfacePoints(const TriangleArrays& a, double edge, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> exponent(-5.0, std::log10(2.0));
  std::vector<Vec3> out;
  for (std::size_t t = 0; t < a.triangles.size(); t += 3) {
    const Triangle& tr = a.triangles[t];
    const Vec3 base = t % 2 ? a.points[tr[0]] : Vec3((a.points[tr[0]] + a.points[tr[1]] + a.points[tr[2]]) / 3.0);
    out.push_back(base + std::pow(10.0, exponent(rng)) * edge * Vec3(n(rng), n(rng), n(rng)).normalized());
  }
  return out;
}

TriangleArrays merged(const TriangleArrays& a, const TriangleArrays& b) {
  TriangleArrays m = a;
  const std::int32_t offset = std::int32_t(m.points.size());
  m.points.insert(m.points.end(), b.points.begin(), b.points.end());
  for (Triangle t : b.triangles) m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return m;
}

}  // namespace

TEST(WindingNumber, FastAgreesWithTheExactSumAndDecidesInsideOutside) {
  // A sphere and a torus (not convex, genus 1), with thousands of triangles so that the far
  // field does most of the work.
  const TriangleArrays sphere = test::icosphere(4), torus = test::torus(2.0, 0.6, 120, 48);
  for (const TriangleArrays& mesh : {sphere, torus}) {
    const FastWindingNumber fast(mesh.points, mesh.triangles), accurate(mesh.points, mesh.triangles, 4.0);
    const TriangleBvh tree(mesh.points, mesh.triangles);
    const BoundingBox box = boxOf(mesh);
    const double diameter = box.diagonal();
    const double edge = (mesh.points[mesh.triangles[0][0]] - mesh.points[mesh.triangles[0][1]]).norm();
    std::vector<Vec3> queries = randomPoints(box, 0.3 * diameter, 3000, 17);
    const std::vector<Vec3> near = nearSurfacePoints(mesh, edge, 19);
    queries.insert(queries.end(), near.begin(), near.end());
    double worst = 0, worstAccurate = 0, sum = 0;
    int decided = 0;
    for (const Vec3& q : queries) {
      const double exact = FastWindingNumber::exact(mesh.points, mesh.triangles, q);
      const double error = std::abs(fast(q) - exact), errorAccurate = std::abs(accurate(q) - exact);
      worst = std::max(worst, error);
      worstAccurate = std::max(worstAccurate, errorAccurate);
      sum += error;
      // beta = 2 trades accuracy for speed: under a thousandth of a turn on average, a few
      // at worst; beta = 4 is within a thousandth everywhere.
      EXPECT_LT(error, 1e-2) << q.transpose();
      EXPECT_LT(errorAccurate, 1e-3) << q.transpose();
      if (std::sqrt(tree.closest(q).distanceSquared) > 1e-6 * diameter) {
        // The exact sum is 0 or 1 up to rounding; the fast value must round the same way.
        ASSERT_TRUE(std::abs(exact) < 1e-6 || std::abs(exact - 1) < 1e-6) << exact;
        EXPECT_EQ(fast(q) > 0.5, exact > 0.5) << q.transpose();
        ++decided;
      }
    }
    EXPECT_LT(sum / double(queries.size()), 1e-3);
    EXPECT_GT(decided, 4000);
    std::printf("winding number |fast - exact|: beta 2 mean %.1e, max %.1e; beta 4 max %.1e\n",
                sum / double(queries.size()), worst, worstAccurate);
  }
}

namespace {

// The exact sum, the default fast value and the accurate (beta = 4) one, against a known value.
void expectWinding(const TriangleArrays& mesh, const Vec3& q, double expected) {
  const FastWindingNumber fast(mesh.points, mesh.triangles), accurate(mesh.points, mesh.triangles, 4.0);
  EXPECT_NEAR(FastWindingNumber::exact(mesh.points, mesh.triangles, q), expected, 1e-9) << q.transpose();
  EXPECT_NEAR(fast(q), expected, 1e-2) << q.transpose();
  EXPECT_NEAR(accurate(q), expected, 1e-3) << q.transpose();
}

}  // namespace

TEST(WindingNumber, KnownValuesForClosedOpenAndDoubledSurfaces) {
  const TriangleArrays sphere = test::icosphere(4);
  expectWinding(sphere, Vec3(0, 0, 0), 1.0);
  expectWinding(sphere, Vec3(0.3, -0.5, 0.6), 1.0);
  expectWinding(sphere, Vec3(3, 0, 0), 0.0);
  EXPECT_NEAR(FastWindingNumber(sphere.points, sphere.triangles)(Vec3(1e6, 1e6, 0)), 0.0, 1e-12);

  // Reversed orientation counts -1; two overlapping spheres count 2 where both enclose.
  TriangleArrays reversed = sphere;
  for (Triangle& t : reversed.triangles) std::swap(t[1], t[2]);
  expectWinding(reversed, Vec3(0.1, 0.2, 0), -1.0);
  TriangleArrays shifted = sphere;
  for (Vec3& p : shifted.points) p.x() += 0.8;
  const TriangleArrays both = merged(sphere, shifted);
  expectWinding(both, Vec3(0.4, 0, 0), 2.0);
  expectWinding(both, Vec3(0.4, 0.3, -0.2), 2.0);
  expectWinding(both, Vec3(-0.6, 0, 0), 1.0);
  expectWinding(both, Vec3(1.4, 0, 0), 1.0);

  // Every triangle twice: twice the winding number, and no trouble from the coincident copies.
  const TriangleArrays doubled = merged(sphere, sphere);
  TriangleArrays sameIndices = sphere;
  sameIndices.triangles.insert(sameIndices.triangles.end(), sphere.triangles.begin(), sphere.triangles.end());
  for (const TriangleArrays& d : {doubled, sameIndices}) {
    expectWinding(d, Vec3(0.2, 0.1, 0), 2.0);
    expectWinding(d, Vec3(0, 0, 1.2), 0.0);
  }
}

TEST(WindingNumber, HalfAtTheMiddleOfAHole) {
  // A sphere with the cap above z = 0.8 cut off: at the centre of the opening, half a turn.
  const TriangleArrays sphere = test::icosphere(5);
  TriangleArrays open;
  open.points = sphere.points;
  for (const Triangle& t : sphere.triangles)
    if (!(sphere.points[t[0]].z() > 0.8 && sphere.points[t[1]].z() > 0.8 && sphere.points[t[2]].z() > 0.8))
      open.triangles.push_back(t);
  ASSERT_LT(open.triangles.size(), sphere.triangles.size());
  // The hole's rim: the vertices above 0.8 that the kept triangles still use.
  std::vector<char> used(open.points.size(), 0);
  for (const Triangle& t : open.triangles)
    for (auto v : t) used[v] = 1;
  Vec3 centre = Vec3::Zero();
  int rim = 0;
  for (std::size_t v = 0; v < open.points.size(); ++v)
    if (used[v] && open.points[v].z() > 0.8) centre += open.points[v], ++rim;
  ASSERT_GT(rim, 10);
  centre /= rim;
  const FastWindingNumber wn(open.points, open.triangles);
  EXPECT_NEAR(wn(centre), 0.5, 0.02);
  EXPECT_NEAR(wn(centre), FastWindingNumber::exact(open.points, open.triangles, centre), 1e-2);
  // Inside and far outside the open sphere it still decides well.
  EXPECT_NEAR(wn(Vec3(0, 0, -0.5)), 1.0, 0.05);
  EXPECT_NEAR(wn(Vec3(0, 0, 5)), 0.0, 0.01);
  EXPECT_GT(wn(Vec3(0, 0, 0.6)), 0.5);
  EXPECT_LT(wn(Vec3(0, 0, 1.1)), 0.5);
}

TEST(WindingNumber, SolidAngleOfOneTriangle) {
  // The triangle through the three unit points cuts off an octant: an eighth of a turn seen from
  // the origin, positive since its normal (1, 1, 1) points away from it.
  const Vec3 a(1, 0, 0), b(0, 1, 0), c(0, 0, 1);
  EXPECT_NEAR(FastWindingNumber::triangleWinding(Vec3::Zero(), a, b, c), 0.125, 1e-15);
  EXPECT_NEAR(FastWindingNumber::triangleWinding(Vec3::Zero(), a, c, b), -0.125, 1e-15);
  // In the triangle's plane, and for a zero-area triangle, nothing.
  EXPECT_EQ(FastWindingNumber::triangleWinding(Vec3(1, 1, -1), a, b, c), 0.0);
  EXPECT_NEAR(FastWindingNumber::triangleWinding(Vec3(0.2, 0.3, 0.1), a, b, 0.5 * (a + b)), 0.0, 1e-15);
  // Just behind its centre it fills half the view.
  EXPECT_NEAR(FastWindingNumber::triangleWinding(Vec3::Constant(1.0 / 3 - 1e-9), a, b, c), 0.5, 1e-6);
}

TEST(WindingNumber, ZeroAreaTrianglesAndQueriesOnTheSurface) {
  TriangleArrays mesh = test::icosphere(3);
  const std::int32_t n = std::int32_t(mesh.points.size());
  mesh.points.push_back(Vec3(0.1, 0.1, 0.1));
  mesh.points.push_back(Vec3(0.2, 0.2, 0.2));
  mesh.triangles.push_back({n, n + 1, n});          // a repeated corner
  mesh.triangles.push_back({0, n, n + 1});          // an ordinary sliver inside
  mesh.triangles.push_back({n, n + 1, n + 1});      // a segment
  const FastWindingNumber wn(mesh.points, mesh.triangles);
  for (const Vec3& q : {Vec3(0.15, 0.15, 0.15), Vec3(0.1, 0.1, 0.1), mesh.points[0], Vec3(0, 0, 0), Vec3(2, 2, 2)}) {
    const double w = wn(q);
    EXPECT_TRUE(std::isfinite(w)) << q.transpose();
    EXPECT_NEAR(w, FastWindingNumber::exact(mesh.points, mesh.triangles, q), 1e-2);
  }
  const FastWindingNumber empty({}, {});
  EXPECT_EQ(empty(Vec3::Zero()), 0.0);
}

TEST(WindingNumber, ParallelEvaluationIsBitForBitTheSerialOne) {
  const TriangleArrays torus = test::torus(2.0, 0.6, 200, 80);
  const std::vector<Vec3> queries = randomPoints(boxOf(torus), 0.5, 20000, 23);
  const FastWindingNumber wn(torus.points, torus.triangles), again(torus.points, torus.triangles);
  std::vector<double> out, outAgain;
  wn.evaluate(queries, out);
  again.evaluate(queries, outAgain);
  ASSERT_EQ(out.size(), queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i) {
    ASSERT_EQ(out[i], wn(queries[i])) << i;
    ASSERT_EQ(out[i], outAgain[i]) << i;
  }
}
