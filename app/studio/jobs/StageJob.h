#pragma once
// One stage run in the thread pool, on snapshots of its inputs: the Data handles are immutable
// and shared, so the document may change meanwhile without touching the run.

#include "document/Model.h"
#include "jobs/Job.h"

#include <bimesh/stage/Runner.h>

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace bimesh::studio {

// What the user asked for: a stage, its inputs by role, the parameter values as given.
struct StageRequest {
  std::string stage;
  std::vector<std::pair<std::string, ModelId>> inputs;  // role -> model
  std::map<std::string, ParamValue> params;             // relative lengths as text ("1.5%")
  bool replaceInput = false;  // put the first output into the first input model
};

class StageJob : public Job {
  Q_OBJECT
public:
  StageJob(StagePtr stage, StageRequest request, StageInputs inputs,
           std::map<std::string, std::string> inputNodes, QString title, QObject* parent = nullptr);
  void start(QThreadPool* pool);

  const StagePtr& stage() const { return stage_; }
  const StageRequest& request() const { return request_; }
  const StageInputs& inputs() const { return inputs_; }
  // Provenance nodes of the inputs when the run started.
  const std::map<std::string, std::string>& inputNodes() const { return inputNodes_; }
  const StageResult& result() const { return *result_; }

protected:
  void done() override {}

private:
  StagePtr stage_;
  StageRequest request_;
  StageInputs inputs_;
  std::map<std::string, std::string> inputNodes_;
  std::shared_ptr<StageResult> result_;
};

}  // namespace bimesh::studio
