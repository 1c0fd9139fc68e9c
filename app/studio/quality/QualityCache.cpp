#include "quality/QualityCache.h"

#include <QPointer>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

namespace bimesh::studio {

namespace {
constexpr std::size_t kMaxEntries = 4;
}

QualityCache::QualityCache(QObject* parent)
    : QObject(parent), pool_(new QThreadPool(this)), sink_(std::make_shared<ProgressSink>()) {
  pool_->setMaxThreadCount(1);
}

QualityCache::~QualityCache() {
  sink_->requestCancel();
  pool_->waitForDone();
}

std::shared_ptr<const QualityReport> QualityCache::find(const void* identity) const {
  for (const Entry& e : entries_)
    if (e.data.identity() == identity && !e.pending) return e.report;
  return nullptr;
}

std::shared_ptr<const QualityReport> QualityCache::request(const Data& data) {
  if (data.kind() != DataKind::Surface && data.kind() != DataKind::TetMesh) return nullptr;
  for (auto it = entries_.begin(); it != entries_.end(); ++it)
    if (it->data.identity() == data.identity()) {
      entries_.splice(entries_.begin(), entries_, it);
      return it->pending ? nullptr : it->report;
    }
  entries_.push_front({data, nullptr, true});
  while (entries_.size() > kMaxEntries && !entries_.back().pending) entries_.pop_back();
  QPointer<QualityCache> self(this);
  auto sink = sink_;
  (void)QtConcurrent::run(pool_, [self, sink, data] {
    std::shared_ptr<const QualityReport> report;
    try {
      report = computeQuality(data, Progress(*sink));
    } catch (const std::exception&) {
      return;  // cancelled while closing
    }
    QMetaObject::invokeMethod(self, [self, data, report] {
      if (!self) return;
      for (Entry& e : self->entries_)
        if (e.data.identity() == data.identity()) {
          e.report = report;
          e.pending = false;
        }
      emit self->ready(data.identity());
    }, Qt::QueuedConnection);
  });
  return nullptr;
}

}  // namespace bimesh::studio
