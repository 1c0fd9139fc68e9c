#pragma once
// Signed distance to a triangle surface, positive inside. Inside and outside come from the
// generalized winding number (|w| >= 1/2 is inside), so self-intersections, small holes,
// duplicated triangles and parts oriented inward do not confuse it; distances are exact
// point-triangle distances.

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/remesh/ScalarGrid.h>

#include <memory>

namespace bimesh {

class TriangleBvh;
class FastWindingNumber;

// For arbitrary points (the nodes of a tet lattice).
class SignedDistanceField {
public:
  explicit SignedDistanceField(const TriangleArrays& surface);
  ~SignedDistanceField();
  SignedDistanceField(SignedDistanceField&&) noexcept;

  double operator()(const Vec3& p) const;
  bool inside(const Vec3& p) const;
  double unsignedDistance(const Vec3& p) const;
  // Many points at once, in parallel; deterministic.
  void evaluate(const std::vector<Vec3>& points, std::vector<double>& out, const Progress* progress = nullptr) const;

  const TriangleBvh& bvh() const { return *bvh_; }

private:
  std::unique_ptr<TriangleBvh> bvh_;
  std::unique_ptr<FastWindingNumber> winding_;
};

struct GridSpec {
  Vec3 origin = Vec3::Zero();
  double spacing = 1.0;
  std::array<int, 3> nodes{0, 0, 0};
};

// A grid around `box`: cubic cells of `spacing`, with `padding` cells beyond the box on every
// side so that the border nodes are outside.
GridSpec gridAround(const BoundingBox& box, double spacing, int padding);

struct SignedDistanceGridReport {
  std::size_t nearNodes = 0;    // within one cell of the surface: exact distance and winding number
  std::size_t ownWinding = 0;   // farther nodes near a hole's rim, with their own winding number
  std::size_t insideNodes = 0;
};

// The signed distance at every node. Exact within `spacing` of the surface (all that the
// snapping and the cut points need); farther nodes get +-2 * spacing with the right sign. No node
// is exactly zero. Deterministic for any number of threads.
ScalarGrid signedDistanceGrid(const TriangleArrays& surface, const GridSpec& spec, const Progress* progress = nullptr,
                              SignedDistanceGridReport* report = nullptr);

}  // namespace bimesh
