// surface.orient: every part consistent and facing outward, by volume or winding number, and
// cavities inward; the GAMer myocardial mesh with a quarter of its faces flipped comes out
// consistent.

#include "EditTestSupport.h"

#include <bimesh/edit/Orient.h>

using namespace bimesh;

namespace {

SurfaceMesh orient(const TriangleArrays& a, OrientReport& report, const OrientOptions& o = {}) {
  return orientSurface(buildSurfaceMesh(a), o, nullptr, &report);
}

TriangleArrays shifted(TriangleArrays a, const Vec3& by) {
  for (Vec3& p : a.points) p += by;
  return a;
}

TriangleArrays joined(const TriangleArrays& a, const TriangleArrays& b) {
  TriangleArrays out = a;
  const std::int32_t offset = std::int32_t(a.points.size());
  out.points.insert(out.points.end(), b.points.begin(), b.points.end());
  for (const Triangle& t : b.triangles) out.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return out;
}

}  // namespace

TEST(Orient, FlippedFacesOfACubeAgreeAgain) {
  TriangleArrays cube = test::cubeSurface();
  for (int f : {0, 3, 7}) std::swap(cube.triangles[f][1], cube.triangles[f][2]);
  OrientReport rep;
  const SurfaceMesh m = orient(cube, rep);
  EXPECT_EQ(rep.parts, 1u);
  EXPECT_EQ(rep.partsTurned, 0u);
  EXPECT_EQ(rep.facesReversed, 3u);
  const SurfaceQuality q = test::expectValid(m, true);
  EXPECT_NEAR(q.volume, 1.0, 1e-12);
}

TEST(Orient, EachPartFacesOutwardOrInward) {
  TriangleArrays inverted = shifted(test::icosphere(2), {5, 0, 0});
  for (Triangle& t : inverted.triangles) std::swap(t[1], t[2]);
  const TriangleArrays both = joined(test::icosphere(2), inverted);
  OrientReport rep;
  const SurfaceQuality q = test::expectValid(orient(both, rep), true);
  EXPECT_EQ(rep.parts, 2u);
  EXPECT_EQ(rep.partsTurned, 1u);
  EXPECT_EQ(rep.facesReversed, 320u);
  const double one = analyzeSurface(test::icosphere(2).points, test::icosphere(2).triangles).volume;
  EXPECT_NEAR(q.volume, 2 * one, 1e-9);
  OrientOptions inward;
  inward.inward = true;
  EXPECT_NEAR(test::expectValid(orient(both, rep, inward), true).volume, -2 * one, 1e-9);
  EXPECT_EQ(rep.partsTurned, 1u);
}

TEST(Orient, ACavityFacesIntoItAndAnIslandInItOutAgain) {
  // Three nested spheres, all inside out: a shell (radii 3 and 2) around an island (radius 1).
  auto sphere = [](double radius, bool insideOut) {
    TriangleArrays s = test::icosphere(2, radius);
    if (insideOut)
      for (Triangle& t : s.triangles) std::swap(t[1], t[2]);
    return s;
  };
  const TriangleArrays nested = joined(joined(sphere(3, true), sphere(2, true)), sphere(1, true));
  auto volumeOf = [](double radius) {
    const TriangleArrays s = test::icosphere(2, radius);
    return analyzeSurface(s.points, s.triangles).volume;
  };
  const double solid = volumeOf(3) - volumeOf(2) + volumeOf(1);
  OrientReport rep;
  const SurfaceQuality q = test::expectValid(orient(nested, rep), true);
  EXPECT_EQ(rep.parts, 3u);
  EXPECT_EQ(rep.cavities, 1u);
  EXPECT_EQ(rep.partsTurned, 2u);  // the outer sphere and the island; the cavity was right
  EXPECT_NEAR(q.volume, solid, 1e-9 * solid);
  // Already right, nothing turns; inward reverses all; without cavities each part faces out.
  EXPECT_NEAR(test::expectValid(orient(joined(joined(sphere(3, false), sphere(2, true)), sphere(1, false)), rep), true).volume,
              solid, 1e-9 * solid);
  EXPECT_EQ(rep.partsTurned, 0u);
  OrientOptions inward;
  inward.inward = true;
  EXPECT_NEAR(test::expectValid(orient(nested, rep, inward), true).volume, -solid, 1e-9 * solid);
  OrientOptions separate;
  separate.cavities = false;
  const double all = volumeOf(3) + volumeOf(2) + volumeOf(1);
  EXPECT_NEAR(test::expectValid(orient(nested, rep, separate), true).volume, all, 1e-9 * all);
  EXPECT_EQ(rep.cavities, 0u);
}

TEST(Orient, OpenHemisphereTurnsOutwardByWindingNumber) {
  TriangleArrays half = test::withoutFaces(test::icosphere(3), [](const Vec3& c) { return c.z() < 0; });
  for (Triangle& t : half.triangles) std::swap(t[1], t[2]);
  OrientReport rep;
  const SurfaceMesh m = orient(half, rep);
  EXPECT_EQ(rep.openParts, 1u);
  EXPECT_EQ(rep.partsTurned, 1u);
  test::expectValid(m, false);
  for (auto f : m.faces()) {
    auto it = m.cfv_begin(f);
    const Vec3 a = m.position(*it), b = m.position(*++it), c = m.position(*++it);
    EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0) << "face " << f.idx() << " faces the centre";
  }
}

TEST(Orient, MyocardialMeshWithAQuarterFlipped) {
  BIMESH_SHARED_SURFACE(input, "surface-bio/gamer_complex-myocardial-surfacemesh.off");
  const TriangleArrays file = toArrays(*input, true);
  const SurfaceQuality before = analyzeSurface(file.points, file.triangles);
  ASSERT_FALSE(before.consistentlyOriented);
  OrientReport rep;
  const SurfaceMesh m = orientSurface(*input, {}, nullptr, &rep);
  EXPECT_EQ(rep.parts, 1u);
  EXPECT_EQ(rep.facesReversed, 17072u);  // 24 % of 71,420
  const SurfaceQuality q = test::expectValid(m, true);
  EXPECT_EQ(q.triangles, 71420u);
  EXPECT_EQ(q.vertices, 35690u);
  ASSERT_TRUE(q.genus);
  EXPECT_EQ(*q.genus, 11);
  EXPECT_GT(q.volume, 0);
  EXPECT_NEAR(q.area, before.area, 1e-9 * before.area);
  EXPECT_LT(test::relativeHausdorff(*input, m), 1e-12) << "no vertex moves";
}
