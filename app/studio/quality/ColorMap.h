#pragma once
// The colours of quality colouring: bad elements red, fair ones yellow, good ones blue.

#include <bimesh/core/Data.h>

#include <QColor>
#include <QString>

namespace bimesh::studio {

// t in [0, 1]: 0 is the worst, 1 the best.
QColor qualityColor(double t);

// What quality colouring shows for a kind of data and the range it maps to colours.
struct QualityScale {
  QString measure;  // "Minimum triangle angle"
  double lo = 0, hi = 60;
};
QualityScale qualityScaleFor(DataKind kind);

}  // namespace bimesh::studio
