#include "session/Session.h"

#include "document/Document.h"
#include "session/PipelineExport.h"

#include <bimesh/core/Error.h>
#include <bimesh/io/MeshIO.h>
#include <bimesh/stage/Runner.h>

#include <nlohmann/json.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <fstream>
#include <sstream>

namespace bimesh::studio {

using nlohmann::json;

void saveSession(const Document& doc, const QString& file) {
  std::vector<ExportTarget> targets;
  std::map<ModelId, int> index;
  for (const Model& m : doc.models()) {
    if (m.data.kind() == DataKind::Selection) continue;
    index[m.id] = int(targets.size());
    targets.push_back({m.id, QString()});
  }
  // Selections are stored inline; everything else through the pipeline.
  std::vector<const Model*> ordered;
  for (const Model& m : doc.models())
    if (m.data.kind() != DataKind::Selection) ordered.push_back(&m);
  for (const Model& m : doc.models())
    if (m.data.kind() == DataKind::Selection) ordered.push_back(&m);
  std::map<ModelId, int> position;
  for (std::size_t i = 0; i < ordered.size(); ++i) position[ordered[i]->id] = int(i);

  PipelineOptions options;
  options.keepSelections = true;
  PipelinePlan plan = planPipeline(doc, targets, file, options);
  json models = json::array();
  json selections = json::object();
  for (const Model* m : ordered) {
    json j{{"name", m->name.toStdString()}, {"data", m->node}, {"color", m->color.name().toStdString()},
           {"visible", m->visible}, {"source", m->source && position.count(m->source) ? position[m->source] : -1}};
    if (!m->filePath.isEmpty()) j["path"] = m->filePath.toStdString();
    models.push_back(j);
    if (auto sel = m->data.get<FaceSelection>()) selections[m->node] = sel->faces;
  }
  for (const auto& [node, faces] : plan.selections) selections[node] = faces;
  const json root{{"bimesh_session", 1},
                  {"pipeline", json::parse(serializePipeline(plan.pipeline))},
                  {"models", models},
                  {"selections", selections}};
  for (const auto& [data, path] : plan.dataFiles) {
    std::filesystem::create_directories(path.parent_path());
    writeFile(path, data);
  }
  writeFileAtomically(file.toStdString(), root.dump(2) + "\n");
}

bool isSessionFile(const QString& file) {
  if (file.endsWith(QLatin1Char('.') + QLatin1String(kSessionSuffix))) return true;
  if (!file.endsWith(QLatin1String(".json"))) return false;
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) return false;
  return f.read(256).contains("\"bimesh_session\"");
}

SessionPlan readSession(const QString& file) {
  const std::string name = file.toStdString();
  std::ifstream in(name, std::ios::binary);
  if (!in) throw InputError(name + ": cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  json root;
  try {
    root = json::parse(ss.str());
  } catch (const json::parse_error& e) {
    throw InputError(name + ": not valid JSON: " + e.what());
  }
  if (!root.is_object() || root.value("bimesh_session", 0) != 1)
    throw InputError(name + ": not a bimesh session (version 1)");
  SessionPlan plan;
  if (!root.contains("pipeline")) throw InputError(name + ": the session has no \"pipeline\"");
  plan.pipeline = parsePipeline(root["pipeline"].dump(), name);
  const QDir base = QFileInfo(file).absoluteDir();
  for (PipelineStep& s : plan.pipeline.steps) {
    if (s.kind == PipelineStep::Kind::Save) throw InputError(name + ": a session's pipeline does not save files");
    if (s.kind == PipelineStep::Kind::Load) s.path = QDir::cleanPath(base.absoluteFilePath(QString::fromStdString(s.path))).toStdString();
  }
  try {
    for (const json& m : root.at("models")) {
      SessionModel sm;
      sm.name = QString::fromStdString(m.at("name").get<std::string>());
      sm.node = m.at("data").get<std::string>();
      sm.color = QColor(QString::fromStdString(m.value("color", std::string("#d8b36a"))));
      sm.visible = m.value("visible", true);
      sm.source = m.value("source", -1);
      sm.path = QString::fromStdString(m.value("path", std::string()));
      plan.models.push_back(sm);
    }
    if (root.contains("selections"))
      for (const auto& [node, faces] : root["selections"].items()) plan.selections[node] = faces.get<std::vector<std::int32_t>>();
  } catch (const json::exception& e) {
    throw InputError(name + ": a model entry is malformed: " + e.what());
  }
  return plan;
}

SessionJob::SessionJob(SessionPlan plan, const StageRegistry& registry, QString file, QObject* parent)
    : Job(tr("Open session %1").arg(QFileInfo(file).fileName()), parent),
      plan_(std::move(plan)),
      registry_(registry),
      file_(std::move(file)),
      outcome_(std::make_shared<Outcome>()) {}

void SessionJob::start(QThreadPool* pool) {
  launch(pool, [plan = plan_, registry = &registry_, out = outcome_](ProgressSink& sink) {
    // Selections first: recorded runs may take them as inputs.
    for (const auto& [node, faces] : plan.selections) {
      auto sel = std::make_shared<FaceSelection>();
      sel->faces = faces;
      out->data[node] = Data(std::shared_ptr<const FaceSelection>(sel));
    }
    const Progress whole(sink);
    const std::size_t n = std::max<std::size_t>(1, plan.pipeline.steps.size());
    for (std::size_t i = 0; i < plan.pipeline.steps.size(); ++i) {
      if (sink.cancelRequested()) {
        out->cancelled = true;
        return;
      }
      const PipelineStep& s = plan.pipeline.steps[i];
      const Progress range = whole.subRange(double(i) / double(n), double(i + 1) / double(n));
      if (s.kind == PipelineStep::Kind::Load) {
        range.report(0.0, "reading " + std::filesystem::path(s.path).filename().string());
        try {
          out->data[s.name] = readFile(s.path).data;
        } catch (const std::exception& e) {
          out->problems << QString::fromStdString(e.what());
        }
        continue;
      }
      StagePtr stage = registry->find(s.stage);
      if (!stage) {
        out->problems << QObject::tr("stage %1 is not available (is its plugin loaded?)").arg(QString::fromStdString(s.stage));
        continue;
      }
      StageInputs inputs;
      bool missing = false;
      for (const auto& [role, name] : s.inputs) {
        auto it = out->data.find(name);
        if (it == out->data.end()) missing = true;
        else inputs.add(role, it->second, "@" + name);
      }
      if (missing) {
        out->problems << QObject::tr("%1 was not run: an input is missing").arg(QString::fromStdString(s.stage));
        continue;
      }
      ParamInput params;
      for (const auto& [k, v] : s.params) params[k] = v;
      range.report(0.0, "running " + s.stage);
      StageResult r = runStage(*stage, inputs, params, range);
      if (r.status == RunStatus::Cancelled) {
        out->cancelled = true;
        return;
      }
      if (!r.ok()) {
        out->problems << QObject::tr("%1 failed: %2").arg(QString::fromStdString(s.stage), QString::fromStdString(r.error));
        continue;
      }
      for (const auto& [role, data] : r.output.data) {
        auto it = s.outputs.find(role);
        out->data[it != s.outputs.end() ? it->second : role] = data;
      }
    }
  });
}

QStringList SessionJob::apply(Document& doc) const {
  QStringList problems = outcome_->problems;
  if (outcome_->cancelled) return {tr("Opening the session was cancelled; nothing was changed")};
  doc.clear();
  Provenance& prov = doc.provenance();
  for (const PipelineStep& s : plan_.pipeline.steps) {
    if (s.kind == PipelineStep::Kind::Load) {
      DataNode n;
      n.kind = DataNode::Kind::File;
      n.path = QString::fromStdString(s.path);
      prov.restoreNode(s.name, n);
    } else if (s.kind == PipelineStep::Kind::Run) {
      RunRecord r;
      r.stage = s.stage;
      if (StagePtr st = registry_.find(s.stage)) r.stageVersion = st->info().version;
      r.params = s.params;
      r.inputs = s.inputs;
      r.outputs = s.outputs;
      const int run = prov.restoreRun(r);
      for (const auto& [role, name] : s.outputs) {
        DataNode n;
        n.kind = DataNode::Kind::Stage;
        n.run = run;
        n.role = role;
        prov.restoreNode(name, n);
      }
    }
  }
  for (const auto& [node, faces] : plan_.selections) {
    auto it = outcome_->data.find(node);
    if (it == outcome_->data.end()) continue;
    DataNode n;
    n.kind = DataNode::Kind::Edit;
    n.description = tr("Face selection");
    n.data = WeakData(it->second);
    prov.restoreNode(node, n);
  }
  std::vector<ModelId> ids(plan_.models.size(), 0);
  for (std::size_t i = 0; i < plan_.models.size(); ++i) {
    auto it = outcome_->data.find(plan_.models[i].node);
    if (it != outcome_->data.end() && !it->second.empty()) ids[i] = doc.newId();
  }
  for (std::size_t i = 0; i < plan_.models.size(); ++i) {
    const SessionModel& sm = plan_.models[i];
    auto it = outcome_->data.find(sm.node);
    if (!ids[i]) {
      problems << tr("%1 was left out: its data could not be made").arg(sm.name);
      continue;
    }
    if (it->second.kind() == DataKind::Selection) {
      DataNode n;
      n.kind = DataNode::Kind::Edit;
      n.description = tr("Face selection");
      n.data = WeakData(it->second);
      prov.restoreNode(sm.node, n);
    }
    Model m;
    m.id = ids[i];
    m.name = sm.name;
    m.data = it->second;
    m.node = sm.node;
    m.color = sm.color.isValid() ? sm.color : doc.nextColor();
    m.visible = sm.visible;
    m.filePath = sm.path;
    m.source = sm.source >= 0 && sm.source < int(ids.size()) ? ids[sm.source] : 0;
    doc.insertModelRaw(-1, m);
  }
  return problems;
}

}  // namespace bimesh::studio
