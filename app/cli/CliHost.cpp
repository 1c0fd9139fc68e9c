#include "CliHost.h"

#include "ProgressBar.h"

#include <bimesh/core/Error.h>
#include <bimesh/edit/FaceList.h>
#include <bimesh/io/MeshIO.h>
#include <bimesh/stage/Json.h>
#include <bimesh/stage/Runner.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace bimesh;
using nlohmann::json;

namespace {

constexpr int kOk = 0, kUsage = 2, kBadInput = 3, kFailed = 4;

int report(const Error& e) {
  std::cerr << "bimesh: " << e.what() << "\n";
  return exitCodeFor(e.kind());
}

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// "role=path" when the part before '=' is one of the roles; otherwise a plain path.
std::pair<std::string, std::string> splitRole(const std::string& item, const std::vector<PortSpec>& ports) {
  const auto eq = item.find('=');
  if (eq != std::string::npos) {
    const std::string role = item.substr(0, eq);
    for (const PortSpec& p : ports)
      if (p.role == role) return {role, item.substr(eq + 1)};
  }
  return {std::string(), item};
}

void writeTextAtomically(const std::string& path, const std::string& text) { writeFileAtomically(path, text); }

std::string formatNumber(double v) {
  char buf[64];
  if (std::abs(v) >= 1e6 || (std::abs(v) < 1e-3 && v != 0)) std::snprintf(buf, sizeof buf, "%.6g", v);
  else std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void printMetric(const std::string& key, const MetricValue& value) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) std::cout << "  " << key << ": " << (v ? "yes" : "no") << "\n";
        else if constexpr (std::is_same_v<T, std::int64_t>) std::cout << "  " << key << ": " << v << "\n";
        else if constexpr (std::is_same_v<T, double>) std::cout << "  " << key << ": " << formatNumber(v) << "\n";
        else if constexpr (std::is_same_v<T, std::string>) std::cout << "  " << key << ": " << v << "\n";
        else std::cout << "  " << key << ": [" << v.size() << " values]\n";
      },
      value);
}

void printHistogram(const char* title, const MetricValue* value) {
  auto counts = value ? std::get_if<std::vector<std::int64_t>>(value) : nullptr;
  if (!counts || counts->empty()) return;
  std::int64_t most = 1;
  for (auto c : *counts) most = std::max(most, c);
  std::cout << title << "\n";
  const int width = int(180 / counts->size());
  for (std::size_t i = 0; i < counts->size(); ++i) {
    const int bar = int(std::lround(40.0 * double((*counts)[i]) / double(most)));
    std::printf("  %3d-%3d° %-40s %lld\n", int(i) * width, int(i + 1) * width, std::string(bar, '#').c_str(),
                static_cast<long long>((*counts)[i]));
  }
}

// The few numbers that say how a step went: sizes and extreme angles.
void printHeadline(const Metrics& m, double seconds) {
  std::string line;
  auto add = [&](const char* label, const char* key, bool integer) {
    if (!m.find(key)) return;
    char buf[96];
    if (integer) std::snprintf(buf, sizeof buf, "%s %lld", label, static_cast<long long>(m.number(key)));
    else std::snprintf(buf, sizeof buf, "%s %.2f°", label, m.number(key));
    line += (line.empty() ? "" : ", ") + std::string(buf);
  };
  add("tets", "after.tets.count", true);
  add("min dihedral", "after.tets.min_dihedral", false);
  add("max dihedral", "after.tets.max_dihedral", false);
  add("tets", "tets.count", true);
  add("min dihedral", "tets.min_dihedral", false);
  add("max dihedral", "tets.max_dihedral", false);
  add("triangles", "surface.triangles", true);
  add("min angle", "surface.min_angle", false);
  add("max angle", "surface.max_angle", false);
  std::printf("    %s (%.1f s)\n", line.c_str(), seconds);
  std::fflush(stdout);
}

void printLog(const std::vector<LogEntry>& log) {
  for (const LogEntry& e : log) std::cerr << (e.level == LogEntry::Level::Warning ? "warning: " : "") << e.text << "\n";
}

}  // namespace

WriteOptions parseWriteOptions(const std::vector<std::string>& items) {
  WriteOptions o;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
    if (key == "encoding" && (value == "binary" || value == "text" || value == "default")) {
      o.encoding = value == "binary" ? WriteOptions::Encoding::Binary
                   : value == "text" ? WriteOptions::Encoding::Text : WriteOptions::Encoding::Default;
    } else if (key == "msh_version" && (value == "2.2" || value == "4.1")) {
      o.mshVersion = value;
    } else {
      throw ParamError("unknown write option '" + item + "' (encoding=binary|text, msh_version=2.2|4.1)");
    }
  }
  return o;
}

CliHost::CliHost() : plugins_(registry_) { plugins_.loadDefault(); }

void CliHost::warnAboutPlugins() const {
  for (const PluginRecord& r : plugins_.failures())
    std::cerr << "warning: plugin " << r.file << " was not loaded: " << r.error << "\n";
  if (registry_.empty()) {
    std::cerr << "warning: no stage plugins were found (searched:";
    for (const std::string& p : PluginManager::defaultSearchPath()) std::cerr << " " << p;
    std::cerr << "; set BIMESH_PLUGIN_PATH)\n";
  }
}

int CliHost::version() const {
  std::cout << "bimesh " << BIMESH_VERSION << " (stage API " << kStageApiVersion << ")\n";
  return kOk;
}

int CliHost::listStages(bool asJson) const {
  warnAboutPlugins();
  if (asJson) {
    json stages = json::array();
    for (const StagePtr& s : registry_.stages()) {
      json j = toJson(s->info());
      j["plugin"] = registry_.provider(s->info().id);
      stages.push_back(j);
    }
    std::cout << json{{"api", kStageApiVersion}, {"stages", stages}}.dump(2) << "\n";
    return kOk;
  }
  for (const StagePtr& s : registry_.stages()) {
    const StageInfo& i = s->info();
    std::cout << i.id << "  " << i.title << " (" << i.version << ")\n";
    std::cout << "    " << i.help << "\n";
    for (const PortSpec& p : i.inputs)
      std::cout << "    input  " << p.role << ": " << describeKinds(p.kinds) << (p.optional ? " (optional)" : "") << "\n";
    for (const PortSpec& p : i.outputs) std::cout << "    output " << p.role << ": " << describeKinds(p.kinds) << "\n";
    for (const ParamSpec& p : i.params) {
      std::cout << "    -p " << p.key << "=" << formatParamValue(p.defaultValue) << "  (" << toString(p.type);
      if (p.min || p.max)
        std::cout << ", " << (p.min ? formatNumber(*p.min) : "") << ".." << (p.max ? formatNumber(*p.max) : "");
      if (!p.choices.empty()) {
        std::cout << ":";
        for (const Choice& c : p.choices) std::cout << " " << c.value;
      }
      if (!p.unit.empty()) std::cout << ", " << p.unit;
      if (p.type == ParamType::Length) std::cout << ", or N% of the diagonal";
      std::cout << (p.advanced ? ", advanced" : "") << ")  " << p.help << "\n";
    }
    std::cout << "\n";
  }
  return kOk;
}

int CliHost::listPlugins(bool asJson) const {
  if (asJson) {
    json a = json::array();
    for (const PluginRecord& r : plugins_.plugins())
      a.push_back({{"file", r.file}, {"id", r.id}, {"name", r.name}, {"version", r.version}, {"api", r.api},
                   {"loaded", r.loaded}, {"error", r.error}, {"stages", r.stages}});
    std::cout << json{{"api", kStageApiVersion}, {"plugins", a}}.dump(2) << "\n";
    return kOk;
  }
  for (const PluginRecord& r : plugins_.plugins()) {
    std::cout << (r.loaded ? "loaded  " : "FAILED  ") << r.id << " " << r.version << " (API " << r.api << ")  " << r.file << "\n";
    if (!r.error.empty()) std::cout << "        " << r.error << "\n";
  }
  return kOk;
}

int CliHost::listFormats(bool asJson) const {
  json a = json::array();
  for (const FormatInfo& f : fileFormats()) {
    if (asJson) a.push_back({{"name", f.name}, {"extensions", f.extensions}, {"reads", describeKinds(f.reads)},
                             {"writes", describeKinds(f.writes)}});
    else {
      std::cout << f.name << ":";
      for (const auto& e : f.extensions) std::cout << " " << e;
      std::cout << "  reads " << describeKinds(f.reads) << ", writes " << describeKinds(f.writes) << "\n";
    }
  }
  if (asJson) std::cout << a.dump(2) << "\n";
  return kOk;
}

int CliHost::run(const RunRequest& req) {
  StagePtr stage;
  ParamInput params;
  std::vector<std::pair<std::string, std::string>> outputs;  // role, path
  try {
    if (registry_.empty()) warnAboutPlugins();
    stage = registry_.require(req.stage);
    const StageInfo& info = stage->info();
    for (const std::string& p : req.params) {
      const auto eq = p.find('=');
      if (eq == std::string::npos || eq == 0) throw ParamError("-p expects key=value, got '" + p + "'");
      params[p.substr(0, eq)] = p.substr(eq + 1);
    }
    // Fail on a wrong output before running a long stage.
    std::size_t next = 0;
    for (const std::string& o : req.outputs) {
      auto [role, path] = splitRole(o, info.outputs);
      if (role.empty()) {
        if (next >= info.outputs.size())
          throw ParamError(info.outputs.empty() ? "stage " + info.id + " produces no output file"
                                                : "more -o files than stage " + info.id + " has outputs");
        role = info.outputs[next++].role;
      }
      if (!formatForPath(path)) throw ParamError(path + ": unknown output file type '" + std::filesystem::path(path).extension().string() + "'");
      for (const PortSpec& port : info.outputs) {
        if (port.role != role) continue;
        bool any = false;
        for (DataKind k : {DataKind::Surface, DataKind::TetMesh, DataKind::Image, DataKind::Molecule})
          if (accepts(port.kinds, k) && canWrite(path, k)) any = true;
        if (!any) throw ParamError(path + ": the " + formatForPath(path)->name + " format cannot hold output '" + role + "' (" + describeKinds(port.kinds) + ")");
      }
      outputs.emplace_back(role, path);
    }
  } catch (const Error& e) {
    return report(e);
  }

  const StageInfo& info = stage->info();
  StageInputs inputs;
  RunTimings timings;
  const auto readStart = std::chrono::steady_clock::now();
  try {
    std::size_t next = 0;
    for (const std::string& i : req.inputs) {
      auto [role, path] = splitRole(i, info.inputs);
      if (role.empty()) {
        if (next >= info.inputs.size()) throw ParamError("more -i files than stage " + info.id + " has inputs");
        role = info.inputs[next++].role;
      }
      const auto port = std::find_if(info.inputs.begin(), info.inputs.end(), [&](const PortSpec& p) { return p.role == role; });
      if (port != info.inputs.end() && port->kinds == kinds(DataKind::Selection)) {
        // A face selection: a list of face ids (numbers and ranges, or JSON), whatever the extension.
        auto selection = std::make_shared<FaceSelection>();
        selection->faces = readFaceList(path);
        inputs.add(role, Data(std::shared_ptr<const FaceSelection>(std::move(selection))), path);
        continue;
      }
      ReadResult r = readFile(path);
      for (const std::string& w : r.warnings) std::cerr << "warning: " << path << ": " << w << "\n";
      inputs.add(role, r.data, path);
    }
  } catch (const Error& e) {
    return report(e);
  }
  timings.read = secondsSince(readStart);

  StageResult result;
  {
    TerminalProgress bar(sink_, !req.quiet);
    result = runStage(*stage, inputs, params, sink_);
  }
  if (!result.ok()) {
    std::cerr << "bimesh: " << info.id << ": " << result.error << "\n";
    if (!req.reportPath.empty()) {
      try {
        writeTextAtomically(req.reportPath, runReport(info, params, result, timings).dump(2) + "\n");
      } catch (const std::exception&) {
      }
    }
    return exitCodeFor(result.status);
  }
  printLog(result.output.log);

  const auto writeStart = std::chrono::steady_clock::now();
  try {
    for (const auto& [role, path] : outputs) {
      const Data* d = result.output.find(role);
      if (!d) throw StageFailure("stage " + info.id + " produced no output '" + role + "'");
      writeFile(path, *d, req.writeOptions);
    }
  } catch (const Error& e) {
    return report(e);
  }
  timings.write = secondsSince(writeStart);
  if (outputs.empty() && !info.outputs.empty() && !req.quiet)
    std::cerr << "note: no -o given, so the result of " << info.id << " was not saved\n";

  const json rep = runReport(info, params, result, timings);
  if (!req.reportPath.empty()) {
    try {
      writeTextAtomically(req.reportPath, rep.dump(2) + "\n");
    } catch (const Error& e) {
      return report(e);
    }
  }
  if (req.json) {
    std::cout << rep.dump(2) << "\n";
  } else if (!req.quiet) {
    std::cout << info.id << ": done in " << formatNumber(result.seconds) << " s\n";
    for (const Metric& m : result.output.metrics.items()) printMetric(m.key, m.value);
    for (const auto& [role, path] : outputs) std::cout << "  wrote " << role << " to " << path << "\n";
  }
  return kOk;
}

int CliHost::quality(const std::string& path, bool asJson, bool histograms) {
  StagePtr stage;
  ReadResult input;
  try {
    stage = registry_.require("mesh.quality");
    input = readFile(path);
  } catch (const Error& e) {
    warnAboutPlugins();
    return report(e);
  }
  StageInputs inputs;
  inputs.add("mesh", input.data, path);
  ParamInput params;
  params["histograms"] = ParamValue(histograms);
  StageResult result;
  {
    TerminalProgress bar(sink_, !asJson);
    result = runStage(*stage, inputs, params, sink_);
  }
  if (!result.ok()) {
    std::cerr << "bimesh: " << path << ": " << result.error << "\n";
    return exitCodeFor(result.status);
  }
  const Metrics& m = result.output.metrics;
  if (asJson) {
    json j = json{{"file", std::filesystem::path(path).filename().string()}, {"format", input.format}};
    j.update(toJson(m));
    j["warnings"] = input.warnings;
    std::cout << j.dump(2) << "\n";
    return kOk;
  }
  for (const std::string& w : input.warnings) std::cerr << "warning: " << path << ": " << w << "\n";
  std::cout << path << " (" << input.format << ")\n";
  std::cout << "  vertices: " << std::int64_t(m.number("vertices")) << "\n";
  if (m.find("tets.count")) {
    std::printf("  tetrahedra: %lld, volume %s\n", static_cast<long long>(m.number("tets.count")),
                formatNumber(m.number("tets.volume")).c_str());
    std::printf("  dihedral angles: min %.3f°, max %.3f°, 1st percentile of tet minimum %.3f°\n",
                m.number("tets.min_dihedral"), m.number("tets.max_dihedral"), m.number("tets.p01_dihedral"));
    std::printf("  radius ratio: min %.4f, mean %.4f\n", m.number("tets.min_radius_ratio"), m.number("tets.mean_radius_ratio"));
    std::printf("  inverted: %lld, degenerate: %lld, faces shared by more than two tets: %lld\n",
                static_cast<long long>(m.number("tets.inverted")), static_cast<long long>(m.number("tets.degenerate")),
                static_cast<long long>(m.number("tets.faces_shared_by_more_than_2")));
  }
  const bool tet = m.find("tets.count") != nullptr;
  std::printf("  %s: %lld triangles, %s, %s, %lld component(s)", tet ? "boundary" : "surface",
              static_cast<long long>(m.number("surface.triangles")), m.number("surface.closed") ? "closed" : "open",
              m.number("surface.manifold") ? "manifold" : "NOT manifold", static_cast<long long>(m.number("surface.components")));
  if (m.find("surface.genus")) std::printf(", genus %lld", static_cast<long long>(m.number("surface.genus")));
  std::printf("\n  triangle angles: min %.3f°, max %.3f°; radius ratio min %.4f, mean %.4f\n", m.number("surface.min_angle"),
              m.number("surface.max_angle"), m.number("surface.min_radius_ratio"), m.number("surface.mean_radius_ratio"));
  std::printf("  area %s, enclosed volume %s, Euler characteristic %lld\n", formatNumber(m.number("surface.area")).c_str(),
              formatNumber(m.number("surface.volume")).c_str(), static_cast<long long>(m.number("surface.euler")));
  std::printf("  border edges %lld, non-manifold edges %lld, non-manifold vertices %lld, inconsistently oriented edges %lld\n",
              static_cast<long long>(m.number("surface.border_edges")), static_cast<long long>(m.number("surface.nonmanifold_edges")),
              static_cast<long long>(m.number("surface.nonmanifold_vertices")),
              static_cast<long long>(m.number("surface.inconsistent_edges")));
  if (histograms) {
    if (tet) printHistogram("dihedral angles:", m.find("tets.dihedral_hist_10deg"));
    printHistogram("triangle angles:", m.find("surface.angle_hist_10deg"));
  }
  return kOk;
}

int CliHost::convert(const std::string& in, const std::string& out, const WriteOptions& options, bool quiet) {
  try {
    StagePtr stage = registry_.require("mesh.convert");
    if (!formatForPath(out)) throw ParamError(out + ": unknown output file type");
    ReadResult input = readFile(in);
    for (const std::string& w : input.warnings) std::cerr << "warning: " << in << ": " << w << "\n";
    ParamInput params;
    // A tet mesh saved in a surface format: its surface is what the user can mean.
    if (input.data.kind() == DataKind::TetMesh && !canWrite(out, DataKind::TetMesh) && canWrite(out, DataKind::Surface)) {
      params["extract"] = ParamValue(std::string("surface"));
      if (!quiet) std::cerr << "note: " << out << " holds surfaces only; writing the surface of the tet mesh\n";
    }
    if (!canWrite(out, input.data.kind()) && params.empty())
      throw ParamError(out + ": the " + formatForPath(out)->name + " format cannot hold a " + toString(input.data.kind()));
    StageInputs inputs;
    inputs.add("mesh", input.data, in);
    StageResult result = runStage(*stage, inputs, params, sink_);
    if (!result.ok()) {
      std::cerr << "bimesh: " << result.error << "\n";
      return exitCodeFor(result.status);
    }
    writeFile(out, *result.output.find("mesh"), options);
    if (!quiet) std::cout << "wrote " << out << " (" << result.output.find("mesh")->summary() << ")\n";
  } catch (const Error& e) {
    return report(e);
  }
  return kOk;
}

int CliHost::pipeline(const std::string& path, const std::string& reportPath, bool quiet) {
  Pipeline p;
  try {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot be opened");
    std::stringstream ss;
    ss << in.rdbuf();
    p = parsePipeline(ss.str(), path);
  } catch (const Error& e) {
    return report(e);
  }
  const auto base = std::filesystem::absolute(path).parent_path();
  PipelineObserver observer;
  std::unique_ptr<TerminalProgress> bar;
  observer.stepStarted = [&](std::size_t i, std::size_t n, const std::string& what) {
    if (bar) bar->finish();
    if (!quiet) std::cout << "[" << i + 1 << "/" << n << "] " << what << std::endl;
  };
  observer.stepFinished = [&](const PipelineStepResult& s) {
    if (bar) bar->finish();
    for (const std::string& w : s.warnings) std::cerr << "warning: " << w << "\n";
    printLog(s.result.output.log);
    if (!quiet && s.kind == PipelineStep::Kind::Run && s.result.ok()) printHeadline(s.result.output.metrics, s.seconds);
  };
  bar = std::make_unique<TerminalProgress>(sink_, !quiet);
  PipelineResult result = runPipeline(p, registry_, base, sink_, observer);
  bar.reset();
  if (!reportPath.empty()) {
    json steps = json::array();
    for (const PipelineStepResult& s : result.steps) {
      json j{{"step", s.index + 1}, {"what", s.what}, {"status", toString(s.result.status)}, {"seconds", s.seconds}};
      if (s.kind == PipelineStep::Kind::Run) {
        j["params"] = toJson(s.result.params);
        j["metrics"] = toJson(s.result.output.metrics);
        j["log"] = toJson(s.result.output.log);
      }
      if (!s.warnings.empty()) j["warnings"] = s.warnings;
      if (!s.result.error.empty()) j["error"] = s.result.error;
      steps.push_back(j);
    }
    json rep{{"pipeline", path}, {"status", toString(result.status)}, {"steps", steps}};
    if (!result.ok()) rep["error"] = result.error;
    try {
      writeTextAtomically(reportPath, rep.dump(2) + "\n");
    } catch (const Error& e) {
      return report(e);
    }
  }
  if (!result.ok()) {
    std::cerr << "bimesh: " << path << ": " << result.error << "\n";
    return exitCodeFor(result.status);
  }
  if (!quiet) std::cout << "pipeline " << path << ": " << result.steps.size() << " steps done\n";
  return kOk;
}
