#include <bimesh/core/Error.h>
#include <bimesh/stage/Stage.h>

namespace bimesh {

const ParamSpec* StageInfo::findParam(std::string_view key) const {
  for (const ParamSpec& p : params)
    if (p.key == key) return &p;
  return nullptr;
}

const PortSpec* StageInfo::findInput(std::string_view role) const {
  for (const PortSpec& p : inputs)
    if (p.role == role) return &p;
  return nullptr;
}

void StageInputs::add(std::string role, Data data, std::string sourceName) {
  for (Entry& e : entries_) {
    if (e.role == role) {
      e.data = std::move(data);
      e.sourceName = std::move(sourceName);
      return;
    }
  }
  entries_.push_back({std::move(role), std::move(data), std::move(sourceName)});
}

bool StageInputs::has(std::string_view role) const {
  for (const Entry& e : entries_)
    if (e.role == role && !e.data.empty()) return true;
  return false;
}

const Data& StageInputs::get(std::string_view role) const {
  for (const Entry& e : entries_)
    if (e.role == role && !e.data.empty()) return e.data;
  throw InputError("input '" + std::string(role) + "' is missing");
}

const std::string& StageInputs::sourceName(std::string_view role) const {
  static const std::string none;
  for (const Entry& e : entries_)
    if (e.role == role) return e.sourceName;
  return none;
}

void StageInputs::throwWrongKind(std::string_view role) const {
  const Data& d = get(role);
  std::string msg = "input '" + std::string(role) + "'";
  if (const std::string& src = sourceName(role); !src.empty()) msg += " (" + src + ")";
  msg += std::string(" is a ") + toString(d.kind()) + ", which this stage cannot take";
  throw InputError(msg);
}

const Data* StageOutput::find(std::string_view role) const {
  for (const auto& [r, d] : data)
    if (r == role) return &d;
  return nullptr;
}

}  // namespace bimesh
