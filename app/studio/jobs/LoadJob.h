#pragma once
// Reads one file in the background.

#include "jobs/Job.h"

#include <bimesh/io/MeshIO.h>

#include <memory>

namespace bimesh::studio {

class LoadJob : public Job {
  Q_OBJECT
public:
  explicit LoadJob(QString path, QObject* parent = nullptr);
  void start(QThreadPool* pool);

  QString path() const { return path_; }
  bool ok() const { return outcome_->error.isEmpty() && !outcome_->result.data.empty(); }
  const ReadResult& result() const { return outcome_->result; }
  QString error() const { return outcome_->error; }

protected:
  void done() override {}

private:
  struct Outcome {
    ReadResult result;
    QString error;
  };
  QString path_;
  std::shared_ptr<Outcome> outcome_;
};

}  // namespace bimesh::studio
