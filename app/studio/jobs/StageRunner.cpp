#include "jobs/StageRunner.h"

#include "Log.h"
#include "StageText.h"
#include "commands/ModelCommands.h"
#include "document/Document.h"

#include <QThread>
#include <QThreadPool>

namespace bimesh::studio {

StageRunner::StageRunner(Document& doc, const StageRegistry& registry, Log& log, QObject* parent)
    : QObject(parent), doc_(doc), registry_(registry), log_(log), pool_(new QThreadPool(this)) {
  // Stages parallelise inside (TBB); two at a time keep the GUI and the viewport responsive.
  pool_->setMaxThreadCount(std::max(2, QThread::idealThreadCount() / 2));
}

StageRunner::~StageRunner() {
  for (StageJob* job : jobs_) job->cancel();
  for (StageJob* job : jobs_) job->waitForWork();
  qDeleteAll(jobs_);
}

StageJob* StageRunner::start(const StageRequest& request, QString* error) {
  auto fail = [&](const QString& why) -> StageJob* {
    if (error) *error = why;
    return nullptr;
  };
  StagePtr stage = registry_.find(request.stage);
  if (!stage) return fail(tr("There is no stage '%1' (is its plugin loaded?)").arg(QString::fromStdString(request.stage)));
  const StageInfo& info = stage->info();
  StageInputs inputs;
  std::map<std::string, std::string> nodes;
  for (const auto& [role, id] : request.inputs) {
    const PortSpec* port = info.findInput(role);
    if (!port) return fail(tr("%1 has no input '%2'").arg(stageTitle(info), QString::fromStdString(role)));
    if (!id) continue;
    const Model* m = doc_.model(id);
    if (!m) return fail(tr("The input model of '%1' no longer exists").arg(stageText(info, port->label)));
    if (!accepts(port->kinds, m->data.kind()))
      return fail(tr("%1 needs a %2 as '%3', but %4 is a %5")
                      .arg(stageTitle(info), QString::fromStdString(describeKinds(port->kinds)),
                           stageText(info, port->label), m->name, QString::fromLatin1(toString(m->data.kind()))));
    inputs.add(role, m->data, m->name.toStdString());
    nodes[role] = m->node;
  }
  for (const PortSpec& port : info.inputs)
    if (!port.optional && !inputs.has(port.role))
      return fail(tr("%1 needs an input for '%2' (%3)")
                      .arg(stageTitle(info), stageText(info, port.label), QString::fromStdString(describeKinds(port.kinds))));

  auto* job = new StageJob(stage, request, std::move(inputs), std::move(nodes), stageTitle(info), this);
  jobs_.append(job);
  connect(job, &Job::finished, this, [this, job] {
    jobs_.removeOne(job);
    logResult(job);
    const bool committed = commit(job);
    emit jobFinished(job, committed);
    job->deleteLater();
  });
  QStringList given;
  for (const auto& [key, value] : request.params) given << QStringLiteral("%1=%2").arg(QString::fromStdString(key), describeValue(value));
  log_.info(tr("%1: started%2").arg(stageTitle(info), given.isEmpty() ? QString() : QStringLiteral(" (") + given.join(QStringLiteral(", ")) + QLatin1Char(')')));
  job->start(pool_);
  emit jobStarted(job);
  return job;
}

void StageRunner::cancelAll() {
  for (StageJob* job : jobs_) job->cancel();
}

void StageRunner::logResult(StageJob* job) {
  const StageInfo& info = job->stage()->info();
  const StageResult& r = job->result();
  if (r.status == RunStatus::Cancelled) {
    log_.warning(tr("%1: cancelled; nothing was changed").arg(stageTitle(info)));
    return;
  }
  if (!r.ok()) {
    log_.error(tr("%1 failed: %2").arg(stageTitle(info), QString::fromStdString(r.error)));
    return;
  }
  log_.info(tr("%1: done in %2 s").arg(stageTitle(info)).arg(r.seconds, 0, 'f', 3));
  for (const LogEntry& e : r.output.log) {
    if (e.level == LogEntry::Level::Warning) log_.warning(tr("%1: %2").arg(stageTitle(info), QString::fromStdString(e.text)));
    else log_.info(tr("%1: %2").arg(stageTitle(info), QString::fromStdString(e.text)));
  }
  for (const Metric& m : r.output.metrics.items()) {
    if (std::holds_alternative<std::vector<double>>(m.value) || std::holds_alternative<std::vector<std::int64_t>>(m.value)) continue;
    log_.info(QStringLiteral("    %1: %2").arg(QString::fromStdString(m.key), describeMetric(m.value)));
  }
}

bool StageRunner::commit(StageJob* job) {
  const StageResult& r = job->result();
  if (!r.ok() || r.output.data.empty()) return false;
  const StageInfo& info = job->stage()->info();
  const StageRequest& req = job->request();

  // The first input present: the source of the results and the base of their names.
  ModelId sourceId = 0;
  QString sourceName;
  for (const auto& [role, id] : req.inputs)
    if (id && job->inputs().has(role)) {
      sourceId = id;
      sourceName = QString::fromStdString(job->inputs().sourceName(role));
      break;
    }
  const Model* source = doc_.model(sourceId);  // may be gone: the results then stand alone
  const std::string shortId = info.id.substr(info.id.find('.') + 1);

  RunRecord record;
  record.stage = info.id;
  record.stageVersion = info.version;
  record.params = req.params;
  record.inputs = job->inputNodes();
  std::map<std::string, QString> baseNames;
  const QString base = sourceName.isEmpty() ? QString::fromStdString(shortId) : sourceName;
  for (const auto& [role, data] : r.output.data)
    baseNames[role] = r.output.data.size() == 1 ? base + QLatin1Char('_') + QString::fromStdString(shortId)
                                                : base + QLatin1Char('_') + QString::fromStdString(role);
  const int run = doc_.provenance().addRun(record, baseNames);
  const RunRecord& recorded = doc_.provenance().runs()[run];

  auto* macro = new MacroCommand(doc_, tr("Run %1").arg(stageTitle(info)));
  bool hideSource = false;
  for (std::size_t k = 0; k < r.output.data.size(); ++k) {
    const auto& [role, data] = r.output.data[k];
    const std::string& node = recorded.outputs.at(role);
    if (k == 0 && req.replaceInput && source) {
      new ReplaceDataCommand(doc_, sourceId, data, node, QString(), macro);
      continue;
    }
    Model m;
    m.id = doc_.newId();
    m.data = data;
    m.node = node;
    m.source = source ? sourceId : 0;
    m.color = doc_.nextColor();
    QString label = stageTitle(info);
    if (r.output.data.size() > 1)
      if (const PortSpec* p = [&]() -> const PortSpec* {
            for (const PortSpec& o : info.outputs)
              if (o.role == role) return &o;
            return nullptr;
          }())
        label = stageText(info, p->label);
    // The tree shows the chain of stages; the name keeps only the first model's name.
    const QString stem = sourceName.section(QStringLiteral(" · "), 0, 0);
    m.name = stem.isEmpty() ? label : QStringLiteral("%1 · %2").arg(stem, label);
    new AddModelCommand(doc_, std::move(m), QString(), macro);
    if (data.kind() == DataKind::Surface || data.kind() == DataKind::TetMesh) hideSource = true;
  }
  // Show the result instead of the input it covers.
  if (hideSource && source && source->visible && source->data.kind() != DataKind::Selection)
    new SetVisibleCommand(doc_, sourceId, false, macro);
  doc_.push(macro);
  return true;
}

}  // namespace bimesh::studio
