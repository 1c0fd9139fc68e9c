#include "Studio.h"

#include "jobs/LoadJob.h"

#include <QDir>
#include <QFileInfo>
#include <QThreadPool>

namespace bimesh::studio {

Studio::Studio(Plugins plugins, QObject* parent)
    : QObject(parent), plugins_(registry_), ioPool_(new QThreadPool(this)) {
  ioPool_->setMaxThreadCount(2);
  if (plugins == Plugins::Default) plugins_.loadDefault();
  runner_ = new StageRunner(document_, registry_, log_, this);
  connect(runner_, &StageRunner::jobStarted, this, [this](StageJob* job) { emit jobStarted(job); });
}

Studio::~Studio() {
  cancelAndWaitForJobs();
  delete runner_;
  runner_ = nullptr;
}

void Studio::track(Job* job) {
  jobs_.append(job);
  connect(job, &Job::finished, this, [this, job] {
    jobs_.removeOne(job);
    job->deleteLater();
  });
  emit jobStarted(job);
}

QList<Job*> Studio::runningJobs() const {
  QList<Job*> out = jobs_;
  for (StageJob* j : runner_->jobs()) out.append(j);
  return out;
}

void Studio::cancelAndWaitForJobs() {
  for (Job* j : runningJobs()) j->cancel();
  for (Job* j : runningJobs()) j->waitForWork();
}

QList<LoadJob*> Studio::openFiles(const QStringList& paths) {
  QList<LoadJob*> out;
  for (const QString& p : paths) {
    const QString path = QFileInfo(p).absoluteFilePath();
    auto* job = new LoadJob(path, this);
    connect(job, &Job::finished, this, [this, job, path] {
      if (!job->ok()) {
        log_.error(tr("Cannot open %1: %2").arg(QDir::toNativeSeparators(path), job->error()));
        emit openFailed(path, job->error());
        return;
      }
      const QString base = QFileInfo(path).completeBaseName();
      for (const std::string& w : job->result().warnings)
        log_.warning(tr("%1: %2").arg(QFileInfo(path).fileName(), QString::fromStdString(w)));
      Model m;
      m.name = base;
      m.data = job->result().data;
      m.filePath = path;
      m.node = document_.provenance().addFile(path, base);
      const ModelId id = document_.addModel(std::move(m), tr("Open %1").arg(QFileInfo(path).fileName()));
      log_.info(tr("Opened %1 (%2): %3")
                    .arg(QDir::toNativeSeparators(path), QString::fromStdString(job->result().format),
                         QString::fromStdString(job->result().data.summary())));
      emit fileOpened(id, path);
    });
    track(job);
    job->start(ioPool_);
    out.append(job);
  }
  return out;
}

TaskJob* Studio::saveModel(ModelId id, const QString& pathIn, const WriteOptions& options) {
  const Model* m = document_.model(id);
  if (!m) return nullptr;
  const QString path = QFileInfo(pathIn).absoluteFilePath();
  const Data data = m->data;
  const QString name = m->name;
  auto* job = new TaskJob(tr("Save %1").arg(QFileInfo(path).fileName()), [data, path, options](ProgressSink& sink) {
    sink.update(0.0, "writing " + QFileInfo(path).fileName().toStdString());
    writeFile(path.toStdString(), data, options);
    return QString();
  }, this);
  connect(job, &Job::finished, this, [this, job, id, path, name] {
    if (!job->error().isEmpty()) {
      log_.error(tr("Cannot save %1 to %2: %3").arg(name, QDir::toNativeSeparators(path), job->error()));
      return;
    }
    document_.setFilePath(id, path);
    log_.info(tr("Saved %1 to %2").arg(name, QDir::toNativeSeparators(path)));
    emit saved(id, path);
  });
  track(job);
  job->start(ioPool_);
  return job;
}

}  // namespace bimesh::studio
