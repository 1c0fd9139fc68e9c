#pragma once
// The quality dock: the angle histogram of the current model (triangle angles of a surface,
// dihedral angles of a tet mesh) with its minimum and maximum marked, the core's quality
// numbers, and highlighting: clicking a bar shows the elements with an angle in it.

#include "document/Model.h"

#include <QWidget>

#include <memory>
#include <vector>

class QComboBox;
class QLabel;
class QFormLayout;

namespace bimesh::studio {

class Document;
class QualityCache;
struct QualityReport;

class QualityDock : public QWidget {
  Q_OBJECT
public:
  QualityDock(Document& doc, QualityCache& cache, QWidget* parent = nullptr);
  ~QualityDock() override;
  void setModel(ModelId id);
  ModelId model() const { return id_; }
  // The bars shown (counts per bin) and the bin width, for tests.
  std::vector<qint64> bars() const;
  double binWidth() const;
  // As if the user clicked bar `index`.
  void clickBar(int index);

signals:
  void highlightRequested(bimesh::studio::ModelId model, const std::vector<std::int32_t>& elements);
  void highlightCleared();

private:
  void refresh();
  void rebuildChart();
  struct Chart;
  std::unique_ptr<Chart> chart_;
  Document& doc_;
  QualityCache& cache_;
  ModelId id_ = 0;
  std::shared_ptr<const QualityReport> report_;
  QComboBox* binWidth_;
  QLabel* title_;
  QLabel* highlight_;
  QWidget* factsBox_;
  QFormLayout* facts_;
};

}  // namespace bimesh::studio
