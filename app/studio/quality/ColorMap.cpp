#include "quality/ColorMap.h"

#include <QCoreApplication>

#include <algorithm>
#include <array>
#include <cmath>

namespace bimesh::studio {

QColor qualityColor(double t) {
  // Red, orange, yellow, green, blue: easy to tell apart and reads "bad to good".
  static const std::array<std::array<double, 3>, 5> stops{{{0.84, 0.15, 0.16}, {0.96, 0.55, 0.18}, {0.98, 0.86, 0.30},
                                                          {0.45, 0.78, 0.42}, {0.22, 0.49, 0.78}}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * double(stops.size() - 1);
  const int i = std::min(int(t), int(stops.size()) - 2);
  const double u = t - i;
  const auto& a = stops[i];
  const auto& b = stops[i + 1];
  return QColor::fromRgbF(float(a[0] + (b[0] - a[0]) * u), float(a[1] + (b[1] - a[1]) * u), float(a[2] + (b[2] - a[2]) * u));
}

QualityScale qualityScaleFor(DataKind kind) {
  if (kind == DataKind::TetMesh)
    // 70.53° is the dihedral angle of the regular tetrahedron.
    return {QCoreApplication::translate("bimesh::studio", "Minimum dihedral angle"), 0.0, 70.53};
  return {QCoreApplication::translate("bimesh::studio", "Minimum triangle angle"), 0.0, 60.0};
}

}  // namespace bimesh::studio
