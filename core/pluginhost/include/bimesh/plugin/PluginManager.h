#pragma once
// Finds, checks and loads stage plugins, and registers their stages. Used by every host (the
// command line tool, the GUI and the tests) so that all of them see the same stages.

#include <bimesh/stage/Registry.h>

#include <memory>
#include <string>
#include <vector>

namespace bimesh {

struct PluginRecord {
  std::string file;
  std::string id, name, version, description;
  int api = 0;
  bool loaded = false;
  std::string error;  // why it was refused or failed, when !loaded
  std::vector<std::string> stages;
};

class PluginManager {
public:
  explicit PluginManager(StageRegistry& registry);
  ~PluginManager();
  PluginManager(const PluginManager&) = delete;
  PluginManager& operator=(const PluginManager&) = delete;

  // Loads the plugins of the default search path; returns the number loaded.
  std::size_t loadDefault();
  // Loads every plugin file (lib*.so) in a folder.
  std::size_t loadFolder(const std::string& folder);
  // Loads one plugin file; failures are recorded, never thrown.
  bool loadFile(const std::string& file);

  const std::vector<PluginRecord>& plugins() const { return records_; }
  std::vector<PluginRecord> failures() const;

  // BIMESH_PLUGIN_PATH (colon-separated), then <executable dir>/plugins (build tree) and
  // <executable dir>/../lib/bimesh/plugins (installed).
  static std::vector<std::string> defaultSearchPath();

private:
  StageRegistry& registry_;
  std::vector<PluginRecord> records_;
  struct Loaders;
  std::unique_ptr<Loaders> loaders_;
};

}  // namespace bimesh
