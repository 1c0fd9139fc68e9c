#include <bimesh/core/Error.h>
#include <bimesh/stage/Param.h>

#include "util/Text.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bimesh {

const char* toString(ParamType type) {
  switch (type) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Real: return "real";
    case ParamType::Length: return "length";
    case ParamType::Choice: return "choice";
    case ParamType::String: return "string";
  }
  return "string";
}

ParamSpec ParamSpec::boolean(std::string key, std::string label, bool def) {
  ParamSpec s;
  s.key = std::move(key);
  s.label = std::move(label);
  s.type = ParamType::Bool;
  s.defaultValue = def;
  return s;
}

ParamSpec ParamSpec::integer(std::string key, std::string label, std::int64_t def, std::int64_t min,
                             std::int64_t max) {
  ParamSpec s;
  s.key = std::move(key);
  s.label = std::move(label);
  s.type = ParamType::Int;
  s.defaultValue = def;
  s.min = double(min);
  s.max = double(max);
  return s;
}

ParamSpec ParamSpec::real(std::string key, std::string label, double def, double min, double max) {
  ParamSpec s;
  s.key = std::move(key);
  s.label = std::move(label);
  s.type = ParamType::Real;
  s.defaultValue = def;
  s.min = min;
  s.max = max;
  return s;
}

ParamSpec ParamSpec::length(std::string key, std::string label, Length def, std::optional<double> min) {
  ParamSpec s;
  s.key = std::move(key);
  s.label = std::move(label);
  s.type = ParamType::Length;
  s.defaultValue = def;
  s.min = min;
  return s;
}

ParamSpec ParamSpec::choice(std::string key, std::string label, std::string def,
                            std::vector<Choice> choices) {
  ParamSpec s;
  s.key = std::move(key);
  s.label = std::move(label);
  s.type = ParamType::Choice;
  s.defaultValue = std::move(def);
  s.choices = std::move(choices);
  return s;
}

ParamSpec ParamSpec::string(std::string key, std::string label, std::string def) {
  ParamSpec s;
  s.key = std::move(key);
  s.label = std::move(label);
  s.type = ParamType::String;
  s.defaultValue = std::move(def);
  return s;
}

namespace {

[[noreturn]] void fail(const ParamSpec& spec, const std::string& what) {
  throw ParamError("parameter '" + spec.key + "': " + what);
}

std::string choiceList(const ParamSpec& spec) {
  std::string out;
  for (const Choice& c : spec.choices) {
    if (!out.empty()) out += ", ";
    out += c.value;
  }
  return out;
}

std::string rangeText(const ParamSpec& spec) {
  std::ostringstream os;
  if (spec.min && spec.max) os << "between " << *spec.min << " and " << *spec.max;
  else if (spec.min) os << "at least " << *spec.min;
  else if (spec.max) os << "at most " << *spec.max;
  return os.str();
}

void checkRange(const ParamSpec& spec, double v, const std::string& shown) {
  if ((spec.min && v < *spec.min) || (spec.max && v > *spec.max))
    fail(spec, "must be " + rangeText(spec) + (spec.unit.empty() ? "" : " " + spec.unit) +
                   ", got " + shown);
}

// Brings a value of a compatible type to the spec's type (an integer for a real, a plain number
// for a length...).
ParamValue coerce(const ParamSpec& spec, const ParamValue& v) {
  switch (spec.type) {
    case ParamType::Bool:
      if (auto b = std::get_if<bool>(&v)) return *b;
      if (auto i = std::get_if<std::int64_t>(&v); i && (*i == 0 || *i == 1)) return *i == 1;
      break;
    case ParamType::Int:
      if (auto i = std::get_if<std::int64_t>(&v)) return *i;
      if (auto d = std::get_if<double>(&v); d && std::isfinite(*d) && std::floor(*d) == *d &&
                                            std::abs(*d) < 9e15)
        return std::int64_t(*d);
      break;
    case ParamType::Real:
      if (auto d = std::get_if<double>(&v); d && std::isfinite(*d)) return *d;
      if (auto i = std::get_if<std::int64_t>(&v)) return double(*i);
      break;
    case ParamType::Length:
      if (auto l = std::get_if<Length>(&v); l && std::isfinite(l->value)) return *l;
      if (auto d = std::get_if<double>(&v); d && std::isfinite(*d)) return Length{*d, false};
      if (auto i = std::get_if<std::int64_t>(&v)) return Length{double(*i), false};
      break;
    case ParamType::Choice:
    case ParamType::String:
      if (auto s = std::get_if<std::string>(&v)) return *s;
      break;
  }
  fail(spec, std::string("expects a ") + toString(spec.type) + " value, got " + formatParamValue(v));
}

}  // namespace

ParamValue parseParamValue(const ParamSpec& spec, std::string_view textIn) {
  const std::string_view text = util::trim(textIn);
  switch (spec.type) {
    case ParamType::Bool: {
      const std::string t = util::lower(text);
      if (t == "true" || t == "1" || t == "yes" || t == "on") return true;
      if (t == "false" || t == "0" || t == "no" || t == "off") return false;
      fail(spec, "expects true or false, got '" + std::string(text) + "'");
    }
    case ParamType::Int: {
      std::int64_t v;
      if (!util::parseInt(text, v)) fail(spec, "expects an integer, got '" + std::string(text) + "'");
      return v;
    }
    case ParamType::Real: {
      double v;
      if (!util::parseDouble(text, v) || !std::isfinite(v))
        fail(spec, "expects a number, got '" + std::string(text) + "'");
      return v;
    }
    case ParamType::Length: {
      const bool percent = !text.empty() && text.back() == '%';
      double v;
      if (!util::parseDouble(percent ? text.substr(0, text.size() - 1) : text, v) || !std::isfinite(v))
        fail(spec, "expects a length such as 0.5 or 1.5% (of the bounding-box diagonal), got '" +
                       std::string(text) + "'");
      return Length{percent ? v / 100.0 : v, percent};
    }
    case ParamType::Choice: {
      for (const Choice& c : spec.choices)
        if (c.value == text) return c.value;
      fail(spec, "expects one of " + choiceList(spec) + ", got '" + std::string(text) + "'");
    }
    case ParamType::String: return std::string(text);
  }
  fail(spec, "unknown type");
}

std::string formatParamValue(const ParamValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t>) return std::to_string(v);
        else if constexpr (std::is_same_v<T, double>) return util::formatDouble(v);
        else if constexpr (std::is_same_v<T, std::string>) return v;
        else return v.relative ? util::formatDouble(v.value * 100.0) + "%" : util::formatDouble(v.value);
      },
      value);
}

namespace {
const ParamValue& lookup(const std::map<std::string, ParamValue, std::less<>>& values, std::string_view key) {
  auto it = values.find(key);
  if (it == values.end()) throw ParamError("parameter '" + std::string(key) + "' is not declared");
  return it->second;
}
template <class T>
const T& typed(const std::map<std::string, ParamValue, std::less<>>& values, std::string_view key,
               const char* type) {
  const ParamValue& v = lookup(values, key);
  if (auto p = std::get_if<T>(&v)) return *p;
  throw ParamError("parameter '" + std::string(key) + "' is not a " + type);
}
}  // namespace

bool ParamSet::getBool(std::string_view key) const { return typed<bool>(values_, key, "bool"); }
std::int64_t ParamSet::getInt(std::string_view key) const {
  return typed<std::int64_t>(values_, key, "int");
}
double ParamSet::getReal(std::string_view key) const {
  const ParamValue& v = lookup(values_, key);
  if (auto d = std::get_if<double>(&v)) return *d;
  if (auto i = std::get_if<std::int64_t>(&v)) return double(*i);
  throw ParamError("parameter '" + std::string(key) + "' is not a number");
}
double ParamSet::getLength(std::string_view key) const {
  return typed<Length>(values_, key, "length").value;
}
const std::string& ParamSet::getString(std::string_view key) const {
  return typed<std::string>(values_, key, "string");
}
const ParamValue& ParamSet::get(std::string_view key) const { return lookup(values_, key); }
bool ParamSet::has(std::string_view key) const { return values_.find(key) != values_.end(); }

ParamSet resolveParams(const std::vector<ParamSpec>& specs, const ParamInput& given, double diagonal,
                       const std::string& stageId) {
  for (const auto& [key, value] : given) {
    const bool known =
        std::any_of(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.key == key; });
    if (known) continue;
    std::string msg = "stage " + stageId + " has no parameter '" + key + "'";
    std::vector<std::string> keys;
    for (const ParamSpec& s : specs) keys.push_back(s.key);
    if (auto close = util::closestMatch(key, keys)) msg += "; did you mean '" + *close + "'?";
    if (keys.empty()) msg += " (it takes none)";
    else msg += " (it takes: " + util::join(keys, ", ") + ")";
    throw ParamError(msg);
  }
  ParamSet set;
  for (const ParamSpec& spec : specs) {
    ParamValue value = spec.defaultValue;
    if (auto it = given.find(spec.key); it != given.end()) {
      if (auto text = std::get_if<std::string>(&it->second)) value = parseParamValue(spec, *text);
      else value = std::get<ParamValue>(it->second);
      // A string for a non-text parameter is its text form ("1.5%" from a pipeline file).
      if (auto s = std::get_if<std::string>(&value); s && spec.type != ParamType::String && spec.type != ParamType::Choice)
        value = parseParamValue(spec, *s);
    }
    value = coerce(spec, value);
    switch (spec.type) {
      case ParamType::Int: checkRange(spec, double(std::get<std::int64_t>(value)), formatParamValue(value)); break;
      case ParamType::Real: checkRange(spec, std::get<double>(value), formatParamValue(value)); break;
      case ParamType::Length: {
        Length len = std::get<Length>(value);
        const double absolute = len.relative ? len.value * diagonal : len.value;
        checkRange(spec, absolute,
                   len.relative ? formatParamValue(value) + " = " + util::formatDouble(absolute)
                                : formatParamValue(value));
        value = Length{absolute, false};
        break;
      }
      case ParamType::Choice: {
        const auto& s = std::get<std::string>(value);
        if (std::none_of(spec.choices.begin(), spec.choices.end(),
                         [&](const Choice& c) { return c.value == s; }))
          fail(spec, "expects one of " + choiceList(spec) + ", got '" + s + "'");
        break;
      }
      default: break;
    }
    set.set(spec.key, std::move(value));
  }
  return set;
}

}  // namespace bimesh
