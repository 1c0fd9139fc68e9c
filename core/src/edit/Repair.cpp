#include <bimesh/edit/Orient.h>
#include <bimesh/edit/Repair.h>
#include <bimesh/edit/SurfaceEditing.h>
#include <bimesh/geometry/SelfIntersection.h>

#include "edit/Soup.h"
#include "mesh/MeshOperations.h"
#include "util/UnionFind.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>
#include <unordered_map>

namespace bimesh {
namespace {

using VH = SurfaceMesh::VertexHandle;
using FH = SurfaceMesh::FaceHandle;
using HH = SurfaceMesh::HalfedgeHandle;
using EH = SurfaceMesh::EdgeHandle;

// A face is flat when its smallest height is below the merge distance, or below this share of
// its longest edge (flat to rounding).
constexpr double kFlat = 1e-10;
// A flat face whose shortest edge is below this share of its longest is a needle.
constexpr double kNeedle = 1e-2;

// Faces of the arrays, with whether each is reversed against the file, filtered together.
struct Faces {
  TriangleArrays& arrays;
  std::vector<char>& reversed;
  template <class Keep>
  std::size_t keepIf(Keep&& keep) {
    std::size_t out = 0, dropped = 0;
    for (std::size_t f = 0; f < arrays.triangles.size(); ++f) {
      if (!keep(f)) {
        ++dropped;
        continue;
      }
      arrays.triangles[out] = arrays.triangles[f];
      reversed[out++] = reversed[f];
    }
    arrays.triangles.resize(out);
    reversed.resize(out);
    return dropped;
  }
  void noteFlips(const std::vector<char>& flips) {
    for (std::size_t f = 0; f < flips.size(); ++f) reversed[f] ^= flips[f];
  }
};

// Points within `distance` of each other (or equal, for 0) become the lowest-numbered of them.
std::size_t mergeClosePoints(TriangleArrays& a, double distance) {
  const std::size_t n = a.points.size();
  util::UnionFind sets(n);
  if (distance <= 0) {
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    auto less = [&](std::uint32_t i, std::uint32_t j) {
      const Vec3 &p = a.points[i], &q = a.points[j];
      return std::tie(p.x(), p.y(), p.z(), i) < std::tie(q.x(), q.y(), q.z(), j);
    };
    std::sort(order.begin(), order.end(), less);
    for (std::size_t k = 1; k < n; ++k)
      if (a.points[order[k]] == a.points[order[k - 1]]) sets.unite(order[k - 1], order[k]);
  } else {
    // Cells of the merge distance: close points are in the same or a neighbouring cell.
    auto cellOf = [&](const Vec3& p) {
      return Eigen::Vector3<std::int64_t>(std::int64_t(std::floor(p.x() / distance)), std::int64_t(std::floor(p.y() / distance)),
                                          std::int64_t(std::floor(p.z() / distance)));
    };
    auto key = [](const Eigen::Vector3<std::int64_t>& c) {
      return std::uint64_t(c.x()) * 0x9E3779B97F4A7C15ull ^ std::uint64_t(c.y()) * 0xC2B2AE3D27D4EB4Full ^
             std::uint64_t(c.z()) * 0x165667B19E3779F9ull;
    };
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
    cells.reserve(n);
    const double d2 = distance * distance;
    for (std::uint32_t i = 0; i < n; ++i) {
      const auto c = cellOf(a.points[i]);
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            auto it = cells.find(key(c + Eigen::Vector3<std::int64_t>(dx, dy, dz)));
            if (it == cells.end()) continue;
            for (std::uint32_t j : it->second)
              if ((a.points[i] - a.points[j]).squaredNorm() <= d2) sets.unite(j, i);
          }
      cells[key(c)].push_back(i);
    }
  }
  std::size_t merged = 0;
  for (std::uint32_t i = 0; i < n; ++i) merged += sets.find(i) != i;
  for (Triangle& t : a.triangles)
    for (std::int32_t& v : t) v = std::int32_t(sets.find(std::uint32_t(v)));
  return merged;
}

double area2(const Vec3& a, const Vec3& b, const Vec3& c) { return (b - a).cross(c - a).norm(); }

// Pairs the faces around an edge of three or more into sheets: in the order the faces have
// around the edge, neighbours that bound a solid wedge between them (their normals point away
// from it) are paired; with an odd count one face is left unpaired. Returns the pairs.
std::vector<std::pair<soup::EdgeSide, soup::EdgeSide>> pairAroundEdge(const TriangleArrays& a,
                                                                      std::vector<soup::EdgeSide> sides) {
  const auto& T = a.triangles;
  const std::int32_t p = soup::from(T, sides[0]), q = soup::to(T, sides[0]);
  const Vec3 axis = (a.points[q] - a.points[p]).normalized();
  const Vec3 u = axis.unitOrthogonal(), w = axis.cross(u);
  struct Around {
    soup::EdgeSide side;
    double angle;
    bool forward;  // runs p -> q: its normal turns towards larger angles
  };
  std::vector<Around> around;
  for (const soup::EdgeSide& s : sides) {
    const Vec3 r = a.points[T[s.face][(s.k + 2) % 3]] - a.points[p];
    around.push_back({s, std::atan2(r.dot(w), r.dot(u)), soup::from(T, s) == p});
  }
  std::sort(around.begin(), around.end(), [](const Around& x, const Around& y) { return x.angle < y.angle; });
  const std::size_t k = around.size();
  // Try every start; score: pairs bounding a solid wedge first, then pairs running opposite ways.
  std::size_t bestStart = 0;
  int bestScore = -1;
  for (std::size_t start = 0; start < (k % 2 ? k : 2); ++start) {
    int score = 0;
    for (std::size_t i = 0; i + 1 < k; i += 2) {
      const Around &x = around[(start + i) % k], &y = around[(start + i + 1) % k];
      if (!x.forward && y.forward) score += 4;
      if (x.forward != y.forward) score += 1;
    }
    if (score > bestScore) {
      bestScore = score;
      bestStart = start;
    }
  }
  std::vector<std::pair<soup::EdgeSide, soup::EdgeSide>> pairs;
  for (std::size_t i = 0; i + 1 < k; i += 2) pairs.emplace_back(around[(bestStart + i) % k].side, around[(bestStart + i + 1) % k].side);
  return pairs;
}

// Removes the smallest faces of every edge held by more than two until two are left.
std::size_t removeSmallestAtCrowdedEdges(Faces& faces) {
  const TriangleArrays& a = faces.arrays;
  const soup::EdgeTable edges = soup::edgeTable(a.triangles);
  std::vector<char> removed(a.triangles.size(), 0);
  auto area = [&](std::uint32_t f) {
    const Triangle& t = a.triangles[f];
    return area2(a.points[t[0]], a.points[t[1]], a.points[t[2]]);
  };
  for (std::size_t e = 0; e < edges.edgeCount(); ++e) {
    if (edges.uses(e) < 3) continue;
    std::vector<std::uint32_t> live;
    for (std::uint32_t i = edges.begin[e]; i < edges.begin[e + 1]; ++i)
      if (!removed[edges.sides[i].face]) live.push_back(edges.sides[i].face);
    if (live.size() < 3) continue;
    std::sort(live.begin(), live.end(), [&](std::uint32_t x, std::uint32_t y) { return area(x) < area(y); });
    for (std::size_t i = 0; i + 2 < live.size(); ++i) removed[live[i]] = 1;
  }
  return faces.keepIf([&](std::size_t f) { return !removed[f]; });
}

std::size_t crowdedEdges(const std::vector<Triangle>& T) {
  const soup::EdgeTable edges = soup::edgeTable(T);
  std::size_t n = 0;
  for (std::size_t e = 0; e < edges.edgeCount(); ++e) n += edges.uses(e) > 2;
  return n;
}

struct DegenerateCounts {
  std::size_t collapsed = 0, flipped = 0, removed = 0;
};

// Whether collapsing h moves no remaining face of its star over (normals keep their side).
bool collapseKeepsFacing(const SurfaceMesh& m, HH h) {
  const VH from = m.from_vertex_handle(h), to = m.to_vertex_handle(h);
  const FH left = m.face_handle(h), right = m.face_handle(m.opposite_halfedge_handle(h));
  for (FH f : m.vf_range(from)) {
    if (f == left || f == right) continue;
    std::array<Vec3, 3> before, after;
    int k = 0;
    for (VH v : m.fv_range(f)) {
      before[k] = m.position(v);
      after[k++] = v == from ? m.position(to) : m.position(v);
    }
    const Vec3 nb = (before[1] - before[0]).cross(before[2] - before[0]);
    const Vec3 na = (after[1] - after[0]).cross(after[2] - after[0]);
    if (nb.dot(na) <= 0) return false;
  }
  return true;
}

// Flat faces: a needle (two corners together) goes by collapsing its shortest edge, a cap
// (a corner on the opposite edge) by flipping that edge; what neither fixes is deleted.
DegenerateCounts fixDegenerateFaces(SurfaceMesh& m, double mergeDistance, const Progress& progress) {
  DegenerateCounts counts;
  auto isFlat = [&](FH f) {
    std::array<Vec3, 3> p;
    int k = 0;
    for (VH v : m.fv_range(f)) p[k++] = m.position(v);
    double longest = 0;
    for (int i = 0; i < 3; ++i) longest = std::max(longest, (p[(i + 1) % 3] - p[i]).norm());
    return area2(p[0], p[1], p[2]) <= std::max(mergeDistance, kFlat * longest) * longest;
  };
  for (int pass = 0; pass < 8; ++pass) {
    progress.throwIfCancelled();
    std::vector<FH> flat;
    for (FH f : m.faces())
      if (isFlat(f)) flat.push_back(f);
    if (flat.empty()) break;
    for (FH f : flat) {
      if (m.status(f).deleted() || !isFlat(f)) continue;
      HH shortest, longest;
      double lo = 1e300, hi = -1;
      for (HH h : m.fh_range(f)) {
        const double len = m.calc_edge_length(h);
        if (len < lo) lo = len, shortest = h;
        if (len > hi) hi = len, longest = h;
      }
      bool fixed = false;
      if (lo <= kNeedle * hi) {
        for (HH h : {shortest, m.opposite_halfedge_handle(shortest)})
          if (m.is_collapse_ok(h) && collapseKeepsFacing(m, h)) {
            m.collapse(h);
            ++counts.collapsed;
            fixed = true;
            break;
          }
      } else if (const EH e = m.edge_handle(longest); !m.is_boundary(e) && flipAllowed(m, e)) {
        m.flip(e);
        const FH g = m.face_handle(m.halfedge_handle(e, 0)), h = m.face_handle(m.halfedge_handle(e, 1));
        if (!isFlat(g) && !isFlat(h)) {
          ++counts.flipped;
          fixed = true;
        } else {
          m.flip(e);
        }
      }
      if (!fixed && m.is_boundary(m.edge_handle(longest))) {
        m.delete_face(f, false);  // a flat face on the border: the border runs over its other edges
        ++counts.removed;
      }
    }
  }
  // Whatever is still flat cannot be fixed in place.
  for (FH f : m.faces())
    if (isFlat(f)) {
      m.delete_face(f, false);
      ++counts.removed;
    }
  collectGarbage(m);
  return counts;
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

RepairResult repairSurface(const SurfaceMesh& input, const RepairOptions& options, const Progress& progress) {
  RepairResult result;
  RepairReport& rep = result.report;
  auto& log = rep.log;
  TriangleArrays arrays = toArrays(input, true);
  std::vector<char> reversed(arrays.triangles.size(), 0);
  Faces faces{arrays, reversed};
  rep.inputVertices = arrays.points.size();
  rep.inputTriangles = arrays.triangles.size();

  progress.report(0.0, "merging vertices");
  rep.unusedVertices = soup::dropUnusedPoints(arrays);
  rep.mergedVertices = mergeClosePoints(arrays, options.mergeDistance);
  rep.collapsedByMerge = faces.keepIf([&](std::size_t f) {
    const Triangle& t = arrays.triangles[f];
    return t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
  });
  {
    std::vector<std::array<std::int32_t, 3>> keys(arrays.triangles.size());
    for (std::size_t f = 0; f < keys.size(); ++f) {
      keys[f] = arrays.triangles[f];
      std::sort(keys[f].begin(), keys[f].end());
    }
    std::vector<std::uint32_t> order(keys.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return keys[x] < keys[y]; });
    std::vector<char> duplicate(keys.size(), 0);
    for (std::size_t i = 1; i < order.size(); ++i) duplicate[order[i]] = keys[order[i]] == keys[order[i - 1]];
    rep.duplicateFaces = faces.keepIf([&](std::size_t f) { return !duplicate[f]; });
  }
  progress.throwIfCancelled();

  // Orient across manifold edges first: pairing faces around crowded edges reads orientation.
  // Each part faces outward (by its signed volume), or without orientOutward the way most of its
  // faces did in the input.
  const bool byVolume = options.orientOutward;
  progress.report(0.15, "non-manifold edges");
  faces.noteFlips(soup::orientParts(arrays, soup::manifoldJoins(arrays.triangles, soup::edgeTable(arrays.triangles)), byVolume));
  rep.nonManifoldEdges = crowdedEdges(arrays.triangles);
  soup::Joins joins;
  if (options.nonManifold == RepairOptions::NonManifold::Remove) {
    rep.nonManifoldFacesRemoved = removeSmallestAtCrowdedEdges(faces);
    joins = soup::manifoldJoins(arrays.triangles, soup::edgeTable(arrays.triangles));
  } else {
    const soup::EdgeTable edges = soup::edgeTable(arrays.triangles);
    joins = soup::manifoldJoins(arrays.triangles, edges);
    for (std::size_t e = 0; e < edges.edgeCount(); ++e) {
      if (edges.uses(e) < 3) continue;
      std::vector<soup::EdgeSide> sides(edges.sides.begin() + edges.begin[e], edges.sides.begin() + edges.begin[e + 1]);
      for (const auto& pair : pairAroundEdge(arrays, std::move(sides))) joins.push_back(pair);
    }
  }
  rep.vertexCopies = soup::splitFans(arrays, joins);
  if (crowdedEdges(arrays.triangles) > 0) {
    // Sheets that meet around an edge twice without parting at its ends: thin them out.
    rep.nonManifoldFacesRemoved += removeSmallestAtCrowdedEdges(faces);
    rep.vertexCopies += soup::splitFans(arrays, soup::manifoldJoins(arrays.triangles, soup::edgeTable(arrays.triangles)));
  }
  faces.noteFlips(soup::orientParts(arrays, soup::manifoldJoins(arrays.triangles, soup::edgeTable(arrays.triangles)), byVolume));
  progress.throwIfCancelled();

  progress.report(0.3, "degenerate faces");
  SurfaceMesh mesh = withoutInputRecords(buildSurfaceMesh(arrays));
  OpenMesh::FPropHandleT<bool> reversedProperty;
  mesh.add_property(reversedProperty, SurfaceMesh::kFlippedProperty);
  {
    std::size_t f = 0;
    for (FH fh : mesh.faces()) mesh.property(reversedProperty, fh) = reversed[f++];
  }
  const DegenerateCounts degenerate = fixDegenerateFaces(mesh, options.mergeDistance, progress);
  rep.degenerateCollapsed = degenerate.collapsed;
  rep.degenerateFlipped = degenerate.flipped;
  rep.degenerateRemoved = degenerate.removed;
  arrays = toArrays(mesh, false);
  reversed.clear();
  for (FH fh : mesh.faces()) reversed.push_back(mesh.property(reversedProperty, fh));

  if (options.selfIntersections != RepairOptions::SelfIntersections::Ignore) {
    progress.report(0.5, "self-intersections");
    const auto pairs = findSelfIntersections(arrays.points, arrays.triangles);
    rep.selfIntersections = pairs.size();
    progress.throwIfCancelled();
    if (options.selfIntersections == RepairOptions::SelfIntersections::Remove && !pairs.empty()) {
      std::vector<char> crossing(arrays.triangles.size(), 0);
      for (const auto& [i, j] : pairs) crossing[i] = crossing[j] = 1;
      rep.selfIntersectingRemoved = faces.keepIf([&](std::size_t f) { return !crossing[f]; });
    }
  }
  // Removing faces may leave faces that touch only at a vertex: keep those apart too.
  rep.vertexCopies += soup::splitFans(arrays, soup::manifoldJoins(arrays.triangles, soup::edgeTable(arrays.triangles)));
  soup::dropUnusedPoints(arrays);

  progress.report(0.8, "orientation");
  mesh = withoutInputRecords(buildSurfaceMesh(arrays));
  {
    mesh.add_property(reversedProperty, SurfaceMesh::kFlippedProperty);
    std::size_t f = 0;
    for (FH fh : mesh.faces()) mesh.property(reversedProperty, fh) = reversed[f++];
  }
  OrientReport orient;
  OrientOptions orientOptions;
  const Progress orientProgress = progress.subRange(0.8, 0.95);
  if (options.orientOutward) {
    result.mesh = orientSurface(mesh, orientOptions, &orientProgress, &orient);
    rep.facesReversed = orient.facesReversed;
  } else {
    for (FH fh : mesh.faces()) rep.facesReversed += mesh.property(reversedProperty, fh);
    result.mesh = withoutInputRecords(mesh);
  }

  rep.parts = std::size_t(connectedParts(result.mesh).count);
  const auto loops = boundaryLoops(result.mesh);
  rep.borderLoops = loops.size();
  for (const auto& loop : loops) rep.borderEdges += loop.size();
  rep.closed = rep.borderLoops == 0;

  if (rep.unusedVertices) log.push_back("removed " + plural(rep.unusedVertices, "vertex", "vertices") + " no face used");
  if (rep.mergedVertices)
    log.push_back("merged " + plural(rep.mergedVertices, "vertex", "vertices") + " into near-duplicates" +
                  (rep.collapsedByMerge ? ", which left " + plural(rep.collapsedByMerge, "face", "faces") + " with a repeated corner (dropped)" : ""));
  if (rep.duplicateFaces) log.push_back("dropped " + plural(rep.duplicateFaces, "face", "faces") + " repeating another face's vertices");
  if (rep.nonManifoldEdges)
    log.push_back(plural(rep.nonManifoldEdges, "edge was", "edges were") + " held by three or more faces: " +
                  (options.nonManifold == RepairOptions::NonManifold::Split ? "their faces were paired into separate sheets"
                                                                            : "the smallest faces were removed") +
                  (rep.nonManifoldFacesRemoved ? " (" + plural(rep.nonManifoldFacesRemoved, "face", "faces") + " removed)" : ""));
  if (rep.vertexCopies) log.push_back("split non-manifold vertices into " + plural(rep.vertexCopies, "extra vertex", "extra vertices") + ", one per fan of faces");
  if (rep.degenerateCollapsed + rep.degenerateFlipped + rep.degenerateRemoved)
    log.push_back("flat faces: " + std::to_string(rep.degenerateCollapsed) + " needles collapsed, " +
                  std::to_string(rep.degenerateFlipped) + " caps flipped away, " + std::to_string(rep.degenerateRemoved) + " removed");
  if (rep.facesReversed) log.push_back(plural(rep.facesReversed, "face", "faces") + " turned to agree with their neighbours" +
                                       (options.orientOutward ? " and face outward" : ""));
  if (rep.selfIntersectingRemoved)
    log.push_back("removed " + plural(rep.selfIntersectingRemoved, "face", "faces") + " of " +
                  plural(rep.selfIntersections, "self-intersecting pair", "self-intersecting pairs") + "; surface.fill_holes can close the holes left");
  else if (rep.selfIntersections)
    log.push_back(plural(rep.selfIntersections, "pair of faces intersects", "pairs of faces intersect") +
                  ": the surface is a manifold but not embedded; surface.remesh rebuilds such surfaces robustly "
                  "(or rerun with self_intersections=remove and fill the holes)");
  if (!rep.closed)
    log.push_back("the result has " + plural(rep.borderLoops, "border loop", "border loops") + " (" +
                  plural(rep.borderEdges, "edge", "edges") + "): surface.fill_holes closes them");
  progress.report(1.0, "repaired");
  return result;
}

}  // namespace bimesh
