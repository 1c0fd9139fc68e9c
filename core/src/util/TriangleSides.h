#pragma once
// The sides of triangles sorted by their vertex pair, in linear time: a counting sort by the low
// vertex (sides land in their bucket in face order), then each small bucket stably sorted by the
// pair. Equal pairs therefore stay in face order, then side order: a total order, the same on
// every run.

#include <bimesh/mesh/SurfaceMesh.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace bimesh::util {

// The key of side (a, b): low << 32 | high.
inline std::uint64_t sideKey(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a);
}

// make(face, side k, from, to) builds a record with a `key` member equal to sideKey(from, to)
// for side k (from corner k to corner k + 1) of each face for which use(face) holds.
template <class Record, class Use, class Make>
std::vector<Record> sortedTriangleSides(const std::vector<Triangle>& faces, std::size_t vertexCount, Use&& use,
                                        Make&& make) {
  std::vector<std::uint32_t> start(vertexCount + 1, 0);
  for (std::uint32_t f = 0; f < faces.size(); ++f) {
    if (!use(f)) continue;
    for (int k = 0; k < 3; ++k) ++start[std::uint32_t(std::min(faces[f][k], faces[f][(k + 1) % 3])) + 1];
  }
  for (std::size_t v = 1; v <= vertexCount; ++v) start[v] += start[v - 1];
  std::vector<Record> sides(start[vertexCount]);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t f = 0; f < faces.size(); ++f) {
      if (!use(f)) continue;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = faces[f][k], b = faces[f][(k + 1) % 3];
        sides[fill[std::min(a, b)]++] = make(f, k, a, b);
      }
    }
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertexCount, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v)
      std::stable_sort(sides.begin() + start[v], sides.begin() + start[v + 1],
                       [](const Record& x, const Record& y) { return x.key < y.key; });
  });
  return sides;
}

}  // namespace bimesh::util
