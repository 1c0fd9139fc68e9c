#pragma once
// The quality of one model's mesh, as the quality dock and quality colouring show it: every
// element's angles (triangle corners or tet dihedrals), their histogram, and the numbers of the
// core's analysis (which agree with meshcheck.py).

#include <bimesh/core/Data.h>
#include <bimesh/core/Progress.h>
#include <bimesh/quality/Quality.h>

#include <QString>

#include <memory>
#include <utility>
#include <vector>

namespace bimesh::studio {

struct QualityReport {
  DataKind kind = DataKind::None;
  const void* identity = nullptr;  // the data it describes
  int anglesPerElement = 3;        // 3 for triangles, 6 for tets
  std::vector<float> angles;       // per element, degrees; NaN for deleted faces
  std::vector<float> elementMin;   // per element: its smallest angle
  Histogram histogram;             // every angle, 1° bins over [0, 180]
  double min = 0, max = 0;
  std::vector<std::pair<QString, QString>> facts;  // label, value

  std::size_t elementCount() const { return elementMin.size(); }
};

// Null when the data is neither a surface nor a tet mesh. Polls progress for cancellation.
std::shared_ptr<const QualityReport> computeQuality(const Data& data, const Progress& progress);

// Elements with at least one angle in [lo, hi).
std::vector<std::int32_t> elementsWithAngleIn(const QualityReport& report, double lo, double hi);

}  // namespace bimesh::studio
