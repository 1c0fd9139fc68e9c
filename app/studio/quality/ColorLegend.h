#pragma once
// The legend of quality colouring: the colour ramp with the measure and its range in degrees.

#include <QWidget>

namespace bimesh::studio {

class ColorLegend : public QWidget {
  Q_OBJECT
public:
  explicit ColorLegend(QWidget* parent = nullptr);
  void setScale(const QString& measure, double lo, double hi);
  QSize sizeHint() const override;

protected:
  void paintEvent(QPaintEvent*) override;

private:
  QString measure_;
  double lo_ = 0, hi_ = 60;
};

}  // namespace bimesh::studio
