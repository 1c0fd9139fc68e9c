#include "jobs/LoadJob.h"

#include <QFileInfo>

#include <filesystem>

namespace bimesh::studio {

LoadJob::LoadJob(QString path, QObject* parent)
    : Job(tr("Open %1").arg(QFileInfo(path).fileName()), parent),
      path_(std::move(path)),
      outcome_(std::make_shared<Outcome>()) {}

void LoadJob::start(QThreadPool* pool) {
  auto outcome = outcome_;
  const std::filesystem::path file = std::filesystem::path(path_.toStdString());
  launch(pool, [outcome, file](ProgressSink& sink) {
    sink.update(0.0, "reading " + file.filename().string());
    try {
      outcome->result = readFile(file);
      // Readers cannot be interrupted; a cancelled open just throws its result away.
      if (sink.cancelRequested()) outcome->error = QObject::tr("cancelled");
    } catch (const std::exception& e) {
      outcome->error = QString::fromStdString(e.what());
    } catch (...) {
      outcome->error = QObject::tr("%1: unknown error while reading").arg(QString::fromStdString(file.string()));
    }
    if (outcome->error.isEmpty() && outcome->result.data.empty())
      outcome->error = QObject::tr("%1: the file holds no data").arg(QString::fromStdString(file.string()));
    sink.update(1.0, {});
  });
}

}  // namespace bimesh::studio
