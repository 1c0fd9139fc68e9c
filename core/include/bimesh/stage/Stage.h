#pragma once
// The stage contract. Every processing step of bimesh (molecule surface, image iso-surface,
// remeshing, tet generation, smoothing, editing, quality...) is a Stage, described by a
// StageInfo and run through run(). The same Stage object runs in the GUI's worker threads, in
// the `bimesh` command line tool and in the tests. See docs/stage-contract.md.

#include <bimesh/core/Data.h>
#include <bimesh/core/Progress.h>
#include <bimesh/stage/Metrics.h>
#include <bimesh/stage/Param.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace bimesh {

// The version of the stage contract and plugin interface. A plugin built for another version is
// refused when it is loaded.
inline constexpr int kStageApiVersion = 1;

struct PortSpec {
  std::string role;   // stable name, e.g. "surface"
  DataKinds kinds;    // accepted kinds (inputs) or produced kind (outputs)
  std::string label;  // shown to users
  std::string help;
  bool optional = false;
};

struct StageInfo {
  std::string id;        // stable, e.g. "surface.remesh"; never translated
  std::string version;   // of the stage's behaviour, e.g. "1.0.0"
  std::string title;     // shown to users, e.g. "Remesh surface"
  std::string category;  // menu group, e.g. "Surface"
  std::string help;      // a paragraph for tooltips and `bimesh stages`
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;
  std::vector<ParamSpec> params;
  // Translation context of title, help and parameter texts (QT_TRANSLATE_NOOP); default: the id.
  std::string translationContext;

  const ParamSpec* findParam(std::string_view key) const;
  const PortSpec* findInput(std::string_view role) const;
};

struct LogEntry {
  enum class Level { Info, Warning };
  Level level = Level::Info;
  std::string text;
};

// The inputs of one run, by role.
class StageInputs {
public:
  void add(std::string role, Data data, std::string sourceName = {});
  bool has(std::string_view role) const;
  const Data& get(std::string_view role) const;  // throws InputError when missing
  // Where an input came from (a file name), for messages; may be empty.
  const std::string& sourceName(std::string_view role) const;

  // The input as T; throws InputError naming the role when it is missing or of another kind.
  template <class T>
  std::shared_ptr<const T> require(std::string_view role) const {
    auto p = get(role).get<T>();
    if (!p) throwWrongKind(role);
    return p;
  }
  template <class T>
  std::shared_ptr<const T> optional(std::string_view role) const {
    return has(role) ? get(role).get<T>() : nullptr;
  }

  struct Entry {
    std::string role;
    Data data;
    std::string sourceName;
  };
  const std::vector<Entry>& entries() const { return entries_; }

private:
  [[noreturn]] void throwWrongKind(std::string_view role) const;
  std::vector<Entry> entries_;
};

// What run() returns: new data by output role, metrics and log lines.
struct StageOutput {
  std::vector<std::pair<std::string, Data>> data;
  Metrics metrics;
  std::vector<LogEntry> log;

  void add(std::string role, Data d) { data.emplace_back(std::move(role), std::move(d)); }
  const Data* find(std::string_view role) const;
  void info(std::string text) { log.push_back({LogEntry::Level::Info, std::move(text)}); }
  void warn(std::string text) { log.push_back({LogEntry::Level::Warning, std::move(text)}); }
};

class Stage {
public:
  virtual ~Stage() = default;
  virtual const StageInfo& info() const = 0;

  // Pure: reads the immutable inputs and returns new data. It must not touch any GUI or
  // document, keep no state between calls (it is const and may run in several threads at
  // once), poll progress.throwIfCancelled() between units of work, and report failures by
  // throwing ParamError, InputError or StageFailure with a message that names the problem.
  // `params` holds every declared parameter, checked and with lengths made absolute.
  virtual StageOutput run(const StageInputs& inputs, const ParamSet& params,
                          Progress& progress) const = 0;
};

using StagePtr = std::shared_ptr<const Stage>;

}  // namespace bimesh
