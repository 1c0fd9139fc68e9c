#pragma once
// Runs a stage under the contract: checks inputs and parameters, resolves relative lengths,
// times the run, turns exceptions into a status, and guarantees that a failed or cancelled run
// returns no data at all.

#include <bimesh/stage/Stage.h>

#include <string>

namespace bimesh {

enum class RunStatus { Ok, InvalidParameters, BadInput, Failed, Cancelled };
const char* toString(RunStatus status);
int exitCodeFor(RunStatus status) noexcept;

struct StageResult {
  RunStatus status = RunStatus::Failed;
  std::string error;    // why it did not succeed, naming the parameter, input or problem
  StageOutput output;   // empty unless status == Ok
  ParamSet params;      // the values used (defaults filled in, lengths absolute)
  double seconds = 0.0;

  bool ok() const { return status == RunStatus::Ok; }
};

StageResult runStage(const Stage& stage, const StageInputs& inputs, const ParamInput& params,
                     ProgressSink& sink);
// The same, reporting into a sub-range of a larger job (a pipeline step).
StageResult runStage(const Stage& stage, const StageInputs& inputs, const ParamInput& params,
                     const Progress& progress);

// The diagonal that relative lengths refer to: the bounding box of the first input.
double referenceDiagonal(const StageInputs& inputs);

}  // namespace bimesh
