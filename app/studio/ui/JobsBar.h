#pragma once
// The running jobs in the status bar: one progress bar with its own Cancel per job.

#include <QHash>
#include <QWidget>

class QHBoxLayout;

namespace bimesh::studio {

class Job;

class JobsBar : public QWidget {
  Q_OBJECT
public:
  explicit JobsBar(QWidget* parent = nullptr);
  void add(Job* job);
  int count() const { return items_.size(); }

private:
  QHBoxLayout* layout_;
  QHash<Job*, QWidget*> items_;
};

}  // namespace bimesh::studio
