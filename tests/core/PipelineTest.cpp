#include "../support/TestMeshes.h"
#include "../support/ToyStages.h"

#include <bimesh/io/MeshIO.h>
#include <bimesh/stage/Pipeline.h>

#include <gtest/gtest.h>

using namespace bimesh;

namespace {
StageRegistry toyRegistry() {
  StageRegistry r;
  r.add(std::make_shared<test::ScaleStage>());
  return r;
}
}  // namespace

TEST(Pipeline, ParsesRunsAndChainsImplicitly) {
  const auto dir = test::scratchDir("pipeline");
  writeFile(dir / "cube.off", Data(std::make_shared<const SurfaceMesh>(buildSurfaceMesh(test::cubeSurface()))));
  test::writeText(dir / "steps.json", R"({"bimesh_pipeline": 1, "steps": [
      {"load": "cube.off"},
      {"run": "toy.scale", "params": {"factor": 2}},
      {"run": "toy.scale", "params": {"factor": 1.5, "offset": "10%"}, "outputs": {"surface": "big"}},
      {"save": "out.off", "data": "big"},
      {"save": "first.ply", "data": "surface"}]})");
  const Pipeline p = parsePipeline(test::readText(dir / "steps.json"), "steps.json");
  ASSERT_EQ(p.steps.size(), 5u);
  const StageRegistry reg = toyRegistry();
  ProgressSink sink;
  PipelineResult r = runPipeline(p, reg, dir, sink);
  ASSERT_TRUE(r.ok()) << r.error;
  auto out = readFile(dir / "out.off").data.get<SurfaceMesh>();
  // 2 * 1.5 = 3, plus 10% of the diagonal of the 2x cube (2 sqrt 3).
  EXPECT_NEAR(out->bounds().max.x(), 3.0 + 0.2 * std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(readFile(dir / "first.ply").data.bounds().max.x(), 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(sink.fraction(), 1.0);
}

TEST(Pipeline, SerializingAndParsingGivesTheSameSteps) {
  Pipeline p;
  PipelineStep load;
  load.kind = PipelineStep::Kind::Load;
  load.path = "in.off";
  load.name = "m";
  PipelineStep run;
  run.stage = "toy.scale";
  run.inputs = {{"surface", "m"}};
  run.outputs = {{"surface", "n"}};
  run.params = {{"factor", ParamValue(0.1 + 0.2)}, {"offset", ParamValue(std::string("2.5%"))}, {"wait", ParamValue(false)}};
  PipelineStep save;
  save.kind = PipelineStep::Kind::Save;
  save.path = "out.msh";
  save.name = "n";
  save.writeOptions.mshVersion = "2.2";
  p.steps = {load, run, save};
  const Pipeline q = parsePipeline(serializePipeline(p), "x");
  ASSERT_EQ(q.steps.size(), 3u);
  EXPECT_EQ(q.steps[1].params, run.params);
  EXPECT_EQ(q.steps[1].inputs, run.inputs);
  EXPECT_EQ(q.steps[2].writeOptions.mshVersion, "2.2");
  EXPECT_EQ(serializePipeline(q), serializePipeline(p));
}

TEST(Pipeline, ErrorsNameTheFileAndTheStep) {
  auto error = [](const std::string& json) {
    try {
      parsePipeline(json, "steps.json");
    } catch (const ParamError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(error("{}").find("not a bimesh pipeline"), std::string::npos);
  EXPECT_NE(error(R"({"bimesh_pipeline": 2, "steps": []})").find("version 2"), std::string::npos);
  EXPECT_NE(error(R"({"bimesh_pipeline": 1, "steps": [{"run": "a", "load": "b"}]})").find("step 1"), std::string::npos);
  EXPECT_NE(error(R"({"bimesh_pipeline": 1, "steps": [{"load": "a"}, {"run": "x", "parms": {}}]})").find("step 2: unknown key \"parms\""),
            std::string::npos);

  const auto dir = test::scratchDir("pipeline-errors");
  const StageRegistry reg = toyRegistry();
  ProgressSink sink;
  PipelineResult r = runPipeline(parsePipeline(R"({"bimesh_pipeline": 1, "steps": [{"load": "nothere.off"}]})", "p"), reg, dir, sink);
  EXPECT_EQ(r.status, RunStatus::BadInput);
  EXPECT_NE(r.error.find("step 1 (load nothere.off)"), std::string::npos) << r.error;
  r = runPipeline(parsePipeline(R"({"bimesh_pipeline": 1, "steps": [{"run": "toy.scale"}]})", "p"), reg, dir, sink);
  EXPECT_EQ(r.status, RunStatus::BadInput);
  r = runPipeline(parsePipeline(R"({"bimesh_pipeline": 1, "steps": [{"run": "toy.nope"}]})", "p"), reg, dir, sink);
  EXPECT_EQ(r.status, RunStatus::InvalidParameters);
}
