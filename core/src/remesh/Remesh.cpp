#include <bimesh/core/Error.h>
#include <bimesh/geometry/SelfIntersection.h>
#include <bimesh/geometry/SurfaceDistance.h>
#include <bimesh/geometry/TriangleBvh.h>
#include <bimesh/geometry/WindingNumber.h>
#include <bimesh/quality/Quality.h>
#include <bimesh/remesh/MarchingCubes.h>
#include <bimesh/remesh/Remesh.h>
#include <bimesh/remesh/SignedDistance.h>
#include <bimesh/remesh/SurfaceImprove.h>

#include "mesh/MeshOperations.h"
#include "util/PhaseTimer.h"
#include "util/UnionFind.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace bimesh {
namespace {

using util::PhaseTimer;

// A wall or gap this many cells thick keeps its topology on the grid (measured on the
// contour-tiled myocardial membranes: walls 3.1 thick kept genus 11 from 1.33 cells across on,
// opened extra handles at 1.04-1.25).
constexpr double kCellsAcrossThinnest = 1.5;
// The automatic resolution's range: the default's, up to what a few million triangles give.
constexpr int kAutoResolutionMin = 128, kAutoResolutionMax = 512;
// A tube less than this many cells around (1.5 cells across) is thinner than the grid resolves.
constexpr double kNeckGirthCells = 1.5 * M_PI;

// The thinnest wall or gap between facing sheets of the input, up to maxDistance (infinity when
// there is none): rays from the triangles' centres along both normal directions. A hit counts
// when the triangle hit shares no corner with the start and lies within about 45 degrees of
// parallel to it; steeper hits are creases and sliver fans, which no grid merges or perforates.
// Where triangles are far smaller than maxDistance, every k-th casts rays: about 9 rays per
// maxDistance^2 of area still find every sheet a grid of that size sees.
double thinnestSheetDistance(const TriangleArrays& s, const TriangleBvh& bvh, double maxDistance) {
  const auto& P = s.points;
  const auto& T = s.triangles;
  auto unitNormal = [&](std::size_t f) -> Vec3 {
    const Vec3 n = (P[T[f][1]] - P[T[f][0]]).cross(P[T[f][2]] - P[T[f][0]]);
    const double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
  };
  double area = 0;
  for (const Triangle& t : T) area += 0.5 * (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]).norm();
  const double rays = 9.0 * area / (maxDistance * maxDistance);
  const std::size_t stride = rays > 0 && rays < double(T.size()) ? std::size_t(double(T.size()) / rays) : 1;
  const double offset = 1e-9 * maxDistance;
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, (T.size() + stride - 1) / stride, 256), std::numeric_limits<double>::infinity(),
      [&](const tbb::blocked_range<std::size_t>& r, double thinnest) {
        for (std::size_t f = r.begin() * stride; f < r.end() * stride && f < T.size(); f += stride) {
          const Vec3 n = unitNormal(f);
          if (n.isZero()) continue;
          const Vec3 centre = (P[T[f][0]] + P[T[f][1]] + P[T[f][2]]) / 3.0;
          for (const Vec3& d : {n, Vec3(-n)}) {
            const TriangleBvh::RayHit hit = bvh.firstHit(centre + offset * d, d, std::min(thinnest, maxDistance));
            if (hit.triangle < 0 || std::abs(unitNormal(std::size_t(hit.triangle)).dot(n)) < 0.7) continue;
            const Triangle& u = T[hit.triangle];
            bool sharesCorner = false;
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j) sharesCorner |= T[f][i] == u[j];
            if (!sharesCorner) thinnest = std::min(thinnest, hit.t + offset);
          }
        }
        return thinnest;
      },
      [](double a, double b) { return std::min(a, b); });
}

// Cells along the longest side that put kCellsAcrossThinnest cells across the thinnest sheet
// distance; 0 when there is none.
int resolutionResolving(double longest, double thinnest) {
  return std::isfinite(thinnest) && thinnest > 0 ? int(std::min(1e9, std::ceil(kCellsAcrossThinnest * longest / thinnest))) : 0;
}

// Holes of the input as read: the loops of its border edges (edges of one triangle), and the
// length of the largest. Measured on the welded triangles, so non-manifold spots do not count.
std::pair<std::size_t, std::size_t> holesOf(const TriangleArrays& a) {
  std::vector<std::pair<std::int32_t, std::int32_t>> edges;
  for (const Triangle& t : a.triangles)
    for (int k = 0; k < 3; ++k) edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  util::UnionFind loopsOf(a.points.size());
  auto find = [&](std::int32_t x) { return std::int32_t(loopsOf.find(std::uint32_t(x))); };
  std::vector<std::int32_t> onBorder;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) {
      loopsOf.unite(std::uint32_t(edges[i].first), std::uint32_t(edges[i].second));
      onBorder.push_back(edges[i].first);
      onBorder.push_back(edges[i].second);
    }
    i = j;
  }
  std::sort(onBorder.begin(), onBorder.end());
  onBorder.erase(std::unique(onBorder.begin(), onBorder.end()), onBorder.end());
  std::vector<std::size_t> loopSize(a.points.size(), 0);
  for (std::int32_t v : onBorder) ++loopSize[find(v)];
  std::size_t loops = 0, largest = 0;
  for (std::int32_t v : onBorder)
    if (find(v) == v) {
      ++loops;
      largest = std::max(largest, loopSize[v]);
    }
  return {loops, largest};
}

// Connected parts of a triangle soup: a label per triangle, and the number of parts.
std::pair<std::vector<std::int32_t>, std::int32_t> componentsOf(const TriangleArrays& a) {
  util::UnionFind parts(a.points.size());
  for (const Triangle& t : a.triangles) {
    parts.unite(std::uint32_t(t[0]), std::uint32_t(t[1]));
    parts.unite(std::uint32_t(t[0]), std::uint32_t(t[2]));
  }
  auto find = [&](std::int32_t x) { return std::int32_t(parts.find(std::uint32_t(x))); };
  std::vector<std::int32_t> label(a.points.size(), -1), faceLabel(a.triangles.size());
  std::int32_t count = 0;
  for (std::size_t f = 0; f < a.triangles.size(); ++f) {
    std::int32_t& l = label[find(a.triangles[f][0])];
    if (l < 0) l = count++;
    faceLabel[f] = l;
  }
  return {faceLabel, count};
}

// The triangles whose part passes `keep`, renumbered.
template <class Keep>
TriangleArrays selectParts(const TriangleArrays& a, const std::vector<std::int32_t>& part, Keep&& keep) {
  TriangleArrays out;
  std::vector<std::int32_t> index(a.points.size(), -1);
  for (std::size_t f = 0; f < a.triangles.size(); ++f) {
    if (!keep(part[f])) continue;
    Triangle u;
    for (int k = 0; k < 3; ++k) {
      const std::int32_t v = a.triangles[f][k];
      if (index[v] < 0) {
        index[v] = std::int32_t(out.points.size());
        out.points.push_back(a.points[v]);
      }
      u[k] = index[v];
    }
    out.triangles.push_back(u);
  }
  return out;
}

// Drops closed parts smaller than a grid cell (they cannot be meshed with good triangles and are
// below the resolution asked for); with keepLargestOnly, all but the largest part.
TriangleArrays dropSmallParts(const TriangleArrays& a, double cell, bool keepLargestOnly, std::size_t& dropped) {
  const auto [part, count] = componentsOf(a);
  std::vector<double> volume(count, 0.0);
  std::vector<std::size_t> faces(count, 0);
  for (std::size_t f = 0; f < a.triangles.size(); ++f) {
    const Triangle& t = a.triangles[f];
    volume[part[f]] += a.points[t[0]].dot(a.points[t[1]].cross(a.points[t[2]])) / 6.0;
    ++faces[part[f]];
  }
  const std::int32_t largest = std::int32_t(std::max_element(faces.begin(), faces.end()) - faces.begin());
  std::vector<char> keep(count, 0);
  dropped = 0;
  for (std::int32_t c = 0; c < count; ++c) {
    keep[c] = keepLargestOnly ? c == largest : std::abs(volume[c]) >= cell * cell * cell;
    dropped += !keep[c];
  }
  return selectParts(a, part, [&](std::int32_t c) { return keep[c] != 0; });
}

// The remeshed vertices lie on the reference, so its faces cut inside wherever the shape bulges
// (by edge^2 / 8R: 1.3% of the volume of the dendrite d001 at 128 cells). Each pass moves every
// vertex along its normal by the offset of its faces' centres from the input (within `reach`,
// area-weighted, then averaged over its neighbours), where no face turns by more than 10 degrees
// and the angles stay within the bounds or get no worse. What a later move left outside that, and
// faces that came to cross another face, are put back as they were.
void fitFaceCentres(TriangleArrays& s, const TriangleBvh& input, double reach, double minAngle, double maxAngle,
                    int passes) {
  auto& P = s.points;
  const auto& T = s.triangles;
  std::vector<std::vector<std::int32_t>> facesOf(P.size());
  for (std::size_t f = 0; f < T.size(); ++f)
    for (int k = 0; k < 3; ++k) facesOf[T[f][k]].push_back(std::int32_t(f));
  // Corners of face f, with vertex `moved` at `at`.
  auto corners = [&](std::int32_t f, std::int32_t moved, const Vec3& at) {
    std::array<Vec3, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = T[f][k] == moved ? at : P[T[f][k]];
    return c;
  };
  auto angleRange = [](const std::array<Vec3, 3>& c) {
    double lo = 180, hi = 0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = c[(k + 1) % 3] - c[k], v = c[(k + 2) % 3] - c[k];
      const double a = std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / M_PI;
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
    return std::pair{lo, hi};
  };
  auto normalOf = [](const std::array<Vec3, 3>& c) { return Vec3((c[1] - c[0]).cross(c[2] - c[0])); };
  auto withinBounds = [&](std::int32_t f, std::int32_t moved, const Vec3& at, const std::array<Vec3, 3>& before) {
    const std::array<Vec3, 3> after = corners(f, moved, at);
    const auto [lo0, hi0] = angleRange(before);
    const auto [lo, hi] = angleRange(after);
    const Vec3 a = normalOf(before), b = normalOf(after);
    return a.dot(b) >= std::cos(10.0 / 180.0 * M_PI) * a.norm() * b.norm() && lo >= std::min(lo0, minAngle) &&
           hi <= std::max(hi0, maxAngle);
  };
  const std::vector<Vec3> original = P;
  for (int pass = 0; pass < passes; ++pass) {
    std::vector<double> offset(T.size(), 0.0), area(T.size(), 0.0);
    tbb::parallel_for(std::size_t(0), T.size(), [&](std::size_t f) {
      const Vec3 n = normalOf(corners(std::int32_t(f), -1, Vec3::Zero()));
      const Vec3 c = (P[T[f][0]] + P[T[f][1]] + P[T[f][2]]) / 3.0;
      const TriangleBvh::ClosestHit hit = input.closest(c, reach * reach);
      if (hit.triangle < 0 || n.isZero()) return;
      area[f] = 0.5 * n.norm();
      offset[f] = (hit.point - c).dot(n.normalized());
    });
    // Per vertex, then averaged over the neighbours six times: the bulge's offset is smooth, the
    // input's tiling ridges are not, and the result should take back neither them nor bumps
    // (with two rounds, tet.generate's surface of the remeshed tiled tube fell to 24°/124°).
    std::vector<double> move(P.size(), 0.0);
    std::vector<char> reached(P.size(), 0);
    for (std::size_t v = 0; v < P.size(); ++v) {
      double sum = 0, weight = 0;
      for (std::int32_t f : facesOf[v]) {
        sum += area[f] * offset[f];
        weight += area[f];
      }
      if (weight > 0) {
        move[v] = sum / weight;
        reached[v] = 1;
      }
    }
    for (int round = 0; round < 6; ++round) {
      std::vector<double> averaged(P.size(), 0.0);
      tbb::parallel_for(std::size_t(0), P.size(), [&](std::size_t v) {
        double sum = 0, weight = 0;
        for (std::int32_t f : facesOf[v])
          for (std::int32_t w : T[f])
            if (reached[w]) {
              sum += move[w];
              weight += 1;
            }
        averaged[v] = weight > 0 ? sum / weight : 0.0;
      });
      move.swap(averaged);
    }
    for (std::size_t v = 0; v < P.size(); ++v) {
      Vec3 n = Vec3::Zero();
      for (std::int32_t f : facesOf[v]) n += normalOf(corners(f, -1, Vec3::Zero()));
      if (!reached[v] || n.isZero()) continue;
      const Vec3 q = P[v] + move[v] * n.normalized();
      bool ok = true;
      for (std::int32_t f : facesOf[v]) ok = ok && withinBounds(f, std::int32_t(v), q, corners(f, -1, Vec3::Zero()));
      if (ok) P[v] = q;
    }
  }
  // Put back the corners of faces that the moves together left outside the bounds (as against
  // the face before the fit) until none is, then the corners of new crossing pairs and their
  // neighbours; again until nothing crosses.
  auto undoOutsideBounds = [&]() {
    for (int round = 0; round < 100; ++round) {
      std::vector<std::int32_t> undo;
      for (std::size_t f = 0; f < T.size(); ++f) {
        const std::array<Vec3, 3> before{original[T[f][0]], original[T[f][1]], original[T[f][2]]};
        if (!withinBounds(std::int32_t(f), -1, Vec3::Zero(), before)) undo.insert(undo.end(), T[f].begin(), T[f].end());
      }
      if (undo.empty()) return true;
      for (std::int32_t v : undo) P[v] = original[v];
    }
    return false;
  };
  for (int round = 0; round < 8; ++round) {
    if (!undoOutsideBounds()) break;
    // A crossing between faces that did not move was there before.
    auto moved = [&](std::int32_t f) {
      return P[T[f][0]] != original[T[f][0]] || P[T[f][1]] != original[T[f][1]] || P[T[f][2]] != original[T[f][2]];
    };
    bool crossing = false;
    for (const auto& pair : findSelfIntersections(P, T)) {
      if (!moved(pair.first) && !moved(pair.second)) continue;
      crossing = true;
      for (std::int32_t f : {pair.first, pair.second})
        for (std::int32_t c : T[f])
          for (std::int32_t g : facesOf[c])
            for (std::int32_t w : T[g]) P[w] = original[w];
    }
    if (!crossing) return;
  }
  P = original;  // did not settle
}

// Tubes of the grid surface three edges around (a cycle of three edges that bounds no face) and
// less than kNeckGirthCells cells around, where faces outside the angle bounds are: cut across
// and capped with a triangle on each side. On such a neck, thinner than the grid resolves, every
// flip, collapse or move folds or pinches the tube (the brain: four clusters down to 17.5°). The two
// caps are moved apart, a quarter of the way towards their sides' other neighbours. Returns the
// number of necks cut; the mesh is built anew when there is one, without the parts smaller than
// a cell that cuts set free, or all but the largest (`dropped` counts them).
std::size_t cutThinNecks(SurfaceMesh& mesh, double cell, double minAngle, double maxAngle, bool keepLargestOnly,
                         std::size_t& dropped) {
  const double maxGirth = kNeckGirthCells * cell;
  TriangleArrays s = toArrays(mesh, false);
  auto& P = s.points;
  auto& T = s.triangles;
  std::vector<std::vector<std::int32_t>> facesOf(P.size());
  for (std::size_t f = 0; f < T.size(); ++f)
    for (std::int32_t v : T[f]) facesOf[v].push_back(std::int32_t(f));
  auto neighbours = [&](std::int32_t v) {
    std::vector<std::int32_t> n;
    for (std::int32_t f : facesOf[v])
      for (std::int32_t w : T[f])
        if (w != v) n.push_back(w);
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    return n;
  };
  auto isFace = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
    for (std::int32_t f : facesOf[a])
      if (std::count(T[f].begin(), T[f].end(), b) && std::count(T[f].begin(), T[f].end(), c)) return true;
    return false;
  };
  // Vertices within two rings of a face outside the bounds.
  std::vector<char> near(P.size(), 0);
  for (const Triangle& t : T) {
    const auto a = triangleAngles(P[t[0]], P[t[1]], P[t[2]]);
    if (std::min({a[0], a[1], a[2]}) >= minAngle && std::max({a[0], a[1], a[2]}) <= maxAngle) continue;
    for (std::int32_t v : t)
      for (std::int32_t w : neighbours(v)) {
        near[w] = 1;
        for (std::int32_t x : neighbours(w)) near[x] = 1;
      }
  }
  struct Cycle {
    double girth;
    std::array<std::int32_t, 3> v;
  };
  std::vector<Cycle> cycles;
  for (std::int32_t a = 0; a < std::int32_t(P.size()); ++a) {
    if (!near[a]) continue;
    const std::vector<std::int32_t> na = neighbours(a);
    for (std::int32_t b : na) {
      for (std::int32_t w : neighbours(b)) {
        if (w < b || !std::binary_search(na.begin(), na.end(), w) || isFace(a, b, w)) continue;
        const double girth = (P[a] - P[b]).norm() + (P[b] - P[w]).norm() + (P[w] - P[a]).norm();
        std::array<std::int32_t, 3> v{a, b, w};
        std::sort(v.begin(), v.end());
        if (girth < maxGirth) cycles.push_back({girth, v});
      }
    }
  }
  std::sort(cycles.begin(), cycles.end(), [](const Cycle& x, const Cycle& y) { return std::tie(x.girth, x.v) < std::tie(y.girth, y.v); });
  cycles.erase(std::unique(cycles.begin(), cycles.end(), [](const Cycle& x, const Cycle& y) { return x.v == y.v; }), cycles.end());
  // One cut per neighbourhood: a cycle with a vertex in the faces around a cut waits.
  std::vector<char> used(P.size(), 0);
  std::size_t cut = 0;
  for (const Cycle& c : cycles) {
    bool free = true;
    for (std::int32_t v : c.v) free = free && !used[v];
    if (!free) continue;
    // The faces around the cycle, in the two groups it separates them into.
    std::vector<std::int32_t> star;
    for (std::int32_t v : c.v) star.insert(star.end(), facesOf[v].begin(), facesOf[v].end());
    std::sort(star.begin(), star.end());
    star.erase(std::unique(star.begin(), star.end()), star.end());
    auto onCycle = [&](std::int32_t x, std::int32_t y) {
      return std::count(c.v.begin(), c.v.end(), x) && std::count(c.v.begin(), c.v.end(), y);
    };
    std::vector<int> group(star.size(), -1);
    int groups = 0;
    for (std::size_t i = 0; i < star.size(); ++i) {
      if (group[i] >= 0) continue;
      std::vector<std::size_t> stack{i};
      group[i] = groups;
      while (!stack.empty()) {
        const Triangle& t = T[star[stack.back()]];
        stack.pop_back();
        for (std::size_t j = 0; j < star.size(); ++j) {
          if (group[j] >= 0) continue;
          const Triangle& u = T[star[j]];
          int shared = 0;
          std::int32_t e[2];
          for (std::int32_t x : t)
            if (std::count(u.begin(), u.end(), x) && shared < 2) e[shared++] = x;
          if (shared == 2 && !onCycle(e[0], e[1])) {
            group[j] = groups;
            stack.push_back(j);
          }
        }
      }
      ++groups;
    }
    if (groups != 2) continue;
    std::vector<std::int32_t> around;
    for (std::int32_t f : star) around.insert(around.end(), T[f].begin(), T[f].end());
    // Side 0 runs along loop[0] -> loop[1] -> loop[2], side 1 the other way; each cap runs
    // against its side.
    auto directed = [&](int side, std::int32_t x, std::int32_t y) {
      for (std::size_t i = 0; i < star.size(); ++i) {
        if (group[i] != side) continue;
        const Triangle& t = T[star[i]];
        for (int k = 0; k < 3; ++k)
          if (t[k] == x && t[(k + 1) % 3] == y) return true;
      }
      return false;
    };
    std::array<std::int32_t, 3> loop = c.v;
    if (!directed(0, loop[0], loop[1])) std::swap(loop[1], loop[2]);
    if (!directed(0, loop[0], loop[1]) || !directed(0, loop[1], loop[2]) || !directed(0, loop[2], loop[0]) ||
        !directed(1, loop[1], loop[0]) || !directed(1, loop[2], loop[1]) || !directed(1, loop[0], loop[2]))
      continue;
    std::array<std::int32_t, 3> copy;
    for (int k = 0; k < 3; ++k) {
      copy[k] = std::int32_t(P.size());
      P.push_back(P[loop[k]]);
    }
    // Where each copy goes: towards the mean of its side's other neighbours.
    std::array<Vec3, 3> moved[2];
    for (int side = 0; side < 2; ++side)
      for (int k = 0; k < 3; ++k) {
        Vec3 sum = Vec3::Zero();
        int n = 0;
        for (std::size_t i = 0; i < star.size(); ++i) {
          if (group[i] != side || !std::count(T[star[i]].begin(), T[star[i]].end(), loop[k])) continue;
          for (std::int32_t x : T[star[i]])
            if (!std::count(loop.begin(), loop.end(), x)) {
              sum += P[x];
              ++n;
            }
        }
        moved[side][k] = n ? Vec3(0.75 * P[loop[k]] + 0.25 * sum / n) : P[loop[k]];
      }
    for (std::size_t i = 0; i < star.size(); ++i)
      if (group[i] == 1)
        for (std::int32_t& x : T[star[i]])
          for (int k = 0; k < 3; ++k)
            if (x == loop[k]) x = copy[k];
    for (int k = 0; k < 3; ++k) {
      P[loop[k]] = moved[0][k];
      P[copy[k]] = moved[1][k];
    }
    T.push_back({loop[1], loop[0], loop[2]});
    T.push_back({copy[0], copy[1], copy[2]});
    ++cut;
    for (std::int32_t v : around) used[v] = 1;
    used.resize(P.size(), 1);
  }
  if (cut) mesh = buildSurfaceMesh(dropSmallParts(s, cell, keepLargestOnly, dropped));
  return cut;
}

}  // namespace

ResolvedDistance inputToOutputWhereResolved(const TriangleArrays& input, const TriangleArrays& output, double cell,
                                            std::size_t samples, std::uint64_t seed) {
  ResolvedDistance r;
  if (input.triangles.empty() || output.triangles.empty()) return r;
  const TriangleBvh inputTree(input.points, input.triangles), outputTree(output.points, output.triangles);
  const FastWindingNumber winding(input.points, input.triangles);
  const std::vector<Vec3> S = sampleSurface(input, samples, seed);
  std::vector<double> distance(S.size());
  tbb::parallel_for(std::size_t(0), S.size(),
                    [&](std::size_t i) { distance[i] = std::sqrt(outputTree.closest(S[i]).distanceSquared); });
  std::vector<std::uint32_t> order(S.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = std::uint32_t(i);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return distance[a] != distance[b] ? distance[a] > distance[b] : a < b; });
  const double radius = 0.5 * cell, off = 1e-4 * cell;
  const double clear = 0.81 * radius * radius;  // the ball may miss touching by a tenth of its radius
  // Farthest first, in batches (the winding numbers just off the surface are the cost): the
  // first resolved sample gives the distance; the unresolved ones beyond a cell are counted.
  constexpr std::size_t kBatch = 2048;
  bool found = false;
  for (std::size_t start = 0; start < order.size() && !(found && distance[order[start]] <= cell); start += kBatch) {
    const std::size_t n = std::min(kBatch, order.size() - start);
    // Per sample: four winding queries, just off the surface on both sides and the two ball centres.
    std::vector<Vec3> normals(n), queries(4 * n);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t k) {
      const Vec3& p = S[order[start + k]];
      const Triangle& t = input.triangles[inputTree.closest(p).triangle];
      const Vec3 cross = (input.points[t[1]] - input.points[t[0]]).cross(input.points[t[2]] - input.points[t[0]]);
      normals[k] = cross.isZero() ? Vec3::Zero() : Vec3(cross.normalized());
      for (int j = 0; j < 4; ++j) queries[4 * k + j] = p + (j == 0 ? off : j == 1 ? -off : j == 2 ? radius : -radius) * normals[k];
    });
    std::vector<double> w;
    winding.evaluate(queries, w);
    auto inside = [&](std::size_t q) { return std::abs(w[q]) >= 0.5; };
    std::vector<char> resolved(n, 0);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t k) {
      const bool plus = inside(4 * k), minus = inside(4 * k + 1);
      if (normals[k].isZero() || plus == minus) return;
      const std::size_t in = plus ? 4 * k + 2 : 4 * k + 3, out = plus ? 4 * k + 3 : 4 * k + 2;  // the ball centres
      resolved[k] = inside(in) && !inside(out) && inputTree.closest(queries[in], clear).triangle < 0 &&
                    inputTree.closest(queries[out], clear).triangle < 0;
    });
    for (std::size_t k = 0; k < n; ++k) {
      const double d = distance[order[start + k]];
      if (!resolved[k]) {
        r.unresolvedBeyondCell += d > cell;
      } else if (!found) {
        found = true;
        r.inputToOutput = d;
      }
    }
  }
  return r;
}

int automaticResolution(const SurfaceMesh& input, double* thinnest) {
  const TriangleArrays surface = toArrays(input, false);
  const double longest = input.bounds().size().maxCoeff();
  const double t = surface.triangles.empty() || !(longest > 0)
                       ? std::numeric_limits<double>::infinity()
                       : thinnestSheetDistance(surface, TriangleBvh(surface.points, surface.triangles),
                                               kCellsAcrossThinnest * longest / kAutoResolutionMin);
  if (thinnest) *thinnest = t;
  return std::clamp(resolutionResolving(longest, t), kAutoResolutionMin, kAutoResolutionMax);
}

RemeshResult remeshSurface(const SurfaceMesh& input, const RemeshOptions& o, const Progress& progress) {
  RemeshResult result;
  Metrics& metrics = result.metrics;
  PhaseTimer timer(metrics);
  if (input.n_faces() == 0) throw InputError("the surface has no triangles");
  // The halfedge mesh is oriented consistently part by part (as built from the file).
  const TriangleArrays surface = toArrays(input, false);
  const BoundingBox box = input.bounds();
  const double longest = box.size().maxCoeff();
  if (!(longest > 0)) throw InputError("the surface is flat or a single point");
  // Walls and gaps thinner than about a cell may be perforated or bridged by the grid, which
  // changes the topology: find the thinnest (within reach of the coarsest grid considered).
  const TriangleBvh inputBvh(surface.points, surface.triangles);
  const bool automatic = o.cellSize <= 0 && o.resolution == 0;
  const double asked = o.cellSize > 0 ? o.cellSize : longest / std::max(automatic ? kAutoResolutionMin : 4, o.resolution);
  const double thinnest = thinnestSheetDistance(surface, inputBvh, kCellsAcrossThinnest * asked);
  const int resolving = resolutionResolving(longest, thinnest);
  const double h = automatic ? longest / std::clamp(resolving, kAutoResolutionMin, kAutoResolutionMax) : asked;
  if (std::isfinite(thinnest)) {
    metrics.set("input.thinnest_sheet_distance", thinnest);
    const std::string note = "walls or gaps between facing sheets of the input are down to " + std::to_string(thinnest) +
                             " across (a cell is " + std::to_string(h) + "): ";
    if (automatic && resolving > kAutoResolutionMax)
      result.log.push_back(note + "resolving them needs " + std::to_string(resolving) + " cells; the automatic resolution stops at " +
                           std::to_string(kAutoResolutionMax) + ", so the grid may open holes in such walls or join such sheets");
    else if (!automatic && thinnest < kCellsAcrossThinnest * h)
      result.log.push_back(note + "the grid may open holes in such walls or join such sheets, which changes the topology; " +
                           (resolving <= 2048 ? "resolution " + std::to_string(resolving) + " resolves them (0 chooses the resolution " +
                                                    "from them, up to " + std::to_string(kAutoResolutionMax) + ")"
                                              : "no grid up to 2048 cells resolves them (such spots are often folds or "
                                                "self-intersections of the input)"));
  }
  metrics.set("grid.resolution", int(std::lround(longest / h)));
  if (longest / h > 2048) throw ParamError("the cell size gives " + std::to_string(int(longest / h)) + " cells along the longest side (at most 2048)");
  const auto [loops, largestLoop] = holesOf(toArrays(input, true));
  metrics.set("input.triangles", input.n_faces());
  metrics.set("input.holes", loops);
  if (loops)
    result.log.push_back("the input has " + std::to_string(loops) + " holes (largest: " + std::to_string(largestLoop) +
                         " edges); the winding number closes the small ones");

  // 1. Signed distance on the grid (positive inside).
  const GridSpec spec = gridAround(box, h, 3);
  metrics.set("grid.cell", h);
  metrics.set("grid.nodes", std::vector<std::int64_t>{spec.nodes[0], spec.nodes[1], spec.nodes[2]});
  SignedDistanceGridReport sdReport;
  const Progress distanceProgress = progress.subRange(0.02, 0.30);
  ScalarGrid field = signedDistanceGrid(surface, spec, &distanceProgress, &sdReport);
  metrics.set("grid.near_nodes", sdReport.nearNodes);
  timer.lap("distance");
  progress.throwIfCancelled();

  // 2. The reference surface: marching cubes of the unsnapped field, the most accurate picture
  //    of the input the grid gives. Smoothed and remeshed vertices stay on it.
  progress.report(0.30, "reference surface");
  const TriangleArrays refArrays = marchingCubes(field);
  if (refArrays.triangles.empty())
    throw StageFailure("no surface at this resolution: the structure is thinner than a cell (" + std::to_string(h) + "); raise the resolution");
  const TriangleBvh referenceBvh(refArrays.points, refArrays.triangles);
  timer.lap("reference");

  // 3. Snapping and marching cubes.
  progress.report(0.36, "snapping");
  const Progress snapProgress = progress.subRange(0.36, 0.42);
  const SnapReport snap = snapToNodes(field, o.delta, &snapProgress);
  metrics.set("snap.candidates", snap.candidates);
  metrics.set("snap.snapped", snap.snapped);
  metrics.set("snap.refused", snap.refused);
  metrics.set("snap.spread", spreadCloseCuts(field, o.delta));
  TriangleArrays mc = marchingCubes(field, &progress);
  field = {};
  std::size_t droppedParts = 0;
  mc = dropSmallParts(mc, h, o.keepLargestOnly, droppedParts);
  metrics.set("dropped_parts", droppedParts);
  if (droppedParts && !o.keepLargestOnly)
    result.log.push_back(std::to_string(droppedParts) + " closed parts smaller than a grid cell were dropped");
  if (mc.triangles.empty())
    throw StageFailure("no surface larger than a grid cell (" + std::to_string(h) + "); raise the resolution");
  SurfaceMesh mesh = buildSurfaceMesh(mc);
  timer.lap("marching_cubes");

  // 4. The paper's angle-safe normal-based smoothing, within half a cell of the reference.
  ShapeConstraint shape{&referenceBvh, 0.5 * h, &refArrays};
  SmoothingOptions smoothing;
  smoothing.iterations = o.smoothingIterations;
  const Progress smoothingProgress = progress.subRange(0.45, 0.55);
  const SmoothingReport sm = smoothNormalBased(mesh, smoothing, shape, &smoothingProgress);
  metrics.set("smoothing.moves", sm.moves);
  timer.lap("smoothing");

  // 5. Beyond the paper: isotropic remeshing and angle repair on the reference.
  if (o.improve) {
    IsotropicOptions iso;
    iso.targetEdge = o.targetEdge > 0 ? o.targetEdge : h;
    iso.iterations = 4;
    // Thin walls and gaps (a cell or two across) are where splits, flips and moves made faces
    // cross (6 pairs on the myocardial membranes): checked there.
    iso.avoidCrossings = true;
    const Progress remeshProgress = progress.subRange(0.55, 0.80);
    remeshIsotropic(mesh, iso, shape, &remeshProgress);
    improveByFlips(mesh, 15.0, true);
    AngleRepairOptions repair;
    repair.minAngle = o.minAngle;
    repair.maxAngle = o.maxAngle;
    repair.avoidCrossings = true;
    const Progress repairProgress = progress.subRange(0.80, 0.95);
    const AngleRepairReport rr = repairAngles(mesh, repair, shape, &repairProgress);
    metrics.set("repair.bad_before", rr.badBefore);
    std::size_t badAfter = rr.badAfter;
    if (badAfter > 0) {
      std::size_t cuts = 0, freed = 0;
      // The repairs after cuts poll cancellation like the first (the bar stays where it is).
      const Progress afterCutsProgress = progress.subRange(0.95, 0.95);
      for (int round = 0; round < 4 && badAfter > 0; ++round) {
        std::size_t dropped = 0;
        const std::size_t now = cutThinNecks(mesh, h, o.minAngle, o.maxAngle, o.keepLargestOnly, dropped);
        if (now == 0) break;
        cuts += now;
        freed += dropped;
        badAfter = repairAngles(mesh, repair, shape, &afterCutsProgress).badAfter;
      }
      metrics.set("repair.necks_cut", cuts);
      metrics.set("dropped_parts", droppedParts + freed);
      if (cuts)
        result.log.push_back(std::to_string(cuts) + " tubes thinner than the grid resolves were cut across, where no other change "
                             "kept their triangles within the angle bounds" +
                             (freed ? " (" + std::to_string(freed) + " parts smaller than a cell they held were dropped)" : ""));
    }
    metrics.set("repair.bad_after", badAfter);
    // Reach the input's sub-cell features (spikes, sharp rims) within 3/4 cell where the angle
    // bounds allow it.
    const std::vector<Vec3> samples = sampleSurface(surface, 100000, 7);
    const FitReport fit = fitToPoints(mesh, samples, inputBvh, 0.75 * h, repair, &progress);
    metrics.set("fit.far_before", fit.farBefore);
    metrics.set("fit.far_after", fit.farAfter);
    timer.lap("improvement");
  }
  collectGarbage(mesh);

  // 6. Check and measure.
  TriangleArrays out = toArrays(mesh, false);
  SurfaceQuality q = analyzeSurface(out.points, out.triangles);
  if (!q.closed || !q.manifold || !q.consistentlyOriented)
    throw StageFailure("internal error: the remeshed surface is not a closed oriented manifold (" +
                       std::to_string(q.boundaryEdges) + " border edges, " + std::to_string(q.nonManifoldEdges) +
                       " non-manifold edges)");
  if (q.volume < 0) {  // the winding number's inside was the other side: turn it around
    for (Triangle& t : out.triangles) std::swap(t[1], t[2]);
    mesh = buildSurfaceMesh(out);
    q = analyzeSurface(out.points, out.triangles);
  }
  if (o.improve) {
    progress.report(0.95, "faces onto the input");
    // A tenth of a cell: the bulge of a cell-long edge on a radius down to 1.25 cells. Farther
    // input is a feature the fit above reached, or a flap inside (2jho: 1.03 cells at 0.25).
    fitFaceCentres(out, inputBvh, 0.1 * h, o.minAngle, o.maxAngle, 1);
    mesh = buildSurfaceMesh(out);
    q = analyzeSurface(out.points, out.triangles);
    timer.lap("face_fit");
  }
  addSurfaceMetrics(metrics, q, true);
  if (o.measure) {
    progress.report(0.96, "measuring against the input");
    const SurfaceDistanceResult d = surfaceDistance(out, surface, 50000, 1);
    metrics.set("hausdorff", d.hausdorff);
    metrics.set("hausdorff_cells", d.hausdorff / h);
    metrics.set("hausdorff_output_to_input", d.maxAtoB);
    metrics.set("hausdorff_input_to_output", d.maxBtoA);
    metrics.set("mean_distance", d.mean);
    if (d.maxBtoA > h) {
      // Sheets and gaps thinner than a cell are beyond any grid of that cell: the distance where
      // the input is a cell thick on both sides tells them from losses of the remeshing.
      const ResolvedDistance resolved = inputToOutputWhereResolved(surface, out, h, 50000, 1);
      metrics.set("hausdorff_input_to_output_resolved", resolved.inputToOutput);
      result.log.push_back("parts of the input thinner than a grid cell were lost: the input is up to " +
                           std::to_string(d.maxBtoA / h) + " cells from the result, " + std::to_string(resolved.inputToOutput / h) +
                           " where it is a cell thick inside and out; raise the resolution to keep them");
    }
    const SurfaceQuality in = analyzeSurface(surface.points, surface.triangles);
    if (in.closed && std::abs(in.volume) > 0) metrics.set("volume_ratio", q.volume / std::abs(in.volume));
    if (in.genus && q.genus && (*in.genus != *q.genus || in.components != q.components))
      result.log.push_back("the topology changed: genus " + std::to_string(*in.genus) + " -> " + std::to_string(*q.genus) +
                           ", parts " + std::to_string(in.components) + " -> " + std::to_string(q.components));
  }
  timer.lap("measure");
  result.mesh = std::move(mesh);
  return result;
}

}  // namespace bimesh
