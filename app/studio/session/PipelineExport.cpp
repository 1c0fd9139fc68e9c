#include "session/PipelineExport.h"

#include "document/Document.h"

#include <bimesh/core/Error.h>
#include <bimesh/io/MeshIO.h>

#include <QDir>
#include <QFileInfo>

#include <algorithm>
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

std::string faceListText(std::vector<std::int32_t> faces) {
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  std::string out;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while (j + 1 < faces.size() && faces[j + 1] == faces[j] + 1) ++j;
    if (!out.empty()) out += ' ';
    out += std::to_string(faces[i]);
    if (j > i) out += '-' + std::to_string(faces[j]);
    i = j + 1;
  }
  return out;
}

PipelinePlan planPipeline(const Document& doc, const std::vector<ExportTarget>& targets, const QString& pipelineFile,
                          const PipelineOptions& options) {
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
  std::map<std::string, std::shared_ptr<const FaceSelection>> selections;
  for (const std::string& name : c.edits) {
    const DataNode* n = prov.node(name);
    const Data data = n->data.lock();
    if (data.empty()) throw InputError("the data '" + name + "' (" + n->description.toStdString() + ") is no longer in memory");
    if (auto sel = data.get<FaceSelection>()) {
      selections[name] = sel;
      if (options.keepSelections) plan.selections[name] = sel->faces;
      continue;
    }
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
    if (!options.keepSelections) {
      for (auto it = s.inputs.begin(); it != s.inputs.end();) {
        auto sel = selections.find(it->second);
        if (sel == selections.end()) {
          ++it;
          continue;
        }
        // The stage gets the same faces through its "faces" parameter.
        StagePtr stage = options.registry ? options.registry->find(r.stage) : nullptr;
        const ParamSpec* faces = stage ? stage->info().findParam("faces") : nullptr;
        if (!faces || faces->type != ParamType::String)
          throw InputError("stage " + r.stage + " takes the face selection '" + it->second +
                           "' as an input and has no \"faces\" parameter, so a pipeline file cannot give it that selection");
        std::string text = faceListText(sel->second->faces);
        if (auto given = s.params.find("faces"); given != s.params.end())
          if (auto g = std::get_if<std::string>(&given->second); g && !g->empty()) text = *g + " " + text;
        s.params["faces"] = text;
        plan.notes << QObject::tr("The face selection %1 given to %2 is written as its faces parameter")
                          .arg(QString::fromStdString(it->second), QString::fromStdString(r.stage));
        it = s.inputs.erase(it);
      }
    }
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
