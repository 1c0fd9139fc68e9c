#pragma once
// What one running bimesh-studio holds, without any window: the stage registry and plugins,
// the document, the stage runner and the log. The main window shows it; tests drive it directly.

#include "Log.h"
#include "document/Document.h"
#include "jobs/StageRunner.h"

#include <bimesh/io/MeshIO.h>
#include <bimesh/plugin/PluginManager.h>
#include <bimesh/stage/Registry.h>

#include <QList>
#include <QObject>
#include <QStringList>

class QThreadPool;

namespace bimesh::studio {

class LoadJob;
class TaskJob;

class Studio : public QObject {
  Q_OBJECT
public:
  enum class Plugins { Default, None };
  explicit Studio(Plugins plugins = Plugins::Default, QObject* parent = nullptr);
  ~Studio() override;

  StageRegistry& registry() { return registry_; }
  PluginManager& plugins() { return plugins_; }
  Document& document() { return document_; }
  StageRunner& runner() { return *runner_; }
  Log& log() { return log_; }
  QThreadPool* ioPool() const { return ioPool_; }

  // Reads files in the background; each becomes a model (one undo step each).
  QList<LoadJob*> openFiles(const QStringList& paths);
  // Writes a model's data atomically in the background.
  TaskJob* saveModel(ModelId id, const QString& path, const WriteOptions& options = {});
  // Every running job (loads, saves, stages), for the status bar and for closing.
  QList<Job*> runningJobs() const;
  void cancelAndWaitForJobs();

signals:
  void jobStarted(bimesh::studio::Job* job);
  void fileOpened(bimesh::studio::ModelId id, const QString& path);
  void openFailed(const QString& path, const QString& error);
  void saved(bimesh::studio::ModelId id, const QString& path);

private:
  void track(Job* job);

  StageRegistry registry_;
  PluginManager plugins_;
  Log log_;
  Document document_;
  QThreadPool* ioPool_;
  StageRunner* runner_;
  QList<Job*> jobs_;  // loads and saves
};

}  // namespace bimesh::studio
