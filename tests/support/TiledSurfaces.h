#pragma once
// Surfaces made the way EM segmentations are: closed contours on parallel slices, tiled slice to
// slice by the shortest-diagonal rule, the end contours capped by a fan from one of their
// vertices. Such surfaces have the slivers, flat fanned caps and (with non-convex end contours)
// self-intersecting caps of real contour-tiled data.

#include <bimesh/mesh/SurfaceMesh.h>

#include <cstdint>
#include <functional>

namespace bimesh::test {

struct TiledShape {
  int slices = 40;
  double sliceSpacing = 1.0;
  // The contour of slice s as points in the xy plane (counter-clockwise seen from +z).
  std::function<std::vector<Eigen::Vector2d>(int slice)> contour;
};

TriangleArrays tileContours(const TiledShape& shape);

// A wiggly tube like a t-tubule: radius 6 +- 1.5, its axis wandering, 24-40 points per contour
// with noise, 40 slices. Convex contours: the caps are flat fans, not self-intersecting.
TriangleArrays tiledTube(std::uint32_t seed = 1);
// A bent tube with bean-shaped (non-convex) contours: the fanned caps fold over themselves.
TriangleArrays tiledBean(std::uint32_t seed = 2);

}  // namespace bimesh::test
