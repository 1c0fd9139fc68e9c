#include <bimesh/core/Error.h>
#include <bimesh/tet/Octree.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace bimesh {

std::uint64_t octantKey(const Octant& o) {
  return (std::uint64_t(o.level) << 57) | (std::uint64_t(o.x) << 38) | (std::uint64_t(o.y) << 19) | std::uint64_t(o.z);
}

namespace {

constexpr int kMaxLevel = 18;  // 19 bits per coordinate in the key

// Triangle-box overlap by the separating axis theorem (Akenine-Moeller).
bool triangleOverlapsBox(const Vec3& centre, const Vec3& half, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 v0 = a - centre, v1 = b - centre, v2 = c - centre;
  const Vec3 e[3] = {v1 - v0, v2 - v1, v0 - v2};
  // The nine edge-axis cross products.
  for (int i = 0; i < 3; ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 u = Vec3::Zero();
      u[axis] = 1.0;
      const Vec3 n = u.cross(e[i]);
      const double p0 = n.dot(v0), p1 = n.dot(v1), p2 = n.dot(v2);
      const double r = half.x() * std::abs(n.x()) + half.y() * std::abs(n.y()) + half.z() * std::abs(n.z());
      if (std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r) return false;
    }
  }
  // The box's own axes.
  for (int axis = 0; axis < 3; ++axis) {
    if (std::min({v0[axis], v1[axis], v2[axis]}) > half[axis] || std::max({v0[axis], v1[axis], v2[axis]}) < -half[axis])
      return false;
  }
  // The triangle's plane.
  const Vec3 n = e[0].cross(e[1]);
  const double d = n.dot(v0);
  const double r = half.x() * std::abs(n.x()) + half.y() * std::abs(n.y()) + half.z() * std::abs(n.z());
  return std::abs(d) <= r;
}

// The largest angle between two of the normals (degrees); exact for a few, a cone bound beyond.
double normalSpread(const std::vector<Vec3>& normals, const std::vector<std::int32_t>& tris) {
  if (tris.size() < 2) return 0.0;
  double minDot = 1.0;
  if (tris.size() <= 24) {
    for (std::size_t i = 0; i < tris.size(); ++i)
      for (std::size_t j = i + 1; j < tris.size(); ++j) minDot = std::min(minDot, normals[tris[i]].dot(normals[tris[j]]));
    return std::acos(std::clamp(minDot, -1.0, 1.0)) * 180.0 / M_PI;
  }
  Vec3 mean = Vec3::Zero();
  for (std::int32_t t : tris) mean += normals[t];
  if (mean.norm() < 1e-6 * double(tris.size())) return 180.0;
  mean.normalize();
  for (std::int32_t t : tris) minDot = std::min(minDot, normals[t].dot(mean));
  return std::min(180.0, 2.0 * std::acos(std::clamp(minDot, -1.0, 1.0)) * 180.0 / M_PI);
}

}  // namespace

BoundingBox Octree::box(const Octant& o) const {
  const double s = cellSize(o.level);
  BoundingBox b;
  b.min = origin_ + s * Vec3(o.x, o.y, o.z);
  b.max = b.min + Vec3::Constant(s);
  return b;
}

Octree Octree::uniform(const Vec3& origin, double size, int depth) {
  Octree t;
  t.origin_ = origin;
  t.size_ = size;
  t.depth_ = depth;
  const std::uint32_t n = 1u << depth;
  for (std::uint32_t z = 0; z < n; ++z)
    for (std::uint32_t y = 0; y < n; ++y)
      for (std::uint32_t x = 0; x < n; ++x) t.leaves_.push_back({std::uint8_t(depth), x, y, z});
  t.index();
  return t;
}

Octree Octree::build(const TriangleArrays& surface, const Vec3& origin, double size, const OctreeOptions& options,
                     const Progress* progress) {
  if (options.maxDepth < 1 || options.maxDepth > kMaxLevel)
    throw ParamError("the octree depth must be between 1 and " + std::to_string(kMaxLevel));
  Octree t;
  t.origin_ = origin;
  t.size_ = size;
  std::vector<Vec3> normals(surface.triangles.size());
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const Triangle& f = surface.triangles[i];
    const Vec3 n = (surface.points[f[1]] - surface.points[f[0]]).cross(surface.points[f[2]] - surface.points[f[0]]);
    normals[i] = n.norm() > 0 ? Vec3(n.normalized()) : Vec3::Zero();
  }
  struct Work {
    Octant octant;
    std::vector<std::int32_t> triangles;
  };
  std::vector<Work> level(1);
  level[0].octant = {0, 0, 0, 0};
  level[0].triangles.resize(surface.triangles.size());
  for (std::size_t i = 0; i < surface.triangles.size(); ++i) level[0].triangles[i] = std::int32_t(i);
  while (!level.empty()) {
    if (progress) {
      progress->throwIfCancelled();
      progress->report(double(level.front().octant.level) / options.maxDepth);
    }
    std::vector<char> split(level.size(), 0);
    std::vector<std::array<std::vector<std::int32_t>, 8>> children(level.size());
    tbb::parallel_for(std::size_t(0), level.size(), [&](std::size_t w) {
      const Work& work = level[w];
      const Octant& o = work.octant;
      const bool refine = o.level < options.maxDepth && !work.triangles.empty() &&
                          (o.level < options.minSurfaceDepth ||
                           (work.triangles.size() > 1 && normalSpread(normals, work.triangles) > options.curvatureAngle));
      if (!refine) return;
      split[w] = 1;
      const double child = t.cellSize(o.level + 1);
      for (int c = 0; c < 8; ++c) {
        const Octant k{std::uint8_t(o.level + 1), 2 * o.x + (c & 1), 2 * o.y + ((c >> 1) & 1), 2 * o.z + ((c >> 2) & 1)};
        const Vec3 centre = origin + child * (Vec3(k.x, k.y, k.z) + Vec3::Constant(0.5));
        // A hair larger than the cell, so that triangles on a face count on both sides.
        const Vec3 half = Vec3::Constant(0.5 * child * (1.0 + 1e-9));
        for (std::int32_t tri : work.triangles) {
          const Triangle& f = surface.triangles[tri];
          if (triangleOverlapsBox(centre, half, surface.points[f[0]], surface.points[f[1]], surface.points[f[2]]))
            children[w][c].push_back(tri);
        }
      }
    });
    std::vector<Work> next;
    for (std::size_t w = 0; w < level.size(); ++w) {
      const Octant& o = level[w].octant;
      if (!split[w]) {
        t.leaves_.push_back(o);
        t.depth_ = std::max<int>(t.depth_, o.level);
        continue;
      }
      for (int c = 0; c < 8; ++c)
        next.push_back({{std::uint8_t(o.level + 1), 2 * o.x + (c & 1), 2 * o.y + ((c >> 1) & 1), 2 * o.z + ((c >> 2) & 1)},
                        std::move(children[w][c])});
    }
    level = std::move(next);
  }
  t.balance();
  return t;
}

void Octree::index() {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> pairs(leaves_.size());
  for (std::size_t i = 0; i < leaves_.size(); ++i) pairs[i] = {octantKey(leaves_[i]), std::uint32_t(i)};
  std::sort(pairs.begin(), pairs.end());
  keys_.resize(pairs.size());
  order_.resize(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    keys_[i] = pairs[i].first;
    order_[i] = pairs[i].second;
  }
}

bool Octree::isLeaf(const Octant& o) const { return std::binary_search(keys_.begin(), keys_.end(), octantKey(o)); }

const Octant* Octree::leafCovering(const Octant& o) const {
  const std::uint32_t n = 1u << o.level;
  if (o.x >= n || o.y >= n || o.z >= n) return nullptr;
  for (int l = o.level; l >= 0; --l) {
    const int up = o.level - l;
    const Octant a{std::uint8_t(l), o.x >> up, o.y >> up, o.z >> up};
    auto it = std::lower_bound(keys_.begin(), keys_.end(), octantKey(a));
    if (it != keys_.end() && *it == octantKey(a)) return &leaves_[order_[it - keys_.begin()]];
  }
  return nullptr;
}

void Octree::balance() {
  // Split any leaf that a leaf two or more levels finer touches, until none does.
  while (true) {
    index();
    std::vector<char> mark(leaves_.size(), 0);
    tbb::parallel_for(std::size_t(0), leaves_.size(), [&](std::size_t i) {
      const Octant& o = leaves_[i];
      if (o.level < 2) return;
      const std::int64_t n = std::int64_t(1) << o.level;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (!dx && !dy && !dz) continue;
            const std::int64_t x = std::int64_t(o.x) + dx, y = std::int64_t(o.y) + dy, z = std::int64_t(o.z) + dz;
            if (x < 0 || y < 0 || z < 0 || x >= n || y >= n || z >= n) continue;
            const Octant* leaf = leafCovering({o.level, std::uint32_t(x), std::uint32_t(y), std::uint32_t(z)});
            if (leaf && leaf->level + 1 < o.level) {
              const std::size_t j = std::size_t(leaf - leaves_.data());
              std::atomic_ref<char>(mark[j]).store(1, std::memory_order_relaxed);
            }
          }
    });
    if (std::find(mark.begin(), mark.end(), 1) == mark.end()) break;
    std::vector<Octant> next;
    next.reserve(leaves_.size() + 7 * std::size_t(std::count(mark.begin(), mark.end(), 1)));
    for (std::size_t i = 0; i < leaves_.size(); ++i) {
      const Octant& o = leaves_[i];
      if (!mark[i]) {
        next.push_back(o);
        continue;
      }
      for (int c = 0; c < 8; ++c)
        next.push_back({std::uint8_t(o.level + 1), 2 * o.x + (c & 1), 2 * o.y + ((c >> 1) & 1), 2 * o.z + ((c >> 2) & 1)});
    }
    leaves_ = std::move(next);
  }
  // A stable order: by level, then position (deterministic lattices).
  std::sort(leaves_.begin(), leaves_.end(), [](const Octant& a, const Octant& b) { return octantKey(a) < octantKey(b); });
  index();
}

}  // namespace bimesh
