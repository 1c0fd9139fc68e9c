#include "quality/QualityDock.h"

#include "document/Document.h"
#include "quality/QualityCache.h"

#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSeries>
#include <QtCharts/QBarSet>
#include <QtCharts/QCategoryAxis>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include <cmath>

namespace bimesh::studio {

struct QualityDock::Chart {
  QChart* chart = nullptr;
  QChartView* view = nullptr;
  std::vector<qint64> bars;
  double width = 5;
  QBarSet* set = nullptr;
};

QualityDock::QualityDock(Document& doc, QualityCache& cache, QWidget* parent)
    : QWidget(parent), chart_(std::make_unique<Chart>()), doc_(doc), cache_(cache) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  title_ = new QLabel(this);
  title_->setWordWrap(true);
  layout->addWidget(title_);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Bins:"), this));
  binWidth_ = new QComboBox(this);
  binWidth_->setObjectName(QStringLiteral("binWidth"));
  for (int w : {1, 2, 5, 10}) binWidth_->addItem(QStringLiteral("%1°").arg(w), w);
  binWidth_->setCurrentIndex(2);
  row->addWidget(binWidth_);
  row->addStretch(1);
  auto* clear = new QPushButton(tr("Clear highlight"), this);
  row->addWidget(clear);
  layout->addLayout(row);

  chart_->chart = new QChart;
  chart_->chart->legend()->hide();
  // Room on the right for the half of the "180°" label that hangs past the plot.
  chart_->chart->setMargins(QMargins(2, 2, 14, 2));
  chart_->chart->setAnimationOptions(QChart::NoAnimation);
  chart_->view = new QChartView(chart_->chart, this);
  chart_->view->setObjectName(QStringLiteral("histogram"));
  chart_->view->setRenderHint(QPainter::Antialiasing);
  chart_->view->setMinimumHeight(200);
  layout->addWidget(chart_->view, 2);
  highlight_ = new QLabel(this);
  highlight_->setWordWrap(true);
  layout->addWidget(highlight_);

  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  factsBox_ = new QWidget(scroll);
  facts_ = new QFormLayout(factsBox_);
  scroll->setWidget(factsBox_);
  layout->addWidget(scroll, 1);

  connect(binWidth_, &QComboBox::currentIndexChanged, this, &QualityDock::rebuildChart);
  connect(clear, &QPushButton::clicked, this, [this] {
    highlight_->clear();
    if (chart_->set) chart_->set->deselectAllBars();
    emit highlightCleared();
  });
  connect(&cache_, &QualityCache::ready, this, [this](const void* identity) {
    const Model* m = doc_.model(id_);
    if (m && m->data.identity() == identity) refresh();
  });
  connect(&doc_, &Document::modelChanged, this, [this](ModelId id, int what) {
    if (id == id_ && (what & ChangedData)) refresh();
  });
  connect(&doc_, &Document::modelRemoved, this, [this](ModelId id) {
    if (id == id_) setModel(0);
  });
  refresh();
}

QualityDock::~QualityDock() = default;

void QualityDock::setModel(ModelId id) {
  if (id == id_) return;
  id_ = id;
  highlight_->clear();
  refresh();
}

void QualityDock::refresh() {
  const Model* m = doc_.model(id_);
  report_ = m ? cache_.request(m->data) : nullptr;
  while (facts_->rowCount() > 0) facts_->removeRow(0);
  if (!m || (m->data.kind() != DataKind::Surface && m->data.kind() != DataKind::TetMesh)) {
    title_->setText(tr("<i>Choose a surface or tet mesh in the models list to see its quality.</i>"));
    report_.reset();
  } else if (!report_) {
    title_->setText(tr("Measuring %1…").arg(m->name.toHtmlEscaped()));
  } else {
    const bool tets = report_->kind == DataKind::TetMesh;
    title_->setText(tr("<b>%1</b>: %2 angles, min <b style='color:#d32f2f'>%3°</b>, max <b style='color:#f57c00'>%4°</b>")
                        .arg(m->name.toHtmlEscaped(), tets ? tr("dihedral") : tr("triangle"))
                        .arg(report_->min, 0, 'f', 2)
                        .arg(report_->max, 0, 'f', 2));
    for (const auto& [label, value] : report_->facts) facts_->addRow(label + QLatin1Char(':'), new QLabel(value, factsBox_));
  }
  rebuildChart();
}

std::vector<qint64> QualityDock::bars() const { return chart_->bars; }
double QualityDock::binWidth() const { return chart_->width; }

void QualityDock::rebuildChart() {
  QChart* chart = chart_->chart;
  chart->removeAllSeries();
  for (QAbstractAxis* a : chart->axes()) {
    chart->removeAxis(a);
    delete a;
  }
  chart_->bars.clear();
  chart_->set = nullptr;
  if (!report_) return;
  const int width = binWidth_->currentData().toInt();
  chart_->width = width;
  const int n = 180 / width;
  chart_->bars.assign(std::size_t(n), 0);
  const auto& counts = report_->histogram.counts;
  for (std::size_t i = 0; i < counts.size(); ++i) chart_->bars[std::min<std::size_t>(i / std::size_t(width), std::size_t(n - 1))] += counts[i];

  auto* set = new QBarSet(report_->kind == DataKind::TetMesh ? tr("Dihedral angles") : tr("Triangle angles"));
  set->setColor(QColor(0x42, 0x7b, 0xc0));
  set->setBorderColor(QColor(0x2a, 0x50, 0x80));
  qint64 most = 1;
  for (qint64 c : chart_->bars) {
    *set << double(c);
    most = std::max(most, c);
  }
  auto* series = new QBarSeries;
  series->setBarWidth(0.95);
  series->append(set);
  chart->addSeries(series);
  // Bars sit on a hidden category axis; a degree axis over the same width labels them.
  QStringList categories;
  for (int i = 0; i < n; ++i) categories << QString::number(i);
  auto* x = new QBarCategoryAxis;
  x->append(categories);
  x->setVisible(false);
  auto* y = new QValueAxis;
  y->setRange(0, double(most) * 1.08);
  y->setLabelFormat(QStringLiteral("%d"));
  y->setTickCount(5);
  y->applyNiceNumbers();  // round ticks (100000, 200000...) instead of fractions of the tallest bar
  const double top = y->max();
  // Labels with a degree sign: a category axis with its labels on the values.
  auto* degrees = new QCategoryAxis;
  degrees->setRange(0, 180);
  degrees->setStartValue(0);
  for (int d = 0; d <= 180; d += 30) degrees->append(QStringLiteral("%1°").arg(d), d);
  degrees->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(degrees, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  set->setSelectedColor(QColor(0xff, 0x40, 0xff));

  // The minimum and maximum, as vertical lines.
  auto marker = [&](double at, const QColor& color) {
    auto* line = new QLineSeries;
    line->append(at, 0);
    line->append(at, top);
    line->setPen(QPen(color, 2, Qt::DashLine));
    chart->addSeries(line);
    line->attachAxis(degrees);
    line->attachAxis(y);
  };
  marker(report_->min, QColor(0xd3, 0x2f, 0x2f));
  marker(report_->max, QColor(0xf5, 0x7c, 0x00));
  chart->legend()->setVisible(false);
  chart_->set = set;
  connect(set, &QBarSet::clicked, this, &QualityDock::clickBar);
  connect(set, &QBarSet::hovered, this, [this, width](bool on, int index) {
    if (on && index >= 0 && std::size_t(index) < chart_->bars.size())
      chart_->view->setToolTip(tr("%1° to %2°: %3 angles — click to highlight their elements")
                                   .arg(index * width)
                                   .arg((index + 1) * width)
                                   .arg(chart_->bars[std::size_t(index)]));
  });
}

void QualityDock::clickBar(int index) {
  if (!report_ || index < 0 || std::size_t(index) >= chart_->bars.size()) return;
  const double lo = index * chart_->width, hi = lo + chart_->width;
  std::vector<std::int32_t> elements = elementsWithAngleIn(*report_, lo, hi);
  if (chart_->set) {
    chart_->set->deselectAllBars();
    chart_->set->selectBar(index);
  }
  const bool tets = report_->kind == DataKind::TetMesh;
  highlight_->setText(tr("Highlighted %1 %2 with an angle between %3° and %4° (drawn on top, in magenta).")
                          .arg(elements.size())
                          .arg(tets ? tr("tets") : tr("triangles"))
                          .arg(lo)
                          .arg(hi));
  emit highlightRequested(id_, elements);
}

}  // namespace bimesh::studio
