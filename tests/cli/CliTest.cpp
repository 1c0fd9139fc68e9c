// The `bimesh` tool as a user runs it: exit codes, JSON output, reports, cancellation.

#include "../support/TestMeshes.h"

#include <bimesh/io/MeshIO.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <csignal>
#include <fcntl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace bimesh;
using nlohmann::json;

namespace {

struct Result {
  int code = -1;
  std::string out, err;
};

// Runs bimesh with `args`; `extraEnv` as NAME=value entries; `interruptAfterMs` sends SIGINT.
Result runBimesh(const std::vector<std::string>& args, const std::vector<std::string>& extraEnv = {},
              int interruptAfterMs = -1) {
  const auto dir = test::scratchDir("cli-run");
  const std::string outFile = (dir / "out").string(), errFile = (dir / "err").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int o = ::open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    for (const std::string& kv : extraEnv) ::putenv(const_cast<char*>(kv.c_str()));
    std::vector<char*> argv{const_cast<char*>(BIMESH_CLI)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(BIMESH_CLI, argv.data());
    ::_exit(127);
  }
  if (interruptAfterMs >= 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(interruptAfterMs));
    ::kill(pid, SIGINT);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = test::readText(outFile);
  r.err = test::readText(errFile);
  return r;
}

class Cli : public ::testing::Test {
protected:
  void SetUp() override {
    dir = test::scratchDir("cli");
    cube = (dir / "cube.off").string();
    tets = (dir / "tets.vtu").string();
    writeFile(cube, Data(std::make_shared<const SurfaceMesh>(buildSurfaceMesh(test::cubeSurface()))));
    writeFile(tets, Data(std::make_shared<const TetMesh>(test::cubeTets(2))));
  }
  std::filesystem::path dir;
  std::string cube, tets;
};

}  // namespace

TEST_F(Cli, VersionAndStages) {
  Result r = runBimesh({"--version"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("bimesh " BIMESH_VERSION), std::string::npos);
  r = runBimesh({"stages", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["api"], 1);
  bool found = false;
  for (const json& s : j["stages"]) {
    if (s["id"] != "mesh.quality") continue;
    found = true;
    EXPECT_EQ(s["params"][0]["key"], "histograms");
    EXPECT_EQ(s["params"][0]["type"], "bool");
    EXPECT_EQ(s["inputs"][0]["role"], "mesh");
  }
  EXPECT_TRUE(found);
}

TEST_F(Cli, QualityJsonHasTheDocumentedKeys) {
  Result r = runBimesh({"quality", cube, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["surface"]["triangles"], 12);
  EXPECT_NEAR(j["surface"]["min_angle"].get<double>(), 45.0, 1e-9);
  EXPECT_NEAR(j["surface"]["max_angle"].get<double>(), 90.0, 1e-9);
  EXPECT_EQ(j["surface"]["closed"], true);
  EXPECT_NEAR(j["surface"]["area"].get<double>(), 6.0, 1e-12);
  EXPECT_NEAR(j["surface"]["volume"].get<double>(), 1.0, 1e-12);

  r = runBimesh({"quality", tets, "--json", "--hist"});
  ASSERT_EQ(r.code, 0) << r.err;
  j = json::parse(r.out);
  EXPECT_EQ(j["tets"]["count"], 48);
  EXPECT_NEAR(j["tets"]["min_dihedral"].get<double>(), 45.0, 1e-9);
  EXPECT_NEAR(j["tets"]["max_dihedral"].get<double>(), 90.0, 1e-9);
  EXPECT_EQ(j["tets"]["dihedral_hist_10deg"].size(), 18u);
  EXPECT_EQ(j["surface"]["closed"], true);

  r = runBimesh({"quality", tets, "--hist"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("dihedral angles:"), std::string::npos);
}

TEST_F(Cli, RunWritesOutputsAndAReport) {
  const std::string out = (dir / "tets.msh").string(), report = (dir / "report.json").string();
  Result r = runBimesh({"run", "mesh.convert", "-i", tets, "-o", out, "--report", report, "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(readFile(out).data.get<TetMesh>()->tets.size(), 48u);
  const json rep = json::parse(test::readText(report));
  EXPECT_EQ(rep["stage"], "mesh.convert");
  EXPECT_EQ(rep["status"], "ok");
  EXPECT_EQ(rep["params"]["extract"], "none");
  EXPECT_TRUE(rep["timings"].contains("run"));
  EXPECT_TRUE(rep["timings"].contains("total"));

  r = runBimesh({"run", "mesh.quality", "-i", cube, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["metrics"]["surface"]["triangles"], 12);
}

TEST_F(Cli, ConvertWritesTheSurfaceOfATetMeshToSurfaceFormats) {
  const std::string out = (dir / "boundary.stl").string();
  Result r = runBimesh({"convert", tets, out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("holds surfaces only"), std::string::npos);
  EXPECT_EQ(readFile(out).data.get<SurfaceMesh>()->n_faces(), 48u);
}

TEST_F(Cli, ExitCodes) {
  EXPECT_EQ(runBimesh({"frobnicate"}).code, 2);
  EXPECT_EQ(runBimesh({"run"}).code, 2);
  Result r = runBimesh({"run", "mesh.qualty", "-i", cube});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("did you mean 'mesh.quality'"), std::string::npos) << r.err;
  r = runBimesh({"run", "mesh.quality", "-i", cube, "-p", "histogram=true"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("did you mean 'histograms'"), std::string::npos) << r.err;
  EXPECT_EQ(runBimesh({"run", "mesh.convert", "-i", cube, "-o", (dir / "x.xyz").string()}).code, 2);
  EXPECT_EQ(runBimesh({"run", "mesh.convert", "-i", cube, "-p", "noequals"}).code, 2);

  r = runBimesh({"quality", (dir / "missing.off").string()});
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("missing.off: no such file"), std::string::npos) << r.err;
  test::writeText(dir / "junk.off", "OFF\n3 1\n0 0 0\n");
  EXPECT_EQ(runBimesh({"quality", (dir / "junk.off").string()}).code, 3);
  EXPECT_EQ(runBimesh({"run", "mesh.convert", "-i", cube, "-o", (dir / "c.off").string(), "-p", "extract=surface"}).code, 3);

  r = runBimesh({"run", "mesh.convert", "-i", tets, "-o", (dir / "s.off").string(), "-p", "extract=surface", "-p", "marker=9"});
  EXPECT_EQ(r.code, 4);
  EXPECT_FALSE(std::filesystem::exists(dir / "s.off"));
}

TEST_F(Cli, InterruptCancelsCleanlyAndWritesNothing) {
  const std::string out = (dir / "never.off").string();
  Result r = runBimesh({"run", "test.slow", "-i", cube, "-o", out}, {"BIMESH_PLUGIN_PATH=" BIMESH_TEST_PLUGIN_DIR}, 700);
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_NE(r.err.find("cancelled"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(Cli, BrokenPluginsAreListedWithTheirErrors) {
  Result r = runBimesh({"plugins", "--json"}, {"BIMESH_PLUGIN_PATH=" BIMESH_TEST_PLUGIN_DIR});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  bool wrong = false;
  for (const json& p : j["plugins"])
    if (p["id"] == "test.wrongapi") {
      wrong = true;
      EXPECT_FALSE(p["loaded"].get<bool>());
      EXPECT_NE(p["error"].get<std::string>().find("API 99"), std::string::npos);
    }
  EXPECT_TRUE(wrong);
}

TEST_F(Cli, PipelinesRunAndFailWithTheStepNamed) {
  test::writeText(dir / "steps.json", R"({"bimesh_pipeline": 1, "steps": [
     {"load": "tets.vtu"}, {"run": "mesh.convert", "params": {"extract": "surface"}}, {"save": "surface.ply"}]})");
  Result r = runBimesh({"pipeline", (dir / "steps.json").string(), "--report", (dir / "rep.json").string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(readFile(dir / "surface.ply").data.get<SurfaceMesh>()->n_faces(), 48u);
  EXPECT_EQ(json::parse(test::readText(dir / "rep.json"))["steps"].size(), 3u);

  test::writeText(dir / "bad.json", R"({"bimesh_pipeline": 1, "steps": [{"load": "tets.vtu"}, {"run": "mesh.nothing"}]})");
  r = runBimesh({"pipeline", (dir / "bad.json").string(), "-q"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("step 2 (run mesh.nothing)"), std::string::npos) << r.err;
}

TEST_F(Cli, TheDocumentedExamplePluginRunsThroughTheTool) {
  const std::string out = (dir / "big.off").string();
  Result r = runBimesh({"run", "surface.scale", "-i", cube, "-o", out, "-p", "factor=3", "-q"},
                       {"BIMESH_PLUGIN_PATH=" BIMESH_EXAMPLE_PLUGIN_DIR});
  ASSERT_EQ(r.code, 0) << r.err;
  const BoundingBox b = readFile(out).data.bounds();
  EXPECT_NEAR(b.min.x(), -1.0, 1e-12);  // about the centroid (0.5, 0.5, 0.5)
  EXPECT_NEAR(b.max.x(), 2.0, 1e-12);
}
