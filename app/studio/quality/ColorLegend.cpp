#include "quality/ColorLegend.h"

#include "quality/ColorMap.h"

#include <QPainter>

#include <cmath>
#include <vector>

namespace bimesh::studio {

ColorLegend::ColorLegend(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("qualityLegend"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void ColorLegend::setScale(const QString& measure, double lo, double hi) {
  measure_ = measure;
  lo_ = lo;
  hi_ = hi;
  update();
}

QSize ColorLegend::sizeHint() const { return QSize(400, fontMetrics().height() * 2 + 14); }

void ColorLegend::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const int h = fontMetrics().height();
  const int textWidth = fontMetrics().horizontalAdvance(measure_) + 16;
  const QRect bar(textWidth, 4, std::max(40, width() - textWidth - 12), h);
  p.drawText(QRect(4, 4, textWidth - 8, h), Qt::AlignVCenter | Qt::AlignLeft, measure_);
  QLinearGradient g(bar.topLeft(), bar.topRight());
  for (int i = 0; i <= 8; ++i) g.setColorAt(i / 8.0, qualityColor(i / 8.0));
  p.fillRect(bar, g);
  p.setPen(palette().color(QPalette::Mid));
  p.drawRect(bar.adjusted(0, 0, -1, -1));
  p.setPen(palette().color(QPalette::WindowText));
  // A label every 10°, and the upper end.
  std::vector<double> ticks;
  for (double v = std::ceil(lo_ / 10) * 10; v < hi_ - 2; v += 10) ticks.push_back(v);
  ticks.push_back(hi_);
  for (double v : ticks) {
    const int x = bar.left() + int(bar.width() * (v - lo_) / std::max(1e-9, hi_ - lo_));
    const QString label = QString::number(v, 'f', v == std::round(v) ? 0 : 1) + QChar(0x00B0);
    const int w = fontMetrics().horizontalAdvance(label);
    p.drawText(QPoint(std::clamp(x - w / 2, 0, width() - w), bar.bottom() + h + 2), label);
  }
}

}  // namespace bimesh::studio
