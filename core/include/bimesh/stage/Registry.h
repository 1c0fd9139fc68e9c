#pragma once
// The stages a host knows, by id. Plugins add their stages here when they are loaded.

#include <bimesh/stage/Stage.h>

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace bimesh {

class StageRegistry {
public:
  // Adds a stage; throws std::invalid_argument when its id is empty or already taken.
  void add(StagePtr stage, std::string provider = {});
  StagePtr find(std::string_view id) const;
  // Like find, but throws ParamError naming the id (and close matches) when it is unknown.
  StagePtr require(std::string_view id) const;
  std::vector<StagePtr> stages() const;  // sorted by id
  // Which plugin (file) provided a stage; empty for stages added by the host itself.
  std::string provider(std::string_view id) const;
  bool empty() const { return stages_.empty(); }

private:
  struct Entry {
    StagePtr stage;
    std::string provider;
  };
  std::map<std::string, Entry, std::less<>> stages_;
};

}  // namespace bimesh
