// The image.isosurface and molecule.surface stages through the command line tool, as users run
// them: outputs that read back as closed surfaces, exit codes for bad parameters and files.

#include "support/TestMeshes.h"

#include <bimesh/image/ImageVolume.h>
#include <bimesh/io/MeshIO.h>
#include <bimesh/quality/Quality.h>

#include <gtest/gtest.h>

using namespace bimesh;

namespace {

int runCli(const std::string& args, const std::filesystem::path& log) {
  return test::runLogged(std::string(BIMESH_CLI) + " " + args, log);
}

SurfaceQuality readSurface(const std::filesystem::path& path) {
  auto mesh = readFile(path).data.get<SurfaceMesh>();
  EXPECT_TRUE(mesh);
  return mesh ? analyzeSurface(*mesh) : SurfaceQuality{};
}

const char* kAtoms =
    "ATOM      1  N   GLY A   1       0.000   0.000   0.000  1.00  0.00           N\n"
    "ATOM      2  CA  GLY A   1       1.450   0.000   0.000  1.00  0.00           C\n"
    "ATOM      3  C   GLY A   1       2.000   1.400   0.000  1.00  0.00           C\n"
    "ATOM      4  O   GLY A   1       1.300   2.400   0.300  1.00  0.00           O\n"
    "HETATM    5  O   HOH A 101       8.000   8.000   8.000  1.00  0.00           O\n";

}  // namespace

TEST(StagesCli, MoleculeSurfaceKinds) {
  const auto dir = test::scratchDir("cli-molecule");
  test::writeText(dir / "gly.pdb", kAtoms);
  for (const char* kind : {"ses", "sas", "gaussian"}) {
    const auto out = dir / (std::string(kind) + ".off");
    EXPECT_EQ(runCli("run molecule.surface -i " + (dir / "gly.pdb").string() + " -o " + out.string() + " -p kind=" + kind +
                         " -p probe=1.4 -p resolution=0.3",
                     dir / "log.txt"),
              0)
        << test::readText(dir / "log.txt");
    const SurfaceQuality q = readSurface(out);
    EXPECT_TRUE(q.closed && q.manifold) << kind;
    EXPECT_EQ(q.components, 1u) << kind << ": the water is left out by default";
  }
  EXPECT_EQ(runCli("run molecule.surface -i " + (dir / "gly.pdb").string() + " -o " + (dir / "w.off").string() +
                       " -p waters=true -p resolution=0.3",
                   dir / "log.txt"),
            0);
  EXPECT_EQ(readSurface(dir / "w.off").components, 2u);
  EXPECT_EQ(runCli("run molecule.surface -i " + (dir / "gly.pdb").string() + " -o " + (dir / "x.off").string() + " -p kind=blob",
                   dir / "log.txt"),
            2);
  EXPECT_EQ(runCli("run molecule.surface -i " + (dir / "gly.pdb").string() + " -o " + (dir / "x.off").string() + " -p chains=Z",
                   dir / "log.txt"),
            3);
  EXPECT_NE(test::readText(dir / "log.txt").find("no atoms are selected"), std::string::npos);
  test::writeText(dir / "bad.pdb", "ATOM      1  N   GLY A   1       0.000\n");
  EXPECT_EQ(runCli("run molecule.surface -i " + (dir / "bad.pdb").string() + " -o " + (dir / "x.off").string(), dir / "log.txt"), 3);
}

TEST(StagesCli, ImageIsosurfaceLevelsAndLabels) {
  const auto dir = test::scratchDir("cli-image");
  ImageVolume im;
  im.dims = {20, 16, 12};
  im.spacing = Vec3(1.5, 1.5, 1.5);
  im.unit = "Å";
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 20; ++i) im.voxels.push_back(float(6 - (Vec3(i, j, k) - Vec3(9.5, 7.5, 5.5)).norm()));
  writeFile(dir / "map.mrc", Data(std::make_shared<const ImageVolume>(im)));
  EXPECT_EQ(runCli("run image.isosurface -i " + (dir / "map.mrc").string() + " -o " + (dir / "level.off").string() + " -p level=1",
                   dir / "log.txt"),
            0)
      << test::readText(dir / "log.txt");
  const SurfaceQuality q = readSurface(dir / "level.off");
  EXPECT_TRUE(q.closed && q.manifold);
  EXPECT_NEAR(q.volume, 4.0 / 3.0 * M_PI * std::pow(5 * 1.5, 3), 0.05 * 4.0 / 3.0 * M_PI * std::pow(5 * 1.5, 3));
  ImageVolume labels = im;
  for (float& v : labels.voxels) v = v > 3 ? 2.0f : v > 0 ? 1.0f : 0.0f;
  labels.isLabelImage = true;
  writeFile(dir / "labels.nii.gz", Data(std::make_shared<const ImageVolume>(labels)));
  EXPECT_EQ(runCli("run image.isosurface -i " + (dir / "labels.nii.gz").string() + " -o " + (dir / "label.off").string() +
                       " -p label=2",
                   dir / "log.txt"),
            0)
      << test::readText(dir / "log.txt");
  EXPECT_LT(readSurface(dir / "label.off").volume, q.volume);
  EXPECT_EQ(runCli("run image.isosurface -i " + (dir / "map.mrc").string() + " -o " + (dir / "x.off").string() + " -p level=high",
                   dir / "log.txt"),
            2);
  EXPECT_EQ(runCli("run image.isosurface -i " + (dir / "map.mrc").string() + " -o " + (dir / "x.off").string() + " -p label=1-",
                   dir / "log.txt"),
            2);
  test::writeText(dir / "cut.mrc", test::readText(dir / "map.mrc").substr(0, 1500));
  EXPECT_EQ(runCli("run image.isosurface -i " + (dir / "cut.mrc").string() + " -o " + (dir / "x.off").string(), dir / "log.txt"), 3);
  EXPECT_NE(test::readText(dir / "log.txt").find("truncated"), std::string::npos);
}
