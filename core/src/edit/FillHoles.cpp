#include <bimesh/core/Error.h>
#include <bimesh/edit/FillHoles.h>
#include <bimesh/edit/SurfaceEditing.h>
#include <bimesh/geometry/SelfIntersection.h>
#include <bimesh/geometry/TriangleBvh.h>
#include <bimesh/quality/Quality.h>
#include <bimesh/remesh/SurfaceImprove.h>

#include "mesh/MeshOperations.h"

#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace bimesh {
namespace {

using VH = SurfaceMesh::VertexHandle;
using FH = SurfaceMesh::FaceHandle;
using HH = SurfaceMesh::HalfedgeHandle;

constexpr double kDeg = 180.0 / M_PI;

// Liepa's weight of a triangulation: its worst dihedral angle (as 1 - cos), then its area.
struct Weight {
  double angle = std::numeric_limits<double>::infinity();
  double area = std::numeric_limits<double>::infinity();
  bool operator<(const Weight& o) const { return angle < o.angle || (angle == o.angle && area < o.area); }
  Weight operator+(const Weight& o) const { return {std::max(angle, o.angle), area + o.area}; }
  bool finite() const { return std::isfinite(angle); }
};

struct HoleLoop {
  std::vector<HH> border;  // border halfedges; border[i] runs from vertex i to vertex i + 1
  std::vector<VH> vertices;
};

// The minimum-weight triangulation of the loop, as triples of loop positions (i < m < k, so
// each triangle runs along the border halfedges), or empty when there is none.
std::vector<std::array<int, 3>> minimumWeightTriangulation(const SurfaceMesh& mesh, const HoleLoop& loop,
                                                           const Progress& progress) {
  const int n = int(loop.vertices.size());
  std::vector<Vec3> p(n), outside(n);  // points, and the normal of the surface face at border edge i
  for (int i = 0; i < n; ++i) {
    p[i] = mesh.position(loop.vertices[i]);
    outside[i] = mesh.unitNormal(mesh.face_handle(mesh.opposite_halfedge_handle(loop.border[i])));
  }
  // Loop vertices the surface already joins: such an edge inside the patch would be held thrice.
  std::vector<int> position(mesh.n_vertices(), -1);
  for (int i = 0; i < n; ++i) position[loop.vertices[i].idx()] = i;
  std::vector<char> joined(std::size_t(n) * n, 0);
  for (int i = 0; i < n; ++i)
    for (VH w : mesh.vv_range(loop.vertices[i]))
      if (const int j = position[w.idx()]; j >= 0) joined[std::size_t(i) * n + j] = 1;
  auto isBorder = [&](int i, int j) { return j == i + 1 || (i == 0 && j == n - 1); };
  auto forbidden = [&](int i, int j) { return !isBorder(i, j) && joined[std::size_t(i) * n + j]; };

  std::vector<Weight> W(std::size_t(n) * n);
  std::vector<int> split(std::size_t(n) * n, -1);
  auto at = [n](int i, int j) { return std::size_t(i) * n + j; };
  for (int i = 0; i + 1 < n; ++i) W[at(i, i + 1)] = {0, 0};
  auto normalOf = [&](int i, int j) {  // the normal of the triangle on edge (i, j) inside [i, j]
    const int m = split[at(i, j)];
    return unitTriangleNormal(p[i], p[m], p[j]);
  };
  for (int span = 2; span < n; ++span) {
    progress.throwIfCancelled();
    for (int i = 0; i + span < n; ++i) {
      const int k = i + span;
      if (forbidden(i, k)) continue;
      Weight best;
      int bestM = -1;
      for (int m = i + 1; m < k; ++m) {
        const Weight& left = W[at(i, m)];
        const Weight& right = W[at(m, k)];
        if (!left.finite() || !right.finite() || forbidden(i, m) || forbidden(m, k)) continue;
        const Vec3 cr = (p[m] - p[i]).cross(p[k] - p[i]);
        const double len = cr.norm();
        const Vec3 nt = len > 0 ? Vec3(cr / len) : Vec3::Zero();
        // A flat triangle (collinear corners) has no normal: it counts as folded over.
        const double longest = std::max({(p[m] - p[i]).squaredNorm(), (p[k] - p[m]).squaredNorm(), (p[k] - p[i]).squaredNorm()});
        double angle = len <= 1e-12 * longest ? 2.0 : 1.0 - nt.dot(m == i + 1 ? outside[i] : normalOf(i, m));
        angle = std::max(angle, 1.0 - nt.dot(k == m + 1 ? outside[m] : normalOf(m, k)));
        if (i == 0 && k == n - 1) angle = std::max(angle, 1.0 - nt.dot(outside[n - 1]));
        const Weight w = left + right + Weight{angle, 0.5 * len};
        if (w < best) {
          best = w;
          bestM = m;
        }
      }
      W[at(i, k)] = best;
      split[at(i, k)] = bestM;
    }
  }
  std::vector<std::array<int, 3>> triangles;
  if (!W[at(0, n - 1)].finite()) return triangles;
  std::vector<std::pair<int, int>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [i, k] = stack.back();
    stack.pop_back();
    if (k - i < 2) continue;
    const int m = split[at(i, k)];
    triangles.push_back({i, m, k});
    stack.emplace_back(i, m);
    stack.emplace_back(m, k);
  }
  return triangles;
}

// Edge length around the hole at each loop vertex: the mean of its surface edges.
std::vector<double> rimEdgeLengths(const SurfaceMesh& mesh, const HoleLoop& loop) {
  std::vector<double> sigma;
  for (VH v : loop.vertices) {
    double sum = 0;
    int count = 0;
    for (HH h : mesh.voh_range(v)) {
      sum += mesh.calc_edge_length(h);
      ++count;
    }
    sigma.push_back(count ? sum / count : 0.0);
  }
  return sigma;
}

struct Patch {
  SurfaceMesh mesh;  // with kOriginProperty: loop vertices keep their surface vertex
};

Patch patchFromTriangulation(const SurfaceMesh& mesh, const HoleLoop& loop, const std::vector<std::array<int, 3>>& tris) {
  TriangleArrays arrays;
  for (VH v : loop.vertices) arrays.points.push_back(mesh.position(v));
  for (const auto& t : tris) arrays.triangles.push_back({t[0], t[1], t[2]});
  Patch patch{buildSurfaceMesh(arrays)};
  OpenMesh::VPropHandleT<int> origin;
  patch.mesh.add_property(origin, kOriginProperty);
  for (VH v : patch.mesh.vertices()) patch.mesh.property(origin, v) = loop.vertices[v.idx()].idx() + 1;
  return patch;
}

// Flips an inner edge of the patch that is not locally Delaunay (its opposite angles sum to more
// than pi), unless the flip would fold the two faces over.
bool relaxEdge(SurfaceMesh& patch, SurfaceMesh::EdgeHandle e) {
  if (patch.is_boundary(e) || !flipAllowed(patch, e)) return false;
  const HH h = patch.halfedge_handle(e, 0), o = patch.halfedge_handle(e, 1);
  const Vec3 a = patch.position(patch.from_vertex_handle(h)), b = patch.position(patch.to_vertex_handle(h));
  const Vec3 c = patch.position(patch.to_vertex_handle(patch.next_halfedge_handle(h)));
  const Vec3 d = patch.position(patch.to_vertex_handle(patch.next_halfedge_handle(o)));
  auto angle = [](const Vec3& apex, const Vec3& p, const Vec3& q) {
    const Vec3 u = p - apex, v = q - apex;
    return std::atan2(u.cross(v).norm(), u.dot(v));
  };
  if (angle(c, a, b) + angle(d, b, a) <= M_PI + 1e-9) return false;
  const Vec3 before = unitTriangleNormal(a, b, c) + unitTriangleNormal(b, a, d);
  if (unitTriangleNormal(c, d, b).dot(before) <= 0 || unitTriangleNormal(d, c, a).dot(before) <= 0) return false;
  patch.flip(e);
  return true;
}

// Liepa's refinement: triangles too large for the edge lengths at their corners (sigma, spread
// from the border inwards) are split at their centroid, and edges are flipped towards a
// Delaunay triangulation, until every triangle fits.
void refineLikeLiepa(SurfaceMesh& patch, const std::vector<double>& rimSigma, const Progress& progress) {
  OpenMesh::VPropHandleT<double> sigma;
  patch.add_property(sigma);
  for (VH v : patch.vertices()) patch.property(sigma, v) = rimSigma[v.idx()];
  auto relaxAll = [&] {
    for (int round = 0; round < 100; ++round) {
      std::size_t flips = 0;
      for (auto e : patch.edges()) flips += relaxEdge(patch, e);
      if (flips == 0) break;
    }
  };
  relaxAll();
  const double alpha = std::sqrt(2.0);
  for (int pass = 0; pass < 100; ++pass) {
    progress.throwIfCancelled();
    bool split = false;
    std::vector<FH> faces(patch.faces().begin(), patch.faces().end());
    for (FH f : faces) {
      std::array<VH, 3> v;
      int k = 0;
      for (VH w : patch.fv_range(f)) v[k++] = w;
      const Vec3 c = (patch.position(v[0]) + patch.position(v[1]) + patch.position(v[2])) / 3.0;
      const double sc = (patch.property(sigma, v[0]) + patch.property(sigma, v[1]) + patch.property(sigma, v[2])) / 3.0;
      bool large = true;
      for (VH w : v) {
        const double d = alpha * (c - patch.position(w)).norm();
        large &= d > sc && d > patch.property(sigma, w);
      }
      if (!large) continue;
      const VH center = patch.add_vertex(SurfaceMesh::toPoint(c));
      patch.property(sigma, center) = sc;
      patch.split(f, center);
      for (HH h : patch.voh_range(center)) relaxEdge(patch, patch.edge_handle(patch.next_halfedge_handle(h)));
      split = true;
    }
    if (!split) break;
    relaxAll();
  }
  patch.remove_property(sigma);
}

bool isInner(const SurfaceMesh& patch, const OpenMesh::VPropHandleT<int>& origin, VH v) {
  return patch.property(origin, v) == 0;
}

// Fairs the inner vertices of the patch with the surface around the hole as boundary condition.
bool fairPatch(Patch& patch, const SurfaceMesh& mesh, const HoleLoop& loop, int order) {
  OpenMesh::VPropHandleT<int> origin;
  patch.mesh.get_property_handle(origin, kOriginProperty);
  // Local points: the patch's vertices, then surface vertices of the faces around the loop.
  TriangleArrays local;
  std::vector<char> free;
  std::vector<std::int32_t> localOfSurface(mesh.n_vertices(), -1), localOfPatch(patch.mesh.n_vertices(), -1);
  for (VH v : patch.mesh.vertices()) {
    localOfPatch[v.idx()] = std::int32_t(local.points.size());
    local.points.push_back(patch.mesh.position(v));
    free.push_back(isInner(patch.mesh, origin, v));
    if (!free.back()) localOfSurface[patch.mesh.property(origin, v) - 1] = localOfPatch[v.idx()];
  }
  for (FH f : patch.mesh.faces()) {
    Triangle t;
    int k = 0;
    for (VH v : patch.mesh.fv_range(f)) t[k++] = localOfPatch[v.idx()];
    local.triangles.push_back(t);
  }
  // L^order at an inner vertex reaches order - 1 rings of surface faces around the loop.
  std::vector<char> taken(mesh.n_faces(), 0);
  std::vector<VH> ring = loop.vertices, next;
  for (int r = 1; r < order; ++r) {
    next.clear();
    for (VH v : ring)
      for (FH f : mesh.vf_range(v)) {
        if (taken[f.idx()]) continue;
        taken[f.idx()] = 1;
        Triangle t;
        int k = 0;
        for (VH w : mesh.fv_range(f)) {
          std::int32_t& i = localOfSurface[w.idx()];
          if (i < 0) {
            i = std::int32_t(local.points.size());
            local.points.push_back(mesh.position(w));
            free.push_back(0);
            next.push_back(w);
          }
          t[k++] = i;
        }
        local.triangles.push_back(t);
      }
    ring.swap(next);
  }
  if (!fairPoints(local.points, local.triangles, free, order)) return false;
  for (VH v : patch.mesh.vertices())
    if (free[localOfPatch[v.idx()]]) patch.mesh.set_point(v, SurfaceMesh::toPoint(local.points[localOfPatch[v.idx()]]));
  return true;
}

// Whether the surface meets the hole at a crease: its faces along the border are, on average,
// steeper than the creaseAngle against the flat patch.
bool rimIsCrease(const SurfaceMesh& mesh, const HoleLoop& loop, const SurfaceMesh& flatPatch, double creaseAngle) {
  Vec3 patchNormal = Vec3::Zero();
  for (FH f : flatPatch.faces()) {
    auto it = flatPatch.cfv_begin(f);
    const Vec3 a = flatPatch.position(*it), b = flatPatch.position(*++it), c = flatPatch.position(*++it);
    patchNormal += (b - a).cross(c - a);
  }
  if (patchNormal.norm() <= 0) return false;
  patchNormal.normalize();
  double sum = 0;
  for (HH h : loop.border)
    sum += std::acos(std::clamp(mesh.unitNormal(mesh.face_handle(mesh.opposite_halfedge_handle(h))).dot(patchNormal), -1.0, 1.0));
  return sum / double(loop.border.size()) * kDeg > creaseAngle;
}

TriangleArrays arraysOf(const SurfaceMesh& m) { return toArrays(m, false); }

double minAngleOf(const TriangleArrays& a) {
  double lo = 180;
  for (const Triangle& t : a.triangles) {
    const auto ang = triangleAngles(a.points[t[0]], a.points[t[1]], a.points[t[2]]);
    lo = std::min({lo, ang[0], ang[1], ang[2]});
  }
  return lo;
}

// Whether a patch crosses the surface, the patches accepted before, or itself.
bool crosses(const TriangleArrays& patch, const TriangleBvh& surfaceTree, const TriangleArrays& surface,
             const TriangleArrays& accepted) {
  if (!findSelfIntersections(patch.points, patch.triangles, 1).empty()) return true;
  const TriangleBvh acceptedTree = accepted.triangles.empty() ? TriangleBvh() : TriangleBvh(accepted.points, accepted.triangles);
  for (const Triangle& t : patch.triangles) {
    const std::array<Vec3, 3> c{patch.points[t[0]], patch.points[t[1]], patch.points[t[2]]};
    BoundingBox box;
    for (const Vec3& q : c) box.extend(q);
    bool hit = false;
    auto visit = [&](const TriangleBvh& tree, const TriangleArrays& other) {
      tree.forEachInBox(box, [&](std::int32_t s) {
        if (hit) return;
        const Triangle& u = other.triangles[s];
        hit = trianglesIntersect(c, {other.points[u[0]], other.points[u[1]], other.points[u[2]]});
      });
    };
    if (!surfaceTree.empty()) visit(surfaceTree, surface);
    if (!hit && !acceptedTree.empty()) visit(acceptedTree, accepted);
    if (hit) return true;
  }
  return false;
}

}  // namespace

const char* toString(HoleReport::Status status) {
  switch (status) {
    case HoleReport::Status::Filled: return "filled";
    case HoleReport::Status::TooManyEdges: return "too many edges";
    case HoleReport::Status::TooWide: return "too wide";
    case HoleReport::Status::NotSimple: return "border passes twice through a vertex";
    case HoleReport::Status::NonManifoldRim: return "border runs through a non-manifold spot (run surface.repair first)";
    case HoleReport::Status::NoTriangulation: return "no triangulation without repeating an edge of the surface";
    case HoleReport::Status::WouldIntersect: return "every patch tried would cross the surface";
  }
  return "?";
}

const char* toString(Fairing fairing) {
  switch (fairing) {
    case Fairing::Auto: return "auto";
    case Fairing::MinimumVariation: return "minimum variation";
    case Fairing::ThinPlate: return "thin plate";
    case Fairing::Membrane: return "membrane";
    case Fairing::None: return "flat";
  }
  return "?";
}

std::string describe(const HoleReport& hole, std::size_t index) {
  char head[160];
  std::snprintf(head, sizeof head, "hole %zu (%zu edges, %.4g across, at %.4g %.4g %.4g): ", index, hole.edges,
                hole.diameter, hole.center.x(), hole.center.y(), hole.center.z());
  if (hole.status != HoleReport::Status::Filled) return std::string(head) + "left open: " + toString(hole.status);
  char body[160];
  std::snprintf(body, sizeof body, "filled with %zu faces and %zu new vertices, %s, min angle %.1f°", hole.facesAdded,
                hole.verticesAdded, toString(hole.fairing), hole.minAngle);
  return std::string(head) + body;
}

bool fairPoints(std::vector<Vec3>& P, const std::vector<Triangle>& T, const std::vector<char>& free, int order) {
  const int n = int(P.size());
  std::vector<int> unknown(n, -1);
  int u = 0;
  for (int i = 0; i < n; ++i)
    if (free[i]) unknown[i] = u++;
  if (u == 0) return true;
  // Cotangent weights (kept positive, so that the membrane system stays well posed) and
  // barycentric areas.
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<double> area(n, 0.0), diagonal(n, 0.0);
  for (const Triangle& t : T) {
    const Vec3 cr = (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]);
    const double a = 0.5 * cr.norm();
    for (int k = 0; k < 3; ++k) {
      const int i = t[k], j = t[(k + 1) % 3], o = t[(k + 2) % 3];
      const Vec3 e1 = P[i] - P[o], e2 = P[j] - P[o];
      const double cot = e1.dot(e2) / std::max(e1.cross(e2).norm(), 1e-300);
      const double w = std::max(0.5 * cot, 1e-6);
      entries.emplace_back(i, j, w);
      entries.emplace_back(j, i, w);
      diagonal[i] += w;
      diagonal[j] += w;
      area[t[k]] += a / 3.0;
    }
  }
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i, -diagonal[i]);
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseMatrix<double> S = K;
  Eigen::VectorXd inverseArea(n);
  for (int i = 0; i < n; ++i) inverseArea[i] = area[i] > 0 ? 1.0 / area[i] : 0.0;
  for (int k = 1; k < order; ++k) S = Eigen::SparseMatrix<double>(K * inverseArea.asDiagonal() * S);
  std::vector<Eigen::Triplet<double>> a;
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(u, 3);
  for (int col = 0; col < S.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(S, col); it; ++it) {
      const int row = unknown[it.row()];
      if (row < 0) continue;
      if (unknown[col] >= 0) a.emplace_back(row, unknown[col], it.value());
      else b.row(row) -= it.value() * P[col].transpose();
    }
  Eigen::SparseMatrix<double> A(u, u);
  A.setFromTriplets(a.begin(), a.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
  solver.compute(A);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::MatrixXd x = solver.solve(b);
  if (solver.info() != Eigen::Success || !x.allFinite()) return false;
  for (int i = 0; i < n; ++i)
    if (unknown[i] >= 0) P[i] = x.row(unknown[i]).transpose();
  return true;
}

HoleFillResult fillHoles(const SurfaceMesh& input, const HoleFillOptions& options, const Progress& progress) {
  HoleFillResult result;
  // Vertices at the input's non-manifold spots (split copies and what they were copied from).
  std::vector<char> nonManifold;
  {
    OpenMesh::VPropHandleT<int> splitFrom;
    const bool recorded = input.get_property_handle(splitFrom, SurfaceMesh::kSplitFromProperty);
    std::vector<int> compact(input.n_vertices(), -1);
    int next = 0;
    for (VH v : input.vertices()) compact[v.idx()] = next++;
    nonManifold.assign(std::size_t(next), 0);
    if (recorded)
      for (VH v : input.vertices())
        if (const int o = input.property(splitFrom, v); o >= 0) {
          nonManifold[compact[v.idx()]] = 1;
          if (compact[o] >= 0) nonManifold[compact[o]] = 1;
        }
  }
  const SurfaceMesh mesh = withoutInputRecords(input);
  const TriangleArrays surface = arraysOf(mesh);
  const TriangleBvh surfaceTree = surface.triangles.empty() ? TriangleBvh() : TriangleBvh(surface.points, surface.triangles);
  TriangleArrays accepted;  // the patches so far, for the crossing test
  std::vector<Patch> patches;

  const auto loops = boundaryLoops(mesh);
  for (std::size_t index = 0; index < loops.size(); ++index) {
    const Progress holeProgress = progress.subRange(double(index) / loops.size(), double(index + 1) / loops.size());
    holeProgress.throwIfCancelled();
    holeProgress.report(0.0, "filling hole " + std::to_string(index + 1) + " of " + std::to_string(loops.size()));
    HoleLoop loop{loops[index], {}};
    HoleReport hole;
    hole.edges = loop.border.size();
    BoundingBox box;
    bool simple = true, touchesNonManifold = false;
    std::vector<char> onLoop(mesh.n_vertices(), 0);
    for (HH h : loop.border) {
      const VH v = mesh.from_vertex_handle(h);
      loop.vertices.push_back(v);
      box.extend(mesh.position(v));
      hole.perimeter += mesh.calc_edge_length(h);
      hole.center += mesh.position(v);
      if (onLoop[v.idx()]) simple = false;
      onLoop[v.idx()] = 1;
      touchesNonManifold |= nonManifold[v.idx()] != 0;
    }
    hole.center /= double(loop.vertices.size());
    hole.diameter = box.diagonal();
    auto leaveOpen = [&](HoleReport::Status status) {
      hole.status = status;
      result.holes.push_back(hole);
    };
    if (hole.edges > options.maxEdges) { leaveOpen(HoleReport::Status::TooManyEdges); continue; }
    if (options.maxDiameter > 0 && hole.diameter > options.maxDiameter) { leaveOpen(HoleReport::Status::TooWide); continue; }
    if (!simple || hole.edges < 3) { leaveOpen(HoleReport::Status::NotSimple); continue; }
    if (touchesNonManifold) { leaveOpen(HoleReport::Status::NonManifoldRim); continue; }

    const auto triangulation = minimumWeightTriangulation(mesh, loop, holeProgress.subRange(0.0, 0.3));
    if (triangulation.empty()) { leaveOpen(HoleReport::Status::NoTriangulation); continue; }
    Patch flat = patchFromTriangulation(mesh, loop, triangulation);

    // Refined to the edge length around the hole, graded between its border vertices.
    const std::vector<double> sigma = rimEdgeLengths(mesh, loop);
    std::vector<Vec3> rim;
    for (VH v : loop.vertices) rim.push_back(mesh.position(v));
    IsotropicOptions iso;
    iso.keepBoundary = true;
    iso.sizing = [&](const Vec3& q) {
      double sum = 0, weights = 0;
      for (std::size_t i = 0; i < rim.size(); ++i) {
        const double d2 = (rim[i] - q).squaredNorm();
        if (d2 <= 0) return sigma[i];
        sum += sigma[i] / d2;
        weights += 1.0 / d2;
      }
      return sum / weights;
    };
    Patch refined = flat;
    if (options.refine && triangulation.size() > 1) refineLikeLiepa(refined.mesh, sigma, holeProgress.subRange(0.3, 0.4));
    holeProgress.throwIfCancelled();

    std::vector<Fairing> attempts;
    Fairing first = options.fairing;
    if (first == Fairing::Auto)
      first = rimIsCrease(mesh, loop, flat.mesh, options.creaseAngle) ? Fairing::Membrane : Fairing::MinimumVariation;
    attempts.push_back(first);
    if (first == Fairing::MinimumVariation) attempts.push_back(Fairing::ThinPlate);
    if (first == Fairing::MinimumVariation || first == Fairing::ThinPlate) attempts.push_back(Fairing::Membrane);
    if (first != Fairing::None) attempts.push_back(Fairing::None);

    bool filled = false;
    for (Fairing fairing : attempts) {
      holeProgress.throwIfCancelled();
      Patch patch = refined;
      const int order = fairing == Fairing::MinimumVariation ? 3 : fairing == Fairing::ThinPlate ? 2 : 1;
      if (fairing != Fairing::None && !fairPatch(patch, mesh, loop, order)) continue;
      if (options.refine && patch.mesh.n_faces() > 1) {
        // Remeshed on its faired shape, then angles repaired there. Remeshing a patch whose border
        // has near-collinear runs can fold it; then only the angle repair, or neither, is kept.
        const TriangleArrays shapeArrays = arraysOf(patch.mesh);
        const TriangleBvh shapeTree(shapeArrays.points, shapeArrays.triangles);
        const ShapeConstraint shape{&shapeTree, 0, &shapeArrays};
        AngleRepairOptions repair;
        repair.minAngle = options.minAngle;
        repair.maxAngle = options.maxAngle;
        for (const bool remesh : {true, false}) {
          SurfaceMesh improved = patch.mesh;
          if (remesh) {
            iso.iterations = 3;
            remeshIsotropic(improved, iso, shape);
          }
          repairAngles(improved, repair, shape);
          const TriangleArrays a = arraysOf(improved);
          if (findSelfIntersections(a.points, a.triangles, 1).empty()) {
            patch.mesh = std::move(improved);
            break;
          }
        }
      }
      splitEdgesJoinedOutside(patch.mesh, mesh, {});
      collectGarbage(patch.mesh);
      const TriangleArrays patchArrays = arraysOf(patch.mesh);
      if (options.avoidIntersections && crosses(patchArrays, surfaceTree, surface, accepted)) continue;
      hole.fairing = fairing;
      hole.facesAdded = patchArrays.triangles.size();
      hole.verticesAdded = patchArrays.points.size() - loop.vertices.size();
      hole.minAngle = minAngleOf(patchArrays);
      const std::int32_t offset = std::int32_t(accepted.points.size());
      accepted.points.insert(accepted.points.end(), patchArrays.points.begin(), patchArrays.points.end());
      for (const Triangle& t : patchArrays.triangles) accepted.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
      patches.push_back(std::move(patch));
      filled = true;
      break;
    }
    if (!filled) { leaveOpen(HoleReport::Status::WouldIntersect); continue; }
    result.holes.push_back(hole);
  }

  std::vector<const SurfaceMesh*> pieces;
  for (const Patch& p : patches) pieces.push_back(&p.mesh);
  std::size_t split = 0;
  result.mesh = replaceFaces(mesh, {}, pieces, &split);
  if (split) throw StageFailure("internal error: the hole patches do not fit their holes (" + std::to_string(split) + " vertices)");
  progress.report(1.0, "holes filled");
  return result;
}

}  // namespace bimesh
