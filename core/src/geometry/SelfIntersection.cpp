#include <bimesh/geometry/SelfIntersection.h>

#include <bimesh/core/Error.h>
#include <bimesh/geometry/Predicates.h>
#include <bimesh/geometry/TriangleBvh.h>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <string>

namespace bimesh {
namespace {

using Corners = std::array<Vec3, 3>;

// The two coordinates kept when a plane is projected onto a coordinate plane.
struct Projection {
  int i, j;
  int orient(const Vec3& a, const Vec3& b, const Vec3& c) const { return orient2d(a[i], a[j], b[i], b[j], c[i], c[j]); }
};

bool isDegenerate(const Corners& t) {
  for (int k = 0; k < 3; ++k)
    if (Projection{(k + 1) % 3, (k + 2) % 3}.orient(t[0], t[1], t[2]) != 0) return false;
  return true;
}

// A projection under which the (non-degenerate) triangle keeps its area, so that its plane maps
// one to one: the dominant axis of the normal is dropped when exactness allows.
Projection projectionOf(const Corners& t) {
  const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]).cwiseAbs();
  int dominant = 0;
  n.maxCoeff(&dominant);
  for (int step = 0; step < 3; ++step) {
    const int k = (dominant + step) % 3;
    const Projection p{(k + 1) % 3, (k + 2) % 3};
    if (p.orient(t[0], t[1], t[2]) != 0) return p;
  }
  return {0, 1};  // not reached for a non-degenerate triangle
}

bool mixedSigns(int a, int b, int c) { return (a > 0 || b > 0 || c > 0) && (a < 0 || b < 0 || c < 0); }

// x on the line through a and b: whether it lies between them.
bool between(const Vec3& x, const Vec3& a, const Vec3& b, const Projection& p) {
  return std::min(a[p.i], b[p.i]) <= x[p.i] && x[p.i] <= std::max(a[p.i], b[p.i]) &&
         std::min(a[p.j], b[p.j]) <= x[p.j] && x[p.j] <= std::max(a[p.j], b[p.j]);
}

bool segmentsIntersect2d(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Projection& pr) {
  const int d1 = pr.orient(p, q, a), d2 = pr.orient(p, q, b), d3 = pr.orient(a, b, p), d4 = pr.orient(a, b, q);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && between(a, p, q, pr)) || (d2 == 0 && between(b, p, q, pr)) || (d3 == 0 && between(p, a, b, pr)) ||
         (d4 == 0 && between(q, a, b, pr));
}

bool pointInTriangle2d(const Vec3& x, const Corners& t, const Projection& p) {
  return !mixedSigns(p.orient(t[0], t[1], x), p.orient(t[1], t[2], x), p.orient(t[2], t[0], x));
}

// Segment pq and triangle t in t's plane.
bool segmentTriangle2d(const Vec3& p, const Vec3& q, const Corners& t, const Projection& pr) {
  if (pointInTriangle2d(p, t, pr) || pointInTriangle2d(q, t, pr)) return true;
  for (int k = 0; k < 3; ++k)
    if (segmentsIntersect2d(p, q, t[k], t[(k + 1) % 3], pr)) return true;
  return false;
}

// Closed segment pq and closed non-degenerate triangle t.
bool segmentTriangle(const Vec3& p, const Vec3& q, const Corners& t) {
  const int sp = orient3d(t[0], t[1], t[2], p), sq = orient3d(t[0], t[1], t[2], q);
  if (sp == sq && sp != 0) return false;
  if (sp == 0 && sq == 0) return segmentTriangle2d(p, q, t, projectionOf(t));
  // The line through p and q crosses t's plane within the segment: inside t or not.
  return !mixedSigns(orient3d(p, q, t[0], t[1]), orient3d(p, q, t[1], t[2]), orient3d(p, q, t[2], t[0]));
}

// Some corner of one triangle on each strict side of the other's plane, or coplanar.
bool planesStraddle(const Corners& a, const Corners& b) {
  const int s0 = orient3d(a[0], a[1], a[2], b[0]), s1 = orient3d(a[0], a[1], a[2], b[1]),
            s2 = orient3d(a[0], a[1], a[2], b[2]);
  return !((s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0));
}

bool coplanar(const Corners& a, const Corners& b) {
  return orient3d(a[0], a[1], a[2], b[0]) == 0 && orient3d(a[0], a[1], a[2], b[1]) == 0 &&
         orient3d(a[0], a[1], a[2], b[2]) == 0;
}

// Triangles with no common corner meet iff an edge of one meets the other (the ends of their
// intersection lie on edges), or, coplanar, one contains the other.
bool disjointCornersIntersect(const Corners& a, const Corners& b) {
  if (!planesStraddle(a, b) || !planesStraddle(b, a)) return false;
  if (coplanar(a, b)) {
    const Projection p = projectionOf(a);
    for (int k = 0; k < 3; ++k)
      if (segmentTriangle2d(b[k], b[(k + 1) % 3], a, p)) return true;
    return pointInTriangle2d(a[0], b, p);
  }
  for (int k = 0; k < 3; ++k)
    if (segmentTriangle(a[k], a[(k + 1) % 3], b) || segmentTriangle(b[k], b[(k + 1) % 3], a)) return true;
  return false;
}

}  // namespace

bool trianglesIntersect(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b) {
  if (isDegenerate(a) || isDegenerate(b)) return false;
  int shared = 0, sharedA[3], sharedB[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) {
        sharedA[shared] = i;
        sharedB[shared] = j;
        ++shared;
      }
  switch (shared) {
    case 0:
      return disjointCornersIntersect(a, b);
    case 1: {
      // Beyond the shared vertex v, the intersection (a segment from v, or a coplanar wedge)
      // reaches the edge of one triangle opposite v, inside the other.
      const int i = sharedA[0], j = sharedB[0];
      return segmentTriangle(a[(i + 1) % 3], a[(i + 2) % 3], b) || segmentTriangle(b[(j + 1) % 3], b[(j + 2) % 3], a);
    }
    case 2: {
      // Across a shared edge, the planes meet only along it unless they coincide; coplanar
      // triangles overlap when both lie on the same side of it.
      const int ca = 3 - sharedA[0] - sharedA[1], cb = 3 - sharedB[0] - sharedB[1];
      if (orient3d(a[0], a[1], a[2], b[cb]) != 0) return false;
      const Projection p = projectionOf(a);
      const Vec3 &u = a[sharedA[0]], &v = a[sharedA[1]];
      return p.orient(u, v, a[ca]) == p.orient(u, v, b[cb]);
    }
    default:
      return true;  // the same triangle twice
  }
}

std::vector<std::pair<std::int32_t, std::int32_t>> findSelfIntersections(const std::vector<Vec3>& points,
                                                                           const std::vector<Triangle>& triangles,
                                                                           std::size_t limit) {
  using Pair = std::pair<std::int32_t, std::int32_t>;
  std::vector<Pair> found;
  const TriangleBvh tree(points, triangles);  // checks the indices
  if (tree.empty() || limit == 0) return found;
  const std::int32_t n = std::int32_t(triangles.size());
  auto cornersOf = [&](std::int32_t t) -> Corners {
    return {points[triangles[t][0]], points[triangles[t][1]], points[triangles[t][2]]};
  };
  std::vector<char> degenerate(n);
  tbb::parallel_for(tbb::blocked_range<std::int32_t>(0, n, 4096), [&](const tbb::blocked_range<std::int32_t>& r) {
    for (std::int32_t t = r.begin(); t < r.end(); ++t) degenerate[t] = isDegenerate(cornersOf(t));
  });

  // Blocks of triangles in index order: all pairs (i, j) of a block's i are found before the
  // next block starts, so a limit cuts the sorted list at the same place on any thread count.
  constexpr std::int32_t kBlock = 1 << 16;
  tbb::enumerable_thread_specific<std::vector<Pair>> local;
  for (std::int32_t blockBegin = 0; blockBegin < n && found.size() < limit; blockBegin += kBlock) {
    const std::int32_t blockEnd = std::min(n, blockBegin + kBlock);
    tbb::parallel_for(tbb::blocked_range<std::int32_t>(blockBegin, blockEnd, 256),
                      [&](const tbb::blocked_range<std::int32_t>& r) {
                        std::vector<Pair>& out = local.local();
                        for (std::int32_t i = r.begin(); i < r.end(); ++i) {
                          if (degenerate[i]) continue;
                          const Corners a = cornersOf(i);
                          BoundingBox box;
                          for (const Vec3& p : a) box.extend(p);
                          tree.forEachInBox(box, [&](std::int32_t j) {
                            if (j > i && !degenerate[j] && trianglesIntersect(a, cornersOf(j))) out.emplace_back(i, j);
                          });
                        }
                      });
    const std::size_t blockStart = found.size();
    for (std::vector<Pair>& pairs : local) {
      found.insert(found.end(), pairs.begin(), pairs.end());
      pairs.clear();
    }
    std::sort(found.begin() + std::ptrdiff_t(blockStart), found.end());
  }
  if (found.size() > limit) found.resize(limit);
  return found;
}

std::size_t countSelfIntersections(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles) {
  return findSelfIntersections(points, triangles).size();
}

}  // namespace bimesh
