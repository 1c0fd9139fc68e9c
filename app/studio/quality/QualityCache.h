#pragma once
// Quality reports computed once per piece of data, in the background, shared by the quality
// dock and quality colouring.

#include "quality/QualityReport.h"

#include <QObject>

#include <list>
#include <memory>

class QThreadPool;

namespace bimesh::studio {

class QualityCache : public QObject {
  Q_OBJECT
public:
  explicit QualityCache(QObject* parent = nullptr);
  ~QualityCache() override;

  // The report if it is ready; otherwise starts computing it and returns null (ready() follows).
  std::shared_ptr<const QualityReport> request(const Data& data);
  std::shared_ptr<const QualityReport> find(const void* identity) const;

signals:
  void ready(const void* identity);

private:
  struct Entry {
    Data data;  // kept while cached, so the identity stays unique
    std::shared_ptr<const QualityReport> report;
    bool pending = true;
  };
  std::list<Entry> entries_;  // most recent first
  QThreadPool* pool_;
  std::shared_ptr<ProgressSink> sink_;  // cancels pending work on destruction
};

}  // namespace bimesh::studio
