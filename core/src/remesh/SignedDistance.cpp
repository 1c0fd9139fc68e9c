#include <bimesh/core/Error.h>
#include <bimesh/geometry/TriangleBvh.h>
#include <bimesh/geometry/WindingNumber.h>
#include <bimesh/remesh/SignedDistance.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <limits>

namespace bimesh {

namespace {
constexpr double kInsideWinding = 0.5;
}

SignedDistanceField::SignedDistanceField(const TriangleArrays& surface)
    : bvh_(std::make_unique<TriangleBvh>(surface.points, surface.triangles)),
      winding_(std::make_unique<FastWindingNumber>(surface.points, surface.triangles)) {}

SignedDistanceField::~SignedDistanceField() = default;
SignedDistanceField::SignedDistanceField(SignedDistanceField&&) noexcept = default;

bool SignedDistanceField::inside(const Vec3& p) const { return std::abs((*winding_)(p)) >= kInsideWinding; }

double SignedDistanceField::unsignedDistance(const Vec3& p) const {
  return std::sqrt(bvh_->closest(p).distanceSquared);
}

double SignedDistanceField::operator()(const Vec3& p) const {
  const double d = unsignedDistance(p);
  return inside(p) ? d : -d;
}

void SignedDistanceField::evaluate(const std::vector<Vec3>& points, std::vector<double>& out, const Progress* progress) const {
  out.resize(points.size());
  std::vector<double> w;
  winding_->evaluate(points, w);
  if (progress) progress->throwIfCancelled();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 4096), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const double d = std::sqrt(bvh_->closest(points[i]).distanceSquared);
      out[i] = std::abs(w[i]) >= kInsideWinding ? d : -d;
    }
  });
}

GridSpec gridAround(const BoundingBox& box, double spacing, int padding) {
  GridSpec g;
  g.spacing = spacing;
  const Vec3 size = box.size();
  for (int a = 0; a < 3; ++a) g.nodes[a] = int(std::ceil(size[a] / spacing)) + 1 + 2 * padding;
  // Centre the box in the grid.
  const Vec3 extent = spacing * Vec3(g.nodes[0] - 1, g.nodes[1] - 1, g.nodes[2] - 1);
  g.origin = box.center() - 0.5 * extent;
  return g;
}

ScalarGrid signedDistanceGrid(const TriangleArrays& surface, const GridSpec& spec, const Progress* progress,
                              SignedDistanceGridReport* report) {
  ScalarGrid g;
  g.origin = spec.origin;
  g.spacing = spec.spacing;
  g.nodes = spec.nodes;
  const double h = spec.spacing;
  const std::size_t n = g.nodeCount();
  if (n == 0) return g;
  if (n > std::size_t(1) << 31) throw ParamError("the distance grid would have " + std::to_string(n) + " nodes; lower the resolution");
  constexpr float kUnset = std::numeric_limits<float>::infinity();
  g.values.assign(n, kUnset);
  const auto& P = surface.points;
  const auto& T = surface.triangles;

  // 1. Exact distances at the nodes within one cell of a triangle (atomic minimum: the result
  //    does not depend on the order).
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, T.size(), 256), [&](const auto& r) {
    for (std::size_t t = r.begin(); t != r.end(); ++t) {
      const Vec3 &a = P[T[t][0]], &b = P[T[t][1]], &c = P[T[t][2]];
      const Vec3 lo = a.cwiseMin(b).cwiseMin(c) - Vec3::Constant(h), hi = a.cwiseMax(b).cwiseMax(c) + Vec3::Constant(h);
      int i0[3], i1[3];
      for (int ax = 0; ax < 3; ++ax) {
        i0[ax] = std::max(0, int(std::ceil((lo[ax] - g.origin[ax]) / h)));
        i1[ax] = std::min(g.nodes[ax] - 1, int(std::floor((hi[ax] - g.origin[ax]) / h)));
      }
      Vec3 normal = (b - a).cross(c - a);
      const double len = normal.norm();
      const bool hasPlane = len > 0;  // zero-area triangles have none
      if (hasPlane) normal /= len;
      for (int k = i0[2]; k <= i1[2]; ++k)
        for (int j = i0[1]; j <= i1[1]; ++j)
          for (int i = i0[0]; i <= i1[0]; ++i) {
            const Vec3 p = g.position(i, j, k);
            if (hasPlane && std::abs(normal.dot(p - a)) > h) continue;
            const double d = (p - closestPointOnTriangle(p, a, b, c)).norm();
            if (d > h) continue;
            std::atomic_ref<float> slot(g.values[g.index(i, j, k)]);
            float cur = slot.load(std::memory_order_relaxed);
            const float df = float(d);
            while (df < cur && !slot.compare_exchange_weak(cur, df, std::memory_order_relaxed)) {
            }
          }
    }
  });
  if (progress) {
    progress->throwIfCancelled();
    progress->report(0.3, "winding numbers near the surface");
  }

  // 2. Inside or outside at those nodes from the winding number.
  std::vector<std::uint32_t> near;
  {
    std::vector<std::vector<std::uint32_t>> perSlab(g.nodes[2]);
    const std::size_t slab = std::size_t(g.nodes[0]) * g.nodes[1];
    tbb::parallel_for(0, g.nodes[2], [&](int k) {
      for (std::size_t m = k * slab; m < (k + 1) * slab; ++m)
        if (g.values[m] != kUnset) perSlab[k].push_back(std::uint32_t(m));
    });
    for (const auto& s : perSlab) near.insert(near.end(), s.begin(), s.end());
  }
  const FastWindingNumber winding(P, T);
  std::vector<double> nearWinding;
  {
    std::vector<Vec3> queries(near.size());
    for (std::size_t q = 0; q < near.size(); ++q) {
      const auto c = g.coords(near[q]);
      queries[q] = g.position(c[0], c[1], c[2]);
    }
    winding.evaluate(queries, nearWinding);
    const std::vector<double>& w = nearWinding;
    const float tiny = float(1e-6 * h);
    tbb::parallel_for(std::size_t(0), near.size(), [&](std::size_t q) {
      float& v = g.values[near[q]];
      const bool in = std::abs(w[q]) >= kInsideWinding;
      v = std::max(v, tiny);  // never exactly zero: zeros are the snapping's to make
      if (!in) v = -v;
    });
  }
  if (progress) {
    progress->throwIfCancelled();
    progress->report(0.7, "inside and outside regions");
  }

  // 3. The other nodes. The winding number is smooth away from the surface, so it is taken at
  //    the corners of blocks of 4^3 cells: a block without surface whose corners agree clearly
  //    gets their sign; far nodes in blocks that hold surface take the sign of a near neighbour
  //    whose winding number is clear (no surface lies between a node farther than a cell and its
  //    neighbours); the rest (near the rim of a hole, where inside and outside blend) get their
  //    own winding number.
  const float far = float(2 * h);
  const int nx = g.nodes[0], ny = g.nodes[1], nz = g.nodes[2];
  constexpr int kBlock = 4;
  auto blockNodes = [&](int n) {
    std::vector<int> c;
    for (int i = 0; i < n - 1; i += kBlock) c.push_back(i);
    c.push_back(n - 1);
    return c;
  };
  const std::vector<int> bx = blockNodes(nx), by = blockNodes(ny), bz = blockNodes(nz);
  std::vector<Vec3> cornerPoints;
  for (int k : bz)
    for (int j : by)
      for (int i : bx) cornerPoints.push_back(g.position(i, j, k));
  std::vector<double> cornerW;
  winding.evaluate(cornerPoints, cornerW);
  if (progress) progress->throwIfCancelled();
  const int cx = int(bx.size()), cy = int(by.size()), cz = int(bz.size());
  auto cornerAt = [&](int i, int j, int k) { return cornerW[(std::size_t(k) * cy + j) * cx + i]; };
  // Per block: 0 no surface and clear, 1 holds surface, 2 no surface but unclear.
  std::vector<char> blockKind(std::size_t(cx - 1) * (cy - 1) * (cz - 1), 0);
  std::vector<char> blockInside(blockKind.size(), 0);
  tbb::parallel_for(0, cz - 1, [&](int bk) {
    for (int bj = 0; bj < cy - 1; ++bj)
      for (int bi = 0; bi < cx - 1; ++bi) {
        const std::size_t b = (std::size_t(bk) * (cy - 1) + bj) * (cx - 1) + bi;
        bool surface = false;
        for (int k = bz[bk]; k <= bz[bk + 1] && !surface; ++k)
          for (int j = by[bj]; j <= by[bj + 1] && !surface; ++j)
            for (int i = bx[bi]; i <= bx[bi + 1]; ++i)
              if (g.values[g.index(i, j, k)] != kUnset) {
                surface = true;
                break;
              }
        if (surface) {
          blockKind[b] = 1;
          continue;
        }
        int in = 0, out = 0;
        for (int c = 0; c < 8; ++c) {
          const double w = std::abs(cornerAt(bi + (c & 1), bj + (c >> 1 & 1), bk + (c >> 2 & 1)));
          in += w >= kInsideWinding + 0.1;
          out += w <= kInsideWinding - 0.1;
        }
        blockKind[b] = (in == 8 || out == 8) ? 0 : 2;
        blockInside[b] = in == 8;
      }
  });
  auto blockOf = [&](int i, int j, int k) {
    const int bi = std::min(i / kBlock, cx - 2), bj = std::min(j / kBlock, cy - 2), bk = std::min(k / kBlock, cz - 2);
    return (std::size_t(bk) * (cy - 1) + bj) * (cx - 1) + bi;
  };
  // Clear blocks first.
  tbb::parallel_for(0, nz, [&](int k) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        float& v = g.values[g.index(i, j, k)];
        if (v != kUnset) continue;
        const std::size_t b = blockOf(i, j, k);
        if (blockKind[b] == 0) v = blockInside[b] ? far : -far;
      }
  });
  // Far nodes next to the surface: breadth-first from the near nodes, within blocks that hold
  // surface.
  // A node whose winding number is near 1/2 (on the surface, or by a hole's rim) passes on no
  // sign.
  std::vector<std::uint32_t> queue;
  for (std::size_t q = 0; q < near.size(); ++q)
    if (std::abs(std::abs(nearWinding[q]) - kInsideWinding) >= 0.1) queue.push_back(near[q]);
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const auto c = g.coords(queue[q]);
    const bool in = g.values[queue[q]] > 0;
    const int nb[6][3] = {{c[0] - 1, c[1], c[2]}, {c[0] + 1, c[1], c[2]}, {c[0], c[1] - 1, c[2]},
                          {c[0], c[1] + 1, c[2]}, {c[0], c[1], c[2] - 1}, {c[0], c[1], c[2] + 1}};
    for (const auto& m : nb) {
      if (m[0] < 0 || m[1] < 0 || m[2] < 0 || m[0] >= nx || m[1] >= ny || m[2] >= nz) continue;
      const std::size_t id = g.index(m[0], m[1], m[2]);
      if (g.values[id] != kUnset || blockKind[blockOf(m[0], m[1], m[2])] != 1) continue;
      g.values[id] = in ? far : -far;
      queue.push_back(std::uint32_t(id));
    }
  }
  queue = {};
  // Whatever is left: its own winding number.
  std::vector<std::uint32_t> rest;
  for (std::size_t id = 0; id < n; ++id)
    if (g.values[id] == kUnset) rest.push_back(std::uint32_t(id));
  if (!rest.empty()) {
    std::vector<Vec3> points(rest.size());
    for (std::size_t q = 0; q < rest.size(); ++q) {
      const auto c = g.coords(rest[q]);
      points[q] = g.position(c[0], c[1], c[2]);
    }
    std::vector<double> w;
    winding.evaluate(points, w);
    for (std::size_t q = 0; q < rest.size(); ++q) g.values[rest[q]] = std::abs(w[q]) >= kInsideWinding ? far : -far;
  }
  const std::size_t regions = rest.size();
  if (report) {
    report->nearNodes = near.size();
    report->ownWinding = regions;
    report->insideNodes = 0;
    for (float v : g.values) report->insideNodes += v > 0;
  }
  if (progress) progress->report(1.0);
  return g;
}

}  // namespace bimesh
