#pragma once
// A linear octree over a cube, refined top-down from a surface and balanced so that any two
// leaves that touch (across a face, an edge or a corner) differ by at most one level. The strong
// balance keeps the BCC lattice built on it simple: no leaf edge ever has more than one hanging
// node, and none lies on a face between two different levels.

#include <bimesh/core/Geometry.h>
#include <bimesh/core/Progress.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <cstdint>
#include <vector>

namespace bimesh {

// A cell: its level (0 = root) and integer position at that level.
struct Octant {
  std::uint8_t level = 0;
  std::uint32_t x = 0, y = 0, z = 0;
  bool operator==(const Octant&) const = default;
};

struct OctreeOptions {
  int maxDepth = 7;
  // A cell with surface in it is split while it holds more than one triangle and the normals of
  // its triangles spread by more than this angle, or while it is coarser than minSurfaceDepth.
  double curvatureAngle = 20.0;  // degrees
  int minSurfaceDepth = 3;
};

class Octree {
public:
  // Refines the cube [origin, origin + size]^3 around the triangles, then balances it.
  static Octree build(const TriangleArrays& surface, const Vec3& origin, double size, const OctreeOptions& options,
                      const Progress* progress = nullptr);
  // A uniform octree: every leaf at `depth` (for tests and uniform lattices).
  static Octree uniform(const Vec3& origin, double size, int depth);

  // Splits every leaf for which split(leaf) is true, repeatedly, up to maxDepth (the outer sphere
  // of an exterior domain uses this), then balances again.
  template <class Split>
  void refineWhere(Split&& split, int maxDepth);

  const std::vector<Octant>& leaves() const { return leaves_; }
  int depth() const { return depth_; }
  const Vec3& origin() const { return origin_; }
  double size() const { return size_; }
  double cellSize(int level) const { return size_ / double(1u << level); }
  BoundingBox box(const Octant& o) const;

  // The leaf that holds the cell o, or a leaf coarser than o that contains it; nullptr when o is
  // subdivided further (or outside the root).
  const Octant* leafCovering(const Octant& o) const;
  bool isLeaf(const Octant& o) const;

private:
  void balance();
  void index();
  std::vector<Octant> leaves_;
  std::vector<std::uint64_t> keys_;  // sorted keys of the leaves, for lookups
  std::vector<std::uint32_t> order_; // leaves_ index of each sorted key
  Vec3 origin_ = Vec3::Zero();
  double size_ = 1.0;
  int depth_ = 0;
};

std::uint64_t octantKey(const Octant& o);

template <class Split>
void Octree::refineWhere(Split&& split, int maxDepth) {
  bool changed = true;
  while (changed) {
    changed = false;
    std::vector<Octant> next;
    next.reserve(leaves_.size());
    for (const Octant& o : leaves_) {
      if (o.level < maxDepth && split(o)) {
        changed = true;
        for (int c = 0; c < 8; ++c)
          next.push_back({std::uint8_t(o.level + 1), 2 * o.x + (c & 1), 2 * o.y + ((c >> 1) & 1), 2 * o.z + ((c >> 2) & 1)});
        depth_ = std::max(depth_, o.level + 1);
      } else {
        next.push_back(o);
      }
    }
    leaves_ = std::move(next);
  }
  balance();
}

}  // namespace bimesh
