#include <bimesh/geometry/WindingNumber.h>

#include <bimesh/core/Error.h>
#include <bimesh/geometry/SpatialOrder.h>

#include "geometry/HugePages.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <cmath>
#include <string>

namespace bimesh {
namespace {

constexpr double kFourPi = 4.0 * M_PI;
// Subtrees above this depth get their moments computed in parallel.
constexpr int kParallelDepth = 6;

// Signed solid angle of a triangle (Van Oosterom and Strackee) as the argument of the complex
// number denominator + i triple: half the angle is atan2(triple, denominator). A zero triple
// product means q is in the triangle's plane (or the triangle has no area): the angle is 0, even
// where the formula would give +-2 pi for a point inside a flat triangle.
struct HalfAngle {
  double re, im;
};

HalfAngle halfSolidAngle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = a - q, v = b - q, w = c - q;
  const double triple = u.dot(v.cross(w));
  if (triple == 0) return {1.0, 0.0};
  const double lu = u.norm(), lv = v.norm(), lw = w.norm();
  return {lu * lv * lw + u.dot(v) * lw + u.dot(w) * lv + v.dot(w) * lu, triple};
}

double solidAngle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const HalfAngle h = halfSolidAngle(q, a, b, c);
  return 2.0 * std::atan2(h.im, h.re);
}

// The solid angles of a leaf's triangles. Two half angles in (-pi/2, pi/2) (positive real part)
// add to less than pi, so their sum is the argument of the product: one atan2 for both (unless
// the product, of the sixth power of lengths, leaves the range of doubles).
double leafSolidAngle(const TriangleBvh& tree, std::int32_t begin, std::int32_t end, const Vec3& q) {
  double sum = 0;
  HalfAngle pending{0, 0};
  bool havePending = false;
  for (std::int32_t slot = begin; slot < end; ++slot) {
    const auto c = tree.cornersAt(slot);
    const HalfAngle h = halfSolidAngle(q, c[0], c[1], c[2]);
    if (!(h.re > 0)) {
      sum += std::atan2(h.im, h.re);
    } else if (havePending) {
      const double re = pending.re * h.re - pending.im * h.im, im = pending.re * h.im + pending.im * h.re;
      const double size = std::abs(re) + std::abs(im);
      sum += size > 1e-280 && size < 1e280 ? std::atan2(im, re) : std::atan2(pending.im, pending.re) + std::atan2(h.im, h.re);
      havePending = false;
    } else {
      pending = h;
      havePending = true;
    }
  }
  if (havePending) sum += std::atan2(pending.im, pending.re);
  return 2.0 * sum;
}

// Index of the monomial x^a y^b z^c (a + b + c = 3) that r_i r_j r_k is, in Expansion::cubic.
int cubicMonomial(int i, int j, int k) {
  int n[3] = {0, 0, 0};
  ++n[i], ++n[j], ++n[k];
  if (n[0] == 3) return 0;
  if (n[1] == 3) return 1;
  if (n[2] == 3) return 2;
  if (n[0] == 2) return n[1] == 1 ? 3 : 4;
  if (n[1] == 2) return n[0] == 1 ? 5 : 6;
  if (n[2] == 2) return n[0] == 1 ? 7 : 8;
  return 9;
}

}  // namespace

// Moments about `centre` of the triangles t of a node, with N_t the area-weighted normal:
// first(i, j) = sum of N_t,i (centroid_t - centre)_j and second[i](j, k) = sum of the integral
// over t of n_i (x - centre)_j (x - centre)_k.
struct FastWindingNumber::Cluster {
  Vec3 centre = Vec3::Zero();
  double radius = 0;
  double area = 0;
  Vec3 normal = Vec3::Zero();
  Eigen::Matrix3d first = Eigen::Matrix3d::Zero();
  std::array<Eigen::Matrix3d, 3> second{Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};

  static Cluster ofLeaf(const TriangleBvh& tree, const TriangleBvh::Node& node) {
    Cluster c;
    Vec3 weighted = Vec3::Zero();
    for (std::int32_t slot = node.first; slot < node.first + node.count; ++slot) {
      const auto p = tree.cornersAt(slot);
      const Vec3 n = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]);
      const double area = n.norm();
      c.area += area;
      c.normal += n;
      weighted += area * (p[0] + p[1] + p[2]) / 3.0;
    }
    c.centre = c.area > 0 ? Vec3(weighted / c.area) : node.box().center();
    for (std::int32_t slot = node.first; slot < node.first + node.count; ++slot) {
      const auto p = tree.cornersAt(slot);
      const Vec3 n = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]);
      const Vec3 d[3] = {p[0] - c.centre, p[1] - c.centre, p[2] - c.centre};
      const Vec3 s = d[0] + d[1] + d[2];
      c.first += n * (s / 3.0).transpose();
      // Integral of (x - centre)(x - centre)' over a triangle, per unit area.
      const Eigen::Matrix3d square =
          (d[0] * d[0].transpose() + d[1] * d[1].transpose() + d[2] * d[2].transpose() + s * s.transpose()) / 12.0;
      for (int i = 0; i < 3; ++i) c.second[i] += n[i] * square;
      for (const Vec3& corner : d) c.radius = std::max(c.radius, corner.norm());
    }
    return c;
  }

  static Cluster merged(const Cluster& left, const Cluster& right, const BoundingBox& box) {
    Cluster c;
    c.area = left.area + right.area;
    c.centre = c.area > 0 ? Vec3((left.area * left.centre + right.area * right.centre) / c.area) : box.center();
    c.normal = left.normal + right.normal;
    double radiusViaChildren = 0;
    for (const Cluster* child : {&left, &right}) {
      const Vec3 e = child->centre - c.centre;
      c.first += child->first + child->normal * e.transpose();
      for (int i = 0; i < 3; ++i) {
        const Vec3 m = child->first.row(i).transpose();
        c.second[i] += child->second[i] + m * e.transpose() + e * m.transpose() + child->normal[i] * e * e.transpose();
      }
      radiusViaChildren = std::max(radiusViaChildren, child->radius + e.norm());
    }
    // Bounds of the farthest corner, a little above it: queries near the threshold visit the
    // children, which makes the error smaller than with the exact radius.
    const double radiusViaBox = (box.min - c.centre).cwiseAbs().cwiseMax((box.max - c.centre).cwiseAbs()).norm();
    c.radius = std::min(radiusViaChildren, radiusViaBox);
    return c;
  }

  Expansion expansion(double beta) const {
    Expansion e;
    e.centre = centre;
    const double farSquared = beta * beta * radius * radius;
    e.farSquared = float(farSquared);
    if (double(e.farSquared) < farSquared) e.farSquared = std::nextafter(e.farSquared, INFINITY);
    for (int i = 0; i < 3; ++i) e.normal[i] = float(normal[i]);
    e.trace = float(first.trace());
    const Eigen::Matrix3d q = 0.5 * (first + first.transpose());
    e.quadratic = {float(q(0, 0)), float(q(1, 1)), float(q(2, 2)), float(q(0, 1)), float(q(1, 2)), float(q(2, 0))};
    for (int k = 0; k < 3; ++k) {
      double h = second[k].trace();
      for (int i = 0; i < 3; ++i) h += 2.0 * second[i](i, k);
      e.linear[k] = float(h);
    }
    double cubic[10] = {};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) cubic[cubicMonomial(i, j, k)] += second[i](j, k);
    for (int m = 0; m < 10; ++m) e.cubic[m] = float(cubic[m]);
    return e;
  }
};

// The far field of an expansion, with r = centre - q.
template <class Expansion>
inline double farSolidAngle(const Expansion& e, const Vec3& r, double distanceSquared) {
  const double x = r.x(), y = r.y(), z = r.z();
  const double distance = std::sqrt(distanceSquared);
  const double inv3 = 1.0 / (distanceSquared * distance), inv2 = inv3 * distance;  // one division
  const double inv5 = inv3 * inv2, inv7 = inv5 * inv2;
  const auto &n = e.normal, &h = e.linear, &q = e.quadratic, &c = e.cubic;
  const double order0 = x * n[0] + y * n[1] + z * n[2];
  const double rQr = x * x * q[0] + y * y * q[1] + z * z * q[2] + 2.0 * (x * y * q[3] + y * z * q[4] + z * x * q[5]);
  const double hr = x * h[0] + y * h[1] + z * h[2];
  const double d = x * x * (x * c[0] + y * c[3] + z * c[4]) + y * y * (y * c[1] + x * c[5] + z * c[6]) +
                   z * z * (z * c[2] + x * c[7] + y * c[8]) + x * y * z * c[9];
  return (order0 + e.trace) * inv3 - (3.0 * rQr + 1.5 * hr) * inv5 + 7.5 * d * inv7;
}

FastWindingNumber::Cluster FastWindingNumber::buildExpansions(std::int32_t index, int depth) {
  const TriangleBvh::Node& node = tree_.nodes()[index];
  Cluster cluster;
  if (node.isLeaf()) {
    cluster = Cluster::ofLeaf(tree_, node);
  } else {
    Cluster left, right;
    if (depth < kParallelDepth)
      tbb::parallel_invoke([&] { left = buildExpansions(index + 1, depth + 1); },
                           [&] { right = buildExpansions(node.first, depth + 1); });
    else {
      left = buildExpansions(index + 1, depth + 1);
      right = buildExpansions(node.first, depth + 1);
    }
    cluster = Cluster::merged(left, right, node.box());
  }
  Expansion& e = expansions_[index];
  e = cluster.expansion(beta_);
  e.first = node.first;
  e.count = node.count;
  return cluster;
}

FastWindingNumber::FastWindingNumber(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles,
                                     double beta)
    : tree_(points, triangles), beta_(beta) {
  detail::reserveHuge(expansions_, tree_.nodes().size());
  expansions_.resize(tree_.nodes().size());
  if (!tree_.empty()) buildExpansions(0, 0);
}

double FastWindingNumber::operator()(const Vec3& q) const {
  if (tree_.empty()) return 0.0;
  double sum = 0;
  std::int32_t stack[TriangleBvh::kMaxDepth + 1];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::int32_t index = stack[--top];
    const Expansion& e = expansions_[index];
    const Vec3 r = e.centre - q;
    const double r2 = r.squaredNorm();
    if (r2 > e.farSquared) {
      sum += farSolidAngle(e, r, r2);
    } else if (e.count > 0) {
      sum += leafSolidAngle(tree_, e.first, e.first + e.count, q);
    } else {
      stack[top++] = e.first;
      stack[top++] = index + 1;
    }
  }
  return sum / kFourPi;
}

void FastWindingNumber::evaluate(const std::vector<Vec3>& queries, std::vector<double>& out) const {
  out.resize(queries.size());
  const std::vector<std::uint32_t> order = mortonOrder(queries);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 256), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t k = r.begin(); k < r.end(); ++k) out[order[k]] = (*this)(queries[order[k]]);
  });
}

double FastWindingNumber::exact(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles, const Vec3& q) {
  double sum = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (std::int32_t v : triangles[t])
      if (v < 0 || std::size_t(v) >= points.size())
        throw InputError("triangle " + std::to_string(t) + " refers to point " + std::to_string(v) + " of " +
                         std::to_string(points.size()));
    sum += solidAngle(q, points[triangles[t][0]], points[triangles[t][1]], points[triangles[t][2]]);
  }
  return sum / kFourPi;
}

double FastWindingNumber::triangleWinding(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  return solidAngle(q, a, b, c) / kFourPi;
}

}  // namespace bimesh
