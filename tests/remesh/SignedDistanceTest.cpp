#include "../support/TestMeshes.h"
#include "../support/TiledSurfaces.h"

#include <bimesh/geometry/WindingNumber.h>
#include <bimesh/remesh/SignedDistance.h>

#include <gtest/gtest.h>

using namespace bimesh;

namespace {

// Every node's sign must be the winding number's, and near nodes must hold the exact distance.
void expectSignsOfTheWindingNumber(const TriangleArrays& s, int resolution, const std::string& name) {
  BoundingBox box;
  for (const Vec3& p : s.points) box.extend(p);
  const double h = box.size().maxCoeff() / resolution;
  const ScalarGrid g = signedDistanceGrid(s, gridAround(box, h, 3));
  const FastWindingNumber w(s.points, s.triangles);
  const SignedDistanceField exact(s);
  // Near a hole's rim the winding number passes through 1/2 away from any triangle, and a node
  // there may take its neighbour's side: only clear winding numbers must match exactly.
  std::size_t wrong = 0, blended = 0, checkedNear = 0;
  for (std::size_t n = 0; n < g.nodeCount(); ++n) {
    const auto c = g.coords(n);
    const Vec3 p = g.position(c[0], c[1], c[2]);
    const double wn = std::abs(w(p));
    const bool inside = wn >= 0.5;
    const double d = exact.unsignedDistance(p);
    if (d < 1e-9 * h) continue;  // on the surface: either sign
    if (inside != (g.values[n] > 0)) (std::abs(wn - 0.5) < 0.1 ? blended : wrong) += 1;
    if (d < 0.999 * h) {
      ++checkedNear;
      ASSERT_NEAR(std::abs(g.values[n]), d, 1e-5 * h) << name << " node " << n;
    } else if (d > 1.001 * h) {
      ASSERT_NEAR(std::abs(g.values[n]), 2 * h, 1e-6 * h) << name << " node " << n;
    }
  }
  EXPECT_EQ(wrong, 0u) << name;
  EXPECT_LE(blended, g.nodeCount() / 10000) << name;
  EXPECT_GT(checkedNear, 100u) << name;
}

}  // namespace

TEST(SignedDistanceGrid, SignsFollowTheWindingNumberEvenThroughHoles) {
  TriangleArrays sphere = test::icosphere(3, 5.0);
  expectSignsOfTheWindingNumber(sphere, 40, "sphere");
  // A cap of six triangles removed: inside and outside meet at the hole.
  TriangleArrays open = sphere;
  open.triangles.erase(open.triangles.begin() + 200, open.triangles.begin() + 206);
  expectSignsOfTheWindingNumber(open, 40, "sphere with a hole");
  expectSignsOfTheWindingNumber(test::torus(3, 1, 32, 16), 48, "torus");
  expectSignsOfTheWindingNumber(test::tiledBean(), 48, "tiled bean with folded caps");
}

TEST(SignedDistanceGrid, NodesOnTheSurfaceAreNeverExactlyZero) {
  // The cube's faces lie on grid planes: many nodes sit exactly on the surface.
  TriangleArrays cube = test::cubeSurface();
  const ScalarGrid g = signedDistanceGrid(cube, gridAround(BoundingBox{Vec3::Zero(), Vec3::Ones()}, 0.125, 3));
  for (float v : g.values) ASSERT_NE(v, 0.0f);
  EXPECT_GT(g.at(7, 7, 7), 0.0f);  // a node inside
  EXPECT_LT(g.at(0, 0, 0), 0.0f);
}
