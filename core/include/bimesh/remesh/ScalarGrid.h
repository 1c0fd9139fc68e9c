#pragma once
// A scalar field sampled at the nodes of a uniform cubic grid. In the remeshing and tet
// generation modules the field is a signed distance that is positive inside the surface.

#include <bimesh/core/Geometry.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bimesh {

struct ScalarGrid {
  Vec3 origin = Vec3::Zero();  // position of node (0, 0, 0)
  double spacing = 1.0;        // cube edge length
  std::array<int, 3> nodes{0, 0, 0};
  std::vector<float> values;   // x fastest

  std::size_t nodeCount() const { return std::size_t(nodes[0]) * nodes[1] * nodes[2]; }
  std::size_t index(int i, int j, int k) const { return (std::size_t(k) * nodes[1] + j) * nodes[0] + i; }
  std::array<int, 3> coords(std::size_t n) const {
    const int i = int(n % nodes[0]);
    const std::size_t r = n / nodes[0];
    return {i, int(r % nodes[1]), int(r / nodes[1])};
  }
  Vec3 position(int i, int j, int k) const { return origin + spacing * Vec3(i, j, k); }
  float& at(int i, int j, int k) { return values[index(i, j, k)]; }
  float at(int i, int j, int k) const { return values[index(i, j, k)]; }
};

}  // namespace bimesh
