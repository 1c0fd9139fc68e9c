#pragma once
// Starts stage runs on snapshots of document models and commits their results on the GUI
// thread as one undo command. A failed or cancelled run changes nothing.

#include "jobs/StageJob.h"

#include <bimesh/stage/Registry.h>

#include <QList>
#include <QObject>

class QThreadPool;

namespace bimesh::studio {

class Document;
class Log;

class StageRunner : public QObject {
  Q_OBJECT
public:
  StageRunner(Document& doc, const StageRegistry& registry, Log& log, QObject* parent = nullptr);
  ~StageRunner() override;

  // Null, with *error saying why, when the stage or an input is unknown or of the wrong kind.
  StageJob* start(const StageRequest& request, QString* error = nullptr);
  const QList<StageJob*>& jobs() const { return jobs_; }
  void cancelAll();
  QThreadPool* pool() const { return pool_; }

signals:
  void jobStarted(bimesh::studio::StageJob* job);
  // After the result was committed (or not, when the run failed or was cancelled).
  void jobFinished(bimesh::studio::StageJob* job, bool committed);

private:
  bool commit(StageJob* job);
  void logResult(StageJob* job);

  Document& doc_;
  const StageRegistry& registry_;
  Log& log_;
  QThreadPool* pool_;
  QList<StageJob*> jobs_;
};

}  // namespace bimesh::studio
