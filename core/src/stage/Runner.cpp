#include <bimesh/core/Error.h>
#include <bimesh/stage/Runner.h>

#include <chrono>
#include <new>

namespace bimesh {

const char* toString(RunStatus status) {
  switch (status) {
    case RunStatus::Ok: return "ok";
    case RunStatus::InvalidParameters: return "invalid-parameters";
    case RunStatus::BadInput: return "bad-input";
    case RunStatus::Failed: return "failed";
    case RunStatus::Cancelled: return "cancelled";
  }
  return "failed";
}

int exitCodeFor(RunStatus status) noexcept {
  switch (status) {
    case RunStatus::Ok: return 0;
    case RunStatus::InvalidParameters: return 2;
    case RunStatus::BadInput: return 3;
    case RunStatus::Failed: return 4;
    case RunStatus::Cancelled: return 130;
  }
  return 4;
}

double referenceDiagonal(const StageInputs& inputs) {
  for (const auto& e : inputs.entries())
    if (!e.data.empty()) return e.data.bounds().diagonal();
  return 0.0;
}

namespace {

void checkInputs(const StageInfo& info, const StageInputs& inputs) {
  for (const auto& e : inputs.entries()) {
    const PortSpec* port = info.findInput(e.role);
    if (!port) {
      std::string roles;
      for (const PortSpec& p : info.inputs) roles += (roles.empty() ? "" : ", ") + p.role;
      throw InputError("stage " + info.id + " has no input '" + e.role + "'" +
                       (roles.empty() ? " (it takes none)" : " (it takes: " + roles + ")"));
    }
    if (!e.data.empty() && !accepts(port->kinds, e.data.kind())) {
      throw InputError("input '" + e.role + "'" + (e.sourceName.empty() ? "" : " (" + e.sourceName + ")") +
                       " of " + info.id + " must be a " + describeKinds(port->kinds) + ", not a " +
                       toString(e.data.kind()));
    }
  }
  for (const PortSpec& port : info.inputs) {
    if (!port.optional && !inputs.has(port.role))
      throw InputError("stage " + info.id + " needs input '" + port.role + "' (" +
                       describeKinds(port.kinds) + ")");
  }
}

void checkOutputs(const StageInfo& info, const StageOutput& out) {
  for (const auto& [role, data] : out.data) {
    const PortSpec* port = nullptr;
    for (const PortSpec& p : info.outputs)
      if (p.role == role) port = &p;
    if (!port) throw StageFailure("stage " + info.id + " returned undeclared output '" + role + "'");
    if (data.empty() || !accepts(port->kinds, data.kind()))
      throw StageFailure("stage " + info.id + " returned a " + toString(data.kind()) + " as output '" +
                         role + "', declared as " + describeKinds(port->kinds));
  }
  for (const PortSpec& port : info.outputs) {
    if (!port.optional && !out.find(port.role))
      throw StageFailure("stage " + info.id + " returned no output '" + port.role + "'");
  }
}

RunStatus statusFor(Error::Kind kind) {
  switch (kind) {
    case Error::Kind::Usage: return RunStatus::InvalidParameters;
    case Error::Kind::Input: return RunStatus::BadInput;
    case Error::Kind::Failure: return RunStatus::Failed;
    case Error::Kind::Cancelled: return RunStatus::Cancelled;
  }
  return RunStatus::Failed;
}

}  // namespace

StageResult runStage(const Stage& stage, const StageInputs& inputs, const ParamInput& params,
                     ProgressSink& sink) {
  return runStage(stage, inputs, params, Progress(sink));
}

StageResult runStage(const Stage& stage, const StageInputs& inputs, const ParamInput& params,
                     const Progress& range) {
  StageResult result;
  const StageInfo& info = stage.info();
  const auto start = std::chrono::steady_clock::now();
  try {
    checkInputs(info, inputs);
    result.params = resolveParams(info.params, params, referenceDiagonal(inputs), info.id);
    range.throwIfCancelled();
    Progress progress(range);
    StageOutput out = stage.run(inputs, result.params, progress);
    // A stage that noticed cancellation late must not hand back a result the user abandoned.
    range.throwIfCancelled();
    checkOutputs(info, out);
    progress.report(1.0);
    result.output = std::move(out);
    result.status = RunStatus::Ok;
  } catch (const Error& e) {
    result.status = statusFor(e.kind());
    result.error = e.what();
  } catch (const std::bad_alloc&) {
    result.status = RunStatus::Failed;
    result.error = "stage " + info.id + " ran out of memory";
  } catch (const std::exception& e) {
    result.status = RunStatus::Failed;
    result.error = "stage " + info.id + " failed: " + e.what();
  } catch (...) {
    result.status = RunStatus::Failed;
    result.error = "stage " + info.id + " failed with an unknown error";
  }
  if (result.status != RunStatus::Ok) result.output = {};
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace bimesh
