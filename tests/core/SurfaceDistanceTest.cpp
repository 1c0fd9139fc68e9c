#include "../support/TestMeshes.h"

#include <bimesh/core/Error.h>
#include <bimesh/geometry/SurfaceDistance.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace bimesh;

TEST(SurfaceDistance, SphereAgainstTheSameSphereScaledByOnePercent) {
  const double r = 3.0;
  const TriangleArrays a = test::icosphere(4, r), b = test::icosphere(4, 1.01 * r);
  const SurfaceDistanceResult d = surfaceDistance(a, b, 20000);
  // Every point of b is 1.01 times a point of a: no sample is farther than 0.01 r, and the
  // vertices (on both spheres) are exactly that far.
  EXPECT_NEAR(d.hausdorff, 0.01 * r, 1e-3 * 0.01 * r);
  EXPECT_NEAR(d.maxAtoB, 0.01 * r, 2e-2 * 0.01 * r);
  EXPECT_NEAR(d.maxBtoA, 0.01 * r, 1e-3 * 0.01 * r);
  EXPECT_EQ(d.hausdorff, std::max(d.maxAtoB, d.maxBtoA));
  EXPECT_NEAR(d.mean, 0.01 * r, 3e-2 * 0.01 * r);
  EXPECT_LE(d.mean, d.hausdorff);
}

TEST(SurfaceDistance, IdenticalSurfacesAreZeroApartAndSamplesFollowTheArea) {
  const TriangleArrays torus = test::torus(2.0, 0.5, 60, 30);
  const SurfaceDistanceResult d = surfaceDistance(torus, torus, 5000);
  EXPECT_LT(d.hausdorff, 1e-12);
  const std::vector<Vec3> samples = sampleSurface(torus, 40000, 5);
  ASSERT_EQ(samples.size(), 40000u + torus.points.size());
  // The outer half of a torus has (R + 2r/pi) / R of the area: more samples than the inner.
  int outer = 0;
  for (std::size_t i = 0; i < 40000; ++i) outer += std::hypot(samples[i].x(), samples[i].y()) > 2.0;
  const double expected = 0.5 * (1.0 + 2.0 * 0.5 / M_PI / 2.0);
  EXPECT_NEAR(outer / 40000.0, expected, 0.01);
}

TEST(SurfaceDistance, DeterministicForASeed) {
  const TriangleArrays a = test::icosphere(3), b = test::torus(0.9, 0.3, 40, 20);
  const SurfaceDistanceResult one = surfaceDistance(a, b, 10000, 7), many = surfaceDistance(a, b, 10000, 7),
                              other = surfaceDistance(a, b, 10000, 8);
  EXPECT_EQ(one.hausdorff, many.hausdorff);
  EXPECT_EQ(one.mean, many.mean);
  EXPECT_EQ(one.maxAtoB, many.maxAtoB);
  EXPECT_EQ(one.maxBtoA, many.maxBtoA);
  EXPECT_NE(one.mean, other.mean);
  EXPECT_NEAR(one.mean, other.mean, 0.05 * one.mean);
}

TEST(SurfaceDistance, OneSidedMaxOfAPatchAndItsWholeSurface) {
  const TriangleArrays sphere = test::icosphere(3);
  TriangleArrays cap;
  cap.points = sphere.points;
  for (const Triangle& t : sphere.triangles)
    if (sphere.points[t[0]].z() > 0.5 && sphere.points[t[1]].z() > 0.5 && sphere.points[t[2]].z() > 0.5)
      cap.triangles.push_back(t);
  ASSERT_FALSE(cap.triangles.empty());
  EXPECT_LT(oneSidedMax(cap, sphere, 2000), 1e-12);
  EXPECT_GT(oneSidedMax(sphere, cap, 2000), 1.5);  // the south pole is far from the cap
  const SurfaceDistanceResult d = surfaceDistance(cap, sphere, 2000);
  EXPECT_EQ(d.hausdorff, d.maxBtoA);
  // Without triangles there is nothing to be near.
  TriangleArrays nothing;
  nothing.points = sphere.points;
  EXPECT_TRUE(std::isinf(oneSidedMax(sphere, nothing, 100)));
  EXPECT_EQ(oneSidedMax(nothing, sphere, 100), 0.0);
  TriangleArrays bad = sphere;
  bad.triangles.push_back({0, 1, 1 << 30});
  EXPECT_THROW(surfaceDistance(bad, sphere), InputError);
}
