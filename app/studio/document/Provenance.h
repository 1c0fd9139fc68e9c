#pragma once
// How each piece of data in the document came to be: read from a file, produced by a recorded
// stage run, or made by an edit in the GUI (a transform, a face selection). The records are
// append-only (undo never removes one, so redo can rely on them); what is recorded for the
// models alive now is what a session stores and what "Export pipeline" replays.

#include <bimesh/core/Data.h>
#include <bimesh/stage/Param.h>

#include <QString>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bimesh::studio {

// A handle that does not keep the data alive.
class WeakData {
public:
  WeakData() = default;
  explicit WeakData(const Data& data);
  Data lock() const;

private:
  std::weak_ptr<const SurfaceMesh> surface_;
  std::weak_ptr<const TetMesh> tets_;
  std::weak_ptr<const ImageVolume> image_;
  std::weak_ptr<const Molecule> molecule_;
  std::weak_ptr<const FaceSelection> selection_;
};

struct DataNode {
  enum class Kind { File, Stage, Edit };
  Kind kind = Kind::File;
  QString path;          // File: absolute path of the file read
  int run = -1;          // Stage: index in Provenance::runs()
  std::string role;      // Stage: output role
  QString description;   // Edit: what was done, e.g. "Transform"
  WeakData data;         // Edit: the data made, while it is alive
};

// One stage run as it was given: replaying it with the same inputs gives the same data.
struct RunRecord {
  std::string stage;
  std::string stageVersion;
  std::map<std::string, ParamValue> params;   // relative lengths as their text ("1.5%")
  std::map<std::string, std::string> inputs;  // role -> node
  std::map<std::string, std::string> outputs; // role -> node
};

class Provenance {
public:
  std::string addFile(const QString& absolutePath, const QString& baseName);
  std::string addEdit(const QString& description, const Data& data, const QString& baseName);
  // Names the outputs (by `outputBaseNames`, role -> base name) and records the run.
  int addRun(RunRecord record, const std::map<std::string, QString>& outputBaseNames);

  const DataNode* node(const std::string& name) const;
  const std::vector<RunRecord>& runs() const { return runs_; }
  const std::map<std::string, DataNode>& nodes() const { return nodes_; }

  // Everything `targets` depend on: the file and edit nodes they start from, and the runs in
  // the order they were made (so each run's inputs come before it).
  struct Closure {
    std::vector<std::string> files, edits;
    std::vector<int> runs;
  };
  Closure closure(const std::vector<std::string>& targets) const;

  void clear();
  // For reading a session back.
  void restoreNode(const std::string& name, DataNode node);
  int restoreRun(RunRecord record);

private:
  std::string uniqueName(const QString& base);
  std::map<std::string, DataNode> nodes_;
  std::vector<RunRecord> runs_;
};

}  // namespace bimesh::studio
