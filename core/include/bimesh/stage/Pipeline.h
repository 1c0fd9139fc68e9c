#pragma once
// Recorded pipelines (STEPS.json): the GUI records every stage it runs, `bimesh pipeline`
// replays them headlessly. Format (paths relative to the file's folder):
//
//   { "bimesh_pipeline": 1,
//     "steps": [
//       { "load": "input.off", "as": "surface" },
//       { "run": "surface.remesh", "inputs": { "surface": "surface" },
//         "params": { "resolution": 128 }, "outputs": { "surface": "remeshed" } },
//       { "save": "remeshed.off", "data": "remeshed", "options": { "encoding": "binary" } } ] }
//
// Names are optional: a step without "inputs" gives its first input the current data (what the
// previous step loaded or produced), one without "outputs" names each output after its role and
// makes the first one current, and a save without "data" saves the current data.

#include <bimesh/io/MeshIO.h>
#include <bimesh/stage/Registry.h>
#include <bimesh/stage/Runner.h>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace bimesh {

struct PipelineStep {
  enum class Kind { Load, Run, Save };
  Kind kind = Kind::Run;
  std::string path;   // load: file to read; save: file to write
  std::string name;   // load: the name it gets (empty: the file's stem); save: the data to
                      // write (empty: the current data)
  std::string stage;  // run: stage id
  std::map<std::string, std::string> inputs;   // run: role -> data name
  std::map<std::string, std::string> outputs;  // run: role -> data name
  std::map<std::string, ParamValue> params;    // run
  WriteOptions writeOptions;                   // save
};

struct Pipeline {
  std::vector<PipelineStep> steps;
};

// Throws ParamError naming the file and step when the JSON is malformed.
Pipeline parsePipeline(const std::string& json, const std::string& file);
std::string serializePipeline(const Pipeline& pipeline);

struct PipelineStepResult {
  std::size_t index = 0;
  PipelineStep::Kind kind = PipelineStep::Kind::Run;
  std::string what;  // "run surface.remesh", "load x.off"...
  StageResult result;
  std::vector<std::string> warnings;  // reader warnings of a load step
  double seconds = 0;
};

struct PipelineResult {
  RunStatus status = RunStatus::Ok;
  std::string error;  // names the step that failed
  std::vector<PipelineStepResult> steps;
  bool ok() const { return status == RunStatus::Ok; }
};

struct PipelineObserver {
  std::function<void(std::size_t index, std::size_t count, const std::string& what)> stepStarted;
  std::function<void(const PipelineStepResult&)> stepFinished;
};

// Runs the steps in order; stops at the first failure. `sink` gets the progress of the whole
// pipeline (each step a share) and its cancel flag stops it between and inside steps.
PipelineResult runPipeline(const Pipeline& pipeline, const StageRegistry& registry,
                           const std::filesystem::path& baseDir, ProgressSink& sink,
                           const PipelineObserver& observer = {});

}  // namespace bimesh
