#include <bimesh/geometry/TriangleBvh.h>

#include <bimesh/core/Error.h>

#include "geometry/HugePages.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace bimesh {
namespace {

constexpr int kBins = 16;
constexpr std::int32_t kAlwaysLeaf = 4;  // ranges this small are never split
constexpr std::int32_t kMaxLeaf = 8;     // ranges this small become leaves when SAH agrees
constexpr double kTraversalCost = 4.0;   // of a node visit, in triangle tests
// Subtrees bigger than this are built in parallel, and their bins counted in parallel.
constexpr std::int32_t kParallelRange = 1 << 14;
// Below this depth, splits are forced to be medians, so that depth stays under kMaxDepth for
// any 2^31 triangles however SAH would cut them.
constexpr int kMedianDepth = TriangleBvh::kMaxDepth - 32;
// Node pruning keeps boxes whose rounded distance ties or barely exceeds the best, so that the
// answer is the exact minimum over triangles and not the minimum over a rounded bound.
constexpr double kPruneSlack = 1.0 + 1e-12;

// Floats at least one ulp below and above x: boxes built from them contain the double input.
// (float(x) is within half an ulp of x; stepping by |f| 2^-23 moves at least one more.)
float roundedDown(double x) {
  const float f = float(std::clamp(x, -double(std::numeric_limits<float>::max()), double(std::numeric_limits<float>::max())));
  return f - (std::abs(f) * 0x1p-23f + std::numeric_limits<float>::denorm_min());
}

float roundedUp(double x) {
  const float f = float(std::clamp(x, -double(std::numeric_limits<float>::max()), double(std::numeric_limits<float>::max())));
  return f + (std::abs(f) * 0x1p-23f + std::numeric_limits<float>::denorm_min());
}

struct FloatBox {
  std::array<float, 3> lo, hi;
  static constexpr float kInf = std::numeric_limits<float>::infinity();

  static FloatBox empty() { return {{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}}; }
  void extend(const FloatBox& b) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], b.lo[k]);
      hi[k] = std::max(hi[k], b.hi[k]);
    }
  }
  void extend(const std::array<float, 3>& p) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  double halfArea() const {
    if (!(lo[0] <= hi[0] && lo[1] <= hi[1] && lo[2] <= hi[2])) return 0.0;
    const double x = double(hi[0]) - lo[0], y = double(hi[1]) - lo[1], z = double(hi[2]) - lo[2];
    return x * y + y * z + z * x;
  }
};

// A triangle while the tree is built: partitioned in place, so that every level reads memory in
// order. No initialisers: millions are allocated at once and filled in parallel.
struct Item {
  FloatBox box;
  std::int32_t triangle;
  float centroid(int k) const { return 0.5f * (box.lo[k] + box.hi[k]); }
};

// The hottest function of closest-point queries. Plain C++ compiles max(d, 0) to a branch per
// axis, which is mispredicted often; SSE2's max instructions have none.
double boxDistanceSquared(const TriangleBvh::Node& n, const Vec3& q) {
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd();
  const __m128d qxy = _mm_loadu_pd(q.data()), qz = _mm_load_sd(q.data() + 2);
  const __m128d loxy = _mm_cvtps_pd(_mm_setr_ps(n.lo[0], n.lo[1], 0, 0)), hixy = _mm_cvtps_pd(_mm_setr_ps(n.hi[0], n.hi[1], 0, 0));
  const __m128d loz = _mm_set_sd(n.lo[2]), hiz = _mm_set_sd(n.hi[2]);
  const __m128d dxy = _mm_max_pd(_mm_max_pd(_mm_sub_pd(loxy, qxy), _mm_sub_pd(qxy, hixy)), zero);
  const __m128d dz = _mm_max_sd(_mm_max_sd(_mm_sub_sd(loz, qz), _mm_sub_sd(qz, hiz)), zero);
  const __m128d squares = _mm_mul_pd(dxy, dxy);
  return _mm_cvtsd_f64(_mm_add_sd(_mm_add_sd(squares, _mm_unpackhi_pd(squares, squares)), _mm_mul_sd(dz, dz)));
#else
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = std::max({double(n.lo[k]) - q[k], q[k] - double(n.hi[k]), 0.0});
    d2 += d * d;
  }
  return d2;
#endif
}

// What a range of items spans: the union of their boxes and the bounds of their centroids.
struct Bounds {
  FloatBox box = FloatBox::empty(), centroids = FloatBox::empty();
  std::int32_t count = 0;
  void add(const Item& item) {
    box.extend(item.box);
    centroids.extend(std::array<float, 3>{item.centroid(0), item.centroid(1), item.centroid(2)});
    ++count;
  }
  void join(const Bounds& o) {
    box.extend(o.box);
    centroids.extend(o.centroids);
    count += o.count;
  }
};

struct Bin {
  FloatBox box = FloatBox::empty();
  std::int32_t count = 0;
  void join(const Bin& o) {
    box.extend(o.box);
    count += o.count;
  }
};

using Bins = std::array<Bin, kBins>;

struct Split {
  std::int32_t mid;  // the begin of the range: no split, a leaf
  Bounds left, right;
};

// Ranges are cut along the longest extent of their centroids, at the bin boundary of least
// surface area heuristic cost. Min, max and counts are exact whatever order they are combined
// in, so the parallel reductions give the same tree on any number of threads.
class Builder {
public:
  explicit Builder(Item* items) : items_(items) {}

  Bounds boundsOf(std::int32_t begin, std::int32_t end) const {
    return reduce<Bounds>(begin, end, [](Bounds& b, const Item& item) { b.add(item); });
  }

  void build(std::int32_t begin, std::int32_t end, int depth, const Bounds& bounds, std::vector<TriangleBvh::Node>& out) {
    const std::size_t self = out.size();
    out.push_back({bounds.box.lo, bounds.box.hi, begin, end - begin});
    const Split split = splitOf(begin, end, depth, bounds);
    if (split.mid == begin) return;
    out[self].count = 0;
    const std::int32_t mid = split.mid;
    if (end - begin > kParallelRange) {
      std::vector<TriangleBvh::Node> left, right;
      detail::reserveHuge(left, std::size_t(mid - begin));  // about three times what is needed
      detail::reserveHuge(right, std::size_t(end - mid));
      tbb::parallel_invoke([&] { build(begin, mid, depth + 1, split.left, left); },
                           [&] { build(mid, end, depth + 1, split.right, right); });
      append(left, out);
      out[self].first = std::int32_t(out.size());
      append(right, out);
    } else {
      build(begin, mid, depth + 1, split.left, out);
      out[self].first = std::int32_t(out.size());
      build(mid, end, depth + 1, split.right, out);
    }
  }

private:
  static void append(const std::vector<TriangleBvh::Node>& subtree, std::vector<TriangleBvh::Node>& out) {
    const std::int32_t offset = std::int32_t(out.size());
    for (TriangleBvh::Node node : subtree) {
      if (!node.isLeaf()) node.first += offset;
      out.push_back(node);
    }
  }

  template <class T, class Accumulate>
  T reduce(std::int32_t begin, std::int32_t end, Accumulate accumulate) const {
    if (end - begin <= kParallelRange) {
      T value{};
      for (std::int32_t i = begin; i < end; ++i) accumulate(value, items_[i]);
      return value;
    }
    return tbb::parallel_reduce(
        tbb::blocked_range<std::int32_t>(begin, end, 4096), T{},
        [&](const tbb::blocked_range<std::int32_t>& r, T value) {
          for (std::int32_t i = r.begin(); i < r.end(); ++i) accumulate(value, items_[i]);
          return value;
        },
        [](T a, const T& b) {
          join(a, b);
          return a;
        });
  }

  static void join(Bounds& a, const Bounds& b) { a.join(b); }
  static void join(Bins& a, const Bins& b) {
    for (int i = 0; i < kBins; ++i) a[i].join(b[i]);
  }

  static int binOf(float coordinate, float lo, float scale) {
    const float f = (coordinate - lo) * scale;
    return f >= kBins - 1 ? kBins - 1 : (f > 0 ? int(f) : 0);  // NaN goes to bin 0
  }

  Split splitOf(std::int32_t begin, std::int32_t end, int depth, const Bounds& bounds) {
    const std::int32_t n = end - begin;
    if (n <= kAlwaysLeaf) return {begin, {}, {}};
    int k = 0;
    float extent = -1;
    for (int axis = 0; axis < 3; ++axis) {
      const float e = bounds.centroids.hi[axis] - bounds.centroids.lo[axis];
      if (e > extent) extent = e, k = axis;
    }
    if (depth >= kMedianDepth || !(extent > 0)) return medianSplit(begin, end, k);

    const float lo = bounds.centroids.lo[k], scale = float(kBins) / extent;
    const Bins bins = reduce<Bins>(begin, end, [&](Bins& b, const Item& item) {
      Bin& bin = b[binOf(item.centroid(k), lo, scale)];
      bin.box.extend(item.box);
      ++bin.count;
    });
    Bins right;  // right[i]: bins i and above
    right[kBins - 1] = bins[kBins - 1];
    for (int i = kBins - 2; i > 0; --i) {
      right[i] = right[i + 1];
      right[i].join(bins[i]);
    }
    double bestCost = std::numeric_limits<double>::infinity();
    int bestBin = -1;
    Bin left;
    for (int i = 0; i < kBins - 1; ++i) {
      left.join(bins[i]);
      if (left.count == 0 || left.count == n) continue;
      const double cost = left.box.halfArea() * left.count + right[i + 1].box.halfArea() * right[i + 1].count;
      if (cost < bestCost) bestCost = cost, bestBin = i;
    }
    if (bestBin < 0) return medianSplit(begin, end, k);
    // A leaf costs n triangle tests; a cut a few of them for the extra nodes (and their cache
    // misses) plus the tests of both sides.
    const double area = bounds.box.halfArea();
    if (n <= kMaxLeaf && !(area > 0 && n * area > kTraversalCost * area + bestCost)) return {begin, {}, {}};

    Split split = partition(begin, end, [&](const Item& item) { return binOf(item.centroid(k), lo, scale) <= bestBin; });
    left = {};
    for (int i = 0; i <= bestBin; ++i) left.join(bins[i]);
    split.left.box = left.box;
    split.right.box = right[bestBin + 1].box;
    return split;
  }

  // Items going left first (Hoare's partition), with the centroid bounds and counts of both
  // sides found on the way.
  template <class GoesLeft>
  Split partition(std::int32_t begin, std::int32_t end, GoesLeft goesLeft) {
    Split split;
    Item *l = items_ + begin, *r = items_ + end;
    auto addCentroid = [](Bounds& b, const Item& item) {
      b.centroids.extend(std::array<float, 3>{item.centroid(0), item.centroid(1), item.centroid(2)});
    };
    while (true) {
      while (l < r && goesLeft(*l)) addCentroid(split.left, *l++);
      while (l < r && !goesLeft(r[-1])) addCentroid(split.right, *--r);
      if (l == r) break;
      std::swap(*l, *--r);
      addCentroid(split.left, *l++);
      addCentroid(split.right, *r);
    }
    split.mid = std::int32_t(l - items_);
    split.left.count = split.mid - begin;
    split.right.count = end - split.mid;
    return split;
  }

  // Halves the range along axis k (ties by triangle index).
  Split medianSplit(std::int32_t begin, std::int32_t end, int k) {
    const std::int32_t mid = begin + (end - begin) / 2;
    std::nth_element(items_ + begin, items_ + mid, items_ + end, [k](const Item& a, const Item& b) {
      return a.centroid(k) < b.centroid(k) || (!(b.centroid(k) < a.centroid(k)) && a.triangle < b.triangle);
    });
    return {mid, boundsOf(begin, mid), boundsOf(mid, end)};
  }

  Item* items_;
};

Vec3 closestPointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (!(length2 > 0)) return a;
  return a + std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) * ab;
}

// A ray prepared for the watertight test of Woop, Benthin and Wald (JCGT 2013): coordinates are
// permuted so that z is the dominant direction and sheared so that the ray is the z axis.
struct Ray {
  Vec3 origin, direction, inverse;
  int kx = 0, ky = 1, kz = 2;
  double sx = 0, sy = 0, sz = 0;

  Ray(const Vec3& o, const Vec3& d) : origin(o), direction(d), inverse(d.cwiseInverse()) {
    d.cwiseAbs().maxCoeff(&kz);
    kx = (kz + 1) % 3;
    ky = (kx + 1) % 3;
    if (d[kz] < 0) std::swap(kx, ky);
    sx = d[kx] / d[kz];
    sy = d[ky] / d[kz];
    sz = 1.0 / d[kz];
  }

  // Entry parameter into box within [0, tMax], or NaN for a miss. The exit is widened by a few
  // ulps so that rounding never loses a box the ray grazes.
  double enter(const TriangleBvh::Node& box, double tMax) const {
    double t0 = 0, t1 = tMax;
    for (int k = 0; k < 3; ++k) {
      if (direction[k] == 0) {
        if (origin[k] < box.lo[k] || origin[k] > box.hi[k]) return std::nan("");
        continue;
      }
      double tNear = (box.lo[k] - origin[k]) * inverse[k], tFar = (box.hi[k] - origin[k]) * inverse[k];
      if (tNear > tFar) std::swap(tNear, tFar);
      t0 = std::max(t0, tNear);
      t1 = std::min(t1, tFar * (1 + 4 * std::numeric_limits<double>::epsilon()));
      if (t0 > t1) return std::nan("");
    }
    return t0;
  }

  // Parameter of the hit with triangle abc, or NaN. Edges and vertices count as hits.
  double hit(const Vec3& a, const Vec3& b, const Vec3& c) const {
    const Vec3 A = a - origin, B = b - origin, C = c - origin;
    const double ax = A[kx] - sx * A[kz], ay = A[ky] - sy * A[kz];
    const double bx = B[kx] - sx * B[kz], by = B[ky] - sy * B[kz];
    const double cx = C[kx] - sx * C[kz], cy = C[ky] - sy * C[kz];
    const double u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
    if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return std::nan("");
    const double det = u + v + w;
    if (det == 0) return std::nan("");
    return (u * sz * A[kz] + v * sz * B[kz] + w * sz * C[kz]) / det;
  }
};

// Ericson's region method; see closestPointOnTriangle. Internal, so that the hot loops can inline
// it (an exported function may be interposed, and calls to it cannot be inlined).
Vec3 closestPoint(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  // An edge region counts only for an edge of some length: a zero-length edge's region says
  // nothing about where the rest of a zero-area triangle is.
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0 && d1 - d3 > 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0 && d2 - d6 > 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0 && (d4 - d3) + (d5 - d6) > 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = va + vb + vc;
  if (va >= 0 && vb >= 0 && vc >= 0 && denom > 0) return a + (vb / denom) * ab + (vc / denom) * ac;
  // Rounding in a (nearly) zero-area triangle left no consistent region: its nearest point is
  // on an edge.
  Vec3 best = closestPointOnSegment(p, a, b);
  for (const Vec3& q : {closestPointOnSegment(p, b, c), closestPointOnSegment(p, c, a)})
    if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
  return best;
}

}  // namespace

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) { return closestPoint(p, a, b, c); }

TriangleBvh::TriangleBvh(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles) {
  if (triangles.empty()) return;
  if (triangles.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw InputError("too many triangles for a triangle tree: " + std::to_string(triangles.size()));
  const std::int32_t n = std::int32_t(triangles.size());
  for (std::int32_t t = 0; t < n; ++t)
    for (std::int32_t v : triangles[t])
      if (v < 0 || std::size_t(v) >= points.size())
        throw InputError("triangle " + std::to_string(t) + " refers to point " + std::to_string(v) + " of " +
                         std::to_string(points.size()));

  const std::unique_ptr<Item[]> items(new Item[n]);
  detail::adviseHugePages(items.get(), n * sizeof(Item));
  tbb::parallel_for(tbb::blocked_range<std::int32_t>(0, n, 4096), [&](const tbb::blocked_range<std::int32_t>& r) {
    for (std::int32_t t = r.begin(); t < r.end(); ++t) {
      BoundingBox box;
      for (std::int32_t v : triangles[t]) box.extend(points[v]);
      Item& item = items[t];
      for (int k = 0; k < 3; ++k) {
        item.box.lo[k] = roundedDown(box.min[k]);
        item.box.hi[k] = roundedUp(box.max[k]);
      }
      item.triangle = t;
    }
  });
  bounds_ = tbb::parallel_reduce(
      tbb::blocked_range<std::int32_t>(0, n, 4096), BoundingBox{},
      [&](const tbb::blocked_range<std::int32_t>& r, BoundingBox box) {
        for (std::int32_t t = r.begin(); t < r.end(); ++t)
          for (std::int32_t v : triangles[t]) box.extend(points[v]);
        return box;
      },
      [](BoundingBox a, const BoundingBox& b) {
        a.extend(b);
        return a;
      });
  detail::reserveHuge(nodes_, std::size_t(n));  // about three times what is needed; pages are touched as nodes come
  Builder builder(items.get());
  builder.build(0, n, 0, builder.boundsOf(0, n), nodes_);

  // Points renumbered in order of first use, so that a leaf's corners sit together in memory.
  detail::reserveHuge(triangleIds_, n);
  detail::reserveHuge(slotTriangles_, n);
  triangleIds_.resize(n);
  slotTriangles_.resize(n);
  std::vector<std::int32_t> renumbered, original;
  detail::reserveHuge(renumbered, points.size());
  renumbered.assign(points.size(), -1);
  detail::reserveHuge(original, std::min(points.size(), 3 * std::size_t(n)));
  for (std::int32_t s = 0; s < n; ++s) {
    triangleIds_[s] = items[s].triangle;
    const Triangle& t = triangles[items[s].triangle];
    for (int c = 0; c < 3; ++c) {
      std::int32_t& id = renumbered[t[c]];
      if (id < 0) {
        id = std::int32_t(original.size());
        original.push_back(t[c]);
      }
      slotTriangles_[s][c] = id;
    }
  }
  detail::reserveHuge(points_, original.size());
  points_.resize(original.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, original.size(), 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) points_[i] = points[original[i]];
  });
}

TriangleBvh::ClosestHit TriangleBvh::closest(const Vec3& q, double maxDistanceSquared) const {
  // Only the distance, index and slot are tracked on the way (without branches: which triangle
  // of a leaf is nearest is unpredictable); the point is found again at the end.
  double best = maxDistanceSquared, limit = best * kPruneSlack;
  std::int32_t bestSlot = -1, bestId = std::numeric_limits<std::int32_t>::max();
  struct Pending {
    std::int32_t node;
    double distanceSquared;
  };
  Pending stack[kMaxDepth + 1];
  int top = 0;
  if (!nodes_.empty()) stack[top++] = {0, boxDistanceSquared(nodes_[0], q)};
  while (top > 0) {
    const Pending pending = stack[--top];
    if (pending.distanceSquared > limit) continue;
    const Node& node = nodes_[pending.node];
    if (node.isLeaf()) {
      for (std::int32_t slot = node.first; slot < node.first + node.count; ++slot) {
        const Triangle& t = slotTriangles_[slot];
        const double d2 = (closestPoint(q, points_[t[0]], points_[t[1]], points_[t[2]]) - q).squaredNorm();
        const std::int32_t id = triangleIds_[slot];
        const bool better = d2 < best || (d2 == best && id < bestId);
        best = better ? d2 : best;
        bestId = better ? id : bestId;
        bestSlot = better ? slot : bestSlot;
      }
      limit = best * kPruneSlack;
      continue;
    }
    // Children near enough are pushed, the nearer last so that it is visited first.
    Pending near{pending.node + 1, boxDistanceSquared(nodes_[pending.node + 1], q)};
    Pending far{node.first, boxDistanceSquared(nodes_[node.first], q)};
    if (far.distanceSquared < near.distanceSquared) std::swap(near, far);
    if (far.distanceSquared <= limit) stack[top++] = far;
    if (near.distanceSquared <= limit) stack[top++] = near;
  }
  if (bestSlot < 0) return {};
  const Triangle& t = slotTriangles_[bestSlot];
  const Vec3 point = closestPoint(q, points_[t[0]], points_[t[1]], points_[t[2]]);
  return {(point - q).squaredNorm(), point, bestId};
}

TriangleBvh::RayHit TriangleBvh::firstHit(const Vec3& origin, const Vec3& direction, double maxT) const {
  constexpr std::int32_t kNone = std::numeric_limits<std::int32_t>::max();
  if (nodes_.empty() || !(direction.squaredNorm() > 0) || !direction.allFinite() || !(maxT >= 0)) return {};
  const Ray ray(origin, direction);
  RayHit best{maxT, kNone};
  struct Pending {
    std::int32_t node;
    double t;
  };
  Pending stack[kMaxDepth + 1];
  int top = 0;
  const double rootT = ray.enter(nodes_[0], maxT);
  if (!std::isnan(rootT)) stack[top++] = {0, rootT};
  while (top > 0) {
    const Pending pending = stack[--top];
    if (pending.t > best.t) continue;
    const Node& node = nodes_[pending.node];
    if (node.isLeaf()) {
      for (std::int32_t slot = node.first; slot < node.first + node.count; ++slot) {
        const Triangle& corners = slotTriangles_[slot];
        const double t = ray.hit(points_[corners[0]], points_[corners[1]], points_[corners[2]]);
        if (!(t >= 0 && t <= best.t)) continue;
        const std::int32_t id = triangleIds_[slot];
        if (t < best.t || id < best.triangle) best = {t, id};
      }
      continue;
    }
    Pending near{pending.node + 1, ray.enter(nodes_[pending.node + 1], best.t)};
    Pending far{node.first, ray.enter(nodes_[node.first], best.t)};
    if (far.t < near.t || std::isnan(near.t)) std::swap(near, far);
    if (!std::isnan(far.t)) stack[top++] = far;
    if (!std::isnan(near.t)) stack[top++] = near;
  }
  if (best.triangle == kNone) return {};
  return best;
}

}  // namespace bimesh
