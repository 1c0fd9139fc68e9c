#include <bimesh/quality/Quality.h>

#include "util/TriangleSides.h"
#include "util/UnionFind.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bimesh {
namespace {

constexpr double kDeg = 180.0 / M_PI;

double angleBetween(const Vec3& u, const Vec3& v) {
  const double c = u.dot(v) / std::max(u.norm() * v.norm(), 1e-300);
  return std::acos(std::clamp(c, -1.0, 1.0)) * kDeg;
}

// numpy.percentile with linear interpolation.
double percentile(std::vector<float>& values, double q) {
  if (values.empty()) return 0.0;
  const double pos = q / 100.0 * double(values.size() - 1);
  const std::size_t lo = std::size_t(std::floor(pos));
  std::nth_element(values.begin(), values.begin() + lo, values.end());
  const double a = values[lo];
  if (lo + 1 >= values.size()) return a;
  const double b = *std::min_element(values.begin() + lo + 1, values.end());
  return a + (pos - double(lo)) * (b - a);
}

double triangleRadiusRatio(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
  const double area2 = (b - a).cross(c - a).squaredNorm() / 4.0;  // area squared
  const double denom = (la + lb + lc) * la * lb * lc;
  return denom > 0 ? std::min(1.0, 16.0 * area2 / denom) : 0.0;
}

double tetRadiusRatio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u = b - a, v = c - a, w = d - a;
  const double vol6 = std::abs(u.cross(v).dot(w));
  const double faces2 = u.cross(v).norm() + v.cross(w).norm() + w.cross(u).norm() + (c - b).cross(d - b).norm();
  if (vol6 <= 0 || faces2 <= 0) return 0.0;
  const double r = vol6 / faces2;  // 3V / (sum of areas), with the factor 2 of both cancelled
  const Vec3 num = u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u) + w.squaredNorm() * u.cross(v);
  const double R = num.norm() / (2.0 * vol6);
  return R > 0 ? std::min(1.0, 3.0 * r / R) : 0.0;
}

}  // namespace

void Histogram::add(double value) {
  if (counts.empty() || !std::isfinite(value)) return;
  long bin = long(std::floor((value - lo) / binWidth()));
  bin = std::clamp(bin, 0L, long(counts.size()) - 1);
  ++counts[bin];
}

std::int64_t Histogram::total() const {
  std::int64_t t = 0;
  for (auto c : counts) t += c;
  return t;
}

std::array<double, 3> triangleAngles(const Vec3& a, const Vec3& b, const Vec3& c) {
  return {angleBetween(b - a, c - a), angleBetween(a - b, c - b), angleBetween(a - c, b - c)};
}

std::array<double, 6> dihedralCosines(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3* p[4] = {&a, &b, &c, &d};
  Vec3 n[4];
  for (int i = 0; i < 4; ++i) {
    const Vec3& x = *p[kTetFaceVertices[i][0]];
    const Vec3 m = (*p[kTetFaceVertices[i][1]] - x).cross(*p[kTetFaceVertices[i][2]] - x);
    n[i] = m / std::max(m.norm(), 1e-300);
  }
  // Edge (i, j) lies between the faces opposite the other two vertices. With both normals
  // outward (or both inward, for a negative tet) the dihedral is pi minus their angle.
  static constexpr int kOpposite[6][2] = {{2, 3}, {1, 3}, {1, 2}, {0, 3}, {0, 2}, {0, 1}};
  std::array<double, 6> out;
  for (int e = 0; e < 6; ++e) out[e] = std::clamp(-n[kOpposite[e][0]].dot(n[kOpposite[e][1]]), -1.0, 1.0);
  return out;
}

std::array<double, 6> dihedralAngles(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  std::array<double, 6> out = dihedralCosines(a, b, c, d);
  for (double& x : out) x = std::acos(x) * kDeg;
  return out;
}

double minDihedralAngle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const auto ang = dihedralAngles(a, b, c, d);
  return *std::min_element(ang.begin(), ang.end());
}

void measureTriangles(const std::vector<Vec3>& P, const std::vector<Triangle>& F, SurfaceQuality& q) {
  q.triangles = F.size();
  q.angleHistogram = Histogram::make(0, 180, 180);
  q.minAngleHistogram = Histogram::make(0, 180, 180);
  if (F.empty()) return;

  // Per-triangle measures in parallel; the deterministic reduction adds the sums in the same
  // order on every run, so areas and volumes do not change in their last digits.
  struct Sums {
    Histogram angles = Histogram::make(0, 180, 180), minAngles = Histogram::make(0, 180, 180);
    double minAngle = std::numeric_limits<double>::infinity(), maxAngle = -std::numeric_limits<double>::infinity();
    double minRadiusRatio = 1.0, ratioSum = 0, area = 0, volume = 0;
    std::size_t degenerate = 0;
  };
  const Sums sums = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, F.size(), 8192), Sums{},
      [&](const tbb::blocked_range<std::size_t>& range, Sums s) {
        for (std::size_t f = range.begin(); f < range.end(); ++f) {
          const Triangle& t = F[f];
          const Vec3 &a = P[t[0]], &b = P[t[1]], &c = P[t[2]];
          const auto ang = triangleAngles(a, b, c);
          for (double x : ang) s.angles.add(x);
          const double lo = std::min({ang[0], ang[1], ang[2]}), hi = std::max({ang[0], ang[1], ang[2]});
          s.minAngles.add(lo);
          s.minAngle = std::min(s.minAngle, lo);
          s.maxAngle = std::max(s.maxAngle, hi);
          const double area = 0.5 * (b - a).cross(c - a).norm();
          s.area += area;
          s.volume += a.dot(b.cross(c)) / 6.0;
          if (area <= 0.0) ++s.degenerate;
          const double rr = triangleRadiusRatio(a, b, c);
          s.minRadiusRatio = std::min(s.minRadiusRatio, rr);
          s.ratioSum += rr;
        }
        return s;
      },
      [](Sums x, const Sums& y) {
        for (std::size_t i = 0; i < x.angles.counts.size(); ++i) x.angles.counts[i] += y.angles.counts[i];
        for (std::size_t i = 0; i < x.minAngles.counts.size(); ++i) x.minAngles.counts[i] += y.minAngles.counts[i];
        x.minAngle = std::min(x.minAngle, y.minAngle);
        x.maxAngle = std::max(x.maxAngle, y.maxAngle);
        x.minRadiusRatio = std::min(x.minRadiusRatio, y.minRadiusRatio);
        x.ratioSum += y.ratioSum;
        x.area += y.area;
        x.volume += y.volume;
        x.degenerate += y.degenerate;
        return x;
      });
  q.angleHistogram = sums.angles;
  q.minAngleHistogram = sums.minAngles;
  q.minAngle = sums.minAngle;
  q.maxAngle = sums.maxAngle;
  q.minRadiusRatio = sums.minRadiusRatio;
  q.area = sums.area;
  q.volume = sums.volume;
  q.degenerateTriangles = sums.degenerate;
  const double ratioSum = sums.ratioSum;
  q.meanRadiusRatio = ratioSum / double(F.size());
}

SurfaceQuality analyzeSurface(const std::vector<Vec3>& P, const std::vector<Triangle>& F) {
  SurfaceQuality q;
  measureTriangles(P, F, q);
  if (F.empty()) return q;

  // Edges as (low vertex, high vertex, corner of low, corner of high, direction).
  struct EdgeRef {
    std::uint64_t key;
    std::uint32_t cornerLo, cornerHi;
    bool forward;  // traversed low -> high by its triangle
  };
  // Sorted by (key, cornerLo): within a key, face order, and cornerLo grows with the face.
  const std::vector<EdgeRef> edges = util::sortedTriangleSides<EdgeRef>(
      F, P.size(), [](std::uint32_t) { return true; },
      [](std::uint32_t f, int k, std::uint32_t i, std::uint32_t j) {
        const std::uint32_t ci = 3 * f + std::uint32_t(k), cj = 3 * f + std::uint32_t((k + 1) % 3);
        return i < j ? EdgeRef{util::sideKey(i, j), ci, cj, true} : EdgeRef{util::sideKey(i, j), cj, ci, false};
      });

  std::vector<char> referenced(P.size(), 0);
  for (const Triangle& t : F)
    for (auto v : t) referenced[v] = 1;
  for (char r : referenced) q.vertices += r;

  util::UnionFind corners(3 * F.size());
  // Orientability: across a manifold edge two faces must have opposite (or, when the edge is
  // traversed the same way twice, different) orientation flips; a contradiction in a part means
  // it cannot be oriented. Union-find with parity over faces.
  std::vector<std::uint32_t> parent(F.size());
  std::vector<char> parity(F.size(), 0);
  for (std::uint32_t f = 0; f < F.size(); ++f) parent[f] = f;
  auto findRoot = [&](std::uint32_t x) {
    std::uint32_t root = x;
    char p = 0;
    while (parent[root] != root) {
      p ^= parity[root];
      root = parent[root];
    }
    // Path compression, keeping each node's parity relative to the root.
    char toRoot = p;
    while (parent[x] != x) {
      const std::uint32_t next = parent[x];
      const char own = parity[x];
      parent[x] = root;
      parity[x] = toRoot;
      toRoot ^= own;
      x = next;
    }
    return std::pair<std::uint32_t, char>(root, p);
  };
  bool orientable = true;
  util::UnionFind vertexSets(P.size());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    int forward = 0;
    while (j < edges.size() && edges[j].key == edges[i].key) {
      forward += edges[j].forward;
      ++j;
    }
    const std::size_t count = j - i;
    ++q.edges;
    if (count == 1) ++q.boundaryEdges;
    else if (count > 2) ++q.nonManifoldEdges;
    else if (forward != 1) ++q.inconsistentEdges;
    if (count == 2) {
      const std::uint32_t f = edges[i].cornerLo / 3, g = edges[i + 1].cornerLo / 3;
      const char relation = forward == 1 ? 0 : 1;  // same direction: one of them must flip
      auto [rf, pf] = findRoot(f);
      auto [rg, pg] = findRoot(g);
      if (rf == rg) {
        if ((pf ^ pg) != relation) orientable = false;
      } else {
        parent[rg] = rf;
        parity[rg] = char(pf ^ pg ^ relation);
      }
    }
    // Corners joined across an edge belong to the same fan of that vertex.
    for (std::size_t k = i + 1; k < j; ++k) {
      corners.unite(edges[i].cornerLo, edges[k].cornerLo);
      corners.unite(edges[i].cornerHi, edges[k].cornerHi);
    }
    vertexSets.unite(std::uint32_t(edges[i].key >> 32), std::uint32_t(edges[i].key & 0xffffffffu));
    i = j;
  }

  // A vertex whose corners fall into more than one fan is non-manifold (a bow tie).
  std::vector<std::int64_t> firstFan(P.size(), -1);
  std::vector<char> flagged(P.size(), 0);
  for (std::size_t f = 0; f < F.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const auto v = F[f][k];
      const std::int64_t root = corners.find(std::uint32_t(3 * f + k));
      if (firstFan[v] < 0) firstFan[v] = root;
      else if (firstFan[v] != root && !flagged[v]) {
        flagged[v] = 1;
        ++q.nonManifoldVertices;
      }
    }
  }
  for (std::size_t v = 0; v < P.size(); ++v)
    if (referenced[v] && vertexSets.find(std::uint32_t(v)) == v) ++q.components;

  q.euler = std::int64_t(q.vertices) - std::int64_t(q.edges) + std::int64_t(F.size());
  q.closed = q.boundaryEdges == 0 && q.nonManifoldEdges == 0;
  q.manifold = q.nonManifoldEdges == 0 && q.nonManifoldVertices == 0;
  q.consistentlyOriented = q.inconsistentEdges == 0 && q.nonManifoldEdges == 0;
  q.orientable = orientable && q.nonManifoldEdges == 0;
  if (q.closed && q.manifold && q.orientable) {
    const std::int64_t twiceGenus = 2 * std::int64_t(q.components) - q.euler;
    if (twiceGenus >= 0 && twiceGenus % 2 == 0) q.genus = twiceGenus / 2;
  }
  return q;
}

SurfaceQuality analyzeSurface(const SurfaceMesh& mesh) {
  const TriangleArrays arrays = toArrays(mesh, true);
  SurfaceQuality q = analyzeSurface(arrays.points, arrays.triangles);
  return q;
}

TetQuality analyzeTets(const TetMesh& mesh) {
  TetQuality q;
  q.tets = mesh.tets.size();
  q.dihedralHistogram = Histogram::make(0, 180, 180);
  q.minDihedralHistogram = Histogram::make(0, 180, 180);
  if (mesh.tets.empty()) return q;

  std::vector<char> used(mesh.points.size(), 0);
  std::vector<float> perTetMin(mesh.tets.size());
  std::size_t positive = 0, negative = 0, zero = 0;
  q.minDihedral = std::numeric_limits<double>::infinity();
  q.maxDihedral = -std::numeric_limits<double>::infinity();
  q.minVolume = std::numeric_limits<double>::infinity();
  q.maxVolume = -std::numeric_limits<double>::infinity();
  q.minRadiusRatio = 1.0;
  double ratioSum = 0;
  std::vector<std::pair<std::int32_t, std::size_t>> regions;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const Tet& k = mesh.tets[t];
    for (auto v : k) used[v] = 1;
    const Vec3 &a = mesh.points[k[0]], &b = mesh.points[k[1]], &c = mesh.points[k[2]], &d = mesh.points[k[3]];
    const auto ang = dihedralAngles(a, b, c, d);
    double lo = ang[0], hi = ang[0];
    for (double x : ang) {
      q.dihedralHistogram.add(x);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    perTetMin[t] = float(lo);
    q.minDihedralHistogram.add(lo);
    if (lo < 10.0) ++q.under10;
    q.minDihedral = std::min(q.minDihedral, lo);
    q.maxDihedral = std::max(q.maxDihedral, hi);

    const double vol = (b - a).cross(c - a).dot(d - a) / 6.0;
    (vol > 0 ? positive : vol < 0 ? negative : zero) += 1;
    q.volume += std::abs(vol);
    q.minVolume = std::min(q.minVolume, vol);
    q.maxVolume = std::max(q.maxVolume, vol);
    double longest = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) longest = std::max(longest, (mesh.points[k[i]] - mesh.points[k[j]]).squaredNorm());
    longest = std::sqrt(longest);
    // Regular tet of edge L has volume L^3 / (6 sqrt 2).
    if (std::abs(vol) <= 1e-12 * longest * longest * longest / (6.0 * std::sqrt(2.0))) ++q.degenerate;
    const double rr = tetRadiusRatio(a, b, c, d);
    q.minRadiusRatio = std::min(q.minRadiusRatio, rr);
    ratioSum += rr;

    const std::int32_t region = mesh.region(t);
    auto it = std::find_if(regions.begin(), regions.end(), [&](const auto& r) { return r.first == region; });
    if (it == regions.end()) regions.push_back({region, 1});
    else ++it->second;
  }
  q.meanRadiusRatio = ratioSum / double(mesh.tets.size());
  // As meshcheck: tets against the majority orientation, and flat ones, count as inverted.
  q.inverted = positive >= negative ? negative + zero : positive + zero;
  q.p01MinDihedral = percentile(perTetMin, 1.0);
  for (char u : used) q.verticesUsed += u;
  std::sort(regions.begin(), regions.end());
  q.regions = std::move(regions);

  const FaceSharing sharing = countFaceSharing(mesh);
  q.boundaryFaces = sharing.boundary;
  q.facesSharedByMoreThanTwo = sharing.overShared;
  return q;
}

namespace {
std::vector<std::int64_t> coarsen(const Histogram& h, int factor) {
  std::vector<std::int64_t> out((h.counts.size() + factor - 1) / factor, 0);
  for (std::size_t i = 0; i < h.counts.size(); ++i) out[i / factor] += h.counts[i];
  return out;
}
}  // namespace

void addSurfaceMetrics(Metrics& m, const SurfaceQuality& q, bool histograms) {
  m.set("surface.triangles", q.triangles);
  m.set("surface.vertices", q.vertices);
  m.set("surface.min_angle", q.minAngle);
  m.set("surface.max_angle", q.maxAngle);
  m.set("surface.min_radius_ratio", q.minRadiusRatio);
  m.set("surface.mean_radius_ratio", q.meanRadiusRatio);
  m.set("surface.degenerate_triangles", q.degenerateTriangles);
  m.set("surface.area", q.area);
  m.set("surface.volume", q.volume);
  m.set("surface.closed", q.closed);
  m.set("surface.manifold", q.manifold);
  m.set("surface.consistently_oriented", q.consistentlyOriented);
  m.set("surface.orientable", q.orientable);
  m.set("surface.edges", q.edges);
  m.set("surface.border_edges", q.boundaryEdges);
  m.set("surface.nonmanifold_edges", q.nonManifoldEdges);
  m.set("surface.nonmanifold_vertices", q.nonManifoldVertices);
  m.set("surface.inconsistent_edges", q.inconsistentEdges);
  m.set("surface.components", q.components);
  m.set("surface.euler", q.euler);
  if (q.genus) m.set("surface.genus", *q.genus);
  if (histograms) {
    m.set("surface.angle_hist_10deg", coarsen(q.angleHistogram, 10));
    m.set("surface.angle_hist_1deg", q.angleHistogram.counts);
    m.set("surface.min_angle_hist_1deg", q.minAngleHistogram.counts);
  }
}

void addTetMetrics(Metrics& m, const TetQuality& q, bool histograms) {
  m.set("tets.count", q.tets);
  m.set("tets.vertices_used", q.verticesUsed);
  m.set("tets.min_dihedral", q.minDihedral);
  m.set("tets.max_dihedral", q.maxDihedral);
  m.set("tets.p01_dihedral", q.p01MinDihedral);
  m.set("tets.under_10deg", q.under10);
  m.set("tets.min_radius_ratio", q.minRadiusRatio);
  m.set("tets.mean_radius_ratio", q.meanRadiusRatio);
  m.set("tets.inverted", q.inverted);
  m.set("tets.degenerate", q.degenerate);
  m.set("tets.volume", q.volume);
  m.set("tets.min_volume", q.minVolume);
  m.set("tets.boundary_faces", q.boundaryFaces);
  m.set("tets.faces_shared_by_more_than_2", q.facesSharedByMoreThanTwo);
  for (const auto& [region, count] : q.regions) m.set("tets.regions." + std::to_string(region), count);
  if (histograms) {
    m.set("tets.dihedral_hist_10deg", coarsen(q.dihedralHistogram, 10));
    m.set("tets.dihedral_hist_1deg", q.dihedralHistogram.counts);
    m.set("tets.min_dihedral_hist_1deg", q.minDihedralHistogram.counts);
  }
}

}  // namespace bimesh
