#include <bimesh/geometry/SelfIntersection.h>
#include <bimesh/geometry/TriangleBvh.h>
#include <bimesh/quality/Quality.h>
#include <bimesh/remesh/SurfaceImprove.h>

#include "mesh/MeshOperations.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <unordered_map>

namespace bimesh {
namespace {

using VH = SurfaceMesh::VertexHandle;
using FH = SurfaceMesh::FaceHandle;
using EH = SurfaceMesh::EdgeHandle;
using HH = SurfaceMesh::HalfedgeHandle;

constexpr double kDeg = 180.0 / M_PI;

// The angle at p between the sides to q and r, in degrees, computed as triangleAngles does.
double cornerAngle(const Vec3& p, const Vec3& q, const Vec3& r) {
  const Vec3 u = q - p, v = r - p;
  const double c = u.dot(v) / std::max(u.norm() * v.norm(), 1e-300);
  return std::acos(std::clamp(c, -1.0, 1.0)) * kDeg;
}

// The smallest (or largest) angle of a triangle faces its shortest (longest) side: one acos
// instead of three, the hot path of flips and collapses. Sides equal to rounding all count, so
// the value is triangleAngles' own.
double extremeAngle(const Vec3& a, const Vec3& b, const Vec3& c, bool largest) {
  const double side[3] = {(b - c).squaredNorm(), (c - a).squaredNorm(), (a - b).squaredNorm()};  // facing a, b, c
  const double pick = largest ? std::max({side[0], side[1], side[2]}) : std::min({side[0], side[1], side[2]});
  double angle = largest ? -1.0 : 1e300;
  for (int k = 0; k < 3; ++k) {
    if (largest ? side[k] < pick * (1 - 1e-9) : side[k] > pick * (1 + 1e-9)) continue;
    const double at = k == 0 ? cornerAngle(a, b, c) : k == 1 ? cornerAngle(b, a, c) : cornerAngle(c, a, b);
    angle = largest ? std::max(angle, at) : std::min(angle, at);
  }
  return angle;
}

double minAngleOf(const Vec3& a, const Vec3& b, const Vec3& c) { return extremeAngle(a, b, c, false); }

std::array<VH, 3> faceVertices(const SurfaceMesh& m, FH f) {
  auto it = m.cfv_begin(f);
  std::array<VH, 3> v;
  v[0] = *it;
  v[1] = *++it;
  v[2] = *++it;
  return v;
}

// Quality of one triangle against the bounds: >= 1 when both hold, lower the worse it is.
struct AngleScore {
  double minAngle, maxAngle;
  double operator()(const Vec3& a, const Vec3& b, const Vec3& c) const {
    const double lo = extremeAngle(a, b, c, false), hi = extremeAngle(a, b, c, true);
    return std::min(lo / minAngle, (180.0 - hi) / (180.0 - maxAngle));
  }
};

Vec3 vertexNormal(const SurfaceMesh& m, VH v) {
  Vec3 n = Vec3::Zero();
  for (FH f : m.vf_range(v)) {
    auto fv = faceVertices(m, f);
    n += (m.position(fv[1]) - m.position(fv[0])).cross(m.position(fv[2]) - m.position(fv[0]));
  }
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

Vec3 edgeNormal(const SurfaceMesh& m, EH e) {
  Vec3 n = Vec3::Zero();
  for (int side = 0; side < 2; ++side) {
    const FH f = m.face_handle(m.halfedge_handle(e, side));
    if (f.is_valid()) n += m.unitNormal(f);
  }
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : n;
}

class Shape {
public:
  explicit Shape(const ShapeConstraint& c) : c_(c) {}
  bool constrained() const { return c_.reference != nullptr; }
  Vec3 project(const Vec3& p) const { return c_.reference ? c_.reference->closest(p).point : p; }
  // The nearest reference point on a triangle facing like `normal`: where two sheets of the
  // reference come close (a thin wall), a vertex must not jump to the other sheet.
  Vec3 project(const Vec3& p, const Vec3& normal) const {
    if (!c_.reference) return p;
    const TriangleBvh::ClosestHit hit = c_.reference->closest(p);
    if (hit.triangle < 0 || normal.isZero() || !c_.referenceMesh) return hit.point;
    const auto& P = c_.referenceMesh->points;
    const auto& T = c_.referenceMesh->triangles;
    auto facing = [&](std::int32_t t) { return unitTriangleNormal(P[T[t][0]], P[T[t][1]], P[T[t][2]]).dot(normal) > 0.3; };
    if (facing(hit.triangle)) return hit.point;
    const double r = 2.0 * std::sqrt(hit.distanceSquared) + 1e-12;
    BoundingBox box;
    box.extend(p - Vec3::Constant(r));
    box.extend(p + Vec3::Constant(r));
    double best = 1e300;
    Vec3 bestPoint = hit.point;
    c_.reference->forEachInBox(box, [&](std::int32_t t) {
      if (!facing(t)) return;
      const Vec3 q = closestPointOnTriangle(p, P[T[t][0]], P[T[t][1]], P[T[t][2]]);
      const double d = (q - p).squaredNorm();
      if (d < best) {
        best = d;
        bestPoint = q;
      }
    });
    return best < 1e300 ? bestPoint : hit.point;
  }
  bool allows(const Vec3& p) const {
    if (!c_.reference || c_.maxDistance <= 0) return true;
    return c_.reference->closest(p, c_.maxDistance * c_.maxDistance).triangle >= 0;
  }

private:
  ShapeConstraint c_;
};

// Greedy colouring of the vertices so that no two neighbours share a colour (deterministic).
std::vector<std::vector<VH>> colourClasses(const SurfaceMesh& m) {
  std::vector<int> colour(m.n_vertices(), -1);
  std::vector<std::vector<VH>> classes;
  std::vector<char> taken;
  for (VH v : m.vertices()) {
    taken.assign(classes.size() + 1, 0);
    for (VH w : m.vv_range(v))
      if (colour[w.idx()] >= 0) taken[colour[w.idx()]] = 1;
    int c = 0;
    while (taken[c]) ++c;
    colour[v.idx()] = c;
    if (c == int(classes.size())) classes.emplace_back();
    classes[c].push_back(v);
  }
  return classes;
}

// The ring of v in order, and the two neighbours of each ring vertex within the ring.
std::vector<VH> ring(const SurfaceMesh& m, VH v) {
  std::vector<VH> r;
  r.reserve(8);  // one allocation for most rings, not four
  for (HH h : m.voh_ccw_range(v)) r.push_back(m.to_vertex_handle(h));
  return r;
}

// The paper's validity test for moving v to q: at every ring vertex, q projects into the wedge
// between its two ring edges. Also no face of the fan may turn over against the fan normal.
bool fanStaysValid(const SurfaceMesh& m, VH v, const Vec3& q, const Vec3& fanNormal) {
  const std::vector<VH> r = ring(m, v);
  const std::size_t n = r.size();
  if (n < 3 || m.is_boundary(v)) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 vi = m.position(r[i]);
    const Vec3 e1 = m.position(r[(i + n - 1) % n]) - vi, e2 = m.position(r[(i + 1) % n]) - vi;
    const Vec3 d = q - vi;
    // Solve d_plane = a e1 + b e2 in the plane of the wedge (least squares).
    const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2), det = g11 * g22 - g12 * g12;
    if (det <= 1e-300) return false;
    const double r1 = e1.dot(d), r2 = e2.dot(d);
    const double a = (g22 * r1 - g12 * r2) / det, b = (g11 * r2 - g12 * r1) / det;
    if (a <= 0 || b <= 0) return false;
    // Face (q, r[i], r[i+1]) must face the same way as the fan.
    if (unitTriangleNormal(q, vi, m.position(r[(i + 1) % n])).dot(fanNormal) <= 0.1) return false;
  }
  return true;
}

double fanMinAngle(const SurfaceMesh& m, VH v, const Vec3& q) {
  const std::vector<VH> r = ring(m, v);
  double lo = 180;
  for (std::size_t i = 0; i < r.size(); ++i) lo = std::min(lo, minAngleOf(q, m.position(r[i]), m.position(r[(i + 1) % r.size()])));
  return lo;
}

// Whether triangles a and b clearly meet in their shared corners at most: the corners of one that
// the other lacks lie on one side of the other's plane, by more than rounding could move them.
// False when unsure; the exact test then decides (it costs a dozen predicates).
bool clearlyApart(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b) {
  auto oneSide = [](const std::array<Vec3, 3>& s, const std::array<Vec3, 3>& t) {
    const Vec3 e1 = s[1] - s[0], e2 = s[2] - s[0];
    const Vec3 n = e1.cross(e2);
    const double scale = 1e-10 * e1.lpNorm<1>() * e2.lpNorm<1>();
    int above = 0, below = 0, shared = 0;
    for (const Vec3& p : t) {
      if (p == s[0] || p == s[1] || p == s[2]) {
        ++shared;
        continue;
      }
      const double d = n.dot(p - s[0]), tolerance = scale * (p - s[0]).lpNorm<1>();
      if (d > tolerance)
        ++above;
      else if (d < -tolerance)
        ++below;
      else
        return false;
    }
    return shared < 3 && (above == 0 || below == 0);
  };
  return oneSide(a, b) || oneSide(b, a);
}

// Keeps operations from making a face cross another face (a fold over a shared corner included).
// Only where two parts of the surface face each other within a few edges (thin walls and gaps,
// tight tubes, folds) can an operation do that: such places are tight (faces with opposite
// normals in the 3x3x3 cells, two mean edges wide, around), and only there are operations checked
// exactly, against the faces filed in per-cell lists; elsewhere the check costs a lookup. Faces
// are filed by their centres with their boxes; a changed face is filed again (`update`), and a
// query looks at the current geometry, so older entries only cost time. The cells are sparse
// (hashed), so elongated shapes cost no more than compact ones.
class CrossingGuard {
public:
  // Disabled, it lets everything pass.
  CrossingGuard(const SurfaceMesh& m, bool enabled) : enabled_(enabled) { build(m); }

  void build(const SurfaceMesh& m) {
    flags_.clear();
    lists_.clear();
    stale_ = false;
    maxRadius_ = 0;
    cell_ = 2 * meanEdgeLength(m);
    if (!enabled_ || !(cell_ > 0)) return;
    // The octants the face normals point into, per cell; a component within 0.15 of zero counts
    // as both signs, so that facing sheets along a coordinate plane are not missed.
    std::unordered_map<std::uint64_t, std::uint8_t> octants;
    for (FH f : m.faces()) {
      const auto v = faceVertices(m, f);
      const Vec3 a = m.position(v[0]), b = m.position(v[1]), c = m.position(v[2]);
      const Vec3 normal = unitTriangleNormal(a, b, c);
      std::uint8_t mask = 0xff;
      for (int k = 0; k < 3; ++k) {
        if (normal[k] > 0.15) mask &= std::uint8_t(k == 0 ? 0xaa : k == 1 ? 0xcc : 0xf0);
        if (normal[k] < -0.15) mask &= std::uint8_t(k == 0 ? 0x55 : k == 1 ? 0x33 : 0x0f);
      }
      octants[keyOf((a + b + c) / 3.0)] |= mask;
    }
    std::vector<std::uint64_t> tight;
    for (const auto& [key, own] : octants) {
      std::uint8_t around = 0;
      forNeighbours(key, 1, [&](std::uint64_t k) {
        const auto it = octants.find(k);
        if (it != octants.end()) around |= it->second;
      });
      if (around & reverseBits(around)) tight.push_back(key);
    }
    // Queries reach up to two cells from a tight cell; a vertex's faces have their centres
    // within a cell of it.
    for (std::uint64_t key : tight) flags_[key] |= kTight;
    for (std::uint64_t key : dilated(tight, 2)) flags_[key] |= kCovered;
    for (std::uint64_t key : dilated(tight, 3)) flags_[key] |= kNearCovered;
    refile(m);
  }

  // After a garbage collection renumbered the faces: they are filed again at the next query.
  void renumbered() { stale_ = true; }

  bool tight(const Vec3& p) const { return has(keyOf(p), kTight); }

  template <class Faces>
  void update(const SurfaceMesh& m, const Faces& faces) {
    for (FH f : faces) file(m, f);
  }
  void updateAround(const SurfaceMesh& m, VH v) {
    if (stale_ || !has(keyOf(m.position(v)), kNearCovered)) return;
    for (FH f : m.vf_range(v)) file(m, f);
  }

  // Whether `after` (new faces in place of `replaced`, or `replaced` moved, `before` being their
  // old corners) cross more pairs of faces than there were: among themselves or with faces
  // nearby. Only more: where faces crossed already, a change that untangles them passes.
  // Corners shared by position count as shared (trianglesIntersect). Not for concurrent use: the
  // first query after `renumbered` files the faces again.
  using Corners = std::array<Vec3, 3>;
  bool worsens(const SurfaceMesh& m, const std::vector<Corners>& before, const std::vector<Corners>& after,
               const std::vector<FH>& replaced) const {
    if (flags_.empty() || crossings(m, after, replaced, 1) == 0) return false;
    const std::size_t most = std::numeric_limits<std::size_t>::max();
    return crossings(m, after, replaced, most) > crossings(m, before, replaced, most);
  }
  // The same with `before` from the replaced faces as they are (for changes not made yet).
  bool worsens(const SurfaceMesh& m, const std::vector<Corners>& after, const std::vector<FH>& replaced) const {
    return !flags_.empty() && worsens(m, cornersOf(m, replaced), after, replaced);
  }
  static std::vector<Corners> cornersOf(const SurfaceMesh& m, const std::vector<FH>& faces) {
    std::vector<Corners> corners;
    for (FH f : faces) {
      const auto v = faceVertices(m, f);
      corners.push_back({m.position(v[0]), m.position(v[1]), m.position(v[2])});
    }
    return corners;
  }

private:
  // Pairs of crossing faces among `triangles` and between them and the faces nearby other than
  // `replaced`, counted up to `limit`.
  std::size_t crossings(const SurfaceMesh& m, const std::vector<Corners>& triangles, const std::vector<FH>& replaced,
                        std::size_t limit) const {
    if (stale_) refile(m);
    std::size_t count = 0;
    for (std::size_t i = 0; i < triangles.size(); ++i)
      for (std::size_t j = i + 1; j < triangles.size(); ++j)
        if (!clearlyApart(triangles[i], triangles[j]) && trianglesIntersect(triangles[i], triangles[j]) && ++count >= limit)
          return count;
    BoundingBox box;
    std::vector<BoundingBox> boxes(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
      for (const Vec3& p : triangles[i]) boxes[i].extend(p);
      box.extend(boxes[i]);
    }
    const auto lo = cellOf(box.min - Vec3::Constant(maxRadius_)), hi = cellOf(box.max + Vec3::Constant(maxRadius_));
    // Entries whose box (as filed) meets a new triangle's; a face that moved since has a newer
    // entry too, so the current geometry decides.
    std::vector<int> candidates;
    for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t x = lo[0]; x <= hi[0]; ++x) {
          const auto it = lists_.find(pack(x, y, z));
          if (it == lists_.end()) continue;
          for (const Entry& entry : it->second)
            for (const BoundingBox& t : boxes)
              if (entry.face >= 0 && entry.meets(t)) {
                candidates.push_back(entry.face);
                break;
              }
        }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    for (int id : candidates) {
      const FH g = m.face_handle(id);
      if (m.status(g).deleted() || std::find(replaced.begin(), replaced.end(), g) != replaced.end()) continue;
      const auto v = faceVertices(m, g);
      const std::array<Vec3, 3> other{m.position(v[0]), m.position(v[1]), m.position(v[2])};
      BoundingBox otherBox;
      for (const Vec3& p : other) otherBox.extend(p);
      for (std::size_t i = 0; i < triangles.size(); ++i)
        if (overlap(boxes[i], otherBox) && !clearlyApart(triangles[i], other) && trianglesIntersect(triangles[i], other) &&
            ++count >= limit)
          return count;
    }
    return count;
  }

  static constexpr std::uint8_t kTight = 1, kCovered = 2, kNearCovered = 4;
  static constexpr std::int64_t kBias = std::int64_t(1) << 20;  // cells are 21-bit signed per axis

  // A face and its box as filed (floats rounded outwards).
  struct Entry {
    int face;
    float lo[3], hi[3];
    bool meets(const BoundingBox& b) const {
      return lo[0] <= b.max.x() && hi[0] >= b.min.x() && lo[1] <= b.max.y() && hi[1] >= b.min.y() && lo[2] <= b.max.z() &&
             hi[2] >= b.min.z();
    }
  };

  // Octant o's opposite is o ^ 7: bit o goes to bit 7 - o.
  static std::uint8_t reverseBits(std::uint8_t b) {
    b = std::uint8_t((b & 0xf0) >> 4 | (b & 0x0f) << 4);
    b = std::uint8_t((b & 0xcc) >> 2 | (b & 0x33) << 2);
    return std::uint8_t((b & 0xaa) >> 1 | (b & 0x55) << 1);
  }
  static bool overlap(const BoundingBox& a, const BoundingBox& b) {
    return (a.min.array() <= b.max.array()).all() && (b.min.array() <= a.max.array()).all();
  }
  static std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
    return std::uint64_t(x + kBias) | std::uint64_t(y + kBias) << 21 | std::uint64_t(z + kBias) << 42;
  }
  std::array<std::int64_t, 3> cellOf(const Vec3& p) const {
    std::array<std::int64_t, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = std::clamp<std::int64_t>(std::int64_t(std::floor(p[k] / cell_)), 8 - kBias, kBias - 8);
    return c;
  }
  std::uint64_t keyOf(const Vec3& p) const {
    const auto c = cellOf(p);
    return pack(c[0], c[1], c[2]);
  }
  template <class F>
  static void forNeighbours(std::uint64_t key, int radius, F&& f) {
    const std::int64_t mask = (std::int64_t(1) << 21) - 1;
    const std::int64_t x = std::int64_t(key & mask) - kBias, y = std::int64_t(key >> 21 & mask) - kBias,
                       z = std::int64_t(key >> 42 & mask) - kBias;
    for (std::int64_t dz = -radius; dz <= radius; ++dz)
      for (std::int64_t dy = -radius; dy <= radius; ++dy)
        for (std::int64_t dx = -radius; dx <= radius; ++dx) f(pack(x + dx, y + dy, z + dz));
  }
  // The cells within `radius` along each axis of the given ones, one axis at a time.
  static std::vector<std::uint64_t> dilated(std::vector<std::uint64_t> keys, int radius) {
    for (int axis = 0; axis < 3; ++axis) {
      const std::uint64_t step = std::uint64_t(1) << (21 * axis);
      std::vector<std::uint64_t> grown;
      grown.reserve(keys.size() * (2 * radius + 1));
      for (std::uint64_t key : keys)
        for (int d = -radius; d <= radius; ++d) grown.push_back(key + std::uint64_t(std::int64_t(d)) * step);
      std::sort(grown.begin(), grown.end());
      grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
      keys = std::move(grown);
    }
    return keys;
  }
  bool has(std::uint64_t key, std::uint8_t flag) const {
    const auto it = flags_.find(key);
    return it != flags_.end() && (it->second & flag);
  }
  void refile(const SurfaceMesh& m) const {
    lists_.clear();
    filedKey_.clear();
    filedSlot_.clear();
    maxRadius_ = 0;
    stale_ = false;
    for (FH f : m.faces()) file(m, f);
  }
  void file(const SurfaceMesh& m, FH f) const {
    if (flags_.empty() || stale_ || m.status(f).deleted()) return;
    const auto v = faceVertices(m, f);
    const Vec3 a = m.position(v[0]), b = m.position(v[1]), c = m.position(v[2]);
    const Vec3 centre = (a + b + c) / 3.0;
    const std::uint64_t key = keyOf(centre);
    if (!has(key, kCovered)) return;
    maxRadius_ = std::max({maxRadius_, (a - centre).norm(), (b - centre).norm(), (c - centre).norm()});
    Entry entry;
    entry.face = f.idx();
    for (int k = 0; k < 3; ++k) {
      entry.lo[k] = std::nextafter(float(std::min({a[k], b[k], c[k]})), -INFINITY);
      entry.hi[k] = std::nextafter(float(std::max({a[k], b[k], c[k]})), INFINITY);
    }
    // One entry per face: overwritten in its cell, or moved to the new one.
    const std::size_t id = std::size_t(f.idx());
    if (id >= filedKey_.size()) {
      filedKey_.resize(id + 1, kNone);
      filedSlot_.resize(id + 1, 0);
    }
    if (filedKey_[id] == key) {
      lists_[key][filedSlot_[id]] = entry;
      return;
    }
    if (filedKey_[id] != kNone) lists_[filedKey_[id]][filedSlot_[id]].face = -1;
    auto& list = lists_[key];
    filedKey_[id] = key;
    filedSlot_[id] = std::uint32_t(list.size());
    list.push_back(entry);
  }

  bool enabled_ = true;
  double cell_ = 0;
  std::unordered_map<std::uint64_t, std::uint8_t> flags_;
  mutable double maxRadius_ = 0;
  mutable bool stale_ = false;
  mutable std::unordered_map<std::uint64_t, std::vector<Entry>> lists_;
  static constexpr std::uint64_t kNone = ~std::uint64_t(0);
  mutable std::vector<std::uint64_t> filedKey_;  // per face: the cell of its entry, kNone: none
  mutable std::vector<std::uint32_t> filedSlot_;
};

}  // namespace

// ---------------------------------------------------------------------------------------------

SmoothingReport smoothNormalBased(SurfaceMesh& mesh, const SmoothingOptions& options, const ShapeConstraint& constraint,
                                  const Progress* progress) {
  SmoothingReport report;
  const Shape shape(constraint);
  const auto classes = colourClasses(mesh);
  const double cosFeature = std::cos(options.featureAngle / kDeg);
  std::vector<Vec3> faceN(mesh.n_faces()), filtered(mesh.n_faces());
  std::vector<double> faceA(mesh.n_faces());
  std::vector<char> moved(mesh.n_vertices()), refused(mesh.n_vertices());
  for (int it = 0; it < options.iterations; ++it) {
    if (progress) {
      progress->throwIfCancelled();
      progress->report(double(it) / options.iterations);
    }
    tbb::parallel_for(std::size_t(0), mesh.n_faces(), [&](std::size_t i) {
      const FH f = mesh.face_handle(int(i));
      auto v = faceVertices(mesh, f);
      const Vec3 c = (mesh.position(v[1]) - mesh.position(v[0])).cross(mesh.position(v[2]) - mesh.position(v[0]));
      faceA[i] = 0.5 * c.norm();
      faceN[i] = faceA[i] > 0 ? Vec3(c / (2 * faceA[i])) : Vec3::Zero();
    });
    // Feature-preserving average of each face normal with its edge neighbours.
    tbb::parallel_for(std::size_t(0), mesh.n_faces(), [&](std::size_t i) {
      const FH f = mesh.face_handle(int(i));
      Vec3 sum = faceA[i] * faceN[i];
      for (FH g : mesh.ff_range(f))
        if (faceN[i].dot(faceN[g.idx()]) >= cosFeature) sum += faceA[g.idx()] * faceN[g.idx()];
      const double len = sum.norm();
      filtered[i] = len > 0 ? Vec3(sum / len) : faceN[i];
    });
    std::fill(moved.begin(), moved.end(), 0);
    std::fill(refused.begin(), refused.end(), 0);
    for (const auto& cls : classes) {
      tbb::parallel_for(std::size_t(0), cls.size(), [&](std::size_t k) {
        const VH v = cls[k];
        if (mesh.is_boundary(v)) return;
        const Vec3 p = mesh.position(v);
        Vec3 normalMove = Vec3::Zero(), fanNormal = Vec3::Zero(), centroid = Vec3::Zero();
        int faces = 0, ringSize = 0;
        for (FH f : mesh.vf_range(v)) {
          auto fv = faceVertices(mesh, f);
          const Vec3 c = (mesh.position(fv[0]) + mesh.position(fv[1]) + mesh.position(fv[2])) / 3.0;
          const Vec3& m = filtered[f.idx()];
          normalMove += m * m.dot(c - p);
          fanNormal += faceA[f.idx()] * m;
          ++faces;
        }
        for (VH w : mesh.vv_range(v)) {
          centroid += mesh.position(w);
          ++ringSize;
        }
        if (faces == 0 || ringSize == 0) return;
        fanNormal.normalize();
        normalMove /= faces;
        const Vec3 lap = centroid / ringSize - p;
        const Vec3 move = normalMove + options.tangentialWeight * (lap - fanNormal * fanNormal.dot(lap));
        const Vec3 oldNormal = vertexNormal(mesh, v);
        const double before = options.keepAngles ? fanMinAngle(mesh, v, p) : 0;
        for (double step : {1.0, 0.5, 0.25}) {
          const Vec3 q = p + step * move;
          if (!fanStaysValid(mesh, v, q, oldNormal)) continue;
          if (options.keepAngles && fanMinAngle(mesh, v, q) < before) continue;
          if (!shape.allows(q)) continue;
          mesh.set_point(v, SurfaceMesh::toPoint(q));
          moved[v.idx()] = 1;
          return;
        }
        refused[v.idx()] = 1;
      });
    }
    for (std::size_t i = 0; i < moved.size(); ++i) {
      report.moves += moved[i];
      report.refused += refused[i];
    }
  }
  return report;
}

// ---------------------------------------------------------------------------------------------

namespace {

// Sharp edges (creases): the normals of the two faces differ by more than the feature angle.
// Remeshing keeps them: no flips across them, collapses only along them, and vertices on a
// crease line slide along it; crease corners stay put.
class Creases {
public:
  explicit Creases(double angle) : cosAngle_(std::cos(angle / kDeg)) {}
  void mark(const SurfaceMesh& m) {
    sharp_.assign(m.n_edges(), 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m.n_edges(), 4096), [&](const tbb::blocked_range<std::size_t>& range) {
      for (std::size_t n = range.begin(); n != range.end(); ++n) {
        const EH e{int(n)};
        if (m.status(e).deleted()) continue;
        if (m.is_boundary(e)) {
          sharp_[n] = 1;
          continue;
        }
        const Vec3 a = m.unitNormal(m.face_handle(m.halfedge_handle(e, 0)));
        const Vec3 b = m.unitNormal(m.face_handle(m.halfedge_handle(e, 1)));
        sharp_[n] = a.dot(b) < cosAngle_;
      }
    });
  }
  bool sharp(EH e) const { return std::size_t(e.idx()) < sharp_.size() && sharp_[e.idx()]; }
  void set(EH e, bool value) {
    if (std::size_t(e.idx()) >= sharp_.size()) sharp_.resize(e.idx() + 1, 0);
    sharp_[e.idx()] = value;
  }
  int degree(const SurfaceMesh& m, VH v) const {
    int d = 0;
    for (EH e : m.ve_range(v)) d += sharp(e);
    return d;
  }
  // The two crease neighbours of a vertex on a crease line.
  std::pair<VH, VH> lineNeighbours(const SurfaceMesh& m, VH v) const {
    VH a, b;
    for (HH h : m.voh_range(v)) {
      if (!sharp(m.edge_handle(h))) continue;
      (a.is_valid() ? b : a) = m.to_vertex_handle(h);
    }
    return {a, b};
  }

private:
  double cosAngle_;
  std::vector<char> sharp_;
};

struct EdgeFlipCheck {
  VH a, b, c, d;  // edge ab, opposite vertices c (left face) and d (right face)
};

bool flipGeometry(const SurfaceMesh& m, EH e, EdgeFlipCheck& g) {
  if (m.is_boundary(e)) return false;
  const HH h = m.halfedge_handle(e, 0), o = m.halfedge_handle(e, 1);
  g.a = m.from_vertex_handle(h);
  g.b = m.to_vertex_handle(h);
  g.c = m.to_vertex_handle(m.next_halfedge_handle(h));
  g.d = m.to_vertex_handle(m.next_halfedge_handle(o));
  return true;
}

// Whether flipping e (quad a b c d) leaves the new faces clear of the faces nearby.
bool flipKeepsClear(const SurfaceMesh& m, EH e, const EdgeFlipCheck& g, const CrossingGuard& guard) {
  const Vec3 a = m.position(g.a), b = m.position(g.b), c = m.position(g.c), d = m.position(g.d);
  if (!guard.tight(a) && !guard.tight(b) && !guard.tight(c) && !guard.tight(d)) return true;
  return !guard.worsens(m, {{c, d, b}, {d, c, a}},
                        {m.face_handle(m.halfedge_handle(e, 0)), m.face_handle(m.halfedge_handle(e, 1))});
}

// Flip the edge when the two new triangles are better by `score`, the shape barely changes and
// nothing folds. Returns true when flipped; `byGuard`, when given, says whether only the
// crossing guard refused.
template <class Score>
bool tryFlip(SurfaceMesh& m, EH e, double maxDihedral, const Score& score, CrossingGuard& guard, bool* byGuard = nullptr) {
  EdgeFlipCheck g;
  if (!flipGeometry(m, e, g) || !flipAllowed(m, e)) return false;
  const Vec3 a = m.position(g.a), b = m.position(g.b), c = m.position(g.c), d = m.position(g.d);
  const Vec3 n1 = unitTriangleNormal(a, b, c), n2 = unitTriangleNormal(b, a, d);
  if (n1.dot(n2) < std::cos(maxDihedral / kDeg)) return false;  // a crease: flipping moves the surface
  const Vec3 m1 = unitTriangleNormal(c, d, b), m2 = unitTriangleNormal(d, c, a);  // the new faces (c d b) and (d c a)
  const Vec3 avg = (n1 + n2).normalized();
  if (m1.dot(avg) < 0.5 || m2.dot(avg) < 0.5) return false;
  const double before = std::min(score(a, b, c), score(b, a, d));
  const double after = std::min(score(c, d, b), score(d, c, a));
  if (after <= before + 1e-9) return false;
  if (!flipKeepsClear(m, e, g, guard)) {
    if (byGuard) *byGuard = true;
    return false;
  }
  m.flip(e);
  guard.update(m, std::array<FH, 2>{m.face_handle(m.halfedge_handle(e, 0)), m.face_handle(m.halfedge_handle(e, 1))});
  return true;
}

struct MinAngleScore {
  double operator()(const Vec3& a, const Vec3& b, const Vec3& c) const { return minAngleOf(a, b, c); }
};

// Whether collapsing h (from -> to) respects the creases: a smooth vertex may go anywhere, a
// vertex on a crease line only along it, a crease corner never.
bool collapseKeepsCreases(const SurfaceMesh& m, HH h, const Creases& creases) {
  const VH from = m.from_vertex_handle(h), to = m.to_vertex_handle(h);
  const int df = creases.degree(m, from);
  if (df == 0) return true;
  if (df != 2 || !creases.sharp(m.edge_handle(h))) return false;
  return creases.degree(m, to) >= 1;
}

// Collapse halfedge h (from -> to): allowed if topologically fine, no face of the merged star
// turns over or rotates much, and `accept(worst score after)` agrees.
template <class Score, class Accept>
bool tryCollapse(SurfaceMesh& m, HH h, const Creases& creases, const Score& score, const Accept& accept,
                 CrossingGuard& guard) {
  if (!m.is_collapse_ok(h) || !collapseKeepsCreases(m, h, creases)) return false;
  const VH from = m.from_vertex_handle(h), to = m.to_vertex_handle(h);
  if (m.is_boundary(from) || m.is_boundary(to)) return false;
  const Vec3 target = m.position(to);
  const FH left = m.face_handle(h), right = m.face_handle(m.opposite_halfedge_handle(h));
  double worst = 1e300;
  std::vector<std::array<Vec3, 3>> merged;
  std::vector<FH> star;
  for (FH f : m.vf_range(from)) {
    star.push_back(f);
    if (f == left || f == right) continue;
    auto fv = faceVertices(m, f);
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = fv[k] == from ? target : m.position(fv[k]);
    const Vec3 fn = unitTriangleNormal(p[0], p[1], p[2]);
    if (fn.dot(m.unitNormal(f)) < 0.5) return false;
    worst = std::min(worst, score(p[0], p[1], p[2]));
    merged.push_back({p[0], p[1], p[2]});
  }
  if (!accept(worst)) return false;
  if ((guard.tight(m.position(from)) || guard.tight(target)) && guard.worsens(m, merged, star)) return false;
  m.collapse(h);
  guard.updateAround(m, to);
  return true;
}

double edgeLength(const SurfaceMesh& m, EH e) {
  const HH h = m.halfedge_handle(e, 0);
  return (m.position(m.to_vertex_handle(h)) - m.position(m.from_vertex_handle(h))).norm();
}

// Splits edge e at its projected midpoint; the halves of a crease edge stay creases. Returns an
// invalid handle, and leaves the mesh alone, when the new faces would cross faces nearby.
VH splitEdge(SurfaceMesh& m, EH e, const Shape& shape, Creases& creases, CrossingGuard& guard) {
  const HH h = m.halfedge_handle(e, 0);
  const VH a = m.from_vertex_handle(h), b = m.to_vertex_handle(h);
  const bool sharp = creases.sharp(e);
  const Vec3 pa = m.position(a), pb = m.position(b);
  const Vec3 q = shape.project(0.5 * (pa + pb), edgeNormal(m, e));
  if (guard.tight(pa) || guard.tight(pb) || guard.tight(q)) {
    std::vector<std::array<Vec3, 3>> halves;
    std::vector<FH> replaced;
    for (const HH side : {h, m.opposite_halfedge_handle(h)}) {
      const FH f = m.face_handle(side);
      if (!f.is_valid()) continue;
      const Vec3 from = m.position(m.from_vertex_handle(side)), to = m.position(m.to_vertex_handle(side));
      const Vec3 apex = m.position(m.to_vertex_handle(m.next_halfedge_handle(side)));
      halves.push_back({from, q, apex});
      halves.push_back({q, to, apex});
      replaced.push_back(f);
    }
    if (guard.worsens(m, halves, replaced)) return VH();
  }
  const VH v = m.add_vertex(SurfaceMesh::toPoint(q));
  m.split_edge(e, v);
  guard.updateAround(m, v);
  for (HH out : m.voh_range(v)) {
    const VH w = m.to_vertex_handle(out);
    creases.set(m.edge_handle(out), sharp && (w == a || w == b));
  }
  return v;
}

}  // namespace

double meanEdgeLength(const SurfaceMesh& m) {
  double sum = 0;
  std::size_t n = 0;  // edges() skips deleted edges, n_edges() counts them
  for (EH e : m.edges()) {
    const HH h = m.halfedge_handle(e, 0);
    sum += (m.position(m.to_vertex_handle(h)) - m.position(m.from_vertex_handle(h))).norm();
    ++n;
  }
  return n ? sum / double(n) : 0.0;
}

std::size_t improveByFlips(SurfaceMesh& mesh, double maxDihedralChange, bool avoidCrossings) {
  std::size_t flips = 0;
  const MinAngleScore score;
  CrossingGuard guard(mesh, avoidCrossings);
  // An edge refused once is refused again while its quad and the rings of the quad's corners stay
  // as they were (those decide whether the new edge exists already): a pass tries only the edges
  // a flip has touched since, and those the crossing guard refused (its answer depends on faces
  // farther away). The flips made are those of full passes.
  std::vector<char> untried(mesh.n_edges(), 1);
  auto touch = [&](VH v) {
    for (FH f : mesh.vf_range(v))
      for (EH around : mesh.fe_range(f)) untried[std::size_t(around.idx())] = 1;
  };
  for (int pass = 0; pass < 20; ++pass) {
    std::size_t now = 0;
    for (EH e : mesh.edges()) {
      if (!untried[std::size_t(e.idx())]) continue;
      untried[std::size_t(e.idx())] = 0;
      bool byGuard = false;
      const HH h = mesh.halfedge_handle(e, 0);
      const VH a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
      if (tryFlip(mesh, e, maxDihedralChange, score, guard, &byGuard)) {
        ++now;
        for (VH v : {a, b, mesh.from_vertex_handle(h), mesh.to_vertex_handle(h)}) touch(v);
      } else if (byGuard) {
        untried[std::size_t(e.idx())] = 1;
      }
    }
    flips += now;
    if (now == 0) break;
  }
  return flips;
}

// ---------------------------------------------------------------------------------------------

namespace {

enum class Relaxed { stayed, moved, deferred };

// Tangential relaxation of one vertex: smooth vertices towards the area-weighted centroid in the
// tangent plane, crease-line vertices towards the middle of their two crease neighbours; back
// onto the reference, and only if the fan stays valid. In a tight place the move is deferred,
// with its target: the parallel sweep cannot check it against faces that move meanwhile.
Relaxed relaxVertex(SurfaceMesh& mesh, VH v, const Shape& shape, const Creases& creases, const CrossingGuard& guard,
                    Vec3& target) {
  if (mesh.is_boundary(v)) return Relaxed::stayed;
  const int degree = creases.degree(mesh, v);
  if (degree == 1 || degree > 2) return Relaxed::stayed;  // a corner
  const Vec3 p = mesh.position(v);
  const Vec3 n = vertexNormal(mesh, v);
  if (degree == 2) {
    const auto [a, b] = creases.lineNeighbours(mesh, v);
    target = 0.5 * p + 0.25 * (mesh.position(a) + mesh.position(b));
  } else {
    Vec3 centroid = Vec3::Zero();
    double weight = 0;
    for (FH f : mesh.vf_range(v)) {
      auto fv = faceVertices(mesh, f);
      const Vec3 a = mesh.position(fv[0]), b = mesh.position(fv[1]), c = mesh.position(fv[2]);
      const double area = 0.5 * (b - a).cross(c - a).norm();
      centroid += area * (a + b + c) / 3.0;
      weight += area;
    }
    if (weight <= 0) return Relaxed::stayed;
    target = centroid / weight;
    target -= n * n.dot(target - p);
  }
  target = shape.project(target, n);
  if (!fanStaysValid(mesh, v, target, n)) return Relaxed::stayed;
  if (guard.tight(p) || guard.tight(target)) return Relaxed::deferred;
  mesh.set_point(v, SurfaceMesh::toPoint(target));
  return Relaxed::moved;
}

// Moves v to q unless its fan then crosses more faces than before.
bool moveIfClear(SurfaceMesh& mesh, VH v, const Vec3& q, const CrossingGuard& guard) {
  const Vec3 p = mesh.position(v);
  std::vector<FH> fan;
  for (FH f : mesh.vf_range(v)) fan.push_back(f);
  const auto before = CrossingGuard::cornersOf(mesh, fan);
  mesh.set_point(v, SurfaceMesh::toPoint(q));
  if (!guard.worsens(mesh, before, CrossingGuard::cornersOf(mesh, fan), fan)) return true;
  mesh.set_point(v, SurfaceMesh::toPoint(p));
  return false;
}

}  // namespace

void remeshIsotropic(SurfaceMesh& mesh, const IsotropicOptions& options, const ShapeConstraint& constraint,
                     const Progress* progress) {
  const Shape shape(constraint);
  auto target = [&](const Vec3& p) { return options.sizing ? options.sizing(p) : options.targetEdge; };
  auto midpoint = [&](EH e) {
    const HH h = mesh.halfedge_handle(e, 0);
    return Vec3(0.5 * (mesh.position(mesh.to_vertex_handle(h)) + mesh.position(mesh.from_vertex_handle(h))));
  };
  const MinAngleScore minAngle;
  Creases creases(options.featureAngle);
  for (int it = 0; it < options.iterations; ++it) {
    if (progress) {
      progress->throwIfCancelled();
      progress->report(double(it) / options.iterations);
    }
    creases.mark(mesh);
    CrossingGuard guard(mesh, options.avoidCrossings);
    // Split long edges at their (projected) midpoints.
    for (int pass = 0; pass < 10; ++pass) {
      std::vector<EH> longEdges;
      for (EH e : mesh.edges())
        if (edgeLength(mesh, e) > 4.0 / 3.0 * target(midpoint(e)) && !(options.keepBoundary && mesh.is_boundary(e)))
          longEdges.push_back(e);
      if (longEdges.empty()) break;
      std::size_t splits = 0;
      for (EH e : longEdges) splits += splitEdge(mesh, e, shape, creases, guard).is_valid();
      if (splits == 0) break;
    }
    // Collapse short edges when no long edge results.
    for (EH e : mesh.edges()) {
      if (mesh.status(e).deleted() || edgeLength(mesh, e) >= 4.0 / 5.0 * target(midpoint(e))) continue;
      for (int side = 0; side < 2; ++side) {
        const HH h = mesh.halfedge_handle(e, side);
        const VH from = mesh.from_vertex_handle(h), to = mesh.to_vertex_handle(h);
        const double high = 4.0 / 3.0 * target(mesh.position(to));
        bool makesLong = false;
        for (VH w : mesh.vv_range(from))
          if ((mesh.position(w) - mesh.position(to)).norm() > high) makesLong = true;
        if (makesLong) continue;
        if (tryCollapse(mesh, h, creases, minAngle, [](double worst) { return worst > 5.0; }, guard)) break;
      }
    }
    collectGarbage(mesh);
    creases.mark(mesh);
    guard.renumbered();
    // Flip towards valence 6 (where the angles do not suffer), never across a crease. The
    // valences are kept as the flips change them (counting them each time was a tenth of this).
    std::vector<int> valence(mesh.n_vertices());
    for (VH v : mesh.vertices()) valence[std::size_t(v.idx())] = int(mesh.valence(v));
    for (EH e : mesh.edges()) {
      EdgeFlipCheck g;
      if (creases.sharp(e) || !flipGeometry(mesh, e, g)) continue;
      auto dev = [](int valence) { return (valence - 6) * (valence - 6); };
      int& va = valence[std::size_t(g.a.idx())];
      int& vb = valence[std::size_t(g.b.idx())];
      int& vc = valence[std::size_t(g.c.idx())];
      int& vd = valence[std::size_t(g.d.idx())];
      const int before = dev(va) + dev(vb) + dev(vc) + dev(vd);
      const int after = dev(va - 1) + dev(vb - 1) + dev(vc + 1) + dev(vd + 1);
      if (after >= before || !flipAllowed(mesh, e)) continue;
      const Vec3 a = mesh.position(g.a), b = mesh.position(g.b), c = mesh.position(g.c), d = mesh.position(g.d);
      if (unitTriangleNormal(a, b, c).dot(unitTriangleNormal(b, a, d)) < std::cos(20.0 / kDeg)) continue;
      // The quad must be convex: in a concave one the new faces would overlap.
      const Vec3 avg = (unitTriangleNormal(a, b, c) + unitTriangleNormal(b, a, d)).normalized();
      if (unitTriangleNormal(c, d, b).dot(avg) < 0.5 || unitTriangleNormal(d, c, a).dot(avg) < 0.5) continue;
      const double oldMin = std::min(minAngleOf(a, b, c), minAngleOf(b, a, d));
      const double newMin = std::min(minAngleOf(c, d, b), minAngleOf(d, c, a));
      if (newMin < std::min(oldMin, 30.0)) continue;
      if (!flipKeepsClear(mesh, e, g, guard)) continue;
      mesh.flip(e);
      --va, --vb, ++vc, ++vd;
      guard.update(mesh, std::array<FH, 2>{mesh.face_handle(mesh.halfedge_handle(e, 0)), mesh.face_handle(mesh.halfedge_handle(e, 1))});
    }
    const auto classes = colourClasses(mesh);
    std::vector<Relaxed> relaxed;
    std::vector<Vec3> targets;
    for (const auto& cls : classes) {
      relaxed.assign(cls.size(), Relaxed::stayed);
      targets.resize(cls.size());
      tbb::parallel_for(std::size_t(0), cls.size(),
                        [&](std::size_t k) { relaxed[k] = relaxVertex(mesh, cls[k], shape, creases, guard, targets[k]); });
      for (std::size_t k = 0; k < cls.size(); ++k)
        if (relaxed[k] == Relaxed::moved) guard.updateAround(mesh, cls[k]);
      // The deferred moves one by one, each checked against the faces as they are now (the
      // targets still hold: no neighbour of a vertex is in its class).
      for (std::size_t k = 0; k < cls.size(); ++k)
        if (relaxed[k] == Relaxed::deferred && moveIfClear(mesh, cls[k], targets[k], guard)) guard.updateAround(mesh, cls[k]);
    }
  }
  collectGarbage(mesh);
}

// ---------------------------------------------------------------------------------------------

namespace {

// Moves v to where the worst score of its star is best: in its tangent plane (a smooth vertex)
// or along its crease line, by pattern search from the current point and the ring centroid,
// projected onto the shape. Crease corners do not move.
template <class Score>
bool relocate(SurfaceMesh& m, VH v, const Score& score, const Shape& shape, const Creases& creases,
              CrossingGuard& guard) {
  if (m.is_boundary(v)) return false;
  const int degree = creases.degree(m, v);
  if (degree == 1 || degree > 2) return false;
  const std::vector<VH> r = ring(m, v);
  const std::size_t n = r.size();
  auto worst = [&](const Vec3& q) {
    double w = 1e300;
    for (std::size_t i = 0; i < n; ++i) w = std::min(w, score(q, m.position(r[i]), m.position(r[(i + 1) % n])));
    return w;
  };
  const Vec3 p = m.position(v);
  const Vec3 normal = vertexNormal(m, v);
  std::vector<Vec3> directions;
  if (degree == 2) {
    const auto [a, b] = creases.lineNeighbours(m, v);
    const Vec3 line = (m.position(b) - m.position(a)).normalized();
    directions = {line, -line};
  } else {
    const Vec3 u = normal.unitOrthogonal(), w = normal.cross(u);
    for (int k = 0; k < 8; ++k) directions.push_back(std::cos(k * M_PI / 4) * u + std::sin(k * M_PI / 4) * w);
  }
  double size = 0;
  Vec3 centroid = Vec3::Zero();
  for (VH x : r) {
    size += (m.position(x) - p).norm();
    centroid += m.position(x);
  }
  size /= double(n);
  centroid /= double(n);
  Vec3 best = p;
  double bestScore = worst(p);
  const double start = bestScore;
  // A fan folded over a fin (a face turned 84+ deg from the vertex normal) fails fanStaysValid
  // wherever v goes. In a tight place, where the guard checks each move exactly, v may still go
  // where no fan face turns by more than 45 deg.
  const bool folded = guard.tight(p) && !fanStaysValid(m, v, p, normal);
  std::vector<Vec3> faceNormals;
  if (folded)
    for (std::size_t i = 0; i < n; ++i) faceNormals.push_back(unitTriangleNormal(p, m.position(r[i]), m.position(r[(i + 1) % n])));
  auto facesKeepTurn = [&](const Vec3& q) {
    for (std::size_t i = 0; i < n; ++i)
      if (unitTriangleNormal(q, m.position(r[i]), m.position(r[(i + 1) % n])).dot(faceNormals[i]) < std::cos(45.0 / kDeg))
        return false;
    return true;
  };
  auto consider = [&](Vec3 q) {
    q = shape.project(q, normal);
    if (!fanStaysValid(m, v, q, normal) && !(folded && facesKeepTurn(q))) return false;
    const double s = worst(q);
    if (s > bestScore + 1e-12) {
      best = q;
      bestScore = s;
      return true;
    }
    return false;
  };
  if (degree == 0) consider(centroid - normal * normal.dot(centroid - p));
  for (double step = 0.25 * size; step > 0.01 * size; step *= 0.5) {
    bool improved = true;
    for (int rounds = 0; improved && rounds < 8; ++rounds) {
      improved = false;
      for (const Vec3& d : directions)
        if (consider(best + step * d)) improved = true;
    }
  }
  if (bestScore <= start + 1e-9) return false;
  if (guard.tight(p) || guard.tight(best)) {
    if (!moveIfClear(m, v, best, guard)) return false;
  } else {
    m.set_point(v, SurfaceMesh::toPoint(best));
  }
  guard.updateAround(m, v);
  return true;
}

}  // namespace

AngleRepairReport repairAngles(SurfaceMesh& mesh, const AngleRepairOptions& options, const ShapeConstraint& constraint,
                               const Progress* progress) {
  AngleRepairReport report;
  const Shape shape(constraint);
  const AngleScore score{options.minAngle, options.maxAngle};
  Creases creases(options.featureAngle);
  auto faceScore = [&](FH f) {
    auto v = faceVertices(mesh, f);
    return score(mesh.position(v[0]), mesh.position(v[1]), mesh.position(v[2]));
  };
  auto countBad = [&]() {  // in parallel: a count, the same in any order
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.n_faces(), 4096), std::size_t(0),
        [&](const tbb::blocked_range<std::size_t>& range, std::size_t bad) {
          for (std::size_t n = range.begin(); n != range.end(); ++n) {
            const FH f{int(n)};
            if (!mesh.status(f).deleted()) bad += faceScore(f) < 1.0;
          }
          return bad;
        },
        std::plus<>());
  };
  report.badBefore = countBad();
  std::size_t previous = report.badBefore;
  CrossingGuard guard(mesh, options.avoidCrossings);
  for (int pass = 0; pass < options.maxPasses && previous > 0; ++pass) {
    if (progress) {
      progress->throwIfCancelled();
      progress->report(double(pass) / options.maxPasses, "repairing angles");
    }
    ++report.passes;
    creases.mark(mesh);
    std::vector<FH> bad;
    for (FH f : mesh.faces())
      if (faceScore(f) < 1.0) bad.push_back(f);
    for (FH f : bad) {
      if (mesh.status(f).deleted() || faceScore(f) >= 1.0) continue;
      // 1. Flip one of its edges (not a crease).
      bool done = false;
      for (HH h : mesh.fh_range(f)) {
        const EH e = mesh.edge_handle(h);
        if (!creases.sharp(e) && tryFlip(mesh, e, 25.0, score, guard)) {
          ++report.flips;
          done = true;
          break;
        }
      }
      if (done) continue;
      // 2. Move one of its vertices; when the vertex's other faces block that, move their far
      // corners first (each such move must better its own star) and try again.
      for (int reach = 0; reach < 2 && !done; ++reach) {
        const auto corners = faceVertices(mesh, f);
        for (VH v : corners) {
          if (reach == 1) {
            std::vector<VH> ring;
            for (VH w : mesh.vv_range(v))
              if (std::find(corners.begin(), corners.end(), w) == corners.end()) ring.push_back(w);
            for (VH w : ring) report.moves += relocate(mesh, w, score, shape, creases, guard);
          }
          if (relocate(mesh, v, score, shape, creases, guard)) {
            ++report.moves;
            done = true;
            break;
          }
        }
      }
      if (done && faceScore(f) >= 1.0) continue;
      // 3. Collapse its shortest edge, or 4. split its longest one.
      HH shortest, longest;
      double lo = 1e300, hi = 0;
      for (HH h : mesh.fh_range(f)) {
        const double len = (mesh.position(mesh.to_vertex_handle(h)) - mesh.position(mesh.from_vertex_handle(h))).norm();
        if (len < lo) {
          lo = len;
          shortest = h;
        }
        if (len > hi) {
          hi = len;
          longest = h;
        }
      }
      const double current = faceScore(f);
      bool collapsed = false;
      for (HH h : {shortest, mesh.opposite_halfedge_handle(shortest)}) {
        if (tryCollapse(mesh, h, creases, score, [&](double worst) { return worst > current + 1e-9; }, guard)) {
          ++report.collapses;
          collapsed = true;
          break;
        }
      }
      if (collapsed) continue;
      const auto fv = faceVertices(mesh, f);
      const auto t = triangleAngles(mesh.position(fv[0]), mesh.position(fv[1]), mesh.position(fv[2]));
      if (std::max({t[0], t[1], t[2]}) > options.maxAngle && !mesh.is_boundary(mesh.edge_handle(longest))) {
        // Split it, keep the split only if the new star is better than the two old faces.
        const FH other = mesh.face_handle(mesh.opposite_halfedge_handle(longest));
        const double before = std::min(current, faceScore(other));
        const VH a = mesh.from_vertex_handle(longest);
        const VH nv = splitEdge(mesh, mesh.edge_handle(longest), shape, creases, guard);
        if (!nv.is_valid()) continue;
        relocate(mesh, nv, score, shape, creases, guard);
        double after = 1e300;
        for (FH g : mesh.vf_range(nv)) after = std::min(after, faceScore(g));
        if (after > before + 1e-9) {
          ++report.splits;
        } else {
          const HH back = mesh.find_halfedge(nv, a);
          if (back.is_valid() && mesh.is_collapse_ok(back)) {
            mesh.collapse(back);
            guard.updateAround(mesh, a);
          }
        }
      }
    }
    collectGarbage(mesh);
    guard.renumbered();
    const std::size_t now = countBad();
    if (now >= previous && pass > 2) {
      previous = now;
      break;
    }
    previous = now;
  }
  report.badAfter = countBad();
  return report;
}

// ---------------------------------------------------------------------------------------------

FitReport fitToPoints(SurfaceMesh& mesh, const std::vector<Vec3>& points, const TriangleBvh& input, double tolerance,
                      const AngleRepairOptions& bounds, const Progress* progress) {
  FitReport report;
  const AngleScore score{bounds.minAngle, bounds.maxAngle};
  auto starScore = [&](VH v) {
    double w = 1e300;
    for (FH f : mesh.vf_range(v)) {
      auto fv = faceVertices(mesh, f);
      w = std::min(w, score(mesh.position(fv[0]), mesh.position(fv[1]), mesh.position(fv[2])));
    }
    return w;
  };
  const double tol2 = tolerance * tolerance;
  CrossingGuard guard(mesh, bounds.avoidCrossings);
  // The star of v stays near the input: its corners (the moved vertex too), face centres, edge
  // midpoints and points between centre and corners within tolerance. Centres and midpoints
  // alone let a moved vertex dig a notch 1.1 cells into the contour-tiled dendrite d001.
  auto starNearInput = [&](VH v) {
    for (FH f : mesh.vf_range(v)) {
      auto fv = faceVertices(mesh, f);
      const Vec3 a = mesh.position(fv[0]), b = mesh.position(fv[1]), c = mesh.position(fv[2]);
      for (const Vec3& p : {a, b, c, Vec3((a + b + c) / 3.0), Vec3(0.5 * (a + b)), Vec3(0.5 * (b + c)), Vec3(0.5 * (c + a)),
                            Vec3((4 * a + b + c) / 6.0), Vec3((a + 4 * b + c) / 6.0), Vec3((a + b + 4 * c) / 6.0)})
        if (input.closest(p, tol2).triangle < 0) return false;
    }
    return true;
  };
  for (int pass = 0; pass < 12; ++pass) {
    if (progress) progress->throwIfCancelled();
    collectGarbage(mesh);
    guard.renumbered();
    // Whether the faces around `moved` (already in place; `old` their positions before) cross
    // more faces than before.
    auto crossesAround = [&](const std::vector<VH>& moved, const std::vector<Vec3>& old) {
      bool tight = false;
      for (VH w : moved) tight = tight || guard.tight(mesh.position(w));
      if (!tight) return false;
      std::vector<FH> faces;
      for (VH w : moved)
        for (FH g : mesh.vf_range(w))
          if (std::find(faces.begin(), faces.end(), g) == faces.end()) faces.push_back(g);
      std::vector<CrossingGuard::Corners> before;
      for (FH g : faces) {
        const auto fv = faceVertices(mesh, g);
        CrossingGuard::Corners c;
        for (int k = 0; k < 3; ++k) {
          const auto at = std::find(moved.begin(), moved.end(), fv[k]);
          c[k] = at == moved.end() ? mesh.position(fv[k]) : old[std::size_t(at - moved.begin())];
        }
        before.push_back(c);
      }
      return guard.worsens(mesh, before, CrossingGuard::cornersOf(mesh, faces), faces);
    };
    auto fileAround = [&](const std::vector<VH>& moved) {
      for (VH w : moved) guard.updateAround(mesh, w);
    };
    const TriangleArrays arrays = toArrays(mesh, false);
    const TriangleBvh bvh(arrays.points, arrays.triangles);
    std::vector<TriangleBvh::ClosestHit> hits(points.size());
    tbb::parallel_for(std::size_t(0), points.size(), [&](std::size_t i) { hits[i] = bvh.closest(points[i]); });
    std::vector<std::pair<double, std::size_t>> far;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (hits[i].distanceSquared > tol2) far.emplace_back(-hits[i].distanceSquared, i);
    if (pass == 0) report.farBefore = far.size();
    report.farAfter = far.size();
    if (far.empty()) break;
    std::sort(far.begin(), far.end());  // farthest first
    // The points near each triangle, to judge a move by all of them, not only the far one.
    std::vector<std::vector<std::uint32_t>> nearTriangle(mesh.n_faces());
    for (std::size_t i = 0; i < points.size(); ++i)
      if (hits[i].distanceSquared > 0.25 * tol2) nearTriangle[hits[i].triangle].push_back(std::uint32_t(i));
    std::vector<char> touched(mesh.n_faces(), 0);
    for (const auto& item : far) {
      const std::size_t i = item.second;
      const FH f = mesh.face_handle(hits[i].triangle);
      if (touched[f.idx()] || mesh.status(f).deleted()) continue;
      std::array<VH, 3> corners = faceVertices(mesh, f);
      // Faces around the corners, and the points near them.
      std::vector<FH> region;
      for (VH c : corners)
        for (FH g : mesh.vf_range(c))
          if (std::find(region.begin(), region.end(), g) == region.end()) region.push_back(g);
      std::vector<std::uint32_t> local;
      for (FH g : region)
        if (std::size_t(g.idx()) < nearTriangle.size()) local.insert(local.end(), nearTriangle[g.idx()].begin(), nearTriangle[g.idx()].end());
      // The worst distance of those points to the faces around v (where a move changes things).
      auto worstNear = [&](VH v) {
        double worst = 0;
        std::vector<FH> faces;
        for (VH c : mesh.vv_range(v))
          for (FH g : mesh.vf_range(c))
            if (std::find(faces.begin(), faces.end(), g) == faces.end()) faces.push_back(g);
        for (std::uint32_t k : local) {
          double best = hits[k].distanceSquared;  // nothing gets worse than the old nearest
          for (FH g : faces) {
            auto fv = faceVertices(mesh, g);
            const Vec3 q = closestPointOnTriangle(points[k], mesh.position(fv[0]), mesh.position(fv[1]), mesh.position(fv[2]));
            best = std::min(best, (q - points[k]).squaredNorm());
          }
          worst = std::max(worst, best);
        }
        return worst;
      };
      const Vec3 s = points[i], foot = hits[i].point;
      const double d = std::sqrt(-item.first);
      bool done = false;
      auto tryMove = [&](VH v) {
        if (mesh.is_boundary(v)) return false;
        const Vec3 p = mesh.position(v);
        const double scoreBefore = std::min(1.0, starScore(v)), distBefore = worstNear(v);
        const Vec3 normal = vertexNormal(mesh, v);
        for (double reach : {1.0, 0.75, 0.5}) {
          // Towards the far point, to `reach` of the way that brings it within 0.7 tolerance.
          const Vec3 q = p + reach * ((s + (foot - s) * (0.7 * tolerance / d)) - foot);
          if (!fanStaysValid(mesh, v, q, normal)) continue;
          mesh.set_point(v, SurfaceMesh::toPoint(q));
          if (starScore(v) >= scoreBefore && worstNear(v) < distBefore && starNearInput(v) && !crossesAround({v}, {p})) {
            fileAround({v});
            return true;
          }
          mesh.set_point(v, SurfaceMesh::toPoint(p));
        }
        return false;
      };
      // A bump: v moves by `delta`, its ring by half of it, so the triangles bend less.
      auto tryBump = [&](VH v) {
        if (mesh.is_boundary(v)) return false;
        std::vector<VH> moved{v};
        for (VH w : mesh.vv_range(v)) moved.push_back(w);
        std::vector<FH> faces;
        for (VH w : moved)
          for (FH g : mesh.vf_range(w))
            if (std::find(faces.begin(), faces.end(), g) == faces.end()) faces.push_back(g);
        auto worstScore = [&]() {
          double w = 1e300;
          for (FH g : faces) {
            auto fv = faceVertices(mesh, g);
            w = std::min(w, score(mesh.position(fv[0]), mesh.position(fv[1]), mesh.position(fv[2])));
          }
          return w;
        };
        const double scoreBefore = std::min(1.0, worstScore()), distBefore = worstNear(v);
        std::vector<Vec3> old;
        std::vector<Vec3> normals;
        for (VH w : moved) {
          old.push_back(mesh.position(w));
          normals.push_back(vertexNormal(mesh, w));
        }
        const Vec3 delta = (s + (foot - s) * (0.7 * tolerance / d)) - foot;
        for (double reach : {1.0, 0.75}) {
          bool valid = true;
          for (std::size_t k = 0; k < moved.size() && valid; ++k) {
            const Vec3 q = old[k] + (k == 0 ? reach : 0.5 * reach) * delta;
            valid = fanStaysValid(mesh, moved[k], q, normals[k]);
            mesh.set_point(moved[k], SurfaceMesh::toPoint(q));
          }
          if (valid && worstScore() >= scoreBefore && worstNear(v) < distBefore && starNearInput(v) && !crossesAround(moved, old)) {
            fileAround(moved);
            return true;
          }
          for (std::size_t k = 0; k < moved.size(); ++k) mesh.set_point(moved[k], SurfaceMesh::toPoint(old[k]));
        }
        return false;
      };
      std::sort(corners.begin(), corners.end(),
                [&](VH a, VH b) { return (mesh.position(a) - s).squaredNorm() < (mesh.position(b) - s).squaredNorm(); });
      for (VH v : corners)
        if (tryMove(v) || tryBump(v)) {
          ++report.moves;
          done = true;
          break;
        }
      if (!done) {
        // A new vertex at the foot point, then towards the far point; undone if it does not help.
        const VH w = mesh.add_vertex(SurfaceMesh::toPoint(foot));
        mesh.split(f, w);
        fileAround({w});
        if (tryMove(w) && starScore(w) >= 1.0) {
          ++report.inserted;
          done = true;
        } else {
          for (HH h : mesh.voh_range(w))
            if (mesh.is_collapse_ok(h)) {
              const VH to = mesh.to_vertex_handle(h);
              mesh.collapse(h);
              fileAround({to});
              break;
            }
        }
      }
      if (done)
        for (FH g : region)
          if (std::size_t(g.idx()) < touched.size()) touched[g.idx()] = 1;
    }
  }
  collectGarbage(mesh);
  return report;
}

}  // namespace bimesh
