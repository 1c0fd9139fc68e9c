#pragma once
// The generalized winding number of a triangle soup: about 1 inside a closed, outward oriented
// surface, 0 outside, 2 where two closed surfaces overlap, and a smooth value between near holes
// (0.5 at the middle of a hole's plane). Evaluated with the fast method of Barill, Dickson,
// Schmidt, Levin and Jacobson ("Fast Winding Numbers for Soups and Clouds", SIGGRAPH 2018):
// far clusters of triangles through second-order Taylor expansions of their dipoles, near
// triangles exactly by their solid angles (Van Oosterom and Strackee).

#include <bimesh/core/Geometry.h>
#include <bimesh/geometry/TriangleBvh.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <array>
#include <vector>

namespace bimesh {

class FastWindingNumber {
public:
  // A cluster of triangles is expanded instead of visited when the query is farther than beta
  // times its radius (a bound of its farthest corner) from its centre. With the paper's 2 the
  // error is about 5e-4 of a turn on average and a few 1e-3 at worst, far below what an
  // inside/outside decision needs; 4 keeps it under 1e-3 everywhere, at several times the cost.
  explicit FastWindingNumber(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles,
                             double beta = 2.0);

  double operator()(const Vec3& q) const;
  // out[i] = (*this)(queries[i]), bit for bit, in parallel and in Morton order (neighbouring
  // queries share most of their tree walk, which then stays in cache).
  void evaluate(const std::vector<Vec3>& queries, std::vector<double>& out) const;

  // The sum of every triangle's solid angle over 4 pi: the reference the fast value approximates.
  static double exact(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles, const Vec3& q);

  // Signed solid angle of triangle abc seen from q, over 4 pi (positive when q is behind it,
  // on the side its normal points away from).
  static double triangleWinding(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c);

  const TriangleBvh& tree() const { return tree_; }

private:
  // The far field of one node's triangles about their area-weighted centre r0: the solid angle
  // seen from q, with r = r0 - q and R = |r|, is about
  //   (r.n + t) / R^3 - (3 r'Qr + 1.5 h.r) / R^5 + 7.5 d(r) / R^7
  // (Taylor expansion of the dipole kernel to second order; n, t, Q, h and the cubic d(r) come
  // from the triangles' area-weighted normals and first and second moments).
  //
  // Two cache lines: what every visit reads (where the node is and its tree links), then the
  // moments that only far nodes need.
  struct alignas(64) Expansion {
    Vec3 centre = Vec3::Zero();
    float farSquared = 0;    // (beta radius)^2 rounded up: expanded for queries farther than its root
    std::int32_t first = 0;  // as TriangleBvh::Node
    std::int32_t count = 0;
    std::array<float, 3> normal{};
    float trace = 0;
    std::array<float, 3> linear{};     // h
    std::array<float, 6> quadratic{};  // Q: xx yy zz xy yz zx
    std::array<float, 10> cubic{};     // d: xxx yyy zzz xxy xxz xyy yyz xzz yzz xyz
  };
  static_assert(sizeof(Expansion) == 128);

  struct Cluster;  // a node's moments while the expansions are built
  Cluster buildExpansions(std::int32_t node, int depth);

  TriangleBvh tree_;
  std::vector<Expansion> expansions_;  // by node
  double beta_;
};

}  // namespace bimesh
