// surface.fill_holes: closed results, patches with good angles that continue the surface, and
// holes that cannot be filled reported, never filled badly.

#include "EditTestSupport.h"

#include <bimesh/edit/FillHoles.h>
#include <bimesh/edit/Repair.h>
#include <bimesh/edit/SurfaceEditing.h>

#include <set>

using namespace bimesh;

namespace {

HoleFillResult fill(const TriangleArrays& input, const HoleFillOptions& options = {}) {
  ProgressSink sink;
  return fillHoles(buildSurfaceMesh(input), options, Progress(sink));
}

// The smallest angle of the faces that were not in the input.
double patchMinAngle(const TriangleArrays& before, const SurfaceMesh& after) {
  const TriangleArrays a = toArrays(after, false);
  std::set<std::array<std::int64_t, 9>> old;
  auto key = [](const TriangleArrays& s, const Triangle& t) {
    std::array<std::array<double, 3>, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = {s.points[t[k]].x(), s.points[t[k]].y(), s.points[t[k]].z()};
    std::sort(c.begin(), c.end());
    std::array<std::int64_t, 9> out;
    for (int k = 0; k < 9; ++k) out[k] = std::llround(c[k / 3][k % 3] * 1e9);
    return out;
  };
  for (const Triangle& t : before.triangles) old.insert(key(before, t));
  std::vector<std::size_t> added;
  for (std::size_t f = 0; f < a.triangles.size(); ++f)
    if (!old.count(key(a, a.triangles[f]))) added.push_back(f);
  EXPECT_FALSE(added.empty());
  return test::minAngleOfFaces(a, added);
}

}  // namespace

TEST(FillHoles, SphereWithACutOutCapStaysOnTheSphere) {
  const double R = 2.0;
  const TriangleArrays sphere = test::icosphere(4, R);
  // A cap of 40° half-angle around +z.
  const TriangleArrays cut = test::withoutFaces(sphere, [&](const Vec3& c) { return c.normalized().z() > std::cos(40.0 * M_PI / 180.0); });
  const HoleFillResult r = fill(cut);
  ASSERT_EQ(r.holes.size(), 1u);
  EXPECT_EQ(r.holes[0].status, HoleReport::Status::Filled) << toString(r.holes[0].status);
  EXPECT_EQ(r.holes[0].fairing, Fairing::MinimumVariation);
  const SurfaceQuality q = test::expectValid(r.mesh, true);
  EXPECT_EQ(q.genus, 0);
  EXPECT_GT(q.volume, 0);
  double worst = 0;
  for (auto v : r.mesh.vertices()) worst = std::max(worst, std::abs(r.mesh.position(v).norm() - R));
  EXPECT_LE(worst, 0.02 * R) << "farthest vertex from the sphere";
  EXPECT_GE(patchMinAngle(cut, r.mesh), 20.0);
  EXPECT_GE(r.holes[0].minAngle, 20.0);
  const TriangleArrays out = toArrays(r.mesh);
  EXPECT_TRUE(findSelfIntersections(out.points, out.triangles, 1).empty());
}

TEST(FillHoles, CubeWithAMissingFaceGetsAFlatLid) {
  TriangleArrays cube = test::cubeSurface();
  cube.triangles.erase(cube.triangles.begin(), cube.triangles.begin() + 2);  // the first face's two triangles
  const HoleFillResult r = fill(cube);
  ASSERT_EQ(r.holes.size(), 1u);
  EXPECT_EQ(r.holes[0].status, HoleReport::Status::Filled);
  EXPECT_EQ(r.holes[0].fairing, Fairing::Membrane) << "the walls meet the hole at a right angle";
  const SurfaceQuality q = test::expectValid(r.mesh, true);
  EXPECT_NEAR(q.volume, 1.0, 1e-9);
  EXPECT_NEAR(q.area, 6.0, 1e-9);
  EXPECT_GE(q.minAngle, 20.0);
}

TEST(FillHoles, TorusWithAHoleKeepsItsHandle) {
  const TriangleArrays torus = test::torus(3, 1, 48, 24);
  const TriangleArrays cut = test::withoutFaces(torus, [](const Vec3& c) { return (c - Vec3(3.7, 0, 0.7)).norm() < 0.6; });
  const HoleFillResult r = fill(cut);
  ASSERT_EQ(r.holes.size(), 1u);
  EXPECT_EQ(r.holes[0].status, HoleReport::Status::Filled);
  const SurfaceQuality q = test::expectValid(r.mesh, true);
  ASSERT_TRUE(q.genus);
  EXPECT_EQ(*q.genus, 1);
  EXPECT_GE(patchMinAngle(cut, r.mesh), 20.0);
  // The patch continues the tube: every vertex near the torus surface.
  double worst = 0;
  for (auto v : r.mesh.vertices()) {
    const Vec3 p = r.mesh.position(v);
    worst = std::max(worst, std::abs(Eigen::Vector2d(std::hypot(p.x(), p.y()) - 3, p.z()).norm() - 1));
  }
  EXPECT_LE(worst, 0.03);
}

TEST(FillHoles, LimitsLeaveLargeHolesOpenAndSayWhy) {
  const TriangleArrays sphere = test::icosphere(3, 1.0);
  const TriangleArrays cut = test::withoutFaces(sphere, [](const Vec3& c) { return c.z() > 0.5 || c.z() < -0.9; });
  const auto loops = boundaryLoops(buildSurfaceMesh(cut));
  ASSERT_EQ(loops.size(), 2u);
  const std::size_t small = std::min(loops[0].size(), loops[1].size()), large = std::max(loops[0].size(), loops[1].size());
  ASSERT_LT(small, large);
  HoleFillOptions o;
  o.maxEdges = small;
  const HoleFillResult r = fill(cut, o);
  ASSERT_EQ(r.holes.size(), 2u);
  for (const HoleReport& h : r.holes) {
    EXPECT_EQ(h.status, h.edges == small ? HoleReport::Status::Filled : HoleReport::Status::TooManyEdges);
    EXPECT_NE(describe(h, 0).find(h.status == HoleReport::Status::Filled ? "filled" : "left open"), std::string::npos);
  }
  const SurfaceQuality q = test::expectValid(r.mesh, false);
  EXPECT_FALSE(q.closed);
  o.maxEdges = 1000;
  o.maxDiameter = 0.5 * (r.holes[0].diameter + r.holes[1].diameter);
  for (const HoleReport& h : fill(cut, o).holes)
    EXPECT_EQ(h.status, h.diameter <= o.maxDiameter ? HoleReport::Status::Filled : HoleReport::Status::TooWide);
}

TEST(FillHoles, NeverAddsAnEdgeTheSurfaceAlreadyHas) {
  // A tetrahedron without two faces: the hole a-b-c-d cannot take the diagonal a-c, which the
  // two remaining faces hold already; only b-d closes it as a manifold.
  TriangleArrays tet;
  tet.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 3, 2}};
  HoleFillOptions o;
  o.refine = false;
  const HoleFillResult r = fill(tet, o);
  ASSERT_EQ(r.holes.size(), 1u);
  EXPECT_EQ(r.holes[0].status, HoleReport::Status::Filled);
  const SurfaceQuality q = test::expectValid(r.mesh, true);
  EXPECT_EQ(q.triangles, 4u);
  EXPECT_NEAR(q.volume, 1.0 / 6.0, 1e-12);
}

TEST(FillHoles, FairingKeepsTheBorderAndSolvesTheInside) {
  // A flat grid whose inner point is lifted: the membrane puts it back into the plane.
  std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
  const std::vector<Triangle> t{{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  ASSERT_TRUE(fairPoints(p, t, {0, 0, 0, 0, 1}, 1));
  EXPECT_NEAR(p[4].z(), 0.0, 1e-12);
  EXPECT_NEAR(p[4].x(), 0.5, 1e-12);
  EXPECT_EQ(p[0], Vec3(0, 0, 0));
}

TEST(FillHoles, CancellationStops) {
  const TriangleArrays cut = test::withoutFaces(test::icosphere(3), [](const Vec3& c) { return c.z() > 0.7; });
  ProgressSink sink;
  sink.requestCancel();
  EXPECT_THROW(fillHoles(buildSurfaceMesh(cut), {}, Progress(sink)), Cancelled);
}

TEST(FillHoles, OpenNerveTerminalIsClosedAfterRepair) {
  BIMESH_SHARED_SURFACE(input, "surface-bio/mesh_tools_nerve_terminal.vtk");
  const RepairResult repaired = repairSurface(*input, {}, test::quietProgress());
  ASSERT_EQ(repaired.report.borderLoops, 2u);
  const HoleFillResult r = fillHoles(repaired.mesh, {}, test::quietProgress());
  ASSERT_EQ(r.holes.size(), 2u);
  for (const HoleReport& h : r.holes) EXPECT_EQ(h.status, HoleReport::Status::Filled) << describe(h, 0);
  const SurfaceQuality q = test::expectValid(r.mesh, true);
  EXPECT_EQ(q.components, 1u);
  EXPECT_GT(q.volume, 0);
  const TriangleArrays a = toArrays(r.mesh, false);
  EXPECT_EQ(countSelfIntersections(a.points, a.triangles), 0u);
  // The input is all still there: it is on the result.
  EXPECT_LT(oneSidedMax(toArrays(*input, false), a, 20000) / input->bounds().diagonal(), 1e-9);
}

TEST(FillHoles, BeetleHolesAreFilledOrSaidWhyNot) {
  BIMESH_SHARED_SURFACE(input, "surface-geom/libigl_beetle.off");
  const RepairResult repaired = repairSurface(*input, {}, test::quietProgress());
  const HoleFillResult r = fillHoles(repaired.mesh, {}, test::quietProgress());
  ASSERT_EQ(r.holes.size(), repaired.report.borderLoops);
  std::size_t open = 0, openEdges = 0;
  for (const HoleReport& h : r.holes)
    if (h.status != HoleReport::Status::Filled) {
      ++open;
      openEdges += h.edges;
    }
  EXPECT_LE(open, 1u);
  const SurfaceQuality q = test::expectValid(r.mesh, false);
  EXPECT_EQ(q.boundaryEdges, openEdges) << "exactly the holes reported open stay open";
  const TriangleArrays a = toArrays(r.mesh, false);
  EXPECT_EQ(countSelfIntersections(a.points, a.triangles), countSelfIntersections(toArrays(repaired.mesh, false).points,
                                                                                   toArrays(repaired.mesh, false).triangles));
}
