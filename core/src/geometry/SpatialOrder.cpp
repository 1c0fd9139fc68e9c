#include <bimesh/geometry/SpatialOrder.h>

#include "geometry/HugePages.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <utility>

namespace bimesh {
namespace {

// The bits of x (below 2^21) spread out to every third bit.
std::uint64_t spread(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

}  // namespace

std::vector<std::uint32_t> mortonOrder(const std::vector<Vec3>& points) {
  BoundingBox box;
  for (const Vec3& p : points)
    if (p.allFinite()) box.extend(p);
  const Vec3 size = box.size();
  const double extent = std::max({size.x(), size.y(), size.z(), 1e-300});
  const double scale = double((1 << 21) - 1) / extent;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
  detail::reserveHuge(keyed, points.size());
  keyed.resize(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      std::uint64_t code = 0;
      if (points[i].allFinite())
        for (int k = 0; k < 3; ++k)
          code |= spread(std::uint64_t(std::clamp((points[i][k] - box.min[k]) * scale, 0.0, double((1 << 21) - 1))))
                  << k;
      keyed[i] = {code, std::uint32_t(i)};
    }
  });
  tbb::parallel_sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order;
  detail::reserveHuge(order, points.size());
  order.resize(points.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
  return order;
}

}  // namespace bimesh
