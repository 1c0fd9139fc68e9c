// surface.smooth, surface.refine and surface.coarsen: valid manifolds, the volume kept, angle
// bounds met, Hausdorff distance to the input small; local work leaves the rest alone.

#include "EditTestSupport.h"

#include <bimesh/edit/Resample.h>
#include <bimesh/edit/Smooth.h>

#include <iostream>
#include <random>
#include <set>

using namespace bimesh;

namespace {

TriangleArrays noisySphere(int levels, double amplitude) {
  TriangleArrays s = test::icosphere(levels);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (Vec3& p : s.points) p *= 1.0 + u(rng);
  return s;
}

double rmsRadialError(const SurfaceMesh& m) {
  double sum = 0;
  for (auto v : m.vertices()) sum += std::pow(m.position(v).norm() - 1.0, 2);
  return std::sqrt(sum / double(m.n_vertices()));
}

// Faces of `region` by centre.
std::vector<char> regionOf(const SurfaceMesh& m, const std::function<bool(const Vec3&)>& in) {
  std::vector<char> r(m.n_faces(), 0);
  for (auto f : m.faces()) {
    Vec3 c = Vec3::Zero();
    for (auto v : m.fv_range(f)) c += m.position(v);
    r[f.idx()] = in(c / 3.0);
  }
  return r;
}

}  // namespace

TEST(Smooth, BilateralTakesNoiseOffASphereAndKeepsItsVolume) {
  const SurfaceMesh noisy = buildSurfaceMesh(noisySphere(4, 0.02));
  SmoothReport rep;
  const SurfaceMesh m = smoothSurface(noisy, {}, test::quietProgress(), &rep);
  const SurfaceQuality q = test::expectValid(m, true);
  EXPECT_EQ(q.triangles, noisy.n_faces());
  EXPECT_LT(rmsRadialError(m), 0.5 * rmsRadialError(noisy));
  EXPECT_NEAR(rep.volumeAfter, rep.volumeBefore, 1e-3 * rep.volumeBefore);
  EXPECT_GT(rep.moves, 0u);
  const TriangleArrays a = toArrays(m, false);
  EXPECT_EQ(countSelfIntersections(a.points, a.triangles), 0u);
}

TEST(Smooth, NormalBasedKeepsAnglesAndOnlyMovesTheRegion) {
  const SurfaceMesh noisy = buildSurfaceMesh(noisySphere(3, 0.02));
  SmoothOptions o;
  o.method = SmoothOptions::Method::NormalBased;
  o.region = regionOf(noisy, [](const Vec3& c) { return c.z() > 0.3; });
  const SurfaceMesh m = smoothSurface(noisy, o, test::quietProgress());
  test::expectValid(m, true);
  EXPECT_EQ(m.n_faces(), noisy.n_faces());
  std::size_t movedBelow = 0;
  std::set<std::array<double, 3>> before;
  for (auto v : noisy.vertices()) before.insert({noisy.point(v)[0], noisy.point(v)[1], noisy.point(v)[2]});
  std::size_t moved = 0;
  for (auto v : m.vertices()) {
    const bool same = before.count({m.point(v)[0], m.point(v)[1], m.point(v)[2]});
    moved += !same;
    movedBelow += !same && m.position(v).z() < 0.2;
  }
  EXPECT_GT(moved, 10u);
  EXPECT_EQ(movedBelow, 0u);
  SmoothOptions none;
  none.region.assign(noisy.n_faces(), 0);
  EXPECT_THROW(smoothSurface(noisy, none, test::quietProgress()), InputError);
}

TEST(Refine, LoopQuadruplesTheFaces) {
  RefineOptions o;
  o.method = RefineOptions::Method::Loop;
  o.levels = 2;
  ResampleReport rep;
  const SurfaceMesh m = refineSurface(buildSurfaceMesh(test::icosphere(1)), o, test::quietProgress(), &rep);
  EXPECT_EQ(rep.facesBefore, 80u);
  EXPECT_EQ(rep.facesAfter, 80u * 16u);
  const SurfaceQuality q = test::expectValid(m, true);
  ASSERT_TRUE(q.genus);
  EXPECT_EQ(*q.genus, 0);
}

TEST(Refine, IsotropicToATargetLengthKeepsThirtyDegrees) {
  const SurfaceMesh sphere = buildSurfaceMesh(test::icosphere(2));
  RefineOptions o;
  o.targetEdge = 0.08;
  ResampleReport rep;
  const SurfaceMesh m = refineSurface(sphere, o, test::quietProgress(), &rep);
  const SurfaceQuality q = test::expectValid(m, true);
  EXPECT_GT(q.triangles, 4 * sphere.n_faces());
  EXPECT_GE(q.minAngle, 30.0);
  double sum = 0;
  for (auto e : m.edges()) sum += m.calc_edge_length(e);
  EXPECT_NEAR(sum / double(m.n_edges()), 0.08, 0.015);
  EXPECT_LT(test::relativeHausdorff(sphere, m), 0.005);
}

TEST(Coarsen, DecimateToATenthWithinHalfAPercent) {
  // 100,000 triangles of a torus down to 10,000.
  const SurfaceMesh torus = buildSurfaceMesh(test::torus(3, 1, 500, 100));
  ASSERT_EQ(torus.n_faces(), 100000u);
  CoarsenOptions o;
  o.targetFaces = 10000;
  o.maxError = 0.005 * torus.bounds().diagonal();
  o.minAngle = 20;
  ResampleReport rep;
  const SurfaceMesh m = coarsenSurface(torus, o, test::quietProgress(), &rep);
  const SurfaceQuality q = test::expectValid(m, true);
  ASSERT_TRUE(q.genus);
  EXPECT_EQ(*q.genus, 1);
  EXPECT_LE(q.triangles, 11000u);
  EXPECT_TRUE(rep.boundsHeld);
  // The bound is 20°: what the decimation leaves below it, the angle repair lifts, within the
  // error bound.
  EXPECT_GE(q.minAngle, 20.0);
  EXPECT_LE(test::relativeHausdorff(torus, m), 0.005);
}

TEST(Coarsen, DecimatingTheBunnyFarKeepsBothBounds) {
  // The whole bunny (11,764 faces) asked down to 1,200 with max_error 0.5% of the diagonal and
  // 20°: the angle repair after the decimation used to move the result 1.47% off the input and
  // leave 18.5°. Now both bounds hold, measured both ways, and the decimation stops above the
  // count where it cannot reach it within them.
  BIMESH_SHARED_SURFACE(bunny, "surface-geom/pmp_bunny_adaptive.off");
  CoarsenOptions o;
  o.targetFaces = 1200;
  o.maxError = 0.005 * bunny->bounds().diagonal();
  o.minAngle = 20;
  ResampleReport rep;
  const SurfaceMesh m = coarsenSurface(*bunny, o, test::quietProgress(), &rep);
  for (const std::string& line : rep.log) std::cout << line << "\n";
  const SurfaceQuality q = test::expectValid(m, true);
  EXPECT_TRUE(rep.boundsHeld);
  EXPECT_TRUE(rep.warnings.empty());
  EXPECT_LE(q.triangles, 3000u);  // far down from 11,764, if not to the count
  EXPECT_GE(q.triangles, 1200u);
  EXPECT_GE(q.minAngle, 20.0 - 1e-9);
  EXPECT_LE(test::relativeHausdorff(*bunny, m, 100000), 0.005);
  EXPECT_LE(rep.hausdorff, o.maxError);
}

TEST(Coarsen, IsotropicToATenthKeepsTwentyDegrees) {
  const SurfaceMesh torus = buildSurfaceMesh(test::torus(3, 1, 500, 100));
  CoarsenOptions o;
  o.method = CoarsenOptions::Method::Isotropic;
  o.targetFaces = 10000;
  const SurfaceMesh m = coarsenSurface(torus, o, test::quietProgress());
  const SurfaceQuality q = test::expectValid(m, true);
  ASSERT_TRUE(q.genus);
  EXPECT_EQ(*q.genus, 1);
  EXPECT_NEAR(double(q.triangles), 10000.0, 1500.0);
  EXPECT_GE(q.minAngle, 20.0);
  EXPECT_LE(test::relativeHausdorff(torus, m), 0.005);
  CoarsenOptions none;
  none.method = CoarsenOptions::Method::Isotropic;
  EXPECT_THROW(coarsenSurface(torus, none, test::quietProgress()), ParamError);
}

TEST(Refine, TheWholeBunnyKeepsThirtyDegrees) {
  // A smooth real input (the adaptively remeshed bunny, 26.7° at least) refined to 0.5% of its
  // diagonal: at least 30° everywhere, on the input.
  BIMESH_SHARED_SURFACE(bunny, "surface-geom/pmp_bunny_adaptive.off");
  RefineOptions o;
  o.targetEdge = 0.005 * bunny->bounds().diagonal();
  ResampleReport rep;
  const SurfaceMesh m = refineSurface(*bunny, o, test::quietProgress(), &rep);
  const SurfaceQuality q = test::expectValid(m, true);
  EXPECT_GT(q.triangles, 2 * bunny->n_faces());
  EXPECT_GE(q.minAngle, 30.0);
  EXPECT_LE(q.maxAngle, 120.0);
  EXPECT_LT(test::relativeHausdorff(*bunny, m), 0.002);
  const TriangleArrays a = toArrays(m, false);
  EXPECT_EQ(countSelfIntersections(a.points, a.triangles), 0u);
}
