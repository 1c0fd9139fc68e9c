#pragma once
// Pairs of triangles of one surface that intersect, decided with exact predicates.
//
// Triangles that share a vertex or an edge (the same point, by index or by equal coordinates)
// are reported only when they meet somewhere else too: a fold-over around a shared vertex, or
// coplanar triangles overlapping on the same side of their shared edge. Pairs that share no
// corner are reported when they touch at all. Two copies of one triangle intersect. Zero-area
// triangles bound nothing and are never reported.

#include <bimesh/core/Geometry.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace bimesh {

// Whether closed triangles a and b intersect other than in the corners they share, under the
// rules above.
bool trianglesIntersect(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b);

// The intersecting pairs (i < j), sorted. With a limit, the first `limit` pairs of that order.
// Throws InputError when a triangle refers to a point that does not exist.
std::vector<std::pair<std::int32_t, std::int32_t>> findSelfIntersections(
    const std::vector<Vec3>& points, const std::vector<Triangle>& triangles,
    std::size_t limit = std::numeric_limits<std::size_t>::max());

std::size_t countSelfIntersections(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles);

}  // namespace bimesh
