#include <bimesh/geometry/Predicates.h>

#include <cmath>
#include <vector>

// The error-free transforms below are exact only if the compiler keeps every rounding step:
// this file is compiled with -ffp-contract=off (core/CMakeLists.txt) so that no a*b+c is fused.

namespace bimesh {
namespace {

constexpr double kEpsilon = 0x1p-53;  // half an ulp of 1
// Shewchuk's static error bounds for the filtered determinants.
constexpr double kOrient2dBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;

// A number as a sum of non-overlapping doubles of increasing magnitude, without zeros: the last
// component carries the sign of the whole.
using Expansion = std::vector<double>;

void twoSum(double a, double b, double& sum, double& err) {
  sum = a + b;
  const double bVirtual = sum - a;
  const double aVirtual = sum - bVirtual;
  err = (a - aVirtual) + (b - bVirtual);
}

void fastTwoSum(double a, double b, double& sum, double& err) {  // needs |a| >= |b|
  sum = a + b;
  err = b - (sum - a);
}

void split(double a, double& hi, double& lo) {
  const double c = 134217729.0 * a;  // 2^27 + 1
  hi = c - (c - a);
  lo = a - hi;
}

void twoProduct(double a, double b, double& product, double& err) {
  product = a * b;
  double aHi, aLo, bHi, bLo;
  split(a, aHi, aLo);
  split(b, bHi, bLo);
  err = aLo * bLo - (((product - aHi * bHi) - aLo * bHi) - aHi * bLo);
}

Expansion difference(double a, double b) {
  const double d = a - b;
  const double bVirtual = a - d;
  const double err = (a - (d + bVirtual)) + (bVirtual - b);
  Expansion e;
  if (err != 0) e.push_back(err);
  if (d != 0) e.push_back(d);
  return e;
}

Expansion grow(const Expansion& e, double b) {
  Expansion h;
  h.reserve(e.size() + 1);
  double q = b;
  for (double component : e) {
    double err;
    twoSum(q, component, q, err);
    if (err != 0) h.push_back(err);
  }
  if (q != 0) h.push_back(q);
  return h;
}

Expansion sum(Expansion e, const Expansion& f) {
  for (double component : f) e = grow(e, component);
  return e;
}

Expansion scale(const Expansion& e, double b) {
  Expansion h;
  if (e.empty() || b == 0) return h;
  h.reserve(2 * e.size());
  double q, err;
  twoProduct(e[0], b, q, err);
  if (err != 0) h.push_back(err);
  for (std::size_t i = 1; i < e.size(); ++i) {
    double productHi, productLo, partial;
    twoProduct(e[i], b, productHi, productLo);
    twoSum(q, productLo, partial, err);
    if (err != 0) h.push_back(err);
    fastTwoSum(productHi, partial, q, err);
    if (err != 0) h.push_back(err);
  }
  if (q != 0) h.push_back(q);
  return h;
}

Expansion product(const Expansion& e, const Expansion& f) {
  Expansion r;
  for (double component : f) r = sum(std::move(r), scale(e, component));
  return r;
}

Expansion negated(Expansion e) {
  for (double& component : e) component = -component;
  return e;
}

int sign(const Expansion& e) { return e.empty() ? 0 : (e.back() > 0 ? 1 : -1); }

int sign(double x) { return (x > 0) - (x < 0); }

// u x v - w x z with every factor exact.
Expansion crossTerm(const Expansion& u, const Expansion& v, const Expansion& w, const Expansion& z) {
  return sum(product(u, v), negated(product(w, z)));
}

int orient3dExact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Expansion ux = difference(b.x(), a.x()), uy = difference(b.y(), a.y()), uz = difference(b.z(), a.z());
  const Expansion vx = difference(c.x(), a.x()), vy = difference(c.y(), a.y()), vz = difference(c.z(), a.z());
  const Expansion wx = difference(d.x(), a.x()), wy = difference(d.y(), a.y()), wz = difference(d.z(), a.z());
  Expansion det = product(ux, crossTerm(vy, wz, vz, wy));
  det = sum(std::move(det), product(uy, crossTerm(vz, wx, vx, wz)));
  det = sum(std::move(det), product(uz, crossTerm(vx, wy, vy, wx)));
  return sign(det);
}

int orient2dExact(double ax, double ay, double bx, double by, double cx, double cy) {
  return sign(crossTerm(difference(ax, cx), difference(by, cy), difference(ay, cy), difference(bx, cx)));
}

}  // namespace

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double ux = b.x() - a.x(), uy = b.y() - a.y(), uz = b.z() - a.z();
  const double vx = c.x() - a.x(), vy = c.y() - a.y(), vz = c.z() - a.z();
  const double wx = d.x() - a.x(), wy = d.y() - a.y(), wz = d.z() - a.z();
  const double vywz = vy * wz, vzwy = vz * wy, vzwx = vz * wx, vxwz = vx * wz, vxwy = vx * wy, vywx = vy * wx;
  const double det = ux * (vywz - vzwy) + uy * (vzwx - vxwz) + uz * (vxwy - vywx);
  const double permanent = std::abs(ux) * (std::abs(vywz) + std::abs(vzwy)) +
                           std::abs(uy) * (std::abs(vzwx) + std::abs(vxwz)) +
                           std::abs(uz) * (std::abs(vxwy) + std::abs(vywx));
  const double bound = kOrient3dBound * permanent;
  if (det > bound || -det > bound) return sign(det);
  return orient3dExact(a, b, c, d);
}

int orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
  const double left = (ax - cx) * (by - cy), right = (ay - cy) * (bx - cx);
  const double det = left - right;
  const double bound = kOrient2dBound * (std::abs(left) + std::abs(right));
  if (det > bound || -det > bound) return sign(det);
  return orient2dExact(ax, ay, bx, by, cx, cy);
}

}  // namespace bimesh
