// Every reader against files that are empty, truncated, corrupted, garbage, or hold NaNs, wrong
// counts and out-of-range indices: a clear InputError naming the file, never a crash or hang.

#include "../support/TestMeshes.h"

#include <bimesh/io/MeshIO.h>

#include <gtest/gtest.h>

#include <random>

using namespace bimesh;

namespace {

using test::errorReading;

const char* kExtensions[] = {".off", ".ply", ".stl", ".obj", ".vtk", ".vtu", ".vtp", ".msh", ".mesh", ".node"};

Data sample(const std::string& ext) {
  if (ext == ".off" || ext == ".ply" || ext == ".stl" || ext == ".obj" || ext == ".vtp")
    return Data(std::make_shared<const SurfaceMesh>(buildSurfaceMesh(test::icosphere(2))));
  return Data(std::make_shared<const TetMesh>(test::cubeTets(3)));
}

}  // namespace

class BadFiles : public ::testing::TestWithParam<const char*> {};

TEST_P(BadFiles, EmptyFile) {
  const std::string ext = GetParam();
  const auto dir = test::scratchDir("bad-empty");
  const auto path = dir / ("empty" + ext);
  test::writeText(path, "");
  const std::string err = errorReading(path);
  EXPECT_NE(err.find(path.string()), std::string::npos) << err;
  EXPECT_NE(err.find("empty"), std::string::npos) << err;
}

TEST_P(BadFiles, TruncatedFilesAreRefusedAndNeverCrash) {
  const std::string ext = GetParam();
  const auto dir = test::scratchDir("bad-truncated");
  const auto good = dir / ("good" + ext);
  writeFile(good, sample(ext));
  const std::string bytes = test::readText(good);
  for (int tenth = 1; tenth <= 9; ++tenth) {
    const auto path = dir / ("cut" + ext);
    test::writeText(path, bytes.substr(0, bytes.size() * tenth / 10));
    if (ext == ".node") std::filesystem::copy_file(dir / "good.ele", dir / "cut.ele", std::filesystem::copy_options::overwrite_existing);
    // OBJ has no counts: a file cut at a line end is a smaller valid mesh.
    if (ext == ".obj") {
      try {
        readFile(path);
      } catch (const InputError&) {
      }
      continue;
    }
    const std::string err = errorReading(path);
    EXPECT_FALSE(err.empty()) << ext << " cut at " << tenth << "/10 was read without complaint";
    EXPECT_NE(err.find("cut"), std::string::npos) << err;
  }
}

TEST_P(BadFiles, GarbageIsRefused) {
  const std::string ext = GetParam();
  const auto dir = test::scratchDir("bad-garbage");
  std::mt19937 rng(42);
  for (int trial = 0; trial < 5; ++trial) {
    std::string junk(2000 + 500 * trial, '\0');
    for (char& c : junk) c = char(rng());
    const auto path = dir / ("junk" + ext);
    test::writeText(path, junk);
    EXPECT_FALSE(errorReading(path).empty()) << ext;
  }
}

TEST_P(BadFiles, RandomCorruptionNeverCrashes) {
  const std::string ext = GetParam();
  const auto dir = test::scratchDir("bad-corrupt");
  const auto good = dir / ("good" + ext);
  writeFile(good, sample(ext));
  const std::string bytes = test::readText(good);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    std::string b = bytes;
    for (int k = 0; k < 8; ++k) b[rng() % b.size()] = char(rng());
    const auto path = dir / ("corrupt" + ext);
    test::writeText(path, b);
    if (ext == ".node") std::filesystem::copy_file(dir / "good.ele", dir / "corrupt.ele", std::filesystem::copy_options::overwrite_existing);
    try {
      ReadResult r = readFile(path);
      // Accepted: then it must be a usable mesh.
      EXPECT_FALSE(r.data.empty());
      EXPECT_TRUE(r.data.bounds().min.allFinite());
    } catch (const InputError&) {
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Readers, BadFiles, ::testing::ValuesIn(kExtensions));

TEST(BadFileDetails, NonFiniteCoordinates) {
  const auto dir = test::scratchDir("nan");
  const std::pair<const char*, const char*> files[] = {
      {"a.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"},
      {"b.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n"},
      {"c.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n3\n0 0 0 0\n1 0 0 0\n0 nan 0 0\nTriangles\n1\n1 2 3 1\nEnd\n"},
      {"d.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 -inf\n3 0 1 0\n$EndNodes\n"
                "$Elements\n1\n1 2 2 1 1 1 2 3\n$EndElements\n"},
      {"e.vtk", "# vtk DataFile Version 4.2\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 double\n0 0 0 1 0 0 0 nan 0\nPOLYGONS 1 4\n3 0 1 2\n"},
      {"f.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"},
      {"g.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 inf 0\nendloop\nendfacet\nendsolid x\n"}};
  for (const auto& [name, text] : files) {
    test::writeText(dir / name, text);
    const std::string err = errorReading(dir / name);
    EXPECT_NE(err.find("not a finite number"), std::string::npos) << name << ": " << err;
    EXPECT_NE(err.find(name), std::string::npos) << err;
  }
}

TEST(BadFileDetails, IndicesOutOfRange) {
  const auto dir = test::scratchDir("range");
  const std::pair<const char*, const char*> files[] = {
      {"a.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"},
      {"b.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"},
      {"c.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n3\n0 0 0 0\n1 0 0 0\n0 1 0 0\nTriangles\n1\n1 2 4 1\nEnd\n"},
      {"d.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
                "$Elements\n1\n1 2 2 1 1 1 2 9\n$EndElements\n"},
      {"e.vtk", "# vtk DataFile Version 4.2\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\n"
                "CELLS 1 5\n4 0 1 2 7\nCELL_TYPES 1\n10\n"},
      {"f.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n"}};
  for (const auto& [name, text] : files) {
    test::writeText(dir / name, text);
    const std::string err = errorReading(dir / name);
    EXPECT_FALSE(err.empty()) << name;
    EXPECT_TRUE(err.find("refers to") != std::string::npos || err.find("out of range") != std::string::npos ||
                err.find("not defined") != std::string::npos)
        << name << ": " << err;
  }
}

TEST(BadFileDetails, WrongCountsAndWrongFormats) {
  const auto dir = test::scratchDir("counts");
  test::writeText(dir / "a.off", "OFF\n10 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(errorReading(dir / "a.off").find("line"), std::string::npos);
  test::writeText(dir / "b.off", "OFF\n999999999999 1 0\n0 0 0\n");
  EXPECT_NE(errorReading(dir / "b.off").find("more than the rest of the file can hold"), std::string::npos);
  test::writeText(dir / "c.stl", std::string(80, ' ') + std::string("\x10\x00\x00\x00", 4) + std::string(50, 'x'));
  EXPECT_NE(errorReading(dir / "c.stl").find("declares 16 triangles"), std::string::npos);
  test::writeText(dir / "d.off", "PLY is not OFF\n");
  EXPECT_NE(errorReading(dir / "d.off").find("not an OFF file"), std::string::npos);
  test::writeText(dir / "e.xyz", "1 2 3\n");
  EXPECT_NE(errorReading(dir / "e.xyz").find("unknown file type"), std::string::npos);
  EXPECT_NE(errorReading(dir / "missing.off").find("no such file"), std::string::npos);
  std::filesystem::create_directory(dir / "sub.off");
  EXPECT_NE(errorReading(dir / "sub.off").find("folder"), std::string::npos);
  test::writeText(dir / "f.node", "3 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n");
  EXPECT_NE(errorReading(dir / "f.node").find("no .ele or .face"), std::string::npos);
  test::writeText(dir / "g.msh", "$MeshFormat\n4.0 0 8\n$EndMeshFormat\n");
  EXPECT_NE(errorReading(dir / "g.msh").find("4 is not supported"), std::string::npos);
  test::writeText(dir / "h.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET RECTILINEAR_GRID\n");
  EXPECT_NE(errorReading(dir / "h.vtk").find("holds no surface"), std::string::npos);
  // Legacy STRUCTURED_POINTS is an image: a header without dimensions is a bad image, said as such.
  test::writeText(dir / "i.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\n");
  EXPECT_NE(errorReading(dir / "i.vtk").find("STRUCTURED_POINTS"), std::string::npos);
}
