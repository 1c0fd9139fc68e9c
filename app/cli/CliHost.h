#pragma once
// The command line host: loads the plugins and runs stages, reading inputs from files and
// writing outputs atomically. Exit codes: 0 ok, 2 usage, 3 bad input, 4 stage failed,
// 130 cancelled.

#include <bimesh/io/MeshIO.h>
#include <bimesh/plugin/PluginManager.h>
#include <bimesh/stage/Pipeline.h>
#include <bimesh/stage/Registry.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

struct RunRequest {
  std::string stage;
  std::vector<std::string> inputs;   // paths, or role=path
  std::vector<std::string> outputs;  // paths, or role=path
  std::vector<std::string> params;   // key=value
  std::string reportPath;
  bimesh::WriteOptions writeOptions;
  bool json = false;
  bool quiet = false;
};

class CliHost {
public:
  CliHost();

  int version() const;
  int listStages(bool json) const;
  int listPlugins(bool json) const;
  int listFormats(bool json) const;
  int run(const RunRequest& request);
  int quality(const std::string& path, bool json, bool histograms);
  int convert(const std::string& in, const std::string& out, const bimesh::WriteOptions& options, bool quiet);
  int pipeline(const std::string& path, const std::string& reportPath, bool quiet);

  bimesh::ProgressSink& sink() { return sink_; }

private:
  void warnAboutPlugins() const;
  bimesh::StageRegistry registry_;
  bimesh::PluginManager plugins_;
  bimesh::ProgressSink sink_;
};

// Parses -W key=value write options (encoding=binary|text, msh_version=2.2|4.1).
bimesh::WriteOptions parseWriteOptions(const std::vector<std::string>& items);
