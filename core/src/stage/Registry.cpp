#include <bimesh/core/Error.h>
#include <bimesh/stage/Registry.h>

#include "util/Text.h"

#include <stdexcept>

namespace bimesh {

void StageRegistry::add(StagePtr stage, std::string provider) {
  if (!stage) throw std::invalid_argument("null stage");
  const std::string& id = stage->info().id;
  if (id.empty()) throw std::invalid_argument("a stage has an empty id");
  if (auto it = stages_.find(id); it != stages_.end()) {
    throw std::invalid_argument("stage id '" + id + "' is already provided" +
                                (it->second.provider.empty() ? "" : " by " + it->second.provider));
  }
  stages_.emplace(id, Entry{std::move(stage), std::move(provider)});
}

StagePtr StageRegistry::find(std::string_view id) const {
  auto it = stages_.find(id);
  return it == stages_.end() ? nullptr : it->second.stage;
}

StagePtr StageRegistry::require(std::string_view id) const {
  if (StagePtr s = find(id)) return s;
  std::vector<std::string> ids;
  for (const auto& [key, entry] : stages_) ids.push_back(key);
  std::string msg = "unknown stage '" + std::string(id) + "'";
  if (auto close = util::closestMatch(id, ids)) msg += "; did you mean '" + *close + "'?";
  else if (ids.empty()) msg += " (no stages are loaded: are the plugins installed?)";
  else msg += " (`bimesh stages` lists them)";
  throw ParamError(msg);
}

std::vector<StagePtr> StageRegistry::stages() const {
  std::vector<StagePtr> out;
  out.reserve(stages_.size());
  for (const auto& [id, entry] : stages_) out.push_back(entry.stage);
  return out;
}

std::string StageRegistry::provider(std::string_view id) const {
  auto it = stages_.find(id);
  return it == stages_.end() ? std::string() : it->second.provider;
}

}  // namespace bimesh
