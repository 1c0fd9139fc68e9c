#include <bimesh/core/Error.h>
#include <bimesh/stage/Json.h>

#include <cmath>

namespace bimesh {

using nlohmann::json;

namespace {
// NaN and infinities have no JSON form; null says "not a number" honestly.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
}  // namespace

json toJson(const ParamValue& value) {
  return std::visit(
      [](const auto& v) -> json {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Length>) {
          if (v.relative) return formatParamValue(ParamValue(v));
          return number(v.value);
        } else if constexpr (std::is_same_v<T, double>) {
          return number(v);
        } else {
          return json(v);
        }
      },
      value);
}

ParamValue paramValueFromJson(const json& value, const std::string& key) {
  if (value.is_boolean()) return value.get<bool>();
  if (value.is_number_integer()) return value.get<std::int64_t>();
  if (value.is_number_unsigned()) return std::int64_t(value.get<std::uint64_t>());
  if (value.is_number_float()) return value.get<double>();
  if (value.is_string()) return value.get<std::string>();
  throw ParamError("parameter '" + key + "': a value must be true/false, a number or a string, not " + value.dump());
}

json toJson(const ParamSpec& spec) {
  json j{{"key", spec.key}, {"label", spec.label}, {"help", spec.help}, {"type", toString(spec.type)},
         {"default", toJson(spec.defaultValue)}, {"advanced", spec.advanced}};
  if (spec.min) j["min"] = *spec.min;
  if (spec.max) j["max"] = *spec.max;
  if (!spec.unit.empty()) j["unit"] = spec.unit;
  if (spec.type == ParamType::Length) j["relative_to"] = "bounding-box diagonal of the first input (write 1.5%)";
  if (!spec.choices.empty()) {
    json choices = json::array();
    for (const Choice& c : spec.choices) choices.push_back({{"value", c.value}, {"label", c.label}, {"help", c.help}});
    j["choices"] = choices;
  }
  return j;
}

json toJson(const PortSpec& port) {
  return {{"role", port.role}, {"kinds", describeKinds(port.kinds)}, {"label", port.label}, {"help", port.help},
          {"optional", port.optional}};
}

json toJson(const StageInfo& info) {
  json inputs = json::array(), outputs = json::array(), params = json::array();
  for (const auto& p : info.inputs) inputs.push_back(toJson(p));
  for (const auto& p : info.outputs) outputs.push_back(toJson(p));
  for (const auto& p : info.params) params.push_back(toJson(p));
  return {{"id", info.id}, {"version", info.version}, {"title", info.title}, {"category", info.category},
          {"help", info.help}, {"inputs", inputs}, {"outputs", outputs}, {"params", params}};
}

json toJson(const Metrics& metrics) {
  json root = json::object();
  for (const Metric& m : metrics.items()) {
    json* node = &root;
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = m.key.find('.', start);
      const std::string part = m.key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (dot == std::string::npos) {
        (*node)[part] = std::visit(
            [](const auto& v) -> json {
              using T = std::decay_t<decltype(v)>;
              if constexpr (std::is_same_v<T, double>) return number(v);
              else if constexpr (std::is_same_v<T, std::vector<double>>) {
                json a = json::array();
                for (double x : v) a.push_back(number(x));
                return a;
              } else return json(v);
            },
            m.value);
        break;
      }
      json& child = (*node)[part];
      if (!child.is_object()) child = json::object();
      node = &child;
      start = dot + 1;
    }
  }
  return root;
}

json toJson(const ParamSet& params) {
  json j = json::object();
  for (const auto& [key, value] : params.values()) j[key] = toJson(value);
  return j;
}

json toJson(const std::vector<LogEntry>& log) {
  json a = json::array();
  for (const LogEntry& e : log) a.push_back({{"level", e.level == LogEntry::Level::Warning ? "warning" : "info"}, {"text", e.text}});
  return a;
}

json runReport(const StageInfo& info, const ParamInput& given, const StageResult& result, const RunTimings& timings) {
  json givenJson = json::object();
  for (const auto& [key, value] : given) {
    if (auto text = std::get_if<std::string>(&value)) givenJson[key] = *text;
    else givenJson[key] = toJson(std::get<ParamValue>(value));
  }
  json j{{"stage", info.id},
         {"stage_version", info.version},
         {"status", toString(result.status)},
         {"params_given", givenJson},
         {"params", toJson(result.params)},
         {"metrics", toJson(result.output.metrics)},
         {"log", toJson(result.output.log)},
         {"timings", {{"read", timings.read}, {"run", result.seconds}, {"write", timings.write},
                      {"total", timings.read + result.seconds + timings.write}}}};
  if (!result.ok()) j["error"] = result.error;
  return j;
}

}  // namespace bimesh
