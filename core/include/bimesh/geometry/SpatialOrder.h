#pragma once
// Points in the order of a Morton (Z-order) curve. Batches of tree queries run in this order
// walk the same nodes and triangles one after the other, which keeps them in cache.

#include <bimesh/core/Geometry.h>

#include <cstdint>
#include <vector>

namespace bimesh {

// A permutation of 0..points.size()-1 (ties by index, so the same on every run).
std::vector<std::uint32_t> mortonOrder(const std::vector<Vec3>& points);

}  // namespace bimesh
