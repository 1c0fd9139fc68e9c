// tet.generate against its targets: a valid conforming lattice, valid meshes with closed manifold
// boundaries and the right markers and regions, dihedral angles in [8.9°, 160°] on many shapes,
// volume within 1% and boundary within one finest cell of the input.

#include "../support/TestMeshes.h"
#include "../support/TiledSurfaces.h"

#include <bimesh/geometry/SurfaceDistance.h>
#include <bimesh/image/Isosurface.h>
#include <bimesh/io/MeshIO.h>
#include <bimesh/mesh/MeshConvert.h>
#include <bimesh/quality/Quality.h>
#include <bimesh/remesh/Remesh.h>
#include <bimesh/tet/BccLattice.h>
#include <bimesh/tet/MarchingTets.h>
#include <bimesh/tet/Octree.h>
#include <bimesh/tet/TetGenerate.h>

#include <gtest/gtest.h>

#include <random>

using namespace bimesh;

namespace {

constexpr double kMinBound = 8.9, kMaxBound = 160.0;

TetGenerateResult generate(const TriangleArrays& s, TetGenerateOptions o) {
  ProgressSink sink;
  return generateTets(buildSurfaceMesh(s), o, Progress(sink));
}

double totalVolume(const TetMesh& m, std::int32_t region = 0) {
  double v = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    if (region == 0 || m.region(t) == region) v += m.signedVolume(t);
  return v;
}

void expectValid(const TetMesh& m, const std::string& name) {
  SCOPED_TRACE(name);
  const TetQuality q = analyzeTets(m);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_EQ(q.degenerate, 0u);
  EXPECT_EQ(q.facesSharedByMoreThanTwo, 0u);
  EXPECT_GE(q.minDihedral, kMinBound);
  EXPECT_LE(q.maxDihedral, kMaxBound);
  for (std::size_t t = 0; t < m.tets.size(); ++t) ASSERT_GT(m.signedVolume(t), 0.0);
  // The structure's surface is a closed 2-manifold.
  const SurfaceMesh s = tetFacesAsSurface(m, kMarkerStructureSurface);
  const TriangleArrays a = toArrays(s);
  const SurfaceQuality sq = analyzeSurface(a.points, a.triangles);
  EXPECT_TRUE(sq.closed);
  EXPECT_TRUE(sq.manifold);
  EXPECT_TRUE(sq.consistentlyOriented);
}

// A smooth random blob: an icosphere pushed in and out by a few random waves.
TriangleArrays blob(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  TriangleArrays s = test::icosphere(4, 1.0);
  Vec3 k[3];
  double amp[3], phase[3];
  for (int w = 0; w < 3; ++w) {
    k[w] = Vec3(u(rng), u(rng), u(rng)).normalized() * (1.5 + 1.5 * std::abs(u(rng)));
    amp[w] = 0.12 * std::abs(u(rng));
    phase[w] = 3 * u(rng);
  }
  const Vec3 stretch(1 + 0.4 * std::abs(u(rng)), 1 + 0.4 * std::abs(u(rng)), 1.0);
  const Vec3 offset(u(rng), u(rng), u(rng));
  for (Vec3& p : s.points) {
    double r = 1.0;
    for (int w = 0; w < 3; ++w) r += amp[w] * std::sin(k[w].dot(p) + phase[w]);
    p = (r * p).cwiseProduct(stretch) + offset;
  }
  return s;
}

}  // namespace

TEST(BccLattice, IsConformingAndFillsTheCube) {
  const TriangleArrays s = blob(3);
  OctreeOptions o;
  o.maxDepth = 6;
  const Octree tree = Octree::build(s, Vec3::Constant(-2.5), 5.0, o);
  // Strong balance: touching leaves differ by at most one level.
  for (const Octant& leaf : tree.leaves()) {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const std::int64_t n = std::int64_t(1) << leaf.level;
          const std::int64_t x = leaf.x + dx, y = leaf.y + dy, z = leaf.z + dz;
          if ((!dx && !dy && !dz) || x < 0 || y < 0 || z < 0 || x >= n || y >= n || z >= n) continue;
          const Octant* other = tree.leafCovering({leaf.level, std::uint32_t(x), std::uint32_t(y), std::uint32_t(z)});
          if (other) {
            ASSERT_GE(int(other->level) + 1, int(leaf.level));
          }
        }
  }
  const BccLattice lattice = buildBccLattice(tree, true);
  TetMesh m;
  m.points = lattice.points;
  m.tets = lattice.tets;
  const TetQuality q = analyzeTets(m);
  EXPECT_EQ(q.facesSharedByMoreThanTwo, 0u);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_NEAR(q.minDihedral, 45.0, 1e-9);  // BCC tets (60°, 90°) and the transition tets
  EXPECT_NEAR(q.maxDihedral, 120.0, 1e-9);
  EXPECT_NEAR(totalVolume(m), 125.0, 1e-9);
  // The boundary is the cube's surface, closed.
  const TriangleArrays b = tetBoundaryArrays(m);
  const SurfaceQuality bq = analyzeSurface(b.points, b.triangles);
  EXPECT_TRUE(bq.closed);
  EXPECT_NEAR(bq.area, 150.0, 1e-9);
}

TEST(TetGenerate, InsideASphere) {
  const TriangleArrays sphere = test::icosphere(4, 1.0);
  TetGenerateOptions o;
  o.maxDepth = 6;
  const TetGenerateResult r = generate(sphere, o);
  expectValid(r.mesh, "sphere");
  const SurfaceQuality in = analyzeSurface(sphere.points, sphere.triangles);
  EXPECT_NEAR(totalVolume(r.mesh) / in.volume, 1.0, 0.01);
  for (auto region : r.mesh.regions) ASSERT_EQ(region, kRegionInside);
  for (auto marker : r.mesh.faceMarkers) ASSERT_EQ(marker, kMarkerStructureSurface);
  const TriangleArrays boundary = toArrays(tetFacesAsSurface(r.mesh));
  EXPECT_LE(surfaceDistance(boundary, sphere, 50000, 3).hausdorff, r.metrics.number("octree.finest_cell"));
}

TEST(TetGenerate, OutsideUpToABoxAndASphere) {
  const TriangleArrays s = test::torus(1.0, 0.4, 48, 24);
  const double torusVolume = analyzeSurface(s.points, s.triangles).volume;
  for (auto outer : {TetGenerateOptions::Outer::Box, TetGenerateOptions::Outer::Sphere}) {
    TetGenerateOptions o;
    o.maxDepth = 6;
    o.domain = TetGenerateOptions::Domain::Outside;
    o.outer = outer;
    const TetGenerateResult r = generate(s, o);
    expectValid(r.mesh, outer == TetGenerateOptions::Outer::Box ? "box" : "sphere");
    for (auto region : r.mesh.regions) ASSERT_EQ(region, kRegionOutside);
    std::size_t structure = 0, outerFaces = 0;
    for (auto marker : r.mesh.faceMarkers) (marker == kMarkerStructureSurface ? structure : outerFaces) += 1;
    EXPECT_GT(structure, 100u);
    EXPECT_GT(outerFaces, 100u);
    // The whole boundary (structure and outer) is closed.
    const TriangleArrays all = tetBoundaryArrays(r.mesh);
    EXPECT_TRUE(analyzeSurface(all.points, all.triangles).closed);
    if (outer == TetGenerateOptions::Outer::Box) {
      const double side = 2.0 * 2.8;  // twice the torus' largest extent
      EXPECT_NEAR(totalVolume(r.mesh), side * side * side - torusVolume, 0.01 * torusVolume);
    }
  }
}

TEST(TetGenerate, BothSidesConformAtTheInterface) {
  const TriangleArrays s = blob(11);
  TetGenerateOptions o;
  o.maxDepth = 6;
  o.domain = TetGenerateOptions::Domain::Both;
  const TetGenerateResult r = generate(s, o);
  expectValid(r.mesh, "both");
  const double inside = totalVolume(r.mesh, kRegionInside), outside = totalVolume(r.mesh, kRegionOutside);
  EXPECT_NEAR(inside / analyzeSurface(s.points, s.triangles).volume, 1.0, 0.01);
  BoundingBox box;
  for (const Vec3& p : s.points) box.extend(p);
  const double side = 2.0 * box.size().maxCoeff();
  EXPECT_NEAR(inside + outside, side * side * side, 1e-6 * side * side * side);
  // The interface: each structure face is shared by an inside and an outside tet.
  const auto nb = tetNeighbors(r.mesh);
  std::size_t interface = 0;
  for (std::size_t t = 0; t < r.mesh.tets.size(); ++t)
    for (int i = 0; i < 4; ++i)
      if (nb[t][i] >= 0 && r.mesh.regions[t] == kRegionInside && r.mesh.regions[nb[t][i]] == kRegionOutside) ++interface;
  std::size_t structureFaces = 0;
  for (auto marker : r.mesh.faceMarkers) structureFaces += marker == kMarkerStructureSurface;
  EXPECT_EQ(interface, structureFaces);
  EXPECT_GT(interface, 100u);
  // Together the two sides fill the box without a gap: the only boundary is the box, one sphere.
  TriangleArrays outer{r.mesh.points, {}};
  for (const TetFace& f : boundaryFaces(r.mesh)) outer.triangles.push_back({f[0], f[1], f[2]});
  const SurfaceQuality q = analyzeSurface(outer.points, outer.triangles);
  EXPECT_TRUE(q.closed && q.manifold);
  EXPECT_EQ(q.components, 1u);
  EXPECT_EQ(q.euler, 2);
}

// A tet whose four nodes all snapped onto the surface lies on it: it must go to one side (the
// positive one), or a two-sided mesh keeps a tet-shaped void there (seen on the t-tubule).
TEST(MarchingTets, ATetWithAllNodesOnTheSurfaceIsKeptOnce) {
  const std::vector<Vec3> points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 1, 1)};
  const std::vector<Tet> tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  for (bool twoSided : {false, true}) {
    SCOPED_TRACE(twoSided ? "both sides" : "positive side");
    std::vector<double> values = {0, 0, 0, 0, -1};  // the first tet on the surface, the second outside
    CutOptions o;
    o.delta = 0;
    o.keepNegative = twoSided;
    const TetMesh m = cutTets(points, tets, values, o);
    ASSERT_EQ(m.tets.size(), twoSided ? 2u : 1u);
    EXPECT_EQ(m.regions[0], kRegionInside);
    if (twoSided) {
      EXPECT_EQ(m.regions[1], kRegionOutside);
    }
    EXPECT_NEAR(totalVolume(m), twoSided ? 1.0 / 6 + 1.0 / 3 : 1.0 / 6, 1e-12);
  }
}

TEST(TetGenerate, DihedralBoundsHoldOverManyShapesAndOffsets) {
  double worstMin = 180, worstMax = 0;
  for (std::uint32_t seed = 1; seed <= 24; ++seed) {
    TetGenerateOptions o;
    o.maxDepth = 5 + int(seed % 2);
    o.measure = false;
    o.domain = seed % 3 == 0 ? TetGenerateOptions::Domain::Both : TetGenerateOptions::Domain::Inside;
    const TetGenerateResult r = generate(blob(seed), o);
    const TetQuality q = analyzeTets(r.mesh);
    worstMin = std::min(worstMin, q.minDihedral);
    worstMax = std::max(worstMax, q.maxDihedral);
    EXPECT_GE(q.minDihedral, kMinBound) << "seed " << seed;
    EXPECT_LE(q.maxDihedral, kMaxBound) << "seed " << seed;
    EXPECT_EQ(q.inverted, 0u) << "seed " << seed;
  }
  std::cout << "dihedral angles over 24 shapes: [" << worstMin << "°, " << worstMax << "°]\n";
}

TEST(TetGenerate, TiledEmSurfacesRawAndRemeshed) {
  const TriangleArrays raw = test::tiledTube();
  TetGenerateOptions o;
  o.maxDepth = 6;
  const TetGenerateResult fromRaw = generate(raw, o);
  expectValid(fromRaw.mesh, "raw tiled tube");
  ProgressSink sink;
  RemeshOptions ro;
  ro.resolution = 64;
  const SurfaceMesh remeshed = remeshSurface(buildSurfaceMesh(raw), ro, Progress(sink)).mesh;
  const TetGenerateResult fromRemeshed = generate(toArrays(remeshed), o);
  expectValid(fromRemeshed.mesh, "remeshed tiled tube");
  const SurfaceQuality in = analyzeSurface(raw.points, raw.triangles);
  EXPECT_NEAR(totalVolume(fromRaw.mesh) / in.volume, 1.0, 0.01);
}

TEST(TetGenerate, StructureSurfaceTrianglesMeetTheRemeshTargets) {
  // Marching tets leaves surface triangles down to a few degrees; the surface work after the cut
  // brings them to what surface.remesh gives, with the tets still inside their bounds.
  ProgressSink sink;
  RemeshOptions ro;
  ro.resolution = 64;
  const TriangleArrays tube = toArrays(remeshSurface(buildSurfaceMesh(test::tiledTube()), ro, Progress(sink)).mesh);
  struct Case {
    std::string name;
    TriangleArrays surface;
    TetGenerateOptions::Domain domain;
  };
  const Case cases[] = {{"sphere", test::icosphere(4, 1.0), TetGenerateOptions::Domain::Inside},
                        {"remeshed tiled tube", tube, TetGenerateOptions::Domain::Inside},
                        {"blob, both sides", blob(7), TetGenerateOptions::Domain::Both}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    TetGenerateOptions o;
    o.maxDepth = 6;
    o.domain = c.domain;
    const TetGenerateResult r = generate(c.surface, o);
    expectValid(r.mesh, c.name);
    const SurfaceQuality q = analyzeSurface(tetFacesAsSurface(r.mesh, kMarkerStructureSurface));
    EXPECT_GE(q.minAngle, 25.0);
    EXPECT_LE(q.maxAngle, 120.0);
    const TriangleArrays boundary = toArrays(tetFacesAsSurface(r.mesh, kMarkerStructureSurface));
    EXPECT_LE(surfaceDistance(boundary, c.surface, 50000, 3).hausdorff, r.metrics.number("octree.finest_cell"));
    std::cout << c.name << ": surface triangles [" << q.minAngle << "°, " << q.maxAngle << "°], flips "
              << r.metrics.number("smoothing.flips") << "\n";
  }
}

TEST(TetGenerate, AThinSheetThatPinchesTheBoundaryGetsAFinerOctree) {
  // The membrane of the EMDB sub-tomogram average EMD-3197, iso-surfaced and remeshed as the user
  // guide does: at the automatic depth (6) its boundary met itself along an edge.
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  const ReadResult read = readFile(data / "volume" / "EMD-3197.map");
  const auto map = read.data.get<ImageVolume>();
  ASSERT_TRUE(map);
  ProgressSink sink;
  IsosurfaceOptions io;
  io.largestComponent = true;
  const IsosurfaceResult iso = extractIsosurface(*map, io, Progress(sink));
  RemeshOptions ro;
  ro.resolution = 64;
  const SurfaceMesh surface = remeshSurface(*iso.mesh, ro, Progress(sink)).mesh;
  const TetGenerateResult r = generateTets(surface, {}, Progress(sink));
  const SurfaceMesh boundary = tetFacesAsSurface(r.mesh, kMarkerStructureSurface);
  const SurfaceQuality q = analyzeSurface(boundary);
  EXPECT_TRUE(q.closed);
  EXPECT_TRUE(q.manifold);
  EXPECT_EQ(r.metrics.number("octree.depth"), 7.0);
  ASSERT_FALSE(r.log.empty());
  EXPECT_NE(r.log.front().find("pinched at octree depth 6"), std::string::npos) << r.log.front();
  // With the depth given, it is the user's: the mesh comes with a warning instead.
  TetGenerateOptions fixed;
  fixed.maxDepth = 6;
  fixed.measure = false;
  const TetGenerateResult atSix = generateTets(surface, fixed, Progress(sink));
  ASSERT_FALSE(atSix.log.empty());
  EXPECT_NE(atSix.log.back().find("warning: the structure's boundary is not a closed manifold"), std::string::npos);
}

TEST(TetGenerate, IsDeterministicAndCancellable) {
  TetGenerateOptions o;
  o.maxDepth = 5;
  const TetGenerateResult a = generate(blob(5), o), b = generate(blob(5), o);
  EXPECT_EQ(a.mesh.tets, b.mesh.tets);
  EXPECT_EQ(a.mesh.points, b.mesh.points);
  ProgressSink sink;
  sink.requestCancel();
  EXPECT_THROW(generateTets(buildSurfaceMesh(blob(5)), o, Progress(sink)), Cancelled);
}
