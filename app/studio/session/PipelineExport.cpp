#include "session/PipelineExport.h"

#include "document/Document.h"

#include <bimesh/core/Error.h>
#include <bimesh/io/MeshIO.h>

#include <QDir>
#include <QFileInfo>

#include <set>

namespace bimesh::studio {

QString dataFolderFor(const QString& file) {
  const QFileInfo fi(file);
  return fi.absoluteDir().filePath(fi.completeBaseName() + QStringLiteral(".data"));
}

const char* exactFormatExtension(DataKind kind) {
  // Both write shortest round-trip decimals; Medit keeps regions and face markers.
  switch (kind) {
    case DataKind::Surface: return ".off";
    case DataKind::TetMesh: return ".mesh";
    default: return nullptr;
  }
}

PipelinePlan planPipeline(const Document& doc, const std::vector<ExportTarget>& targets, const QString& pipelineFile) {
  const QDir base = QFileInfo(pipelineFile).absoluteDir();
  auto relative = [&](const QString& path) { return QDir::fromNativeSeparators(base.relativeFilePath(path)).toStdString(); };
  const Provenance& prov = doc.provenance();
  PipelinePlan plan;

  std::vector<std::string> nodes;
  for (const ExportTarget& t : targets) {
    const Model* m = doc.model(t.model);
    if (!m) throw InputError("a model to export no longer exists");
    if (m->node.empty() || !prov.node(m->node))
      throw InputError(m->name.toStdString() + ": how its data was made is not recorded");
    nodes.push_back(m->node);
  }
  const Provenance::Closure c = prov.closure(nodes);

  for (const std::string& name : c.files) {
    PipelineStep s;
    s.kind = PipelineStep::Kind::Load;
    s.path = relative(prov.node(name)->path);
    s.name = name;
    plan.pipeline.steps.push_back(s);
  }
  const QString dataDir = dataFolderFor(pipelineFile);
  for (const std::string& name : c.edits) {
    const DataNode* n = prov.node(name);
    const Data data = n->data.lock();
    if (data.empty()) throw InputError("the data '" + name + "' (" + n->description.toStdString() + ") is no longer in memory");
    const char* ext = exactFormatExtension(data.kind());
    if (!ext)
      throw InputError("'" + name + "' is a " + toString(data.kind()) + " made in the GUI (" + n->description.toStdString() +
                       "), and pipeline files cannot hold that kind of data yet");
    const QString file = QDir(dataDir).filePath(QString::fromStdString(name) + QLatin1String(ext));
    plan.dataFiles.emplace_back(data, std::filesystem::path(file.toStdString()));
    plan.notes << QObject::tr("%1 was made in the GUI (%2); the pipeline loads it from %3")
                      .arg(QString::fromStdString(name), n->description, QDir::toNativeSeparators(file));
    PipelineStep s;
    s.kind = PipelineStep::Kind::Load;
    s.path = relative(file);
    s.name = name;
    plan.pipeline.steps.push_back(s);
  }
  for (int index : c.runs) {
    const RunRecord& r = prov.runs()[index];
    PipelineStep s;
    s.kind = PipelineStep::Kind::Run;
    s.stage = r.stage;
    s.inputs = r.inputs;
    s.outputs = r.outputs;
    s.params = r.params;
    plan.pipeline.steps.push_back(s);
  }
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (targets[i].savePath.isEmpty()) continue;
    PipelineStep s;
    s.kind = PipelineStep::Kind::Save;
    const QString path = QFileInfo(targets[i].savePath).isAbsolute() ? targets[i].savePath : base.filePath(targets[i].savePath);
    s.path = relative(path);
    s.name = nodes[i];
    plan.pipeline.steps.push_back(s);
  }
  return plan;
}

void writePipeline(const PipelinePlan& plan, const QString& pipelineFile) {
  for (const auto& [data, path] : plan.dataFiles) {
    std::filesystem::create_directories(path.parent_path());
    writeFile(path, data);
  }
  writeFileAtomically(pipelineFile.toStdString(), serializePipeline(plan.pipeline));
}

}  // namespace bimesh::studio
