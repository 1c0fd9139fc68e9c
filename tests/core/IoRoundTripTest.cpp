#include "../support/TestMeshes.h"

#include <bimesh/io/MeshIO.h>
#include <bimesh/quality/Quality.h>

#include <gtest/gtest.h>

#include <algorithm>

using namespace bimesh;

namespace {

std::shared_ptr<const SurfaceMesh> sphere() {
  TriangleArrays a = test::icosphere(2, 1.5);
  for (Vec3& p : a.points) p += Vec3(0.1, -0.2, 1.0 / 3.0);  // values that need all 17 digits
  return std::make_shared<const SurfaceMesh>(buildSurfaceMesh(a));
}

void expectSameSurface(const SurfaceMesh& a, const SurfaceMesh& b, double tol) {
  const TriangleArrays x = toArrays(a), y = toArrays(b);
  ASSERT_EQ(x.points.size(), y.points.size());
  if (tol == 0) {
    ASSERT_EQ(x.triangles, y.triangles);
    ASSERT_EQ(x.points, y.points);
    return;
  }
  // STL: float coordinates, and vertices numbered in the order facets use them.
  ASSERT_EQ(x.triangles.size(), y.triangles.size());
  for (std::size_t f = 0; f < x.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) ASSERT_LE((x.points[x.triangles[f][k]] - y.points[y.triangles[f][k]]).norm(), tol);
}

// Faces with markers as a sorted list, since some formats group faces by marker.
std::vector<std::array<std::int32_t, 4>> markedFaces(const TetMesh& m) {
  std::vector<std::array<std::int32_t, 4>> out;
  for (std::size_t i = 0; i < m.faces.size(); ++i) {
    std::array<std::int32_t, 3> f = m.faces[i];
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());  // keep orientation
    out.push_back({f[0], f[1], f[2], m.faceMarkers[i]});
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::array<std::int32_t, 5>> regionTets(const TetMesh& m) {
  std::vector<std::array<std::int32_t, 5>> out;
  for (std::size_t i = 0; i < m.tets.size(); ++i)
    out.push_back({m.tets[i][0], m.tets[i][1], m.tets[i][2], m.tets[i][3], m.region(i)});
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

class SurfaceRoundTrip : public ::testing::TestWithParam<std::pair<std::string, WriteOptions::Encoding>> {};

TEST_P(SurfaceRoundTrip, PointsAndTrianglesComeBack) {
  const auto [ext, encoding] = GetParam();
  const auto dir = test::scratchDir("surface-roundtrip");
  const auto path = dir / ("sphere" + ext);
  auto mesh = sphere();
  WriteOptions opts;
  opts.encoding = encoding;
  writeFile(path, Data(mesh), opts);
  ReadResult r = readFile(path);
  ASSERT_EQ(r.data.kind(), DataKind::Surface) << ext;
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  // STL stores float32.
  expectSameSurface(*mesh, *r.data.get<SurfaceMesh>(), ext == ".stl" ? 1e-6 : 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    Formats, SurfaceRoundTrip,
    ::testing::Values(std::pair{".off", WriteOptions::Encoding::Default}, std::pair{".obj", WriteOptions::Encoding::Default},
                      std::pair{".ply", WriteOptions::Encoding::Binary}, std::pair{".ply", WriteOptions::Encoding::Text},
                      std::pair{".stl", WriteOptions::Encoding::Binary}, std::pair{".stl", WriteOptions::Encoding::Text},
                      std::pair{".vtk", WriteOptions::Encoding::Text}, std::pair{".vtk", WriteOptions::Encoding::Binary},
                      std::pair{".vtp", WriteOptions::Encoding::Default}, std::pair{".vtu", WriteOptions::Encoding::Default},
                      std::pair{".msh", WriteOptions::Encoding::Default}, std::pair{".mesh", WriteOptions::Encoding::Default},
                      std::pair{".node", WriteOptions::Encoding::Default}));

class TetRoundTrip : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(TetRoundTrip, PointsTetsRegionsAndMarkersComeBack) {
  const auto [ext, option] = GetParam();
  const auto dir = test::scratchDir("tet-roundtrip");
  const auto path = dir / ("cube" + ext);
  auto mesh = std::make_shared<TetMesh>(test::cubeTets(3, 0.1));
  mesh->faceMarkers[0] = 7;  // an unusual marker survives too
  WriteOptions opts;
  if (option == "binary") opts.encoding = WriteOptions::Encoding::Binary;
  if (option == "2.2") opts.mshVersion = "2.2";
  writeFile(path, Data(std::shared_ptr<const TetMesh>(mesh)), opts);
  ReadResult r = readFile(path);
  auto back = r.data.get<TetMesh>();
  ASSERT_TRUE(back) << ext;
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  ASSERT_EQ(back->points, mesh->points);
  EXPECT_EQ(regionTets(*back), regionTets(*mesh));
  EXPECT_EQ(markedFaces(*back), markedFaces(*mesh));
}

INSTANTIATE_TEST_SUITE_P(Formats, TetRoundTrip,
                         ::testing::Values(std::pair{".vtk", ""}, std::pair{".vtk", "binary"}, std::pair{".vtu", ""},
                                           std::pair{".msh", ""}, std::pair{".msh", "2.2"}, std::pair{".mesh", ""},
                                           std::pair{".node", ""}, std::pair{".ele", ""}));

TEST(Io, WritesAreAtomic) {
  const auto dir = test::scratchDir("atomic");
  const auto path = dir / "keep.off";
  writeFile(path, Data(sphere()));
  const std::string before = test::readText(path);
  // A tet mesh cannot go into OFF: the write fails and the old file stays as it was.
  EXPECT_THROW(writeFile(path, Data(std::make_shared<const TetMesh>(test::cubeTets(1)))), InputError);
  EXPECT_EQ(test::readText(path), before);
  // Writing into a folder that does not exist fails cleanly.
  EXPECT_THROW(writeFile(dir / "missing" / "x.off", Data(sphere())), Error);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "temporary file left: " << e.path();
}

TEST(Io, TetGenOrientationIsNormalised) {
  const auto dir = test::scratchDir("orient");
  TetMesh m = test::cubeTets(2);
  for (Tet& t : m.tets) std::swap(t[0], t[1]);  // the other convention
  writeFile(dir / "neg.vtk", Data(std::make_shared<const TetMesh>(m)));
  ReadResult r = readFile(dir / "neg.vtk");
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("flipped"), std::string::npos);
  EXPECT_EQ(analyzeTets(*r.data.get<TetMesh>()).inverted, 0u);
  EXPECT_GT(r.data.get<TetMesh>()->signedVolume(0), 0.0);
}

TEST(Io, PolygonsAreSplitAndReported) {
  const auto dir = test::scratchDir("poly");
  test::writeText(dir / "quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  ReadResult r = readFile(dir / "quad.off");
  EXPECT_EQ(r.data.get<SurfaceMesh>()->n_faces(), 2u);
  ASSERT_EQ(r.warnings.size(), 1u);
  test::writeText(dir / "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1 4/1\nf -4 -3 -2\n");
  r = readFile(dir / "quad.obj");
  EXPECT_EQ(r.data.get<SurfaceMesh>()->n_faces(), 3u);
}

TEST(Io, SharedDataFilesReadWithTheirKnownCounts) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  struct Case {
    const char* file;
    std::size_t vertices, triangles;
  };
  const Case cases[] = {{"surface-bio/gamer_single-TT.off", 4980, 9956},
                        {"surface-bio/mesh_tools_d001_dendrite_volrover.obj", 22276, 44576},
                        {"surface-bio/mesh_tools_meshheal_a001.mesh", 3716, 6988},
                        {"surface-bio/mesh_tools_nerve_terminal.vtk", 36195, 71808},
                        {"surface-bio/mesh_tools_ra_shaft.stl", 4985, 9970},
                        {"surface-geom/pymeshfix_StanfordBunny.ply", 50000, 99785},
                        {"surface-bio/mesh_tools_contour_tiler_head.vtk", 42736, 84543}};
  for (const Case& c : cases) {
    ReadResult r = readFile(data / c.file);
    const TriangleArrays a = toArrays(*r.data.get<SurfaceMesh>());
    EXPECT_EQ(a.points.size(), c.vertices) << c.file;
    EXPECT_EQ(a.triangles.size(), c.triangles) << c.file;
  }
}

TEST(Io, BrokenSharedDataFilesGiveWarningsThatNameTheProblem) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  ReadResult r = readFile(data / "surface-bio/mesh_tools_meshalyzer_bad_mesh_too.mesh");
  std::string all;
  for (const auto& w : r.warnings) all += w + "\n";
  EXPECT_NE(all.find("267 of 1397 faces refer to 139 vertex ids"), std::string::npos) << all;
  EXPECT_NE(all.find("line 550"), std::string::npos) << all;
  r = readFile(data / "surface-bio/gamer_complex-myocardial-surfacemesh.off");
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("orientation is inconsistent"), std::string::npos);
  r = readFile(data / "surface-bio/niivue_simplify_brain.obj");
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("not a 2-manifold"), std::string::npos);
}
