#include "TiledSurfaces.h"

#include <cmath>
#include <random>

namespace bimesh::test {

TriangleArrays tileContours(const TiledShape& shape) {
  TriangleArrays a;
  std::vector<std::int32_t> first;  // index of each contour's first point
  std::vector<std::int32_t> count;
  for (int s = 0; s < shape.slices; ++s) {
    const auto c = shape.contour(s);
    first.push_back(std::int32_t(a.points.size()));
    count.push_back(std::int32_t(c.size()));
    for (const auto& p : c) a.points.push_back(Vec3(p.x(), p.y(), s * shape.sliceSpacing));
  }
  auto at = [&](int s, int i) { return first[s] + (i % count[s]); };
  for (int s = 0; s + 1 < shape.slices; ++s) {
    // Start the upper contour at the point nearest to the lower one's start.
    int j0 = 0;
    double best = 1e300;
    for (int j = 0; j < count[s + 1]; ++j) {
      const double d = (a.points[at(s + 1, j)] - a.points[at(s, 0)]).squaredNorm();
      if (d < best) {
        best = d;
        j0 = j;
      }
    }
    int i = 0, j = 0;
    while (i < count[s] || j < count[s + 1]) {
      const Vec3& li = a.points[at(s, i)];
      const Vec3& uj = a.points[at(s + 1, j0 + j)];
      const bool advanceLower = j >= count[s + 1] ||
                                (i < count[s] && (a.points[at(s, i + 1)] - uj).squaredNorm() <
                                                     (a.points[at(s + 1, j0 + j + 1)] - li).squaredNorm());
      if (advanceLower) {
        a.triangles.push_back({at(s, i), at(s, i + 1), at(s + 1, j0 + j)});
        ++i;
      } else {
        a.triangles.push_back({at(s, i), at(s + 1, j0 + j + 1), at(s + 1, j0 + j)});
        ++j;
      }
    }
  }
  // Caps: fans from the first vertex, as contour tilers close the ends.
  for (int k = 1; k + 1 < count[0]; ++k) a.triangles.push_back({at(0, 0), at(0, k + 1), at(0, k)});
  const int top = shape.slices - 1;
  for (int k = 1; k + 1 < count[top]; ++k) a.triangles.push_back({at(top, 0), at(top, k), at(top, k + 1)});
  return a;
}

TriangleArrays tiledTube(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-0.25, 0.25);
  std::uniform_int_distribution<int> points(24, 40);
  TiledShape shape;
  shape.slices = 40;
  shape.contour = [&](int s) {
    const int n = points(rng);
    const double r = 6.0 + 1.5 * std::sin(0.3 * s);
    const Eigen::Vector2d centre(2.0 * std::sin(0.15 * s), 1.5 * std::cos(0.1 * s));
    const double phase = 0.7 * s;  // each slice starts elsewhere, as manual contours do
    std::vector<Eigen::Vector2d> c;
    for (int k = 0; k < n; ++k) {
      const double t = phase + 2 * M_PI * k / n;
      c.push_back(centre + (r + noise(rng)) * Eigen::Vector2d(std::cos(t), std::sin(t)));
    }
    return c;
  };
  return tileContours(shape);
}

TriangleArrays tiledBean(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-0.2, 0.2);
  TiledShape shape;
  shape.slices = 36;
  shape.contour = [&](int s) {
    const int n = 36;
    const Eigen::Vector2d centre(3.0 * std::sin(M_PI * s / 35.0), 0.0);  // the tube bends
    std::vector<Eigen::Vector2d> c;
    for (int k = 0; k < n; ++k) {
      const double t = 2 * M_PI * k / n;
      // A bean: a circle with a dent on one side.
      const double r = 7.0 - 1.2 * std::exp(-std::pow(std::remainder(t - M_PI, 2 * M_PI), 2) / 0.3) + noise(rng);
      c.push_back(centre + r * Eigen::Vector2d(std::cos(t), 0.8 * std::sin(t)));
    }
    // Start the fan on the dent side, so the cap fans fold over the dent.
    std::rotate(c.begin(), c.begin() + n / 2, c.end());
    return c;
  };
  return tileContours(shape);
}

}  // namespace bimesh::test
