// tet.smooth: ODT moves inner vertices to Chen's position, boundary ODT keeps the volume, no tet
// ever turns over, regions and markers stay, the minimum dihedral improves; with improvement on
// the angles reach the targets on generated meshes; a TetGen mesh is taken and improved.

#include "../support/TestMeshes.h"

#include <bimesh/io/MeshIO.h>
#include <bimesh/mesh/MeshConvert.h>
#include <bimesh/quality/Quality.h>
#include <bimesh/remesh/Remesh.h>
#include <bimesh/tet/TetGenerate.h>
#include <bimesh/tet/TetSmooth.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <random>

using namespace bimesh;

namespace {

TetMesh sphereTets(int depth) {
  TetGenerateOptions o;
  o.maxDepth = depth;
  o.measure = false;
  ProgressSink sink;
  return generateTets(buildSurfaceMesh(test::icosphere(4, 1.0)), o, Progress(sink)).mesh;
}

double volume(const TetMesh& m) {
  double v = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t) v += m.signedVolume(t);
  return v;
}

TetSmoothResult smooth(const TetMesh& m, TetSmoothOptions o) {
  ProgressSink sink;
  return smoothTets(m, o, Progress(sink));
}

// The improvement's targets (issue: min >= 25, max <= 130, 1st percentile >= 30) on a valid
// mesh whose volume stayed within 0.1% of `before`'s.
TetQuality expectImprovementTargets(const TetSmoothResult& r, const TetMesh& before) {
  const TetQuality q = analyzeTets(r.mesh);
  EXPECT_GE(q.minDihedral, 25.0);
  EXPECT_LE(q.maxDihedral, 130.0);
  EXPECT_GE(q.p01MinDihedral, 30.0);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_EQ(q.facesSharedByMoreThanTwo, 0u);
  EXPECT_LE(std::abs(volume(r.mesh) / volume(before) - 1.0), 1e-3);
  return q;
}

}  // namespace

TEST(Odt, InnerPositionIsTheCentreOfASymmetricStarAndPullsAPerturbedOneBack) {
  // The centre of the cube [-1,1]^3 joined to its 12 boundary triangles.
  TriangleArrays cube = test::cubeSurface();
  std::vector<Vec3> points;
  for (const Vec3& p : cube.points) points.push_back(2.0 * p - Vec3::Ones());
  points.push_back(Vec3::Zero());
  const std::int32_t c = std::int32_t(points.size() - 1);
  std::vector<Tet> star;
  for (const Triangle& t : cube.triangles) star.push_back({t[0], t[1], t[2], c});
  EXPECT_LT(odtInnerPosition(points, star, c).norm(), 1e-12);
  points[c] = Vec3(0.3, -0.2, 0.1);
  EXPECT_LT(odtInnerPosition(points, star, c).norm(), 0.5 * points[c].norm());
}

TEST(TetSmooth, OdtAloneImprovesTheMinimumDihedralAndBreaksNothing) {
  const TetMesh m = sphereTets(6);
  const TetQuality before = analyzeTets(m);
  TetSmoothOptions o;
  const TetSmoothResult r = smooth(m, o);
  const TetQuality after = analyzeTets(r.mesh);
  EXPECT_GT(after.minDihedral, before.minDihedral);
  EXPECT_GE(after.p01MinDihedral, before.p01MinDihedral);
  EXPECT_EQ(after.inverted, 0u);
  EXPECT_EQ(after.facesSharedByMoreThanTwo, 0u);
  EXPECT_EQ(r.mesh.tets.size(), m.tets.size());
  EXPECT_EQ(r.mesh.faces, m.faces);
  EXPECT_EQ(r.mesh.faceMarkers, m.faceMarkers);
  EXPECT_EQ(r.mesh.regions, m.regions);
  EXPECT_LE(std::abs(volume(r.mesh) / volume(m) - 1.0), 1e-3);
  EXPECT_LE(r.metrics.number("boundary_hausdorff_relative"), 0.002);
}

TEST(TetSmooth, BoundaryOdtKeepsTheVolumeOfASphere) {
  const TetMesh m = sphereTets(5);
  TetSmoothOptions o;
  o.moveInner = false;  // only the boundary moves: any volume change is theirs
  o.iterations = 20;
  const TetSmoothResult r = smooth(m, o);
  EXPECT_GT(r.metrics.number("odt.moves"), 100);
  EXPECT_LE(std::abs(volume(r.mesh) / volume(m) - 1.0), 1e-3);
  for (std::size_t v = 0; v < m.points.size(); ++v)  // boundary vertices stay on the surface
    if ((r.mesh.points[v] - m.points[v]).norm() > 0) {
      EXPECT_NEAR(r.mesh.points[v].norm(), 1.0, 0.02);
    }
}

TEST(TetSmooth, ImprovementReachesTheTargetsOnAGeneratedMesh) {
  const TetMesh m = sphereTets(6);
  TetSmoothOptions o;
  o.improve = true;
  const TetSmoothResult r = smooth(m, o);
  const TetQuality q = expectImprovementTargets(r, m);
  // Boundary 2-2 flips change boundary faces: the face list is still exactly the boundary, and
  // each marker keeps its number of faces.
  auto sortedFaces = [](std::vector<TetFace> faces) {
    for (TetFace& f : faces) std::sort(f.begin(), f.end());
    std::sort(faces.begin(), faces.end());
    return faces;
  };
  EXPECT_EQ(sortedFaces(r.mesh.faces), sortedFaces(boundaryFaces(r.mesh)));
  EXPECT_GT(r.metrics.number("improve.boundary_flips"), 0);
  std::map<std::int32_t, std::size_t> before, after;
  for (auto marker : m.faceMarkers) ++before[marker];
  for (auto marker : r.mesh.faceMarkers) ++after[marker];
  EXPECT_EQ(after, before);
  std::cout << "improved sphere: [" << q.minDihedral << "°, " << q.maxDihedral << "°], 1st percentile "
            << q.p01MinDihedral << "°\n";
}

TEST(TetSmooth, TakesAndImprovesATetGenMesh) {
  if (std::system("command -v tetgen > /dev/null 2>&1") != 0) GTEST_SKIP() << "tetgen is not installed";
  const auto dir = test::scratchDir("tetgen");
  writeFile(dir / "ball.off", Data(std::make_shared<const SurfaceMesh>(buildSurfaceMesh(test::icosphere(3, 1.0)))));
  ASSERT_EQ(std::system(("cd " + dir.string() + " && tetgen -pq1.2 -Q ball.off > /dev/null").c_str()), 0);
  const ReadResult read = readFile(dir / "ball.1.ele");
  const TetMesh& m = *read.data.get<TetMesh>();
  const TetQuality before = analyzeTets(m);
  TetSmoothOptions o;
  o.improve = true;
  const TetQuality after = expectImprovementTargets(smooth(m, o), m);
  std::cout << "TetGen -pq1.2 ball: [" << before.minDihedral << "°, " << before.maxDihedral << "°] -> [" << after.minDihedral
            << "°, " << after.maxDihedral << "°]\n";
}

TEST(TetSmooth, InsertedVerticesFreeTheStuckTetsOfATetGenMesh) {
  // TetGen -pq1.2 of the bundled t-tubule remeshed coarsely: its worst tets after the other
  // improvements have three or four vertices on the boundary; new inner vertices free them.
  if (std::system("command -v tetgen > /dev/null 2>&1") != 0) GTEST_SKIP() << "tetgen is not installed";
  ProgressSink sink;
  const auto input = readFile(BIMESH_EXAMPLE_SURFACE).data.get<SurfaceMesh>();
  ASSERT_TRUE(input);
  RemeshOptions ro;
  ro.resolution = 32;
  const auto dir = test::scratchDir("tetgen-tt");
  writeFile(dir / "tt.off", Data(std::make_shared<const SurfaceMesh>(remeshSurface(*input, ro, Progress(sink)).mesh)));
  ASSERT_EQ(std::system(("cd " + dir.string() + " && tetgen -pq1.2 -Q tt.off > /dev/null").c_str()), 0);
  const auto tets = readFile(dir / "tt.1.ele").data.get<TetMesh>();
  ASSERT_TRUE(tets);
  const TetMesh& m = *tets;
  TetSmoothOptions o;
  o.improve = true;
  o.insertVertices = false;
  const TetSmoothResult kept = smooth(m, o);
  o.insertVertices = true;
  const TetSmoothResult inserted = smooth(m, o);
  const double added = inserted.metrics.number("improve.vertices_inserted");
  EXPECT_GT(added, 0.0);
  EXPECT_EQ(kept.metrics.number("improve.vertices_inserted"), 0.0);
  EXPECT_EQ(kept.mesh.points.size(), m.points.size());
  EXPECT_EQ(inserted.mesh.points.size(), m.points.size() + std::size_t(added));
  const TetQuality without = analyzeTets(kept.mesh), with = analyzeTets(inserted.mesh);
  for (const TetSmoothResult* r : {&kept, &inserted}) {
    const TetQuality q = analyzeTets(r->mesh);
    EXPECT_EQ(q.inverted, 0u);
    EXPECT_EQ(q.facesSharedByMoreThanTwo, 0u);
    EXPECT_LE(std::abs(r->metrics.number("volume_change")), 1e-3);
    EXPECT_LE(r->metrics.number("boundary_hausdorff_relative"), 0.002);
  }
  EXPECT_GT(with.minDihedral, without.minDihedral + 1.0);
  EXPECT_LT(with.maxDihedral, without.maxDihedral - 2.0);
  // The targets, on a mesh TetGen made.
  EXPECT_GE(with.minDihedral, 25.0);
  EXPECT_LE(with.maxDihedral, 130.0);
  EXPECT_GE(with.p01MinDihedral, 30.0);
  // Its boundary triangles (TetGen's Steiner points split them down to 15°) get better too.
  const TriangleArrays boundaryIn = tetBoundaryArrays(m), boundaryOut = tetBoundaryArrays(inserted.mesh);
  const double angleIn = analyzeSurface(boundaryIn.points, boundaryIn.triangles).minAngle;
  const double angleOut = analyzeSurface(boundaryOut.points, boundaryOut.triangles).minAngle;
  EXPECT_GT(angleOut, angleIn + 5.0);
  std::cout << "boundary triangles' smallest angle " << angleIn << "° -> " << angleOut << "°\n";
  std::cout << "TetGen -pq1.2 t-tubule: " << added << " vertices inserted: [" << without.minDihedral << "°, "
            << without.maxDihedral << "°] -> [" << with.minDihedral << "°, " << with.maxDihedral << "°]\n";
}

TEST(TetSmooth, TheTTubuleExampleImprovesWithOdtAloneAndMeetsTheTargetsWithImprovement) {
  // The bundled contour-tiled t-tubule through the pipeline at a coarse resolution (about 100k
  // tets): ODT alone must raise the worst tet, whose inner vertices' ODT places do not.
  ProgressSink sink;
  const ReadResult read = readFile(BIMESH_EXAMPLE_SURFACE);
  const auto input = read.data.get<SurfaceMesh>();
  ASSERT_TRUE(input);
  RemeshOptions ro;
  ro.resolution = 64;
  const SurfaceMesh surface = remeshSurface(*input, ro, Progress(sink)).mesh;
  TetGenerateOptions to;
  to.measure = false;
  const TetMesh m = generateTets(surface, to, Progress(sink)).mesh;
  const TetQuality before = analyzeTets(m);
  const TetQuality odt = analyzeTets(smooth(m, {}).mesh);
  EXPECT_GT(odt.minDihedral, before.minDihedral + 5.0);
  EXPECT_LT(odt.maxDihedral, before.maxDihedral);
  EXPECT_GT(odt.p01MinDihedral, before.p01MinDihedral);
  TetSmoothOptions o;
  o.improve = true;
  const TetSmoothResult r = smooth(m, o);
  const TetQuality q = expectImprovementTargets(r, m);
  EXPECT_LE(r.metrics.number("boundary_hausdorff_relative"), 0.002);
  // tet.generate's boundary triangles (25°-120°) stay above 25°: the boundary flips and moves
  // may not trade them for the tets.
  const TriangleArrays boundaryIn = tetBoundaryArrays(m), boundaryOut = tetBoundaryArrays(r.mesh);
  const double angleIn = analyzeSurface(boundaryIn.points, boundaryIn.triangles).minAngle;
  EXPECT_GE(analyzeSurface(boundaryOut.points, boundaryOut.triangles).minAngle, std::min(angleIn, 25.0) - 1e-9);
  std::cout << "t-tubule example: [" << before.minDihedral << "°, " << before.maxDihedral << "°] -> ODT [" << odt.minDihedral
            << "°, " << odt.maxDihedral << "°] -> improved [" << q.minDihedral << "°, " << q.maxDihedral << "°], 1st percentile "
            << q.p01MinDihedral << "°\n";
}

TEST(TetSmooth, AFlatCapOnTheBoundaryIsRemoved) {
  // A pyramid (two tets under a square) with a flat cap tet on the square: the cap's two top
  // faces meet at its edge (1, 3), which no other tet holds, at almost 180°.
  TetMesh m;
  const double eps = 1e-3;
  m.points = {Vec3(0, 0, 0), Vec3(1, 0, eps), Vec3(1, 1, 0), Vec3(0, 1, eps), Vec3(0.5, 0.5, -1)};
  m.tets = {{0, 1, 2, 4}, {0, 2, 3, 4}, {1, 3, 0, 2}};  // the cap's edge first: the improver tries it first
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    if (m.signedVolume(t) < 0) std::swap(m.tets[t][2], m.tets[t][3]);
  m.regions.assign(m.tets.size(), kRegionInside);
  ensureBoundaryFaces(m);
  ASSERT_GT(analyzeTets(m).maxDihedral, 179.0);
  TetSmoothOptions o;
  o.iterations = 0;
  o.improve = true;
  const TetSmoothResult r = smooth(m, o);
  EXPECT_EQ(r.metrics.number("improve.caps_removed"), 1.0);
  ASSERT_EQ(r.mesh.tets.size(), 2u);
  const TetQuality q = analyzeTets(r.mesh);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_LT(q.maxDihedral, 179.0);
  auto sorted = [](std::vector<TetFace> faces) {
    for (TetFace& f : faces) std::sort(f.begin(), f.end());
    std::sort(faces.begin(), faces.end());
    return faces;
  };
  EXPECT_EQ(sorted(r.mesh.faces), sorted(boundaryFaces(r.mesh)));  // the top is the square's two faces now
  EXPECT_EQ(r.mesh.faces.size(), 6u);
  EXPECT_LE(std::abs(volume(r.mesh) / volume(m) - 1.0), 1e-3);
}

TEST(TetSmooth, RefusesBrokenMeshes) {
  TetMesh m = test::cubeTets(2);
  std::swap(m.tets[3][0], m.tets[3][1]);
  ProgressSink sink;
  EXPECT_THROW(smoothTets(m, TetSmoothOptions{}, Progress(sink)), InputError);
}
