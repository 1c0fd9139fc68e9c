#pragma once
// A piece of work that runs in a thread pool off the GUI thread, with progress and its own
// cancel. The work gets a ProgressSink; done() then runs on the GUI thread, where results are
// committed. A job is deleted only after its work has returned.

#include <bimesh/core/Progress.h>

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <functional>
#include <memory>

class QThreadPool;

namespace bimesh::studio {

class Job : public QObject {
  Q_OBJECT
public:
  explicit Job(QString title, QObject* parent = nullptr);
  ~Job() override;  // cancels and waits for the work

  QString title() const { return title_; }
  double fraction() const { return fraction_; }
  QString message() const { return message_; }
  bool isRunning() const { return running_; }
  bool cancelRequested() const { return sink_->cancelRequested(); }
  // Blocks until the work has returned (done() still runs later, from the event loop).
  void waitForWork();

public slots:
  void cancel();

signals:
  void progressChanged(double fraction, const QString& message);
  // On the GUI thread, after done(); the job may be deleted later.
  void finished();

protected:
  void launch(QThreadPool* pool, std::function<void(ProgressSink&)> work);
  virtual void done() = 0;

private:
  QString title_;
  QString message_;
  double fraction_ = 0;
  bool running_ = false;
  std::shared_ptr<ProgressSink> sink_;
  QFutureWatcher<void> watcher_;
};

}  // namespace bimesh::studio

namespace bimesh::studio {

// A job around one function that returns an error text (empty on success): saving a file,
// writing a pipeline.
class TaskJob : public Job {
  Q_OBJECT
public:
  TaskJob(QString title, std::function<QString(ProgressSink&)> task, QObject* parent = nullptr);
  void start(QThreadPool* pool);
  QString error() const { return *error_; }

protected:
  void done() override {}

private:
  std::function<QString(ProgressSink&)> task_;
  std::shared_ptr<QString> error_;
};

}  // namespace bimesh::studio
