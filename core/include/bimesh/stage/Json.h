#pragma once
// JSON forms of the stage contract: stage descriptions (`bimesh stages --json`), metrics (dotted
// keys nested), parameters and run reports. Needs nlohmann_json.

#include <bimesh/stage/Runner.h>
#include <bimesh/stage/Stage.h>

#include <nlohmann/json.hpp>

namespace bimesh {

nlohmann::json toJson(const ParamValue& value);
// A JSON value as a parameter value (bool, integer, real or string text); throws ParamError.
ParamValue paramValueFromJson(const nlohmann::json& value, const std::string& key);

nlohmann::json toJson(const ParamSpec& spec);
nlohmann::json toJson(const PortSpec& port);
nlohmann::json toJson(const StageInfo& info);
// Metrics with dotted keys nested into objects: "tets.min_dihedral" -> {"tets": {"min_dihedral": ..}}.
nlohmann::json toJson(const Metrics& metrics);
nlohmann::json toJson(const ParamSet& params);
nlohmann::json toJson(const std::vector<LogEntry>& log);

// The report of one run: stage id and version, parameters given and used, metrics, log, status
// and timings (seconds).
struct RunTimings {
  double read = 0, run = 0, write = 0;
};
nlohmann::json runReport(const StageInfo& info, const ParamInput& given, const StageResult& result,
                         const RunTimings& timings);

}  // namespace bimesh
