#include "document/Provenance.h"

#include <algorithm>
#include <set>

namespace bimesh::studio {

WeakData::WeakData(const Data& data)
    : surface_(data.get<SurfaceMesh>()),
      tets_(data.get<TetMesh>()),
      image_(data.get<ImageVolume>()),
      molecule_(data.get<Molecule>()),
      selection_(data.get<FaceSelection>()) {}

Data WeakData::lock() const {
  if (auto p = surface_.lock()) return Data(p);
  if (auto p = tets_.lock()) return Data(p);
  if (auto p = image_.lock()) return Data(p);
  if (auto p = molecule_.lock()) return Data(p);
  if (auto p = selection_.lock()) return Data(p);
  return {};
}

std::string Provenance::uniqueName(const QString& base) {
  // Pipeline names are free text, but plain ones read better in STEPS.json.
  std::string clean;
  for (QChar c : base) {
    if (c.isLetterOrNumber() && c.unicode() < 128) clean += char(c.unicode());
    else if (c == '.' || c == '-' || c == '_') clean += char(c.unicode());
    else if (!clean.empty() && clean.back() != '_') clean += '_';
  }
  while (!clean.empty() && clean.back() == '_') clean.pop_back();
  if (clean.empty()) clean = "data";
  std::string name = clean;
  for (int n = 2; nodes_.count(name); ++n) name = clean + "_" + std::to_string(n);
  return name;
}

std::string Provenance::addFile(const QString& absolutePath, const QString& baseName) {
  const std::string name = uniqueName(baseName);
  DataNode n;
  n.kind = DataNode::Kind::File;
  n.path = absolutePath;
  nodes_[name] = n;
  return name;
}

std::string Provenance::addEdit(const QString& description, const Data& data, const QString& baseName) {
  const std::string name = uniqueName(baseName);
  DataNode n;
  n.kind = DataNode::Kind::Edit;
  n.description = description;
  n.data = WeakData(data);
  nodes_[name] = n;
  return name;
}

int Provenance::addRun(RunRecord record, const std::map<std::string, QString>& outputBaseNames) {
  const int index = int(runs_.size());
  for (const auto& [role, base] : outputBaseNames) {
    const std::string name = uniqueName(base);
    DataNode n;
    n.kind = DataNode::Kind::Stage;
    n.run = index;
    n.role = role;
    nodes_[name] = n;
    record.outputs[role] = name;
  }
  runs_.push_back(std::move(record));
  return index;
}

const DataNode* Provenance::node(const std::string& name) const {
  auto it = nodes_.find(name);
  return it == nodes_.end() ? nullptr : &it->second;
}

Provenance::Closure Provenance::closure(const std::vector<std::string>& targets) const {
  Closure out;
  std::set<std::string> seen;
  std::set<int> runs;
  std::vector<std::string> todo(targets.begin(), targets.end());
  while (!todo.empty()) {
    const std::string name = todo.back();
    todo.pop_back();
    if (name.empty() || !seen.insert(name).second) continue;
    const DataNode* n = node(name);
    if (!n) continue;
    switch (n->kind) {
      case DataNode::Kind::File: out.files.push_back(name); break;
      case DataNode::Kind::Edit: out.edits.push_back(name); break;
      case DataNode::Kind::Stage:
        if (n->run >= 0 && n->run < int(runs_.size()) && runs.insert(n->run).second)
          for (const auto& [role, input] : runs_[n->run].inputs) todo.push_back(input);
        break;
    }
  }
  std::sort(out.files.begin(), out.files.end());
  std::sort(out.edits.begin(), out.edits.end());
  out.runs.assign(runs.begin(), runs.end());  // a std::set is ordered: the order they were made
  return out;
}

void Provenance::clear() {
  nodes_.clear();
  runs_.clear();
}

void Provenance::restoreNode(const std::string& name, DataNode node) { nodes_[name] = std::move(node); }

int Provenance::restoreRun(RunRecord record) {
  runs_.push_back(std::move(record));
  return int(runs_.size()) - 1;
}

}  // namespace bimesh::studio
