#include <bimesh/geometry/SurfaceDistance.h>

#include <bimesh/core/Error.h>
#include <bimesh/geometry/SpatialOrder.h>
#include <bimesh/geometry/TriangleBvh.h>

#include "geometry/HugePages.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace bimesh {
namespace {

// Uniform in [0, 1) from 53 random bits, the same on every standard library.
double uniform(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1p-53; }

void checkIndices(const TriangleArrays& surface) {
  for (std::size_t t = 0; t < surface.triangles.size(); ++t)
    for (std::int32_t v : surface.triangles[t])
      if (v < 0 || std::size_t(v) >= surface.points.size())
        throw InputError("triangle " + std::to_string(t) + " refers to point " + std::to_string(v) + " of " +
                         std::to_string(surface.points.size()));
}

struct OneSided {
  double max = 0, mean = 0;
};

OneSided oneSided(const std::vector<Vec3>& samples, const TriangleBvh& to) {
  std::vector<double> distance;
  detail::reserveHuge(distance, samples.size());
  distance.resize(samples.size());
  const std::vector<std::uint32_t> order = mortonOrder(samples);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, samples.size(), 512), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t k = r.begin(); k < r.end(); ++k)
      distance[order[k]] = std::sqrt(to.closest(samples[order[k]]).distanceSquared);
  });
  OneSided result;
  double sum = 0;
  for (double d : distance) {  // in sample order, so that the sum never depends on scheduling
    result.max = std::max(result.max, d);
    sum += d;
  }
  if (!distance.empty()) result.mean = sum / double(distance.size());
  return result;
}

}  // namespace

std::vector<Vec3> sampleSurface(const TriangleArrays& surface, std::size_t samples, std::uint64_t seed) {
  checkIndices(surface);
  const auto& p = surface.points;
  std::vector<double> cumulativeArea(surface.triangles.size());
  double total = 0;
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    const Triangle& tr = surface.triangles[t];
    total += 0.5 * (p[tr[1]] - p[tr[0]]).cross(p[tr[2]] - p[tr[0]]).norm();
    cumulativeArea[t] = total;
  }
  std::vector<Vec3> out;
  detail::reserveHuge(out, (total > 0 ? samples : 0) + p.size());
  if (total > 0) {
    std::mt19937_64 rng(seed);
    for (std::size_t k = 0; k < samples; ++k) {
      const double at = uniform(rng) * total;
      const std::size_t t = std::min<std::size_t>(
          std::upper_bound(cumulativeArea.begin(), cumulativeArea.end(), at) - cumulativeArea.begin(),
          cumulativeArea.size() - 1);
      const double s = std::sqrt(uniform(rng)), r = uniform(rng);
      const Triangle& tr = surface.triangles[t];
      out.push_back((1 - s) * p[tr[0]] + s * (1 - r) * p[tr[1]] + s * r * p[tr[2]]);
    }
  }
  std::vector<char> used(p.size(), 0);
  for (const Triangle& tr : surface.triangles)
    for (std::int32_t v : tr) used[v] = 1;
  for (std::size_t v = 0; v < p.size(); ++v)
    if (used[v]) out.push_back(p[v]);
  return out;
}

SurfaceDistanceResult surfaceDistance(const TriangleArrays& a, const TriangleArrays& b, std::size_t samples,
                                      std::uint64_t seed) {
  const OneSided ab = oneSided(sampleSurface(a, samples, seed), TriangleBvh(b.points, b.triangles));
  const OneSided ba = oneSided(sampleSurface(b, samples, seed), TriangleBvh(a.points, a.triangles));
  return {std::max(ab.max, ba.max), 0.5 * (ab.mean + ba.mean), ab.max, ba.max};
}

double oneSidedMax(const TriangleArrays& from, const TriangleArrays& to, std::size_t samples, std::uint64_t seed) {
  return oneSided(sampleSurface(from, samples, seed), TriangleBvh(to.points, to.triangles)).max;
}

}  // namespace bimesh
