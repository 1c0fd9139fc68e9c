#include "jobs/Job.h"

#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

namespace bimesh::studio {

Job::Job(QString title, QObject* parent)
    : QObject(parent), title_(std::move(title)), sink_(std::make_shared<ProgressSink>()) {
  connect(&watcher_, &QFutureWatcher<void>::finished, this, [this] {
    running_ = false;
    done();
    emit finished();
  });
}

Job::~Job() {
  sink_->requestCancel();
  watcher_.disconnect(this);
  watcher_.waitForFinished();
}

void Job::waitForWork() { watcher_.waitForFinished(); }

void Job::cancel() {
  if (!running_ || sink_->cancelRequested()) return;
  sink_->requestCancel();
  message_ = tr("cancelling…");
  emit progressChanged(fraction_, message_);
}

void Job::launch(QThreadPool* pool, std::function<void(ProgressSink&)> work) {
  running_ = true;
  // The listener runs on the worker thread; the job outlives the work (see ~Job), and queued
  // calls to a deleted object are dropped by Qt.
  sink_->setListener([this](double fraction, const std::string& message) {
    const QString text = QString::fromStdString(message);
    QMetaObject::invokeMethod(this, [this, fraction, text] {
      if (!running_) return;
      fraction_ = fraction;
      if (!sink_->cancelRequested()) message_ = text;
      emit progressChanged(fraction_, message_);
    }, Qt::QueuedConnection);
  });
  auto sink = sink_;
  watcher_.setFuture(QtConcurrent::run(pool, [sink, work = std::move(work)] { work(*sink); }));
}

}  // namespace bimesh::studio

namespace bimesh::studio {

TaskJob::TaskJob(QString title, std::function<QString(ProgressSink&)> task, QObject* parent)
    : Job(std::move(title), parent), task_(std::move(task)), error_(std::make_shared<QString>()) {}

void TaskJob::start(QThreadPool* pool) {
  launch(pool, [task = task_, error = error_](ProgressSink& sink) {
    try {
      *error = task(sink);
    } catch (const std::exception& e) {
      *error = QString::fromStdString(e.what());
    } catch (...) {
      *error = QObject::tr("unknown error");
    }
  });
}

}  // namespace bimesh::studio
