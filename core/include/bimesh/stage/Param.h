#pragma once
// Declared stage parameters: what a stage takes, described once and turned into the GUI form,
// the command line (-p key=value), recorded pipelines and the documentation.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace bimesh {

// A length either in the input's own units or as a fraction of the bounding-box diagonal of the
// stage's first input. Relative lengths keep recorded pipelines portable across inputs; they
// are resolved to absolute values when the stage runs. Text form: "0.5" or "1.5%".
struct Length {
  double value = 0.0;
  bool relative = false;  // value is a fraction of the diagonal
  bool operator==(const Length&) const = default;
};

using ParamValue = std::variant<bool, std::int64_t, double, std::string, Length>;

enum class ParamType { Bool, Int, Real, Length, Choice, String };
const char* toString(ParamType type);

struct Choice {
  std::string value;  // stable, used on the command line and in pipelines
  std::string label;  // shown to users (translatable)
  std::string help;
};

struct ParamSpec {
  std::string key;    // stable, lowercase with underscores
  std::string label;  // shown to users (translatable)
  std::string help;
  ParamType type = ParamType::Real;
  ParamValue defaultValue = 0.0;
  std::optional<double> min, max;  // inclusive bounds for Int, Real, Length (absolute values)
  std::vector<Choice> choices;     // for Choice
  std::string unit;                // shown after the value: "°", "cells", "iterations"...
  bool advanced = false;           // hidden behind "Advanced" in forms

  // Builders, so that a stage declares a parameter in one expression.
  static ParamSpec boolean(std::string key, std::string label, bool def);
  static ParamSpec integer(std::string key, std::string label, std::int64_t def, std::int64_t min,
                           std::int64_t max);
  static ParamSpec real(std::string key, std::string label, double def, double min, double max);
  static ParamSpec length(std::string key, std::string label, Length def,
                          std::optional<double> min = 0.0);
  static ParamSpec choice(std::string key, std::string label, std::string def,
                          std::vector<Choice> choices);
  static ParamSpec string(std::string key, std::string label, std::string def);
  ParamSpec& withHelp(std::string text) { help = std::move(text); return *this; }
  ParamSpec& withUnit(std::string text) { unit = std::move(text); return *this; }
  ParamSpec& asAdvanced() { advanced = true; return *this; }
};

// Parses the text form of a value for `spec` ("true", "12", "0.5", "1.5%", a choice value).
// Throws ParamError naming the parameter.
ParamValue parseParamValue(const ParamSpec& spec, std::string_view text);
// The text form that parseParamValue reads back to the same value.
std::string formatParamValue(const ParamValue& value);

// The values of one run: every declared parameter, defaults filled in, lengths absolute.
class ParamSet {
public:
  ParamSet() = default;

  bool getBool(std::string_view key) const;
  std::int64_t getInt(std::string_view key) const;
  double getReal(std::string_view key) const;  // Real or Int
  double getLength(std::string_view key) const;  // absolute, after resolution
  const std::string& getString(std::string_view key) const;  // String or Choice
  const ParamValue& get(std::string_view key) const;
  bool has(std::string_view key) const;

  void set(std::string key, ParamValue value) { values_[std::move(key)] = std::move(value); }
  const std::map<std::string, ParamValue, std::less<>>& values() const { return values_; }

private:
  std::map<std::string, ParamValue, std::less<>> values_;
};

// Given values by key: parsed values, or texts still to parse against the spec.
using ParamInput = std::map<std::string, std::variant<ParamValue, std::string>, std::less<>>;

// Checks every given key against `specs` (unknown keys, wrong types, out-of-range values throw
// ParamError naming the key and what is allowed), fills in defaults and resolves relative
// lengths against `diagonal`.
ParamSet resolveParams(const std::vector<ParamSpec>& specs, const ParamInput& given,
                       double diagonal, const std::string& stageId);

}  // namespace bimesh
