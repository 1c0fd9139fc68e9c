// The plugins as the hosts see them: loaded from the build tree, checked, registered, run.

#include "../support/TestMeshes.h"

#include <bimesh/io/MeshIO.h>
#include <bimesh/plugin/PluginManager.h>
#include <bimesh/stage/Runner.h>

#include <QCoreApplication>
#include <gtest/gtest.h>

using namespace bimesh;

namespace {
std::string find(const std::vector<PluginRecord>& records, const std::string& file) {
  for (const auto& r : records)
    if (r.file.find(file) != std::string::npos) return r.loaded ? "loaded" : r.error;
  return "missing";
}
}  // namespace

TEST(PluginHost, LoadsTheBuiltPluginsAndTheirStages) {
  StageRegistry reg;
  PluginManager pm(reg);
  EXPECT_GE(pm.loadFolder(BIMESH_PLUGIN_DIR), 2u);
  EXPECT_TRUE(reg.find("mesh.quality"));
  EXPECT_TRUE(reg.find("mesh.convert"));
  EXPECT_EQ(reg.provider("mesh.quality"), "bimesh.quality");
  for (const PluginRecord& r : pm.plugins()) {
    EXPECT_TRUE(r.loaded) << r.file << ": " << r.error;
    EXPECT_EQ(r.api, kStageApiVersion);
    EXPECT_FALSE(r.version.empty());
  }
}

TEST(PluginHost, BrokenPluginsAreReportedNotFatal) {
  const auto dir = test::scratchDir("broken-plugins");
  test::writeText(dir / "libgarbage.so", "this is not a shared library");
  std::filesystem::copy_file(BIMESH_TEST_PLUGIN_DIR "/libbimesh_test_wrongapi.so", dir / "libbimesh_test_wrongapi.so");
  StageRegistry reg;
  PluginManager pm(reg);
  EXPECT_EQ(pm.loadFolder(dir.string()), 0u);
  ASSERT_EQ(pm.failures().size(), 2u);
  EXPECT_NE(find(pm.plugins(), "libgarbage.so").find("not a Qt plugin"), std::string::npos) << find(pm.plugins(), "libgarbage.so");
  const std::string wrong = find(pm.plugins(), "wrongapi");
  EXPECT_NE(wrong.find("built for stage API 99"), std::string::npos) << wrong;
  EXPECT_NE(wrong.find("provides API 1"), std::string::npos) << wrong;
  EXPECT_TRUE(reg.empty());
}

TEST(PluginHost, APluginIdLoadsOnce) {
  StageRegistry reg;
  PluginManager pm(reg);
  pm.loadFolder(BIMESH_PLUGIN_DIR);
  EXPECT_EQ(pm.loadFolder(BIMESH_PLUGIN_DIR), 0u);
  EXPECT_NE(pm.failures().front().error.find("already loaded"), std::string::npos);
}

TEST(QualityStage, MeasuresSurfacesAndTetMeshes) {
  StageRegistry reg;
  PluginManager pm(reg);
  pm.loadFolder(BIMESH_PLUGIN_DIR);
  StagePtr q = reg.require("mesh.quality");
  ProgressSink sink;
  StageInputs in;
  in.add("mesh", Data(std::make_shared<const TetMesh>(test::cubeTets(2))));
  ParamInput params;
  params["histograms"] = std::string("true");
  StageResult r = runStage(*q, in, params, sink);
  ASSERT_TRUE(r.ok()) << r.error;
  const Metrics& m = r.output.metrics;
  EXPECT_EQ(m.number("tets.count"), 48);
  EXPECT_NEAR(m.number("tets.min_dihedral"), 45.0, 1e-9);
  EXPECT_NEAR(m.number("tets.volume"), 8.0, 1e-9);
  EXPECT_EQ(m.number("surface.triangles"), 48);  // 6 sides x 4 squares x 2
  EXPECT_TRUE(m.number("surface.closed"));
  EXPECT_NEAR(m.number("surface.volume"), 8.0, 1e-9);
  EXPECT_TRUE(m.find("tets.dihedral_hist_10deg"));
  EXPECT_TRUE(r.output.data.empty());
}

TEST(ConvertStage, ExtractsTheSurfaceOfATetMeshByMarker) {
  StageRegistry reg;
  PluginManager pm(reg);
  pm.loadFolder(BIMESH_PLUGIN_DIR);
  StagePtr c = reg.require("mesh.convert");
  ProgressSink sink;
  StageInputs in;
  in.add("mesh", Data(std::make_shared<const TetMesh>(test::cubeTets(2))));
  ParamInput params;
  params["extract"] = std::string("surface");
  StageResult all = runStage(*c, in, params, sink);
  ASSERT_TRUE(all.ok()) << all.error;
  EXPECT_EQ(all.output.find("mesh")->get<SurfaceMesh>()->n_faces(), 48u);
  params["marker"] = std::string("2");  // the x = 0 side
  StageResult side = runStage(*c, in, params, sink);
  ASSERT_TRUE(side.ok()) << side.error;
  EXPECT_EQ(side.output.find("mesh")->get<SurfaceMesh>()->n_faces(), 8u);
  params["marker"] = std::string("5");
  EXPECT_EQ(runStage(*c, in, params, sink).status, RunStatus::Failed);
}

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
