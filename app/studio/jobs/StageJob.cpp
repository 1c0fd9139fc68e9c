#include "jobs/StageJob.h"

namespace bimesh::studio {

StageJob::StageJob(StagePtr stage, StageRequest request, StageInputs inputs,
                   std::map<std::string, std::string> inputNodes, QString title, QObject* parent)
    : Job(std::move(title), parent),
      stage_(std::move(stage)),
      request_(std::move(request)),
      inputs_(std::move(inputs)),
      inputNodes_(std::move(inputNodes)),
      result_(std::make_shared<StageResult>()) {}

void StageJob::start(QThreadPool* pool) {
  ParamInput params;
  for (const auto& [key, value] : request_.params) params[key] = value;
  launch(pool, [stage = stage_, inputs = inputs_, params, result = result_](ProgressSink& sink) {
    *result = runStage(*stage, inputs, params, sink);
  });
}

}  // namespace bimesh::studio
