// The editing stages through the command line tool and the plugin, as users run them.

#include "EditTestSupport.h"

#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <fstream>

using namespace bimesh;

namespace {

int runCli(const std::string& args, const std::filesystem::path& log) {
  const std::string command = std::string(BIMESH_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

SurfaceQuality readQuality(const std::filesystem::path& path) {
  auto mesh = readFile(path).data.get<SurfaceMesh>();
  EXPECT_TRUE(mesh) << path;
  return mesh ? analyzeSurface(*mesh) : SurfaceQuality{};
}

void writeOff(const std::filesystem::path& path, const TriangleArrays& a) {
  std::string text = "OFF\n" + std::to_string(a.points.size()) + " " + std::to_string(a.triangles.size()) + " 0\n";
  for (const Vec3& p : a.points) text += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
  for (const Triangle& t : a.triangles)
    text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  test::writeText(path, text);
}

}  // namespace

TEST(EditCli, EveryStageIsListed) {
  const auto dir = test::scratchDir("edit-cli-stages");
  ASSERT_EQ(runCli("stages", dir / "log.txt"), 0);
  const std::string text = test::readText(dir / "log.txt");
  for (const char* id : {"surface.delete_faces", "surface.fill_holes", "surface.orient", "surface.repair", "surface.refine",
                         "surface.coarsen", "surface.smooth", "mesh.measure"})
    EXPECT_NE(text.find(id), std::string::npos) << id;
}

TEST(EditCli, DeleteFillRepairOrientMeasure) {
  const auto dir = test::scratchDir("edit-cli");
  const auto log = dir / "log.txt";
  TriangleArrays cube = test::cubeSurface();
  writeOff(dir / "cube.off", cube);
  // Faces by id, then the hole filled again.
  ASSERT_EQ(runCli("run surface.delete_faces -i " + (dir / "cube.off").string() + " -o " + (dir / "open.off").string() +
                       " -p \"faces=0 1\"",
                   log),
            0)
      << test::readText(log);
  EXPECT_EQ(readQuality(dir / "open.off").boundaryEdges, 4u);
  ASSERT_EQ(runCli("run surface.fill_holes -i " + (dir / "open.off").string() + " -o " + (dir / "closed.off").string() +
                       " --report " + (dir / "fill.json").string(),
                   log),
            0)
      << test::readText(log);
  const SurfaceQuality closed = readQuality(dir / "closed.off");
  EXPECT_TRUE(closed.closed && closed.manifold);
  EXPECT_NEAR(closed.volume, 1.0, 1e-5);
  const auto report = nlohmann::json::parse(test::readText(dir / "fill.json"));
  EXPECT_EQ(report.dump().find("\"filled\":1") != std::string::npos, true) << report.dump();
  // A face id that is not there is bad input, named.
  EXPECT_EQ(runCli("run surface.delete_faces -i " + (dir / "cube.off").string() + " -o " + (dir / "x.off").string() +
                       " -p faces=12",
                   log),
            3);
  EXPECT_NE(test::readText(log).find("face 12"), std::string::npos) << test::readText(log);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.off"));
  // A soup with flipped faces: repaired, then oriented (already outward: nothing to do).
  TriangleArrays soup = test::cubeSoup(0);
  std::swap(soup.triangles[2][1], soup.triangles[2][2]);
  writeOff(dir / "soup.off", soup);
  ASSERT_EQ(runCli("run surface.repair -i " + (dir / "soup.off").string() + " -o " + (dir / "repaired.off").string(), log), 0)
      << test::readText(log);
  const SurfaceQuality repaired = readQuality(dir / "repaired.off");
  EXPECT_TRUE(repaired.closed && repaired.manifold && repaired.consistentlyOriented);
  EXPECT_EQ(repaired.vertices, 8u);
  EXPECT_NEAR(repaired.volume, 1.0, 1e-5);
  ASSERT_EQ(runCli("run surface.orient -i " + (dir / "repaired.off").string() + " -o " + (dir / "oriented.off").string() +
                       " -p normals=inward",
                   log),
            0)
      << test::readText(log);
  EXPECT_NEAR(readQuality(dir / "oriented.off").volume, -1.0, 1e-5);
  // Measurements as JSON.
  ASSERT_EQ(runCli("run mesh.measure -i " + (dir / "open.off").string() + " --report " + (dir / "measure.json").string(), log), 0)
      << test::readText(log);
  const auto m = nlohmann::json::parse(test::readText(dir / "measure.json"));
  const std::string dump = m.dump();
  EXPECT_NE(dump.find("\"loops\":1"), std::string::npos) << dump;
  EXPECT_NE(dump.find("\"triangles\":10"), std::string::npos) << dump;
  // A bad parameter value.
  EXPECT_EQ(runCli("run surface.fill_holes -i " + (dir / "open.off").string() + " -o " + (dir / "x.off").string() +
                       " -p fairing=wavy",
                   log),
            2);
}

TEST(EditCli, RefineCoarsenSmooth) {
  const auto dir = test::scratchDir("edit-cli-resample");
  const auto log = dir / "log.txt";
  writeOff(dir / "sphere.off", test::icosphere(3));
  ASSERT_EQ(runCli("run surface.refine -i " + (dir / "sphere.off").string() + " -o " + (dir / "fine.off").string() +
                       " -p target_edge=2%",
                   log),
            0)
      << test::readText(log);
  const SurfaceQuality fine = readQuality(dir / "fine.off");
  EXPECT_TRUE(fine.closed && fine.manifold);
  EXPECT_GT(fine.triangles, 1280u * 2);
  EXPECT_GE(fine.minAngle, 30.0);
  ASSERT_EQ(runCli("run surface.coarsen -i " + (dir / "fine.off").string() + " -o " + (dir / "coarse.off").string() +
                       " -p target_faces=500",
                   log),
            0)
      << test::readText(log);
  const SurfaceQuality coarse = readQuality(dir / "coarse.off");
  EXPECT_TRUE(coarse.closed && coarse.manifold);
  EXPECT_LE(coarse.triangles, 550u);
  ASSERT_EQ(runCli("run surface.smooth -i " + (dir / "coarse.off").string() + " -o " + (dir / "smooth.off").string(), log), 0)
      << test::readText(log);
  const SurfaceQuality smooth = readQuality(dir / "smooth.off");
  EXPECT_TRUE(smooth.closed && smooth.manifold);
  EXPECT_NEAR(smooth.volume, coarse.volume, 1e-3 * coarse.volume);
}
