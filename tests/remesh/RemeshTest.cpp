// surface.remesh against its targets: closed, manifold, outward, no self-intersections, angles in
// [25°, 120°], Hausdorff distance to the input within one cell, volume within 1%, topology kept.

#include "../support/TestMeshes.h"
#include "../support/TiledSurfaces.h"

#include <bimesh/geometry/SelfIntersection.h>
#include <bimesh/geometry/SurfaceDistance.h>
#include <bimesh/io/MeshIO.h>
#include <bimesh/quality/Quality.h>
#include <bimesh/remesh/Remesh.h>

#include <gtest/gtest.h>

using namespace bimesh;

namespace {

struct Expect {
  std::size_t components = 1;
  std::int64_t genus = 0;
  bool checkVolume = true;
};

// A remeshed surface, with what every result must be checked: closed, manifold, outward, angles
// within [25°, 120°], no crossing faces.
struct Remeshed {
  RemeshResult result;
  TriangleArrays out;
  SurfaceQuality q;
};

Remeshed remeshAndCheck(const SurfaceMesh& in, const RemeshOptions& options) {
  ProgressSink sink;
  Remeshed r{remeshSurface(in, options, Progress(sink)), {}, {}};
  r.out = toArrays(r.result.mesh);
  r.q = analyzeSurface(r.out.points, r.out.triangles);
  EXPECT_TRUE(r.q.closed);
  EXPECT_TRUE(r.q.manifold);
  EXPECT_TRUE(r.q.consistentlyOriented);
  EXPECT_GT(r.q.volume, 0.0) << "oriented inward";
  EXPECT_GE(r.q.minAngle, 25.0);
  EXPECT_LE(r.q.maxAngle, 120.0);
  EXPECT_EQ(findSelfIntersections(r.out.points, r.out.triangles, 10).size(), 0u);
  return r;
}

void checkRemesh(const TriangleArrays& input, const RemeshOptions& options, const Expect& expect, const std::string& name) {
  SCOPED_TRACE(name);
  const Remeshed remeshed = remeshAndCheck(buildSurfaceMesh(input), options);
  const RemeshResult& r = remeshed.result;
  const TriangleArrays& out = remeshed.out;
  const SurfaceQuality& q = remeshed.q;
  EXPECT_EQ(q.components, expect.components);
  ASSERT_TRUE(q.genus);
  EXPECT_EQ(*q.genus, expect.genus);
  const double cell = r.metrics.number("grid.cell");
  ASSERT_GT(cell, 0);
  // Measured as meshcheck does: samples plus every vertex, both ways.
  const SurfaceDistanceResult d = surfaceDistance(out, input, 100000, 12345);
  EXPECT_LE(d.hausdorff, cell) << "Hausdorff " << d.hausdorff / cell << " cells (out->in " << d.maxAtoB / cell
                               << ", in->out " << d.maxBtoA / cell << ")";
  if (expect.checkVolume) {
    const SurfaceQuality qi = analyzeSurface(input.points, input.triangles);
    EXPECT_NEAR(q.volume / std::abs(qi.volume), 1.0, 0.01);
  }
}

}  // namespace

TEST(Remesh, TiledTubeLikeATTubule) {
  checkRemesh(test::tiledTube(), RemeshOptions{}, {}, "tiled tube");
}

TEST(Remesh, TiledBeanWithSelfIntersectingCaps) {
  const TriangleArrays bean = test::tiledBean();
  ASSERT_GT(findSelfIntersections(bean.points, bean.triangles).size(), 0u) << "the test input should fold over";
  // The input's own volume counts folded caps twice: compare with a clean remesh instead.
  checkRemesh(bean, RemeshOptions{}, {1, 0, false}, "tiled bean");
}

TEST(Remesh, TorusKeepsItsHandle) {
  checkRemesh(test::torus(3, 1, 48, 24), RemeshOptions{}, {1, 1, true}, "torus");
}

TEST(Remesh, SurvivesFlippedDuplicatedAndOpenInput) {
  TriangleArrays s = test::icosphere(3, 5.0);
  for (std::size_t f = 0; f < s.triangles.size(); f += 3) std::swap(s.triangles[f][1], s.triangles[f][2]);  // flipped
  s.triangles.push_back(s.triangles[10]);                                                                   // duplicated
  s.triangles.erase(s.triangles.begin() + 100);                                                             // a hole
  RemeshOptions o;
  o.resolution = 64;
  const SurfaceMesh in = buildSurfaceMesh(s);
  ProgressSink sink;
  const RemeshResult r = remeshSurface(in, o, Progress(sink));
  const TriangleArrays out = toArrays(r.mesh);
  const SurfaceQuality q = analyzeSurface(out.points, out.triangles);
  EXPECT_TRUE(q.closed);
  EXPECT_TRUE(q.manifold);
  EXPECT_GT(q.volume, 0.0);
  EXPECT_NEAR(q.volume, 4.0 / 3.0 * M_PI * 125.0, 0.02 * 4.0 / 3.0 * M_PI * 125.0);
  EXPECT_GE(q.minAngle, 25.0);
  EXPECT_EQ(r.metrics.number("input.holes"), 1);
}

TEST(Remesh, IsDeterministic) {
  RemeshOptions o;
  o.resolution = 48;
  const SurfaceMesh in = buildSurfaceMesh(test::tiledTube(5));
  ProgressSink s1, s2;
  const TriangleArrays a = toArrays(remeshSurface(in, o, Progress(s1)).mesh);
  const TriangleArrays b = toArrays(remeshSurface(in, o, Progress(s2)).mesh);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.points, b.points);
}

TEST(Remesh, CancellationStopsIt) {
  const SurfaceMesh in = buildSurfaceMesh(test::tiledTube());
  ProgressSink sink;
  sink.requestCancel();
  EXPECT_THROW(remeshSurface(in, RemeshOptions{}, Progress(sink)), Cancelled);
}

TEST(Remesh, FeaturesThinnerThanACellFailClearly) {
  TriangleArrays sliver = test::icosphere(2, 1.0);
  for (Vec3& p : sliver.points) p.z() *= 0.001;  // a disc far thinner than a cell
  RemeshOptions o;
  o.resolution = 16;
  ProgressSink sink;
  try {
    remeshSurface(buildSurfaceMesh(sliver), o, Progress(sink));
    FAIL() << "expected a failure";
  } catch (const StageFailure& e) {
    EXPECT_NE(std::string(e.what()).find("raise the resolution"), std::string::npos) << e.what();
  }
}

bool logMentions(const RemeshResult& r, const std::string& text) {
  for (const std::string& line : r.log)
    if (line.find(text) != std::string::npos) return true;
  return false;
}

TEST(Remesh, AutomaticResolutionKeepsATubeThinnerThanTheDefaultCell) {
  // Tube 0.016 across on a ring 2.016 wide: a cell at 128 is 0.01575, and the tube falls apart.
  const SurfaceMesh in = buildSurfaceMesh(test::torus(1.0, 0.008, 384, 16));
  ProgressSink sink;
  const RemeshResult coarse = remeshSurface(in, RemeshOptions{}, Progress(sink));
  EXPECT_TRUE(logMentions(coarse, "walls or gaps between facing sheets")) << "no hint at the thin tube";
  EXPECT_TRUE(logMentions(coarse, "the topology changed"));
  RemeshOptions o;
  o.resolution = 0;
  const RemeshResult r = remeshSurface(in, o, Progress(sink));
  EXPECT_GT(r.metrics.number("grid.resolution"), 128);
  const TriangleArrays out = toArrays(r.mesh);
  const SurfaceQuality q = analyzeSurface(out.points, out.triangles);
  EXPECT_TRUE(q.closed && q.manifold);
  EXPECT_EQ(q.components, 1u);
  ASSERT_TRUE(q.genus);
  EXPECT_EQ(*q.genus, 1);
  EXPECT_GE(q.minAngle, 25.0);
  EXPECT_LE(q.maxAngle, 120.0);
  EXPECT_FALSE(logMentions(r, "the topology changed"));
}

// The GAMer myocardial membranes (genus 11) have walls down to 3.1 across, a third of a cell at
// the default resolution: the grid perforates them (genus 62 at 128; 460 cells still gave 12,
// 490 and 512 gave 11). Marching cubes alone decides the topology, so the improvement is skipped.
TEST(Remesh, MyocardialMembranesGetAResolutionThatKeepsTheirWalls) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  const ReadResult read = readFile(data / "surface-bio/gamer_complex-myocardial-surfacemesh.off");
  const SurfaceMesh& in = *read.data.get<SurfaceMesh>();
  double thinnest = 0;
  EXPECT_GE(automaticResolution(in, &thinnest), 490);
  EXPECT_NEAR(thinnest, 3.12, 0.05);
  RemeshOptions o;
  o.improve = false;
  o.smoothingIterations = 0;
  ProgressSink sink;
  const RemeshResult coarse = remeshSurface(in, o, Progress(sink));
  EXPECT_DOUBLE_EQ(coarse.metrics.number("input.thinnest_sheet_distance"), thinnest);
  EXPECT_TRUE(logMentions(coarse, "walls or gaps between facing sheets"));
  EXPECT_TRUE(logMentions(coarse, "the topology changed: genus 11 ->"));
}

// The myocardial membranes at the default resolution: thin walls and gaps everywhere, where the
// isotropic remeshing's splits, flips and moves made 6 pairs of faces cross before it checked
// them against the faces nearby. The improvement must not change the grid's topology either (the
// grid itself does: genus 62 instead of 11, see above). One triangle on a sharp fin stayed at
// 15.3°: its short edge closes a handle (no collapse), each flip bends the surface 29°+, and each
// corner's fan is folded over the fin, so no move passed the fan test until folded fans could move.
TEST(Remesh, MyocardialMembranesStayFreeOfSelfIntersections) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  const ReadResult read = readFile(data / "surface-bio/gamer_complex-myocardial-surfacemesh.off");
  const SurfaceMesh& in = *read.data.get<SurfaceMesh>();
  const Remeshed remeshed = remeshAndCheck(in, RemeshOptions{});
  const RemeshResult& r = remeshed.result;
  const SurfaceQuality& q = remeshed.q;
  EXPECT_LE(r.metrics.number("hausdorff_cells"), 1.0);
  EXPECT_NEAR(r.metrics.number("volume_ratio"), 1.0, 0.01);
  RemeshOptions gridOnly;
  gridOnly.improve = false;
  gridOnly.measure = false;
  ProgressSink sink;
  const RemeshResult g = remeshSurface(in, gridOnly, Progress(sink));
  const SurfaceQuality qg = analyzeSurface(g.mesh);
  ASSERT_TRUE(q.genus && qg.genus);
  EXPECT_EQ(*q.genus, *qg.genus);
  EXPECT_EQ(q.components, qg.components);
}

// The contour-tiled dendrite d001 at 256 cells: a snap refused there (it would have pinched a
// flap thinner than a cell) left cuts 0.013 and 0.018 of an edge from one node, a 1.22° triangle
// that no flip, collapse or move could mend. Spreading those cuts keeps the angle bounds.
TEST(Remesh, DendriteD001At256KeepsTheAngleBounds) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  const ReadResult read = readFile(data / "surface-bio/mesh_tools_d001_dendrite_volrover.obj");
  RemeshOptions o;
  o.resolution = 256;
  o.measure = false;
  ProgressSink sink;
  const RemeshResult r = remeshSurface(*read.data.get<SurfaceMesh>(), o, Progress(sink));
  EXPECT_GT(r.metrics.number("snap.spread"), 0);
  const TriangleArrays out = toArrays(r.mesh);
  const SurfaceQuality q = analyzeSurface(out.points, out.triangles);
  EXPECT_TRUE(q.closed && q.manifold && q.consistentlyOriented);
  EXPECT_GE(q.minAngle, 25.0);
  EXPECT_LE(q.maxAngle, 120.0);
}

// A fin far thinner than a cell, stuck into a ball (the two overlap, as tiled caps do): the grid
// cannot hold the fin, and the measure leaves it out but not the ball.
TEST(Remesh, ResolvedDistanceLeavesOutWhatNoGridHolds) {
  TriangleArrays input = test::icosphere(3, 1.0);
  TriangleArrays fin = test::icosphere(2, 1.0);
  // x 0.8 to 2.2, 0.004 thick, between the grid's node planes z = 0 and 0.1
  for (Vec3& p : fin.points) p = Vec3(0.8 + 0.7 * (p.x() + 1), 0.4 * p.y(), 0.047 + 0.002 * p.z());
  const std::int32_t base = std::int32_t(input.points.size());
  input.points.insert(input.points.end(), fin.points.begin(), fin.points.end());
  for (Triangle t : fin.triangles) input.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  RemeshOptions o;
  o.resolution = 32;
  ProgressSink sink;
  const RemeshResult r = remeshSurface(buildSurfaceMesh(input), o, Progress(sink));
  const double cell = r.metrics.number("grid.cell");
  const TriangleArrays out = toArrays(r.mesh);
  const SurfaceDistanceResult d = surfaceDistance(out, input, 50000, 3);
  ASSERT_GT(d.maxBtoA, 4 * cell) << "the fin should be lost";
  const ResolvedDistance resolved = inputToOutputWhereResolved(input, out, cell, 50000, 3);
  EXPECT_LE(resolved.inputToOutput, cell) << resolved.inputToOutput / cell << " cells";
  EXPECT_GT(resolved.inputToOutput, 0.1 * cell) << "the ball's samples count";
  EXPECT_GT(resolved.unresolvedBeyondCell, 1000u) << "the fin's samples";
}

// The contour-tiled dendrite d001 at the default resolution. Its input is up to 7.9 cells from the
// result, but only where no grid can follow it: a flange of the top contour at z = 8.02 that
// tapers from a quarter of a cell to 0.0025 of one, and a crack half a cell wide that the grid
// bridges. Where the input is a cell thick both ways it stays within a cell. The other way the
// fit to the input's samples had moved vertices into a notch 1.09 cells from the input.
TEST(Remesh, DendriteD001StaysWithinACellWhereTheGridResolvesIt) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  const ReadResult read = readFile(data / "surface-bio/mesh_tools_d001_dendrite_volrover.obj");
  const SurfaceMesh& in = *read.data.get<SurfaceMesh>();
  const TriangleArrays input = toArrays(in, false);
  const Remeshed remeshed = remeshAndCheck(in, RemeshOptions{});
  const RemeshResult& r = remeshed.result;
  const TriangleArrays& out = remeshed.out;
  const SurfaceQuality& q = remeshed.q;
  const double cell = r.metrics.number("grid.cell");
  ASSERT_GT(cell, 0);
  const SurfaceDistanceResult d = surfaceDistance(out, input, 100000, 12345);
  EXPECT_LE(d.maxAtoB, cell) << "output to input: " << d.maxAtoB / cell << " cells";
  const ResolvedDistance resolved = inputToOutputWhereResolved(input, out, cell, 20000, 12345);
  EXPECT_LE(resolved.inputToOutput, cell) << resolved.inputToOutput / cell << " cells";
  EXPECT_GT(resolved.inputToOutput, 0.5 * cell) << "the measure should leave out only the thin parts";
  EXPECT_GT(resolved.unresolvedBeyondCell, 100u) << "the flange's samples";
  EXPECT_LE(r.metrics.number("hausdorff_input_to_output_resolved"), cell);
  // Flat faces between vertices on this thin, curved shape cut inside it (1.3 % of the volume
  // before the faces' centres were fitted back onto the input).
  const SurfaceQuality original = analyzeSurface(input.points, input.triangles);
  ASSERT_TRUE(original.closed);
  EXPECT_NEAR(q.volume / original.volume, 1.0, 0.01);
}

// The niivue brain: sheets 3e-5 apart, which the grid joins, leave tubes thinner than a cell and
// three edges around, where every flip, collapse or move folded or pinched the tube (four
// clusters of faces from 17.5° to 131.6°). Those tubes are cut across. The input is up to 9.7
// cells from the result where it is thinner than a cell; elsewhere within one.
TEST(Remesh, BrainTubesThinnerThanACellAreCutToKeepTheAngleBounds) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  const ReadResult read = readFile(data / "surface-bio/niivue_simplify_brain.obj");
  const SurfaceMesh& in = *read.data.get<SurfaceMesh>();
  const TriangleArrays input = toArrays(in, false);
  const Remeshed remeshed = remeshAndCheck(in, RemeshOptions{});
  const RemeshResult& r = remeshed.result;
  const double cell = r.metrics.number("grid.cell");
  ASSERT_GT(cell, 0);
  EXPECT_EQ(r.metrics.number("repair.bad_after", -1), 0);
  EXPECT_GT(r.metrics.number("repair.necks_cut"), 0);
  EXPECT_LE(r.metrics.number("repair.necks_cut"), 20) << "only the tubes with faces outside the bounds";
  EXPECT_TRUE(logMentions(r, "tubes thinner than the grid resolves were cut"));
  const SurfaceDistanceResult d = surfaceDistance(remeshed.out, input, 100000, 12345);
  EXPECT_LE(d.maxAtoB, cell) << "output to input: " << d.maxAtoB / cell << " cells";
  const ResolvedDistance resolved = inputToOutputWhereResolved(input, remeshed.out, cell, 20000, 12345);
  EXPECT_LE(resolved.inputToOutput, cell) << resolved.inputToOutput / cell << " cells";
  EXPECT_NEAR(remeshed.q.volume / std::abs(analyzeSurface(input.points, input.triangles).volume), 1.0, 0.01);
}

class RemeshSharedData : public ::testing::TestWithParam<std::tuple<const char*, std::int64_t>> {};

TEST_P(RemeshSharedData, MeetsTheTargets) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  const auto [file, genus] = GetParam();
  ReadResult read = readFile(data / file);
  const TriangleArrays input = toArrays(*read.data.get<SurfaceMesh>(), false);
  checkRemesh(input, RemeshOptions{}, {1, genus, true}, file);
}

INSTANTIATE_TEST_SUITE_P(ClosedSurfaces, RemeshSharedData,
                         ::testing::Values(std::tuple{"surface-bio/gamer_single-TT.off", 0},
                                           std::tuple{"surface-bio/gamer_2jho_molsurf.off", 1},
                                           std::tuple{"surface-bio/mesh_tools_ra_shaft.stl", 1},
                                           std::tuple{"surface-geom/pmp_bunny_adaptive.off", 0},
                                           std::tuple{"surface-geom/libigl_fertility.off", 4}));
