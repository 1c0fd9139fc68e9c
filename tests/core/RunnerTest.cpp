#include "../support/TestMeshes.h"
#include "../support/ToyStages.h"

#include <bimesh/stage/Registry.h>
#include <bimesh/stage/Runner.h>

#include <gtest/gtest.h>

#include <future>

using namespace bimesh;

namespace {
StageInputs cubeInput() {
  StageInputs in;
  in.add("surface", Data(std::make_shared<const SurfaceMesh>(buildSurfaceMesh(test::cubeSurface()))), "cube");
  return in;
}
}  // namespace

TEST(Runner, RunsAStageAndReturnsItsOutputs) {
  test::ScaleStage stage;
  ProgressSink sink;
  ParamInput params;
  params["factor"] = std::string("3");
  params["offset"] = std::string("10%");  // of the cube's diagonal sqrt(3)
  StageResult r = runStage(stage, cubeInput(), params, sink);
  ASSERT_TRUE(r.ok()) << r.error;
  auto out = r.output.find("surface")->get<SurfaceMesh>();
  ASSERT_TRUE(out);
  EXPECT_NEAR(out->bounds().max.x(), 3.0 + 0.1 * std::sqrt(3.0), 1e-12);
  EXPECT_DOUBLE_EQ(r.params.getLength("offset"), 0.1 * std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(r.output.metrics.number("factor"), 3.0);
  EXPECT_DOUBLE_EQ(sink.fraction(), 1.0);
  ASSERT_EQ(r.output.log.size(), 1u);
}

TEST(Runner, TheInputIsNotModified) {
  test::ScaleStage stage;
  ProgressSink sink;
  StageInputs in = cubeInput();
  auto before = toArrays(*in.get("surface").get<SurfaceMesh>());
  ASSERT_TRUE(runStage(stage, in, {}, sink).ok());
  auto after = toArrays(*in.get("surface").get<SurfaceMesh>());
  EXPECT_EQ(before.points, after.points);
}

TEST(Runner, AFailedStageReturnsAClearStatusAndNoData) {
  test::ScaleStage stage;
  ProgressSink sink;
  ParamInput params;
  params["factor"] = std::string("0");
  StageResult r = runStage(stage, cubeInput(), params, sink);
  EXPECT_EQ(r.status, RunStatus::Failed);
  EXPECT_NE(r.error.find("collapse"), std::string::npos);
  EXPECT_TRUE(r.output.data.empty());
  EXPECT_EQ(exitCodeFor(r.status), 4);
}

TEST(Runner, BadParametersAndInputsAreReportedBeforeRunning) {
  test::ScaleStage stage;
  ProgressSink sink;
  ParamInput params;
  params["factor"] = std::string("1000");
  StageResult r = runStage(stage, cubeInput(), params, sink);
  EXPECT_EQ(r.status, RunStatus::InvalidParameters);
  EXPECT_EQ(exitCodeFor(r.status), 2);
  EXPECT_NE(r.error.find("'factor'"), std::string::npos);

  StageInputs none;
  r = runStage(stage, none, {}, sink);
  EXPECT_EQ(r.status, RunStatus::BadInput);
  EXPECT_NE(r.error.find("needs input 'surface'"), std::string::npos);

  StageInputs wrongKind;
  wrongKind.add("surface", Data(std::make_shared<const TetMesh>(test::cubeTets(1))), "tets.vtu");
  r = runStage(stage, wrongKind, {}, sink);
  EXPECT_EQ(r.status, RunStatus::BadInput);
  EXPECT_NE(r.error.find("tets.vtu"), std::string::npos);
  EXPECT_NE(r.error.find("must be a surface"), std::string::npos);
}

TEST(Runner, CancellationStopsARunningStageAndReturnsNoData) {
  test::ScaleStage stage;
  ProgressSink sink;
  ParamInput params;
  params["wait"] = ParamValue(true);
  test::ScaleStage::started = false;
  auto future = std::async(std::launch::async, [&] { return runStage(stage, cubeInput(), params, sink); });
  while (!test::ScaleStage::started) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  sink.requestCancel();
  StageResult r = future.get();
  EXPECT_EQ(r.status, RunStatus::Cancelled);
  EXPECT_EQ(exitCodeFor(r.status), 130);
  EXPECT_TRUE(r.output.data.empty());
}

TEST(Runner, OutputsThatBreakTheDeclarationAreRefused) {
  test::LiarStage stage;
  ProgressSink sink;
  StageResult r = runStage(stage, cubeInput(), {}, sink);
  EXPECT_EQ(r.status, RunStatus::Failed);
  EXPECT_NE(r.error.find("declared as tetmesh"), std::string::npos);
  EXPECT_TRUE(r.output.data.empty());
}

TEST(Registry, FindsStagesAndSuggestsCloseIds) {
  StageRegistry reg;
  reg.add(std::make_shared<test::ScaleStage>(), "tests");
  EXPECT_TRUE(reg.find("toy.scale"));
  EXPECT_EQ(reg.provider("toy.scale"), "tests");
  EXPECT_THROW(reg.add(std::make_shared<test::ScaleStage>()), std::invalid_argument);
  try {
    reg.require("toy.scal");
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'toy.scale'"), std::string::npos);
  }
}
