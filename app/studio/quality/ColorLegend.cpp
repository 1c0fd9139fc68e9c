#include "quality/ColorLegend.h"

#include "quality/ColorMap.h"

#include <QPainter>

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
  const int ticks = 6;
  for (int i = 0; i <= ticks; ++i) {
    const double v = lo_ + (hi_ - lo_) * i / ticks;
    const int x = bar.left() + bar.width() * i / ticks;
    const QString label = QString::number(v, 'f', 0) + QChar(0x00B0);
    const int w = fontMetrics().horizontalAdvance(label);
    p.drawText(QPoint(std::clamp(x - w / 2, 0, width() - w), bar.bottom() + h + 2), label);
  }
}

}  // namespace bimesh::studio
