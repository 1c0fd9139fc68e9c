#include "ui/JobsBar.h"

#include "jobs/Job.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QToolButton>

namespace bimesh::studio {

JobsBar::JobsBar(QWidget* parent) : QWidget(parent) {
  layout_ = new QHBoxLayout(this);
  layout_->setContentsMargins(0, 0, 0, 0);
}

void JobsBar::add(Job* job) {
  auto* item = new QWidget(this);
  item->setObjectName(QStringLiteral("job"));
  auto* row = new QHBoxLayout(item);
  row->setContentsMargins(4, 0, 4, 0);
  auto* label = new QLabel(job->title(), item);
  auto* bar = new QProgressBar(item);
  bar->setRange(0, 1000);
  bar->setMaximumWidth(160);
  bar->setMaximumHeight(16);
  bar->setTextVisible(true);
  auto* cancel = new QToolButton(item);
  cancel->setText(tr("Cancel"));
  cancel->setToolTip(tr("Stop %1; nothing of it is kept").arg(job->title()));
  cancel->setAutoRaise(true);
  row->addWidget(label);
  row->addWidget(bar);
  row->addWidget(cancel);
  layout_->addWidget(item);
  items_.insert(job, item);
  connect(cancel, &QToolButton::clicked, job, &Job::cancel);
  connect(job, &Job::progressChanged, item, [label, bar, job](double f, const QString& message) {
    bar->setValue(int(f * 1000));
    label->setText(message.isEmpty() ? job->title() : QStringLiteral("%1: %2").arg(job->title(), message));
  });
  auto remove = [this, job] {
    if (QWidget* w = items_.take(job)) w->deleteLater();
  };
  connect(job, &Job::finished, this, remove);
  connect(job, &QObject::destroyed, this, remove);
}

}  // namespace bimesh::studio
