#include <bimesh/core/Error.h>
#include <bimesh/stage/Json.h>
#include <bimesh/stage/Pipeline.h>

#include <algorithm>
#include <chrono>

namespace bimesh {

using nlohmann::json;

namespace {

[[noreturn]] void bad(const std::string& file, std::size_t step, const std::string& why) {
  throw ParamError(file + ": step " + std::to_string(step + 1) + ": " + why);
}

std::map<std::string, std::string> stringMap(const json& j, const std::string& file, std::size_t step, const char* what) {
  std::map<std::string, std::string> out;
  if (j.is_null()) return out;
  if (!j.is_object()) bad(file, step, std::string("\"") + what + "\" must be an object of names");
  for (const auto& [k, v] : j.items()) {
    if (!v.is_string()) bad(file, step, std::string("\"") + what + "\"." + k + " must be a string");
    out[k] = v.get<std::string>();
  }
  return out;
}

WriteOptions writeOptionsFrom(const json& j, const std::string& file, std::size_t step) {
  WriteOptions o;
  if (j.is_null()) return o;
  if (!j.is_object()) bad(file, step, "\"options\" must be an object");
  for (const auto& [k, v] : j.items()) {
    if (k == "encoding" && v.is_string()) {
      const std::string e = v.get<std::string>();
      if (e == "binary") o.encoding = WriteOptions::Encoding::Binary;
      else if (e == "text") o.encoding = WriteOptions::Encoding::Text;
      else if (e != "default") bad(file, step, "encoding must be text, binary or default");
    } else if (k == "msh_version" && v.is_string()) {
      o.mshVersion = v.get<std::string>();
    } else {
      bad(file, step, "unknown save option '" + k + "'");
    }
  }
  return o;
}

json writeOptionsJson(const WriteOptions& o) {
  json j = json::object();
  if (o.encoding == WriteOptions::Encoding::Binary) j["encoding"] = "binary";
  if (o.encoding == WriteOptions::Encoding::Text) j["encoding"] = "text";
  if (o.mshVersion != WriteOptions().mshVersion) j["msh_version"] = o.mshVersion;
  return j;
}

}  // namespace

Pipeline parsePipeline(const std::string& text, const std::string& file) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw ParamError(file + ": not valid JSON: " + e.what());
  }
  if (!root.is_object() || !root.contains("bimesh_pipeline"))
    throw ParamError(file + ": not a bimesh pipeline (no \"bimesh_pipeline\" key)");
  if (root["bimesh_pipeline"] != 1)
    throw ParamError(file + ": pipeline format version " + root["bimesh_pipeline"].dump() + " is not supported (1 is)");
  if (!root.contains("steps") || !root["steps"].is_array()) throw ParamError(file + ": \"steps\" must be an array");
  Pipeline p;
  const json& steps = root["steps"];
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const json& s = steps[i];
    if (!s.is_object()) bad(file, i, "a step must be an object");
    PipelineStep step;
    const int kinds = int(s.contains("load")) + int(s.contains("run")) + int(s.contains("save"));
    if (kinds != 1) bad(file, i, "a step has exactly one of \"load\", \"run\" or \"save\"");
    auto str = [&](const char* key) -> std::string {
      if (!s.contains(key)) return {};
      if (!s[key].is_string()) bad(file, i, std::string("\"") + key + "\" must be a string");
      return s[key].get<std::string>();
    };
    if (s.contains("load")) {
      step.kind = PipelineStep::Kind::Load;
      step.path = str("load");
      step.name = str("as");
      if (step.path.empty()) bad(file, i, "\"load\" needs a file name");
    } else if (s.contains("save")) {
      step.kind = PipelineStep::Kind::Save;
      step.path = str("save");
      step.name = str("data");
      if (step.path.empty()) bad(file, i, "\"save\" needs a file name");
      step.writeOptions = writeOptionsFrom(s.value("options", json()), file, i);
    } else {
      step.kind = PipelineStep::Kind::Run;
      step.stage = str("run");
      if (step.stage.empty()) bad(file, i, "\"run\" needs a stage id");
      step.inputs = stringMap(s.value("inputs", json()), file, i, "inputs");
      step.outputs = stringMap(s.value("outputs", json()), file, i, "outputs");
      const json params = s.value("params", json::object());
      if (!params.is_object()) bad(file, i, "\"params\" must be an object");
      for (const auto& [k, v] : params.items()) step.params[k] = paramValueFromJson(v, k);
    }
    for (const auto& [k, v] : s.items()) {
      static const char* kKnown[] = {"load", "as", "run", "inputs", "outputs", "params", "save", "data", "options", "comment"};
      if (std::find(std::begin(kKnown), std::end(kKnown), k) == std::end(kKnown)) bad(file, i, "unknown key \"" + k + "\"");
    }
    p.steps.push_back(std::move(step));
  }
  return p;
}

std::string serializePipeline(const Pipeline& p) {
  json steps = json::array();
  for (const PipelineStep& s : p.steps) {
    json j = json::object();
    switch (s.kind) {
      case PipelineStep::Kind::Load:
        j["load"] = s.path;
        if (!s.name.empty()) j["as"] = s.name;
        break;
      case PipelineStep::Kind::Save:
        j["save"] = s.path;
        if (!s.name.empty()) j["data"] = s.name;
        if (json o = writeOptionsJson(s.writeOptions); !o.empty()) j["options"] = o;
        break;
      case PipelineStep::Kind::Run: {
        j["run"] = s.stage;
        if (!s.inputs.empty()) j["inputs"] = s.inputs;
        json params = json::object();
        for (const auto& [k, v] : s.params) params[k] = toJson(v);
        j["params"] = params;
        if (!s.outputs.empty()) j["outputs"] = s.outputs;
        break;
      }
    }
    steps.push_back(j);
  }
  return json{{"bimesh_pipeline", 1}, {"steps", steps}}.dump(2) + "\n";
}

PipelineResult runPipeline(const Pipeline& pipeline, const StageRegistry& registry, const std::filesystem::path& baseDir,
                           ProgressSink& sink, const PipelineObserver& observer) {
  PipelineResult result;
  std::map<std::string, Data> data;
  std::string current;
  const std::size_t n = pipeline.steps.size();
  const Progress whole(sink);
  auto resolve = [&](const std::string& path) {
    const std::filesystem::path p(path);
    return p.is_absolute() ? p : baseDir / p;
  };
  auto names = [&]() {
    std::string out;
    for (const auto& [k, v] : data) out += (out.empty() ? "" : ", ") + k;
    return out.empty() ? std::string("none yet") : out;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const PipelineStep& step = pipeline.steps[i];
    PipelineStepResult sr;
    sr.index = i;
    sr.kind = step.kind;
    sr.what = step.kind == PipelineStep::Kind::Run ? "run " + step.stage
              : step.kind == PipelineStep::Kind::Load ? "load " + step.path : "save " + step.path;
    if (observer.stepStarted) observer.stepStarted(i, n, sr.what);
    const Progress range = whole.subRange(double(i) / double(n), double(i + 1) / double(n));
    const auto start = std::chrono::steady_clock::now();
    auto fail = [&](RunStatus status, const std::string& why) {
      result.status = status;
      result.error = "step " + std::to_string(i + 1) + " (" + sr.what + "): " + why;
      sr.result.status = status;
      sr.result.error = why;
      result.steps.push_back(sr);
      if (observer.stepFinished) observer.stepFinished(sr);
      return result;
    };
    if (range.cancelled()) return fail(RunStatus::Cancelled, "cancelled");
    try {
      if (step.kind == PipelineStep::Kind::Load) {
        range.report(0.0, "reading " + step.path);
        ReadResult r = readFile(resolve(step.path));
        const std::string name = step.name.empty() ? std::filesystem::path(step.path).stem().string() : step.name;
        data[name] = r.data;
        current = name;
        sr.warnings = std::move(r.warnings);
        sr.result.status = RunStatus::Ok;
      } else if (step.kind == PipelineStep::Kind::Save) {
        const std::string name = step.name.empty() ? current : step.name;
        auto it = data.find(name);
        if (it == data.end()) return fail(RunStatus::InvalidParameters, "no data named '" + name + "' (there is: " + names() + ")");
        range.report(0.0, "writing " + step.path);
        writeFile(resolve(step.path), it->second, step.writeOptions);
        sr.result.status = RunStatus::Ok;
      } else {
        StagePtr stage = registry.find(step.stage);
        if (!stage) return fail(RunStatus::InvalidParameters, "unknown stage '" + step.stage + "'");
        const StageInfo& info = stage->info();
        for (const auto& [role, name] : step.inputs)
          if (!info.findInput(role)) return fail(RunStatus::InvalidParameters, "the stage has no input '" + role + "'");
        StageInputs inputs;
        for (std::size_t k = 0; k < info.inputs.size(); ++k) {
          const PortSpec& port = info.inputs[k];
          std::string name;
          if (auto it = step.inputs.find(port.role); it != step.inputs.end()) name = it->second;
          else if (k == 0) name = current;
          if (name.empty()) continue;
          auto it = data.find(name);
          if (it == data.end()) return fail(RunStatus::InvalidParameters, "no data named '" + name + "' (there is: " + names() + ")");
          inputs.add(port.role, it->second, "@" + name);
        }
        ParamInput params;
        for (const auto& [k, v] : step.params) params[k] = v;
        sr.result = runStage(*stage, inputs, params, range);
        if (!sr.result.ok()) return fail(sr.result.status, sr.result.error);
        for (std::size_t k = 0; k < sr.result.output.data.size(); ++k) {
          const auto& [role, d] = sr.result.output.data[k];
          auto it = step.outputs.find(role);
          const std::string name = it != step.outputs.end() ? it->second : role;
          data[name] = d;
          if (k == 0) current = name;
        }
      }
    } catch (const Error& e) {
      const RunStatus status = e.kind() == Error::Kind::Usage ? RunStatus::InvalidParameters
                               : e.kind() == Error::Kind::Input ? RunStatus::BadInput
                               : e.kind() == Error::Kind::Cancelled ? RunStatus::Cancelled : RunStatus::Failed;
      return fail(status, e.what());
    } catch (const std::exception& e) {
      return fail(RunStatus::Failed, e.what());
    }
    sr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    range.report(1.0);
    result.steps.push_back(sr);
    if (observer.stepFinished) observer.stepFinished(result.steps.back());
  }
  return result;
}

}  // namespace bimesh
