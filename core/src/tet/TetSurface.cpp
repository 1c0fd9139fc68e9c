#include "tet/TetSurface.h"

#include <bimesh/quality/Quality.h>

#include "tet/VertexClasses.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>

namespace bimesh::tet {
namespace {

constexpr double kDeg = 180.0 / M_PI;
constexpr double kRejected = -std::numeric_limits<double>::infinity();

// Surface triangle angles: the bounds a fan should be inside, and the aim its moves optimise for
// (a little inside them, so that the later tet smoothing has room).
struct AngleBounds {
  double lo, hi;
  // >= 1 when all corners with these extreme cosines are inside [lo, hi], lower the worse.
  double score(double largestCos, double smallestCos) const {
    const double smallest = std::acos(std::clamp(largestCos, -1.0, 1.0)) * kDeg;
    const double largest = std::acos(std::clamp(smallestCos, -1.0, 1.0)) * kDeg;
    return std::min(smallest / lo, (180.0 - largest) / (180.0 - hi));
  }
};
constexpr AngleBounds kTriangleBounds{25.0, 120.0}, kTriangleAim{30.0, 110.0};

// Vertex -> tets, compressed.
struct Incidence {
  std::vector<std::int32_t> offsets, tets;
  explicit Incidence(const TetMesh& m) : offsets(m.points.size() + 1, 0) {
    for (const Tet& t : m.tets)
      for (auto v : t) ++offsets[v + 1];
    for (std::size_t i = 1; i < offsets.size(); ++i) offsets[i] += offsets[i - 1];
    tets.resize(offsets.back());
    std::vector<std::int32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t t = 0; t < m.tets.size(); ++t)
      for (auto v : m.tets[t]) tets[fill[v]++] = std::int32_t(t);
  }
};

// The worst dihedral angles of the tets around v with v moved to `at`.
struct StarAngles {
  double minAngle = 180, maxAngle = 0;
  bool inverted = false;
};

StarAngles starAngles(const TetMesh& mesh, const Incidence& inc, std::int32_t v, const Vec3& at) {
  StarAngles s;
  double largest = -1, smallest = 1;  // dihedral cosines
  for (std::int32_t k = inc.offsets[v]; k < inc.offsets[v + 1]; ++k) {
    const Tet& t = mesh.tets[inc.tets[k]];
    Vec3 p[4];
    for (int j = 0; j < 4; ++j) p[j] = t[j] == v ? at : mesh.points[t[j]];
    if ((p[1] - p[0]).cross(p[2] - p[0]).dot(p[3] - p[0]) <= 0) s.inverted = true;
    for (double c : dihedralCosines(p[0], p[1], p[2], p[3])) {
      largest = std::max(largest, c);
      smallest = std::min(smallest, c);
    }
  }
  if (inc.offsets[v] < inc.offsets[v + 1]) {
    s.minAngle = std::acos(largest) * kDeg;
    s.maxAngle = std::acos(smallest) * kDeg;
  }
  return s;
}

// Whether every tet around v, with v at `at`, keeps its orientation and its dihedral angles in
// [lo, hi] degrees (stops at the first that does not).
bool starWithin(const TetMesh& mesh, const Incidence& inc, std::int32_t v, const Vec3& at, double lo, double hi) {
  const double cosLo = std::cos(lo / kDeg), cosHi = std::cos(hi / kDeg);
  for (std::int32_t k = inc.offsets[v]; k < inc.offsets[v + 1]; ++k) {
    const Tet& t = mesh.tets[inc.tets[k]];
    Vec3 p[4];
    for (int j = 0; j < 4; ++j) p[j] = t[j] == v ? at : mesh.points[t[j]];
    if ((p[1] - p[0]).cross(p[2] - p[0]).dot(p[3] - p[0]) <= 0) return false;
    for (double c : dihedralCosines(p[0], p[1], p[2], p[3]))
      if (c > cosLo || c < cosHi) return false;
  }
  return true;
}

// How far the star is inside [minTarget, maxTarget]: >= 1 inside, lower the worse.
double boundScore(const StarAngles& s, double minTarget, double maxTarget) {
  if (s.inverted) return -1;
  return std::min(s.minAngle / minTarget, (180.0 - s.maxAngle) / (180.0 - maxTarget));
}

std::vector<Vec3> tangentDirections(const Vec3& normal) {
  const Vec3 u = normal.unitOrthogonal(), w = normal.cross(u);
  std::vector<Vec3> d;
  for (int k = 0; k < 8; ++k) d.push_back(std::cos(k * M_PI / 4) * u + std::sin(k * M_PI / 4) * w);
  return d;
}

std::vector<Vec3> axisDirections() {
  std::vector<Vec3> d;
  for (int a = 0; a < 3; ++a)
    for (double sign : {1.0, -1.0}) {
      Vec3 x = Vec3::Zero();
      x[a] = sign;
      d.push_back(x);
    }
  return d;
}

// Pattern search: steps from `from` down to `to` (halved each level, at most `rounds` sweeps of
// the directions per level) towards a better score. `evaluate(q)` may move q (onto the input)
// and returns its score, kRejected where q may not go. True when `best` moved.
template <class Evaluate>
bool patternSearch(Vec3& best, double& bestScore, const std::vector<Vec3>& directions, double from, double to,
                   int rounds, Evaluate&& evaluate) {
  bool moved = false;
  for (double step = from; step > to; step *= 0.5) {
    bool improved = true;
    for (int r = 0; improved && r < rounds; ++r) {
      improved = false;
      for (const Vec3& d : directions) {
        Vec3 q = best + step * d;
        const double s = evaluate(q);
        if (s > bestScore + 1e-9) {
          best = q;
          bestScore = s;
          improved = moved = true;
        }
      }
    }
  }
  return moved;
}

// The mesh with its incidence and, per vertex, the structure faces around it.
struct Work {
  TetMesh& mesh;
  const std::vector<char>& onStructure;
  const TriangleBvh& input;
  const SurfaceOptions& o;
  const Incidence inc;
  std::vector<std::vector<std::int32_t>> fan;  // structure faces around each vertex
  std::vector<char> fixed;                     // on the outer boundary: stays

  // Classes of movable vertices no two of which share a tet: the vertices of a class move in
  // parallel, and as they read no position of their class, the same way on any thread count.
  std::vector<std::vector<std::int32_t>> classes;

  Work(TetMesh& m, const std::vector<char>& s, const TriangleBvh& in, const SurfaceOptions& opt)
      : mesh(m), onStructure(s), input(in), o(opt), inc(m), fan(m.points.size()), fixed(m.points.size(), 0) {
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      if (mesh.faceMarkers[f] == kMarkerStructureSurface)
        for (auto v : mesh.faces[f]) fan[v].push_back(std::int32_t(f));
      else
        for (auto v : mesh.faces[f]) fixed[v] = 1;
    }
    classes = vertexClasses(
        mesh.points.size(), [&](std::size_t v) { return movable(v); },
        [&](std::size_t v, auto visit) {
          for (std::int32_t k = inc.offsets[v]; k < inc.offsets[v + 1]; ++k)
            for (auto u : mesh.tets[inc.tets[k]]) visit(u);
        });
  }

  // Calls move(v) for every movable vertex, class by class; returns how many moved.
  template <class Move>
  std::size_t forEachMovable(const Progress& progress, Move&& move) const {
    std::size_t moved = 0;
    for (const auto& cls : classes) {
      progress.throwIfCancelled();
      moved += tbb::parallel_reduce(
          tbb::blocked_range<std::size_t>(0, cls.size(), 256), std::size_t(0),
          [&](const tbb::blocked_range<std::size_t>& r, std::size_t n) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) n += move(cls[i]) ? 1 : 0;
            return n;
          },
          std::plus<>());
    }
    return moved;
  }

  // A structure vertex that may move.
  bool movable(std::size_t v) const { return onStructure[v] && !fan[v].empty() && !fixed[v]; }
  bool nearInput(const Vec3& p) const { return input.closest(p, o.maxOffset * o.maxOffset).triangle >= 0; }

  // The (area-weighted) normal of v's fan; zero where it has no area.
  Vec3 fanNormal(std::int32_t v) const {
    Vec3 n = Vec3::Zero();
    for (std::int32_t f : fan[v]) {
      const TetFace& face = mesh.faces[f];
      n += (mesh.points[face[1]] - mesh.points[face[0]]).cross(mesh.points[face[2]] - mesh.points[face[0]]);
    }
    const double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
  }

  // The worst angle score of v's fan with v at q.
  double fanScore(std::int32_t v, const Vec3& q, const AngleBounds& bounds) const {
    double largest = -1, smallest = 1;
    for (std::int32_t f : fan[v]) {
      const TetFace& face = mesh.faces[f];
      Vec3 p[3];
      for (int k = 0; k < 3; ++k) p[k] = face[k] == v ? q : mesh.points[face[k]];
      const Vec3 ab = (p[1] - p[0]).normalized(), bc = (p[2] - p[1]).normalized(), ca = (p[0] - p[2]).normalized();
      for (double c : {-ab.dot(ca), -ab.dot(bc), -bc.dot(ca)}) {
        largest = std::max(largest, c);
        smallest = std::min(smallest, c);
      }
    }
    return bounds.score(largest, smallest);
  }

  double starSize(std::int32_t v) const {
    double size = 0;
    for (std::int32_t k = inc.offsets[v]; k < inc.offsets[v + 1]; ++k)
      for (auto w : mesh.tets[inc.tets[k]])
        if (w != v) size = std::max(size, (mesh.points[w] - mesh.points[v]).norm());
    return size;
  }
};

// Normal-based smoothing of the structure's surface vertices, restricted: a move (onto the input
// surface) is taken only if no tet around the vertex turns over, their smallest dihedral angle
// does not drop and their largest does not grow.
std::size_t smoothNormals(Work& w, const Progress& progress) {
  TetMesh& mesh = w.mesh;
  std::size_t moves = 0;
  for (int it = 0; it < w.o.smoothingIterations; ++it) {
    progress.throwIfCancelled();
    progress.report(0.3 * it / w.o.smoothingIterations);
    moves += w.forEachMovable(progress, [&](std::int32_t v) {
      const Vec3 p = mesh.points[v];
      // Fit the face normals, plus half the tangential ring Laplacian.
      Vec3 normalMove = Vec3::Zero(), normal = Vec3::Zero(), ring = Vec3::Zero();
      int ringCount = 0;
      for (std::int32_t f : w.fan[v]) {
        const TetFace& face = mesh.faces[f];
        const Vec3 a = mesh.points[face[0]], b = mesh.points[face[1]], c = mesh.points[face[2]];
        const Vec3 n = (b - a).cross(c - a);
        normal += n;
        const Vec3 u = n.normalized();
        normalMove += u * u.dot((a + b + c) / 3.0 - p);
        for (auto x : face)
          if (x != v) {
            ring += mesh.points[x];
            ++ringCount;
          }
      }
      normal.normalize();
      normalMove /= double(w.fan[v].size());
      const Vec3 lap = ring / double(ringCount) - p;
      Vec3 target = p + normalMove + 0.5 * (lap - normal * normal.dot(lap));
      const TriangleBvh::ClosestHit onInput = w.input.closest(target);
      if (onInput.triangle >= 0 && (onInput.point - target).norm() < w.o.maxOffset) target = onInput.point;
      const StarAngles before = starAngles(mesh, w.inc, v, p);
      const StarAngles after = starAngles(mesh, w.inc, v, target);
      if (after.inverted || after.minAngle < before.minAngle || after.maxAngle > before.maxAngle) return false;
      if (!w.nearInput(target)) return false;
      mesh.points[v] = target;
      return true;
    });
  }
  return moves;
}

// The vertices of the tets outside the dihedral bounds move where their stars are best (surface
// vertices along the input, interior ones freely). Returns the moves; counts the bad tets.
std::size_t repairTets(Work& w, SurfaceReport& report, const Progress& progress) {
  TetMesh& mesh = w.mesh;
  const double minTarget = w.o.minDihedral, maxTarget = w.o.maxDihedral;
  auto isBad = [&](const Tet& t) {
    const auto a = dihedralAngles(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    return *std::min_element(a.begin(), a.end()) < minTarget || *std::max_element(a.begin(), a.end()) > maxTarget;
  };
  for (const Tet& t : mesh.tets) report.badBefore += isBad(t);
  const std::vector<Vec3> axes = axisDirections();
  std::size_t moves = 0;
  for (int pass = 0; pass < 10; ++pass) {
    progress.throwIfCancelled();
    progress.report(0.3 + 0.01 * pass);
    std::size_t moved = 0;
    for (const Tet& t : mesh.tets) {
      if (!isBad(t)) continue;
      for (auto v : t) {
        if (w.fixed[v]) continue;
        const Vec3 p = mesh.points[v];
        std::vector<Vec3> directions = axes;
        if (w.onStructure[v]) {
          const Vec3 normal = w.fanNormal(v);
          if (normal.isZero()) continue;
          directions = tangentDirections(normal);
        }
        Vec3 best = p;
        double bestScore = boundScore(starAngles(mesh, w.inc, v, p), minTarget, maxTarget);
        const double size = w.starSize(v);
        auto evaluate = [&](Vec3& q) {
          if (w.onStructure[v]) {
            const TriangleBvh::ClosestHit h = w.input.closest(q);
            if (h.triangle >= 0 && (h.point - q).norm() < w.o.maxOffset) q = h.point;
            if (!w.nearInput(q)) return kRejected;
          }
          return boundScore(starAngles(mesh, w.inc, v, q), minTarget, maxTarget);
        };
        if (patternSearch(best, bestScore, directions, 0.2 * size, 0.005 * size, 6, evaluate)) {
          mesh.points[v] = best;
          ++moved;
        }
      }
    }
    moves += moved;
    if (moved == 0) break;
  }
  return moves;
}

// Moves surface vertex v (within the input) to where the worst angle of its triangles is best,
// if that is below the aim: only to places where no tet around it turns over or leaves the
// dihedral bounds (or what it had, if that was outside).
bool improveFan(Work& w, std::int32_t v) {
  TetMesh& mesh = w.mesh;
  const Vec3 p = mesh.points[v];
  double bestScore = w.fanScore(v, p, kTriangleAim);
  if (bestScore >= 1.0) return false;
  const Vec3 normal = w.fanNormal(v);
  if (normal.isZero()) return false;
  const StarAngles before = starAngles(mesh, w.inc, v, p);
  const double lo = std::min(before.minAngle, w.o.minDihedral), hi = std::max(before.maxAngle, w.o.maxDihedral);
  Vec3 centroid = Vec3::Zero();
  double size = 0;
  int ringCount = 0;
  for (std::int32_t f : w.fan[v])
    for (auto x : mesh.faces[f])
      if (x != v) {
        centroid += mesh.points[x];
        size += (mesh.points[x] - p).norm();
        ++ringCount;
      }
  centroid /= ringCount;
  size /= ringCount;
  auto evaluate = [&](Vec3& q) {
    // The fan first, before the projection (which moves q little): most tries end here.
    if (w.fanScore(v, q, kTriangleAim) <= bestScore + 1e-9) return kRejected;
    const TriangleBvh::ClosestHit h = w.input.closest(q, w.o.maxOffset * w.o.maxOffset);
    if (h.triangle < 0) return kRejected;
    q = h.point;
    const double s = w.fanScore(v, q, kTriangleAim);
    if (s <= bestScore + 1e-9 || !starWithin(mesh, w.inc, v, q, lo, hi)) return kRejected;
    return s;
  };
  Vec3 best = p;
  bool moved = false;
  Vec3 q = centroid - normal * normal.dot(centroid - p);
  if (const double s = evaluate(q); s > bestScore + 1e-9) {
    best = q;
    bestScore = s;
    moved = true;
  }
  moved |= patternSearch(best, bestScore, tangentDirections(normal), 0.25 * size, 0.01 * size, 8, evaluate);
  if (moved) mesh.points[v] = best;
  return moved;
}

std::size_t optimiseAngles(Work& w, const Progress& progress, int passes = 6) {
  std::size_t moves = 0;
  for (int pass = 0; pass < passes; ++pass) {
    progress.throwIfCancelled();
    const std::size_t moved = w.forEachMovable(progress, [&](std::int32_t v) { return improveFan(w, v); });
    moves += moved;
    if (moved == 0) break;
  }
  return moves;
}

// Fans still outside the triangle bounds are mostly held by a tet at a dihedral bound: the
// interior vertices of such tets move to make them better (never out of the bounds), and the
// surface vertex tries again.
std::size_t unblockFans(Work& w, const Progress& progress) {
  TetMesh& mesh = w.mesh;
  const double lo = w.o.minDihedral, hi = w.o.maxDihedral;
  const std::vector<Vec3> axes = axisDirections();
  std::size_t moves = 0;
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    if (!w.movable(v) || w.fanScore(std::int32_t(v), mesh.points[v], kTriangleBounds) >= 1.0) continue;
    progress.throwIfCancelled();
    for (std::int32_t k = w.inc.offsets[v]; k < w.inc.offsets[v + 1]; ++k) {
      const Tet t = mesh.tets[w.inc.tets[k]];
      const auto a = dihedralAngles(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
      if (*std::min_element(a.begin(), a.end()) > lo + 5 && *std::max_element(a.begin(), a.end()) < hi - 5) continue;
      for (auto u : t) {
        if (w.onStructure[u] || w.fixed[u]) continue;
        const StarAngles before = starAngles(mesh, w.inc, u, mesh.points[u]);
        const double ulo = std::min(before.minAngle, lo), uhi = std::max(before.maxAngle, hi);
        Vec3 best = mesh.points[u];
        double bestScore = boundScore(before, lo + 10, hi - 15);
        auto evaluate = [&](Vec3& q) {
          if (!starWithin(mesh, w.inc, u, q, ulo, uhi)) return kRejected;
          return boundScore(starAngles(mesh, w.inc, u, q), lo + 10, hi - 15);
        };
        if (patternSearch(best, bestScore, axes, 0.2 * w.starSize(u), 0.005 * w.starSize(u), 6, evaluate)) {
          mesh.points[u] = best;
          ++moves;
        }
      }
    }
    moves += improveFan(w, std::int32_t(v));
  }
  return moves;
}

// Flips of surface edges at the vertices with too many surface triangles (lattice nodes snapped
// onto the surface carry up to 16, and no placement gives those all 25°): edge v-x, between
// faces v-x-a and x-v-b, becomes a-b. On each side of the surface the tets around v-x (a chain
// from a to b) are replaced by tets from v and from x to a triangulation of the chain's polygon,
// the one with the best smallest dihedral angle. Only where v or x has 10 triangles or more and
// the valences get closer to 6, the surface bends by 30° or less, the new triangles face as the
// old ones and stay near the input, every new tet is inside the dihedral bounds, and no edge
// doubles.
enum class FlipRule { Valence, Angles };

class SurfaceEdgeFlips {
public:
  SurfaceEdgeFlips(TetMesh& mesh, const std::vector<char>& onStructure, const TriangleBvh& input, const SurfaceOptions& o)
      : mesh_(mesh), P_(mesh.points), onStructure_(onStructure), input_(input), o_(o), around_(mesh.points.size()),
        facesOf_(mesh.points.size()), fixed_(mesh.points.size(), 0) {
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
      for (auto v : mesh.tets[t]) around_[v].push_back(std::int32_t(t));
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
      for (auto v : mesh.faces[f]) {
        if (mesh.faceMarkers[f] == kMarkerStructureSurface)
          facesOf_[v].push_back(std::int32_t(f));
        else
          fixed_[v] = 1;
      }
  }

  std::size_t run(FlipRule rule, const Progress& progress) {
    std::size_t flips = 0;
    for (int pass = 0; pass < 4; ++pass) {
      progress.throwIfCancelled();
      const std::vector<std::uint64_t> edges = candidateEdges(rule);
      std::size_t flipped = 0;
      for (std::size_t i = 0; i < edges.size(); ++i) {
        if ((i & 4095) == 0) progress.throwIfCancelled();  // a pass over a big surface takes seconds
        flipped += flip(std::int32_t(edges[i] >> 32), std::int32_t(edges[i] & 0xffffffffu), rule);
      }
      flips += flipped;
      if (flipped == 0) break;
    }
    return flips;
  }

private:
  static constexpr int kMaxShell = 16;
  // The tets around an edge v-x; for each of their other vertices (the ring), the tets it is in.
  struct Shell {
    std::int32_t tets[kMaxShell], ring[kMaxShell][2], ringVertex[2 * kMaxShell], ringTets[2 * kMaxShell][2];
    int size = 0, ringSize = 0, tetsOf[2 * kMaxShell] = {};
    int ends[2] = {0, 0};  // the ring vertices a and b of the two surface faces v-x-a, x-v-b
  };
  struct Chain {
    std::int32_t region = 0;
    std::vector<std::int32_t> tets, polygon;  // polygon: a, ..., b
  };

  int valence(std::int32_t v) const { return int(facesOf_[v].size()); }
  static bool has(const Tet& t, std::int32_t x) { return t[0] == x || t[1] == x || t[2] == x || t[3] == x; }
  bool hasEdge(std::int32_t a, std::int32_t b) const {
    for (std::int32_t t : around_[a])
      if (has(mesh_.tets[t], b)) return true;
    return false;
  }
  std::int32_t faceWith(std::int32_t v, std::int32_t x, std::int32_t a) const {
    for (std::int32_t f : facesOf_[v]) {
      const TetFace& k = mesh_.faces[f];
      if (std::find(k.begin(), k.end(), x) != k.end() && std::find(k.begin(), k.end(), a) != k.end()) return f;
    }
    return -1;
  }
  double triangleScore(const TetFace& f) const {
    const Vec3 ab = (P_[f[1]] - P_[f[0]]).normalized(), bc = (P_[f[2]] - P_[f[1]]).normalized(),
               ca = (P_[f[0]] - P_[f[2]]).normalized();
    const double c[3] = {-ab.dot(ca), -ab.dot(bc), -bc.dot(ca)};
    return kTriangleBounds.score(*std::max_element(c, c + 3), *std::min_element(c, c + 3));
  }

  // The structure's surface edges, of the triangles outside the bounds for the angle rule.
  std::vector<std::uint64_t> candidateEdges(FlipRule rule) const {
    std::vector<std::uint64_t> edges;
    for (std::size_t f = 0; f < mesh_.faces.size(); ++f) {
      if (mesh_.faceMarkers[f] != kMarkerStructureSurface) continue;
      if (rule == FlipRule::Angles && triangleScore(mesh_.faces[f]) >= 1.0) continue;
      for (int k = 0; k < 3; ++k) {
        std::uint32_t a = mesh_.faces[f][k], b = mesh_.faces[f][(k + 1) % 3];
        if (a > b) std::swap(a, b);
        edges.push_back((std::uint64_t(a) << 32) | b);
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
  }

  // The shell of v-x with its two surface faces (on the domain's boundary or between regions).
  bool gatherShell(std::int32_t v, std::int32_t x, Shell& s) const {
    for (std::int32_t t : around_[v]) {
      if (!has(mesh_.tets[t], x)) continue;
      if (s.size == kMaxShell) return false;
      int other = 0;
      for (auto u : mesh_.tets[t])
        if (u != v && u != x) s.ring[s.size][other++] = u;
      for (int k = 0; k < 2; ++k) {
        int r = 0;
        while (r < s.ringSize && s.ringVertex[r] != s.ring[s.size][k]) ++r;
        if (r == s.ringSize) s.ringVertex[s.ringSize++] = s.ring[s.size][k];
        if (s.tetsOf[r] == 2) return false;
        s.ringTets[r][s.tetsOf[r]++] = s.size;
      }
      s.tets[s.size++] = t;
    }
    if (s.size < 2) return false;
    int endCount = 0;
    for (int r = 0; r < s.ringSize; ++r) {
      const bool single = s.tetsOf[r] == 1;
      const bool surface = single ? bool(onStructure_[s.ringVertex[r]])
                                  : mesh_.region(s.tets[s.ringTets[r][0]]) != mesh_.region(s.tets[s.ringTets[r][1]]);
      if (single && !surface) return false;
      if (surface) {
        if (endCount == 2) return false;
        s.ends[endCount++] = r;
      }
    }
    return endCount == 2;
  }

  // The chains from a to b, one per side (region) of the surface; together the whole shell.
  bool chainsOf(const Shell& s, std::vector<Chain>& chains) const {
    const std::int32_t a = s.ringVertex[s.ends[0]];
    std::size_t covered = 0;
    for (int side = 0; side < s.tetsOf[s.ends[0]]; ++side) {
      Chain c;
      int r = s.ends[0], t = s.ringTets[r][side];
      c.region = mesh_.region(s.tets[t]);
      c.polygon.push_back(a);
      while (true) {
        c.tets.push_back(s.tets[t]);
        const std::int32_t next = s.ring[t][0] == s.ringVertex[r] ? s.ring[t][1] : s.ring[t][0];
        r = 0;
        while (s.ringVertex[r] != next) ++r;
        c.polygon.push_back(next);
        if (r == s.ends[1]) break;
        if (r == s.ends[0] || s.tetsOf[r] != 2) return false;
        t = s.ringTets[r][0] == t ? s.ringTets[r][1] : s.ringTets[r][0];
      }
      covered += c.tets.size();
      chains.push_back(std::move(c));
    }
    return covered == std::size_t(s.size);
  }

  // The surface nearly flat at v-x, the new triangles v-a-b and x-b-a facing as the old ones did
  // and near the input.
  bool surfaceAllowsFlip(const Chain& first, std::int32_t v, std::int32_t x, std::int32_t a, std::int32_t b) const {
    static const double cosBend = std::cos(30.0 / kDeg);
    auto outwardNormal = [&](std::int32_t t, std::int32_t opposite) {
      const Tet& k = mesh_.tets[t];
      int i = 0;
      while (k[i] != opposite) ++i;
      return unitTriangleNormal(P_[k[kTetFaceVertices[i][0]]], P_[k[kTetFaceVertices[i][1]]], P_[k[kTetFaceVertices[i][2]]]);
    };
    const Vec3 n1 = outwardNormal(first.tets.front(), first.polygon[1]);
    const Vec3 n2 = outwardNormal(first.tets.back(), first.polygon[first.polygon.size() - 2]);
    if (n1.dot(n2) < cosBend) return false;
    const Vec3 mean = (n1 + n2).normalized();
    Vec3 m1 = unitTriangleNormal(P_[v], P_[a], P_[b]), m2 = unitTriangleNormal(P_[x], P_[b], P_[a]);
    if (m1.dot(mean) < 0) {
      m1 = -m1;
      m2 = -m2;
    }
    if (m1.dot(mean) < cosBend || m2.dot(mean) < cosBend) return false;
    const double offset2 = o_.maxOffset * o_.maxOffset;
    return input_.closest(0.5 * (P_[a] + P_[b]), offset2).triangle >= 0 &&
           input_.closest((P_[v] + P_[a] + P_[b]) / 3.0, offset2).triangle >= 0 &&
           input_.closest((P_[x] + P_[a] + P_[b]) / 3.0, offset2).triangle >= 0;
  }

  // The chain's polygon triangulated for the best smallest dihedral of the new tets from v and
  // from x (dynamic programming over its sub-polygons); false if no triangulation keeps the bounds.
  bool triangulate(const Chain& c, std::int32_t v, std::int32_t x, std::vector<Tet>& out) const {
    const int k = int(c.polygon.size()) - 1;
    const Vec3 &pv = P_[v], &px = P_[x];
    const bool positive = (px - pv).cross(P_[c.polygon[0]] - pv).dot(P_[c.polygon[1]] - pv) > 0;
    auto tetsFor = [&](int i, int m, int j) {
      const std::int32_t ri = c.polygon[i], rm = c.polygon[m], rj = c.polygon[j];
      return positive ? std::array<Tet, 2>{Tet{v, ri, rm, rj}, Tet{x, rj, rm, ri}}
                      : std::array<Tet, 2>{Tet{v, rj, rm, ri}, Tet{x, ri, rm, rj}};
    };
    auto quality = [&](int i, int m, int j) {
      double worst = 180;
      for (const Tet& t : tetsFor(i, m, j)) {
        const Vec3 &p0 = P_[t[0]], &p1 = P_[t[1]], &p2 = P_[t[2]], &p3 = P_[t[3]];
        if ((p1 - p0).cross(p2 - p0).dot(p3 - p0) <= 0) return -1.0;
        const auto ang = dihedralAngles(p0, p1, p2, p3);
        const double lo = *std::min_element(ang.begin(), ang.end()), hi = *std::max_element(ang.begin(), ang.end());
        if (lo < o_.minDihedral || hi > o_.maxDihedral) return -1.0;
        worst = std::min(worst, lo);
      }
      return worst;
    };
    // best[i][j]: the best worst angle over the triangulations of polygon i..j (-1: none).
    std::vector<std::vector<double>> best(k + 1, std::vector<double>(k + 1, 180.0));
    std::vector<std::vector<int>> apex(k + 1, std::vector<int>(k + 1, -1));
    for (int len = 2; len <= k; ++len)
      for (int i = 0; i + len <= k; ++i) {
        const int j = i + len;
        best[i][j] = -1;
        if (len < k && hasEdge(c.polygon[i], c.polygon[j])) continue;
        for (int m = i + 1; m < j; ++m) {
          if (best[i][m] < 0 || best[m][j] < 0) continue;
          const double q = std::min({best[i][m], best[m][j], quality(i, m, j)});
          if (q > best[i][j]) {
            best[i][j] = q;
            apex[i][j] = m;
          }
        }
      }
    if (best[0][k] < 0) return false;
    std::vector<std::pair<int, int>> todo{{0, k}};
    while (!todo.empty()) {
      const auto [i, j] = todo.back();
      todo.pop_back();
      if (j - i < 2) continue;
      const int m = apex[i][j];
      for (const Tet& t : tetsFor(i, m, j)) out.push_back(t);
      todo.push_back({i, m});
      todo.push_back({m, j});
    }
    return true;
  }

  // Each chain's tets replaced (its old slots first: a chain of k tets becomes 2(k - 1)), and the
  // surface faces v-x-a and x-v-b (the quad v-b-x-a when v-x runs forward in the first) become
  // v-b-a and b-x-a in the same slots.
  void commit(const std::vector<Chain>& chains, const std::vector<std::vector<Tet>>& replacement, std::int32_t v,
              std::int32_t x, std::int32_t a, std::int32_t b, std::int32_t f1, std::int32_t f2) {
    for (std::size_t ci = 0; ci < chains.size(); ++ci) {
      const Chain& c = chains[ci];
      for (std::int32_t t : c.tets)
        for (auto u : mesh_.tets[t]) {
          auto& list = around_[u];
          list.erase(std::find(list.begin(), list.end(), t));
        }
      for (std::size_t k = 0; k < replacement[ci].size(); ++k) {
        std::int32_t slot;
        if (k < c.tets.size()) {
          slot = c.tets[k];
          mesh_.tets[slot] = replacement[ci][k];
          mesh_.regions[slot] = c.region;
        } else {
          slot = std::int32_t(mesh_.tets.size());
          mesh_.tets.push_back(replacement[ci][k]);
          mesh_.regions.push_back(c.region);
        }
        for (auto u : mesh_.tets[slot]) around_[u].push_back(slot);
      }
    }
    const TetFace& k1 = mesh_.faces[f1];
    const bool forward = (k1[0] == v && k1[1] == x) || (k1[1] == v && k1[2] == x) || (k1[2] == v && k1[0] == x);
    mesh_.faces[f1] = forward ? TetFace{v, b, a} : TetFace{v, a, b};
    mesh_.faces[f2] = forward ? TetFace{b, x, a} : TetFace{a, x, b};
    facesOf_[v].erase(std::find(facesOf_[v].begin(), facesOf_[v].end(), f2));
    facesOf_[x].erase(std::find(facesOf_[x].begin(), facesOf_[x].end(), f1));
    facesOf_[a].push_back(f2);
    facesOf_[b].push_back(f1);
  }

  // Edge v-x flipped to a-b if the rule gains and everything holds; true if it was.
  bool flip(std::int32_t v, std::int32_t x, FlipRule rule) {
    if (fixed_[v] || fixed_[x] || valence(v) < 5 || valence(x) < 5) return false;
    if (rule == FlipRule::Valence && std::max(valence(v), valence(x)) < 10) return false;
    Shell shell;
    if (!gatherShell(v, x, shell)) return false;
    const std::int32_t a = shell.ringVertex[shell.ends[0]], b = shell.ringVertex[shell.ends[1]];
    auto dev = [](int d) { return (d - 6) * (d - 6); };
    if (rule == FlipRule::Valence
            ? dev(valence(v) - 1) + dev(valence(x) - 1) + dev(valence(a) + 1) + dev(valence(b) + 1) >=
                  dev(valence(v)) + dev(valence(x)) + dev(valence(a)) + dev(valence(b))
            : std::min(triangleScore({v, b, a}), triangleScore({b, x, a})) <=
                  std::min(triangleScore({v, x, a}), triangleScore({v, x, b})) + 1e-9)
      return false;
    const std::int32_t f1 = faceWith(v, x, a), f2 = faceWith(v, x, b);
    if (f1 < 0 || f2 < 0 || fixed_[a] || fixed_[b] || hasEdge(a, b)) return false;
    std::vector<Chain> chains;
    if (!chainsOf(shell, chains) || !surfaceAllowsFlip(chains[0], v, x, a, b)) return false;
    std::vector<std::vector<Tet>> replacement(chains.size());
    for (std::size_t c = 0; c < chains.size(); ++c)
      if (!triangulate(chains[c], v, x, replacement[c])) return false;
    commit(chains, replacement, v, x, a, b, f1, f2);
    return true;
  }

  TetMesh& mesh_;
  const std::vector<Vec3>& P_;
  const std::vector<char>& onStructure_;
  const TriangleBvh& input_;
  const SurfaceOptions& o_;
  std::vector<std::vector<std::int32_t>> around_;   // vertex -> tets
  std::vector<std::vector<std::int32_t>> facesOf_;  // structure faces around each vertex
  std::vector<char> fixed_;
};

std::size_t flipSurfaceEdges(TetMesh& mesh, const std::vector<char>& onStructure, const TriangleBvh& input,
                             const SurfaceOptions& o, FlipRule rule, const Progress& progress) {
  return SurfaceEdgeFlips(mesh, onStructure, input, o).run(rule, progress);
}

}  // namespace

void markFaces(TetMesh& mesh, const std::vector<char>& onStructure) {
  mesh.faces.clear();
  mesh.faceMarkers.clear();
  const auto nb = tetNeighbors(mesh);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (int i = 0; i < 4; ++i) {
      const std::int32_t o = nb[t][i];
      if (o >= 0 && (mesh.regions[o] == mesh.regions[t] || mesh.regions[t] > mesh.regions[o])) continue;
      const Tet& k = mesh.tets[t];
      const TetFace f{k[kTetFaceVertices[i][0]], k[kTetFaceVertices[i][1]], k[kTetFaceVertices[i][2]]};
      mesh.faces.push_back(f);
      const bool structure = onStructure[f[0]] && onStructure[f[1]] && onStructure[f[2]];
      mesh.faceMarkers.push_back(structure ? kMarkerStructureSurface : kMarkerOuterBoundary);
    }
  }
}

SurfaceReport improveSurface(TetMesh& mesh, const std::vector<char>& onStructure, const TriangleBvh& input,
                             const SurfaceOptions& o, const Progress& progress) {
  SurfaceReport report;
  std::optional<Work> w(std::in_place, mesh, onStructure, input, o);
  report.smoothingMoves = smoothNormals(*w, progress);
  report.repairMoves = repairTets(*w, report, progress);
  progress.report(0.4, "surface angles");
  report.angleMoves = optimiseAngles(*w, progress, 3);
  progress.report(0.7, "surface flips");
  w.reset();  // the flips keep an incidence of their own
  report.flips = flipSurfaceEdges(mesh, onStructure, input, o, FlipRule::Valence, progress);
  w.emplace(mesh, onStructure, input, o);
  progress.report(0.8, "surface angles");
  if (report.flips > 0) report.angleMoves += optimiseAngles(*w, progress, 6);
  report.angleMoves += unblockFans(*w, progress);
  // The few fans still outside the bounds: flips of their edges where that makes the two
  // triangles better, and another try.
  bool stragglers = false;
  for (std::size_t v = 0; v < mesh.points.size() && !stragglers; ++v)
    stragglers = w->movable(v) && w->fanScore(std::int32_t(v), mesh.points[v], kTriangleBounds) < 1.0;
  if (stragglers) {
    w.reset();
    const std::size_t flips = flipSurfaceEdges(mesh, onStructure, input, o, FlipRule::Angles, progress);
    report.flips += flips;
    w.emplace(mesh, onStructure, input, o);
    if (flips > 0) report.angleMoves += unblockFans(*w, progress);
  }
  for (const Tet& t : mesh.tets) {
    const auto a = dihedralAngles(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    report.badAfter += *std::min_element(a.begin(), a.end()) < o.minDihedral ||
                       *std::max_element(a.begin(), a.end()) > o.maxDihedral;
  }
  return report;
}

}  // namespace bimesh::tet
