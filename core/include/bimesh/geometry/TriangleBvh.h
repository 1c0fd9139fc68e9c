#pragma once
// An axis-aligned bounding-box tree over triangles (binned SAH, flat node array, leaves of up
// to 8 triangles): exact closest points, box queries and first hits along a ray. The tree keeps
// its own copy of the points, so the arrays it was built from may change or go afterwards.
// Building and every query are deterministic: the same input gives the same tree and the same
// answers whatever the number of threads.

#include <bimesh/core/Geometry.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace bimesh {

// The point of triangle abc nearest to p (Ericson's region method). Zero-area triangles give
// the nearest point of their edges, never NaN.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

class TriangleBvh {
public:
  // Leaves hold triangles [first, first + count) of the leaf order; an inner node's left child
  // is the next node in the array and `first` is its right child. Bounds are floats rounded
  // outwards (two nodes to a cache line), so they always contain the node's triangles.
  struct Node {
    std::array<float, 3> lo, hi;
    std::int32_t first = 0;
    std::int32_t count = 0;
    bool isLeaf() const { return count > 0; }
    BoundingBox box() const { return {Vec3(lo[0], lo[1], lo[2]), Vec3(hi[0], hi[1], hi[2])}; }
  };

  struct ClosestHit {
    double distanceSquared = std::numeric_limits<double>::infinity();
    Vec3 point = Vec3::Zero();
    std::int32_t triangle = -1;  // -1: nothing within the distance asked for
  };

  struct RayHit {
    double t = std::numeric_limits<double>::infinity();  // hit point = origin + t * direction
    std::int32_t triangle = -1;                           // -1: no hit
  };

  // The deepest a tree gets; traversal stacks are this big.
  static constexpr int kMaxDepth = 64;

  TriangleBvh() = default;
  // Throws InputError when a triangle refers to a point that does not exist.
  TriangleBvh(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles);

  bool empty() const { return nodes_.empty(); }
  BoundingBox bounds() const { return bounds_; }  // exact
  std::size_t triangleCount() const { return triangleIds_.size(); }

  // The nearest point of all triangles within sqrt(maxDistanceSquared) of q (nearer child
  // first, pruned by box distance). Of triangles at the same distance, the one with the lowest
  // index is reported.
  ClosestHit closest(const Vec3& q, double maxDistanceSquared = std::numeric_limits<double>::infinity()) const;

  // The first triangle that origin + t * direction meets for t in [0, maxT] (watertight: a ray
  // through a shared edge or vertex hits one of its triangles). Ties go to the lowest index.
  RayHit firstHit(const Vec3& origin, const Vec3& direction,
                  double maxT = std::numeric_limits<double>::infinity()) const;

  // Calls f(triangle index) for every triangle whose bounding box overlaps box (touching
  // counts), in tree order.
  template <class F>
  void forEachInBox(const BoundingBox& box, F&& f) const;

  // The tree itself, for algorithms that walk it.
  const std::vector<Node>& nodes() const { return nodes_; }
  std::int32_t triangleAt(std::int32_t slot) const { return triangleIds_[slot]; }
  std::array<Vec3, 3> cornersAt(std::int32_t slot) const {
    const Triangle& t = slotTriangles_[slot];
    return {points_[t[0]], points_[t[1]], points_[t[2]]};
  }

private:
  BoundingBox bounds_;
  std::vector<Node> nodes_;
  std::vector<std::int32_t> triangleIds_;  // input index of each slot of the leaf order
  std::vector<Triangle> slotTriangles_;    // corners of each slot, as indices into points_
  std::vector<Vec3> points_;               // the points used, in order of first use by slot
};

template <class F>
void TriangleBvh::forEachInBox(const BoundingBox& box, F&& f) const {
  if (nodes_.empty() || box.empty()) return;
  auto overlaps = [&box](const auto& lo, const auto& hi) {
    return lo[0] <= box.max.x() && hi[0] >= box.min.x() && lo[1] <= box.max.y() && hi[1] >= box.min.y() &&
           lo[2] <= box.max.z() && hi[2] >= box.min.z();
  };
  std::int32_t stack[kMaxDepth + 1];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::int32_t index = stack[--top];
    const Node& node = nodes_[index];
    if (!overlaps(node.lo, node.hi)) continue;
    if (!node.isLeaf()) {
      stack[top++] = node.first;
      stack[top++] = index + 1;
      continue;
    }
    for (std::int32_t slot = node.first; slot < node.first + node.count; ++slot) {
      const auto c = cornersAt(slot);
      const Vec3 lo = c[0].cwiseMin(c[1]).cwiseMin(c[2]), hi = c[0].cwiseMax(c[1]).cwiseMax(c[2]);
      if (overlaps(lo, hi)) f(triangleIds_[slot]);
    }
  }
}

}  // namespace bimesh
