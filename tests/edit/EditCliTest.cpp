// The editing stages through the command line tool and the plugin, as users run them.

#include "EditTestSupport.h"

#include <bimesh/edit/FaceList.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>

using namespace bimesh;

namespace {

int runCli(const std::string& args, const std::filesystem::path& log) {
  return test::runLogged(std::string(BIMESH_CLI) + " " + args, log);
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

TEST(EditCli, RefineAndCoarsenASelectionFile) {
  // The cap z > 0.5 of a sphere as a face list given as the stage's selection input: refined,
  // then coarsened again; the faces outside are written as they were read.
  const auto dir = test::scratchDir("edit-cli-selection");
  const auto log = dir / "log.txt";
  const TriangleArrays sphere = test::icosphere(3);
  writeOff(dir / "sphere.off", sphere);
  std::string ids = "# the cap\n";
  std::size_t selected = 0;
  for (std::size_t f = 0; f < sphere.triangles.size(); ++f) {
    const Triangle& t = sphere.triangles[f];
    if ((sphere.points[t[0]] + sphere.points[t[1]] + sphere.points[t[2]]).z() / 3.0 <= 0.5) continue;
    ids += std::to_string(f) + "\n";
    ++selected;
  }
  test::writeText(dir / "cap.txt", ids);
  ASSERT_EQ(runCli("run surface.refine -i " + (dir / "sphere.off").string() + " -i " + (dir / "cap.txt").string() + " -o " +
                       (dir / "fine.off").string() + " -p target_edge=1%",
                   log),
            0)
      << test::readText(log);
  EXPECT_NE(test::readText(log).find("selected faces"), std::string::npos) << test::readText(log);
  auto input = readFile(dir / "sphere.off").data.get<SurfaceMesh>();
  auto fine = readFile(dir / "fine.off").data.get<SurfaceMesh>();
  ASSERT_TRUE(input && fine);
  const SurfaceQuality q = test::expectValid(*fine, true);
  EXPECT_GE(q.minAngle, 30.0);
  EXPECT_GT(q.triangles, sphere.triangles.size() + 4 * selected);
  // Every face outside the cap is in the result, corner for corner.
  auto key = [](const SurfaceMesh& m, SurfaceMesh::FaceHandle f) {
    std::vector<std::array<long long, 3>> c;
    for (auto v : m.fv_range(f))
      c.push_back({std::llround(m.point(v)[0] * 1e6), std::llround(m.point(v)[1] * 1e6), std::llround(m.point(v)[2] * 1e6)});
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    return c;
  };
  std::multiset<std::vector<std::array<long long, 3>>> after;
  for (auto f : fine->faces()) after.insert(key(*fine, f));
  std::size_t missing = 0, kept = 0;
  const std::vector<std::int32_t> list = readFaceList(dir / "cap.txt");
  std::vector<char> inCap(input->n_faces(), 0);
  for (std::int32_t f : list) inCap[f] = 1;
  for (auto f : input->faces()) {
    if (inCap[f.idx()]) continue;
    ++kept;
    const auto it = after.find(key(*input, f));
    if (it == after.end()) ++missing;
    else after.erase(it);
  }
  EXPECT_EQ(kept, sphere.triangles.size() - selected);
  EXPECT_EQ(missing, 0u);
  // The same selection by role, to coarsen: fewer faces than the input.
  ASSERT_EQ(runCli("run surface.coarsen -i " + (dir / "sphere.off").string() + " -i selection=" + (dir / "cap.txt").string() +
                       " -o " + (dir / "coarse.off").string() + " -p target_faces=" +
                       std::to_string(sphere.triangles.size() - selected / 2),
                   log),
            0)
      << test::readText(log);
  const SurfaceQuality coarse = readQuality(dir / "coarse.off");
  EXPECT_TRUE(coarse.closed && coarse.manifold);
  EXPECT_LT(coarse.triangles, sphere.triangles.size());
  EXPECT_GE(coarse.minAngle, 20.0);
  // A face id the surface does not have is bad input.
  test::writeText(dir / "bad.txt", "1280\n");
  EXPECT_EQ(runCli("run surface.refine -i " + (dir / "sphere.off").string() + " -i " + (dir / "bad.txt").string() + " -o " +
                       (dir / "x.off").string(),
                   log),
            3)
      << test::readText(log);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.off"));
}
