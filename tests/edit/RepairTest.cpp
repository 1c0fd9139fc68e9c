// surface.repair: near-duplicates merged, repeated faces dropped, non-manifold edges and
// vertices split, orientation made outward; on the broken meshes of shared/data, a valid
// manifold that stays on the input.

#include "EditTestSupport.h"

#include <bimesh/edit/FillHoles.h>
#include <bimesh/edit/Repair.h>
#include <bimesh/edit/SurfaceEditing.h>

using namespace bimesh;

namespace {

RepairResult repair(const SurfaceMesh& mesh, const RepairOptions& o = {}) { return repairSurface(mesh, o, test::quietProgress()); }
RepairResult repair(const TriangleArrays& a, const RepairOptions& o = {}) { return repair(buildSurfaceMesh(a), o); }

bool logMentions(const RepairReport& r, const std::string& word) {
  for (const std::string& line : r.log)
    if (line.find(word) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(Repair, TriangleSoupOfACubeIsWeldedShut) {
  RepairOptions o;
  o.mergeDistance = 1e-6;
  const RepairResult r = repair(test::cubeSoup(1e-8), o);
  EXPECT_EQ(r.report.inputVertices, 36u);
  EXPECT_EQ(r.report.mergedVertices, 28u);
  EXPECT_EQ(r.report.collapsedByMerge, 0u);
  const SurfaceQuality q = test::expectValid(r.mesh, true);
  EXPECT_EQ(q.vertices, 8u);
  EXPECT_EQ(q.triangles, 12u);
  EXPECT_NEAR(q.volume, 1.0, 1e-6);
  EXPECT_TRUE(r.report.closed);
  // Without a merge distance the jittered copies stay apart: twelve loose triangles.
  const RepairResult apart = repair(test::cubeSoup(1e-8));
  EXPECT_EQ(apart.report.mergedVertices, 0u);
  EXPECT_EQ(apart.report.parts, 12u);
  EXPECT_EQ(apart.report.borderLoops, 12u);
}

TEST(Repair, RepeatedFacesAndUnusedVerticesGo) {
  TriangleArrays cube = test::cubeSurface();
  cube.triangles.push_back(cube.triangles[3]);
  Triangle reversed = cube.triangles[5];
  std::swap(reversed[1], reversed[2]);
  cube.triangles.push_back(reversed);
  cube.points.push_back({5, 5, 5});  // used by nothing
  const RepairResult r = repair(cube);
  EXPECT_EQ(r.report.duplicateFaces, 2u);
  EXPECT_EQ(r.report.unusedVertices, 1u);
  const SurfaceQuality q = test::expectValid(r.mesh, true);
  EXPECT_EQ(q.triangles, 12u);
  EXPECT_NEAR(q.volume, 1.0, 1e-12);
}

TEST(Repair, TwoTetrahedraOnOneEdgeBecomeTwoSheets) {
  // Both tetrahedra hold the edge 0-1: four faces around it.
  TriangleArrays a;
  a.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0.2}, {0.5, 0.5, 1}, {0.5, -1, 0.2}, {0.5, -0.5, -1}};
  auto tet = [&](int p, int q, int r, int s) {  // outward for positively oriented (p, q, r, s)
    a.triangles.push_back({p, r, q});
    a.triangles.push_back({p, q, s});
    a.triangles.push_back({q, r, s});
    a.triangles.push_back({p, s, r});
  };
  tet(0, 1, 2, 3);
  tet(0, 1, 4, 5);
  const RepairResult r = repair(a);
  EXPECT_EQ(r.report.nonManifoldEdges, 1u);
  EXPECT_EQ(r.report.nonManifoldFacesRemoved, 0u);
  EXPECT_EQ(r.report.vertexCopies, 2u) << "both ends of the edge get a second vertex";
  const SurfaceQuality q = test::expectValid(r.mesh, true);
  EXPECT_EQ(q.components, 2u);
  EXPECT_EQ(q.triangles, 8u);
  EXPECT_GT(q.volume, 0);
  ASSERT_TRUE(q.genus);
  EXPECT_EQ(*q.genus, 0);
  // Removing instead keeps the two largest faces at the edge.
  RepairOptions o;
  o.nonManifold = RepairOptions::NonManifold::Remove;
  const RepairResult removed = repair(a, o);
  EXPECT_EQ(removed.report.nonManifoldFacesRemoved, 2u);
  test::expectValid(removed.mesh, false);
}

TEST(Repair, CubesTouchingAtACornerAreKeptApart) {
  TriangleArrays a = test::cubeSurface();
  const TriangleArrays b = test::cubeSurface();
  // The second cube's corner (0,0,0) is moved onto the first's (1,1,1) and shares its index.
  std::vector<std::int32_t> index;
  for (const Vec3& p : b.points) {
    if (p == Vec3(0, 0, 0)) {
      index.push_back(std::int32_t(std::find(a.points.begin(), a.points.end(), Vec3(1, 1, 1)) - a.points.begin()));
    } else {
      index.push_back(std::int32_t(a.points.size()));
      a.points.push_back(p + Vec3(1, 1, 1));
    }
  }
  for (const Triangle& t : b.triangles) a.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
  const RepairResult r = repair(a);
  EXPECT_EQ(r.report.vertexCopies, 1u);
  EXPECT_EQ(r.report.nonManifoldEdges, 0u);
  const SurfaceQuality q = test::expectValid(r.mesh, true);
  EXPECT_EQ(q.components, 2u);
  EXPECT_NEAR(q.volume, 2.0, 1e-12);
}

TEST(Repair, InsideOutPartsTurnOutward) {
  TriangleArrays cube = test::cubeSurface();
  for (Triangle& t : cube.triangles) std::swap(t[1], t[2]);
  std::swap(cube.triangles[4][1], cube.triangles[4][2]);  // and one against its neighbours
  const RepairResult r = repair(cube);
  EXPECT_EQ(r.report.facesReversed, 11u);
  const SurfaceQuality q = test::expectValid(r.mesh, true);
  EXPECT_NEAR(q.volume, 1.0, 1e-12);
}

TEST(Repair, TheCavitiesOfAMolecularSurfaceStayCavities) {
  // A sphere with a cavity, as molecule.surface makes them: the cavity faces into the void.
  TriangleArrays cavity = test::icosphere(2, 0.5);
  for (Triangle& t : cavity.triangles) std::swap(t[1], t[2]);
  TriangleArrays solid = test::icosphere(3, 2.0);
  const std::int32_t offset = std::int32_t(solid.points.size());
  solid.points.insert(solid.points.end(), cavity.points.begin(), cavity.points.end());
  for (const Triangle& t : cavity.triangles) solid.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const double before = analyzeSurface(solid.points, solid.triangles).volume;
  const RepairResult r = repair(solid);
  EXPECT_EQ(r.report.facesReversed, 0u);
  EXPECT_NEAR(test::expectValid(r.mesh, true).volume, before, 1e-12 * before);
}

TEST(Repair, WithoutOrientPartsAreOnlyMadeConsistent) {
  // An inside-out cube with one face against its neighbours, and an outward tetrahedron apart
  // from it: orient=false turns the one face to agree and leaves both parts facing as they did.
  TriangleArrays a = test::cubeSurface();
  for (Triangle& t : a.triangles) std::swap(t[1], t[2]);
  std::swap(a.triangles[4][1], a.triangles[4][2]);
  const std::int32_t o = std::int32_t(a.points.size());
  a.points.insert(a.points.end(), {{3, 0, 0}, {4, 0, 0}, {3, 1, 0}, {3, 0, 1}});
  a.triangles.insert(a.triangles.end(), {{o, o + 2, o + 1}, {o, o + 1, o + 3}, {o + 1, o + 2, o + 3}, {o, o + 3, o + 2}});
  RepairOptions keep;
  keep.orientOutward = false;
  const RepairResult r = repair(a, keep);
  EXPECT_EQ(r.report.facesReversed, 1u);
  const SurfaceQuality q = test::expectValid(r.mesh, true);
  EXPECT_EQ(q.components, 2u);
  EXPECT_NEAR(q.volume, -1.0 + 1.0 / 6.0, 1e-12);
  EXPECT_FALSE(logMentions(r.report, "outward"));
  // Outward (the default): the cube turns, eleven faces.
  const RepairResult out = repair(a);
  EXPECT_EQ(out.report.facesReversed, 11u);
  EXPECT_NEAR(test::expectValid(out.mesh, true).volume, 1.0 + 1.0 / 6.0, 1e-12);
}

TEST(Repair, AxonWithNearDuplicateVerticesCloses) {
  BIMESH_SHARED_SURFACE(input, "surface-bio/mesh_tools_meshheal_a001.mesh");
  RepairOptions o;
  o.mergeDistance = 1e-6 * input->bounds().diagonal();
  const RepairResult r = repair(*input, o);
  EXPECT_EQ(r.report.inputVertices, 3716u);
  EXPECT_EQ(r.report.mergedVertices, 388u);
  EXPECT_TRUE(r.report.closed);
  const SurfaceQuality q = test::expectValid(r.mesh, true);
  EXPECT_EQ(q.components, 1u);
  ASSERT_TRUE(q.genus);
  EXPECT_EQ(*q.genus, 0);
  EXPECT_GT(q.volume, 0);
  EXPECT_LT(test::relativeHausdorff(*input, r.mesh), 1e-4);
}

TEST(Repair, DanglingReferencesLeaveOneHoleThatIsReported) {
  // The reader drops the 267 faces that use undefined vertices; repair reports the hole left.
  BIMESH_SHARED_SURFACE(input, "surface-bio/mesh_tools_meshalyzer_bad_mesh_too.mesh");
  const RepairResult r = repair(*input);
  EXPECT_EQ(r.report.inputTriangles, 1397u - 267u);
  EXPECT_EQ(r.report.unusedVertices, 1u);
  EXPECT_EQ(r.report.borderLoops, 1u);
  EXPECT_EQ(r.report.borderEdges, 386u);
  EXPECT_TRUE(logMentions(r.report, "surface.fill_holes"));
  test::expectValid(r.mesh, false);
  // Its one loop runs around most of the neurite: every patch across it would cut through the
  // surface, and fill_holes says so rather than closing it badly.
  const HoleFillResult filled = fillHoles(r.mesh, {}, test::quietProgress());
  ASSERT_EQ(filled.holes.size(), 1u);
  EXPECT_EQ(filled.holes[0].status, HoleReport::Status::WouldIntersect);
  test::expectValid(filled.mesh, false);
}

TEST(Repair, ContourTiledHeadBecomesAManifold) {
  BIMESH_SHARED_SURFACE(input, "surface-bio/mesh_tools_contour_tiler_head.vtk");
  const RepairResult r = repair(*input);
  EXPECT_GT(r.report.nonManifoldEdges, 0u);
  EXPECT_GT(r.report.duplicateFaces, 0u);
  EXPECT_GT(r.report.selfIntersections, 0u);
  EXPECT_TRUE(logMentions(r.report, "surface.remesh"));
  const SurfaceQuality q = test::expectValid(r.mesh, false);
  EXPECT_EQ(q.nonManifoldEdges, 0u);
  EXPECT_EQ(q.nonManifoldVertices, 0u);
  EXPECT_GE(q.components, 135u);
  // Every face kept is a face of the input (or a flip of a flat pair of them)...
  const double diagonal = input->bounds().diagonal();
  EXPECT_LT(oneSidedMax(toArrays(r.mesh, false), toArrays(*input, false), 20000) / diagonal, 1e-9);
  // ...and what was removed is small: faces repeated, flat, or the smallest at crowded edges.
  EXPECT_NEAR(q.area, analyzeSurface(*input).area, 1e-3 * q.area);
  // (The other way round the distance is large, 64 of a 297 diagonal, measured: among the faces
  // dropped are the tiler's zero-area slivers, segments with nothing else near them.)
}

TEST(Repair, SelfIntersectingBrainFacesCanBeRemoved) {
  BIMESH_SHARED_SURFACE(input, "surface-bio/niivue_simplify_brain.obj");
  const RepairResult reported = repair(*input);
  EXPECT_GT(reported.report.selfIntersections, 1000u);
  EXPECT_EQ(reported.report.selfIntersectingRemoved, 0u);
  const SurfaceQuality q = test::expectValid(reported.mesh, false);
  EXPECT_EQ(q.nonManifoldEdges, 0u);
  RepairOptions o;
  o.selfIntersections = RepairOptions::SelfIntersections::Remove;
  const RepairResult removed = repair(*input, o);
  EXPECT_GT(removed.report.selfIntersectingRemoved, 0u);
  test::expectValid(removed.mesh, false);
  const TriangleArrays a = toArrays(removed.mesh, false);
  EXPECT_EQ(countSelfIntersections(a.points, a.triangles), 0u);
}

TEST(Repair, CancellationStops) {
  ProgressSink sink;
  sink.requestCancel();
  EXPECT_THROW(repairSurface(buildSurfaceMesh(test::cubeSurface()), {}, Progress(sink)), Cancelled);
}
