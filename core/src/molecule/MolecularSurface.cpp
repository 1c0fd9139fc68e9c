#include <bimesh/molecule/MolecularSurface.h>

#include "mesh/MeshOperations.h"
#include "molecule/Creases.h"
#include "molecule/SphereUnion.h"
#include "util/PhaseTimer.h"
#include "util/UnionFind.h"

#include <bimesh/core/Error.h>
#include <bimesh/geometry/SelfIntersection.h>
#include <bimesh/geometry/TriangleBvh.h>
#include <bimesh/quality/Quality.h>
#include <bimesh/remesh/MarchingCubes.h>
#include <bimesh/remesh/SurfaceImprove.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <optional>

namespace bimesh {
namespace {

using molecule::PointCells;
using molecule::SphereUnion;

const char* nameOf(MolecularSurfaceKind kind) {
  switch (kind) {
    case MolecularSurfaceKind::SolventAccessible: return "solvent accessible";
    case MolecularSurfaceKind::SolventExcluded: return "solvent excluded";
    case MolecularSurfaceKind::Gaussian: return "Gaussian";
  }
  return "";
}

using util::PhaseTimer;

// The blobby density sum_i exp(-B (d_i^2 / r_i^2 - 1)), cut off where a term drops below 1e-4.
class GaussianDensity {
public:
  GaussianDensity(const std::vector<Sphere>& atoms, double blobbiness) : atoms_(atoms), b_(blobbiness) {
    std::vector<Vec3> centres;
    for (const Sphere& a : atoms) {
      centres.push_back(a.center);
      maxCutoff_ = std::max(maxCutoff_, cutoff(a));
    }
    cells_ = PointCells(centres, 0.5 * maxCutoff_);
  }
  double cutoff(const Sphere& a) const { return a.radius * std::sqrt(1 + std::log(1e4) / b_); }
  double maxCutoff() const { return maxCutoff_; }
  double term(const Sphere& a, double d2) const { return std::exp(-b_ * (d2 / (a.radius * a.radius) - 1)); }

  // Density and gradient at p.
  double at(const Vec3& p, Vec3* gradient = nullptr) const {
    double sum = 0;
    if (gradient) gradient->setZero();
    cells_.forEachNear(p, maxCutoff_, [&](std::uint32_t i, const Vec3&) {
      const Sphere& a = atoms_[i];
      const Vec3 v = p - a.center;
      const double d2 = v.squaredNorm(), c = cutoff(a);
      if (d2 >= c * c) return;
      const double t = term(a, d2);
      sum += t;
      if (gradient) *gradient -= (2 * b_ * t / (a.radius * a.radius)) * v;
    });
    return sum;
  }

private:
  const std::vector<Sphere>& atoms_;
  double b_;
  double maxCutoff_ = 0;
  PointCells cells_;
};

// Visits the grid nodes within `reach` of every sphere, plane by plane (one thread per plane, so
// updates never race): f(node index, sphere, distance from its centre).
template <class F>
void scatter(const ScalarGrid& grid, const std::vector<Sphere>& spheres, const std::vector<double>& reach, F&& f,
             const Progress& progress) {
  std::vector<std::uint32_t> byZ(spheres.size());
  std::iota(byZ.begin(), byZ.end(), 0u);
  std::sort(byZ.begin(), byZ.end(), [&](std::uint32_t a, std::uint32_t b) { return spheres[a].center.z() < spheres[b].center.z(); });
  const double maxReach = *std::max_element(reach.begin(), reach.end());
  const double h = grid.spacing;
  tbb::parallel_for(0, grid.nodes[2], [&](int k) {
    const double z = grid.origin.z() + k * h;
    auto first = std::lower_bound(byZ.begin(), byZ.end(), z - maxReach,
                                  [&](std::uint32_t a, double v) { return spheres[a].center.z() < v; });
    for (auto it = first; it != byZ.end() && spheres[*it].center.z() <= z + maxReach; ++it) {
      const Sphere& s = spheres[*it];
      const double dz = z - s.center.z(), r = reach[*it];
      if (std::abs(dz) >= r) continue;
      const double disc = std::sqrt(r * r - dz * dz);
      const int j0 = std::max(0, int(std::ceil((s.center.y() - disc - grid.origin.y()) / h)));
      const int j1 = std::min(grid.nodes[1] - 1, int(std::floor((s.center.y() + disc - grid.origin.y()) / h)));
      for (int j = j0; j <= j1; ++j) {
        const double dy = grid.origin.y() + j * h - s.center.y();
        const double row2 = r * r - dz * dz - dy * dy;
        if (row2 < 0) continue;
        const double row = std::sqrt(row2);
        const int i0 = std::max(0, int(std::ceil((s.center.x() - row - grid.origin.x()) / h)));
        const int i1 = std::min(grid.nodes[0] - 1, int(std::floor((s.center.x() + row - grid.origin.x()) / h)));
        for (int i = i0; i <= i1; ++i) {
          const double dx = grid.origin.x() + i * h - s.center.x();
          f(grid.index(i, j, k), *it, std::sqrt(dx * dx + dy * dy + dz * dz));
        }
      }
    }
    if ((k & 7) == 0) progress.throwIfCancelled();
  });
}

ScalarGrid makeGrid(const std::vector<Sphere>& spheres, double margin, double h) {
  BoundingBox box;
  for (const Sphere& s : spheres) box.extend(s.center);
  ScalarGrid grid;
  grid.spacing = h;
  grid.origin = box.min - Vec3::Constant(margin);
  const Vec3 size = box.size() + Vec3::Constant(2 * margin);
  double nodes = 1;
  for (int a = 0; a < 3; ++a) {
    nodes *= std::ceil(size[a] / h) + 1;
    grid.nodes[a] = int(std::min(1e9, std::ceil(size[a] / h) + 1));
  }
  if (nodes > double(1 << 28))
    throw ParamError("resolution: a grid spacing of " + std::to_string(h) + " Å gives " + std::to_string(std::int64_t(nodes)) +
                     " grid nodes for this molecule (at most 268 million); use a coarser spacing");
  grid.values.assign(grid.nodeCount(), 0.0f);
  return grid;
}

// Keeps the connected components of the triangles for which keep(enclosed volume) holds;
// returns how many were dropped. Points no kept triangle uses go too (they would be isolated
// vertices of the mesh).
template <class Keep>
std::size_t keepComponents(TriangleArrays& a, Keep&& keep) {
  util::UnionFind parts(a.points.size());
  for (const Triangle& t : a.triangles) {
    parts.unite(std::uint32_t(t[0]), std::uint32_t(t[1]));
    parts.unite(std::uint32_t(t[0]), std::uint32_t(t[2]));
  }
  auto find = [&](std::int32_t x) { return std::int32_t(parts.find(std::uint32_t(x))); };
  std::vector<double> volume(a.points.size(), 0.0);
  for (const Triangle& t : a.triangles)
    volume[find(t[0])] += a.points[t[0]].dot(a.points[t[1]].cross(a.points[t[2]])) / 6;
  std::vector<char> dropped(a.points.size(), 0);
  std::size_t kept = 0;
  for (const Triangle& t : a.triangles) {
    const std::int32_t root = find(t[0]);
    if (!keep(volume[root])) {
      dropped[root] = 1;
      continue;
    }
    a.triangles[kept++] = t;
  }
  a.triangles.resize(kept);
  const std::size_t droppedParts = std::size_t(std::count(dropped.begin(), dropped.end(), 1));
  if (droppedParts == 0) return 0;
  std::vector<std::int32_t> renumbered(a.points.size(), -1);
  std::vector<Vec3> usedPoints;
  for (Triangle& t : a.triangles)
    for (auto& corner : t) {
      if (renumbered[corner] < 0) {
        renumbered[corner] = std::int32_t(usedPoints.size());
        usedPoints.push_back(a.points[corner]);
      }
      corner = renumbered[corner];
    }
  a.points = std::move(usedPoints);
  return droppedParts;
}

// Moves every vertex onto the exact surface. Moves that would turn a triangle over, or push one
// of its angles past [minAngle, maxAngle] where it was not already worse, are undone: near the
// cusps and tight creases of the exact surface such vertices stay on the (half-cell close)
// improved surface instead.
template <class Project>
std::size_t projectOntoSurface(SurfaceMesh& mesh, Project&& project, double minAngle = 0, double maxAngle = 180) {
  std::vector<SurfaceMesh::Point> before(mesh.n_vertices());
  for (auto v : mesh.vertices()) before[v.idx()] = mesh.point(v);
  std::vector<Vec3> target(mesh.n_vertices());
  // Neighbouring vertices mostly follow each other: each one's nearest sample is a hint for the next.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.n_vertices(), 256), [&](const tbb::blocked_range<std::size_t>& range) {
    std::int64_t hint = -1;
    for (std::size_t n = range.begin(); n != range.end(); ++n) target[n] = project(SurfaceMesh::toVec(before[n]), hint);
  });
  struct Shape {
    Vec3 normal;
    double minAngle, maxAngle;
  };
  auto shapeOf = [&](SurfaceMesh::FaceHandle f) {
    auto fv = mesh.cfv_iter(f);
    const Vec3 a = mesh.position(*fv), b = mesh.position(*++fv), c = mesh.position(*++fv);
    const auto angles = triangleAngles(a, b, c);
    return Shape{(b - a).cross(c - a), *std::min_element(angles.begin(), angles.end()),
                 *std::max_element(angles.begin(), angles.end())};
  };
  std::vector<Shape> shapeBefore(mesh.n_faces());
  for (auto f : mesh.faces()) shapeBefore[f.idx()] = shapeOf(f);
  for (auto v : mesh.vertices())
    if (target[v.idx()].allFinite()) mesh.set_point(v, SurfaceMesh::toPoint(target[v.idx()]));
  auto spoiled = [&](SurfaceMesh::FaceHandle f) {
    const Shape& was = shapeBefore[f.idx()];
    const Shape now = shapeOf(f);
    if (now.normal.dot(was.normal) <= 0) return true;
    return (now.minAngle < minAngle && now.minAngle < was.minAngle) || (now.maxAngle > maxAngle && now.maxAngle > was.maxAngle);
  };
  // Undoing a move can spoil a neighbour that kept its own: repeat until nothing changes (at
  // worst every vertex is back where it was). Only the faces around vertices just put back can
  // change their answer.
  std::size_t reverted = 0;
  std::vector<SurfaceMesh::FaceHandle> check(mesh.faces().begin(), mesh.faces().end());
  std::vector<char> queued(mesh.n_faces(), 0);
  for (int pass = 0; pass < 16 && !check.empty(); ++pass) {
    std::vector<SurfaceMesh::VertexHandle> undo;
    for (auto f : check)
      if (spoiled(f))
        for (auto v : mesh.fv_range(f)) undo.push_back(v);
    check.clear();
    std::fill(queued.begin(), queued.end(), 0);
    std::size_t changed = 0;
    for (auto v : undo)
      if (mesh.point(v) != before[v.idx()]) {
        mesh.set_point(v, before[v.idx()]);
        ++changed;
        for (auto f : mesh.vf_range(v))
          if (!queued[std::size_t(f.idx())]) {
            queued[std::size_t(f.idx())] = 1;
            check.push_back(f);
          }
      }
    if (changed == 0) break;
    reverted += changed;
  }
  return reverted;
}

}  // namespace

MolecularSurfaceResult molecularSurface(const std::vector<Sphere>& atoms, const MolecularSurfaceOptions& o,
                                        const Progress& progress) {
  MolecularSurfaceResult result;
  Metrics& metrics = result.metrics;
  PhaseTimer timer(metrics);
  if (atoms.empty()) throw InputError("no atoms are selected");
  for (const Sphere& a : atoms)
    if (!(a.radius > 0) || !std::isfinite(a.radius) || !a.center.allFinite())
      throw InputError("an atom has a radius that is not a positive number, or no position");
  const double h = o.gridSpacing;
  if (!(h > 0)) throw ParamError("resolution: the grid spacing must be positive");
  if (!(o.probe >= 0)) throw ParamError("probe: the probe radius cannot be negative");
  const MolecularSurfaceKind kind =
      o.kind == MolecularSurfaceKind::SolventExcluded && o.probe == 0 ? MolecularSurfaceKind::SolventAccessible : o.kind;
  const double probe = o.kind == MolecularSurfaceKind::Gaussian ? 0.0 : o.probe;
  metrics.set("atoms", atoms.size());

  // 1. The field on the grid, positive inside.
  progress.report(0.0, "preparing the atoms");
  std::vector<Sphere> grown = atoms;
  for (Sphere& s : grown) s.radius += probe;
  std::optional<SphereUnion> accessible;
  std::optional<GaussianDensity> density;
  double maxRadius = 0;
  for (const Sphere& s : grown) maxRadius = std::max(maxRadius, s.radius);
  ScalarGrid field;
  const float outside = float(-2 * h), inside = float(2 * h);
  if (kind == MolecularSurfaceKind::Gaussian) {
    density.emplace(atoms, o.blobbiness);
    field = makeGrid(atoms, density->maxCutoff() + 2 * h, h);
    std::vector<double> reach(atoms.size());
    for (std::size_t i = 0; i < atoms.size(); ++i) reach[i] = density->cutoff(atoms[i]);
    progress.report(0.05, "Gaussian density");
    scatter(field, atoms, reach, [&](std::size_t n, std::uint32_t i, double d) {
      field.values[n] += float(density->term(atoms[i], d * d));
    }, progress.subRange(0.05, 0.3));
    for (float& v : field.values) v = std::log(std::max(v, 1e-12f));  // 0 at the surface, distance-like near it
  } else {
    accessible.emplace(grown, std::clamp(h, 0.1, 0.5), &progress);
    metrics.set("sas.arcs", accessible->arcCount());
    metrics.set("sas.vertices", accessible->vertexCount());
    timer.lap("atoms");
    field = makeGrid(grown, maxRadius + 3 * h, h);
    // max_i (R_i - d_i): exact outside the accessible surface, a lower bound of the depth inside.
    // Nodes of edges the surface crosses have |field| <= h (it is 1-Lipschitz): beyond, only
    // the side matters.
    const double band = kind == MolecularSurfaceKind::SolventExcluded ? probe + 1.01 * h : 2 * h;
    std::fill(field.values.begin(), field.values.end(), outside);
    std::vector<double> reach(grown.size());
    for (std::size_t i = 0; i < grown.size(); ++i) reach[i] = grown[i].radius + 2 * h;
    progress.report(0.1, "accessible surface");
    scatter(field, grown, reach, [&](std::size_t n, std::uint32_t i, double d) {
      field.values[n] = std::max(field.values[n], float(std::min(grown[i].radius - d, band)));
    }, progress.subRange(0.1, 0.2));
    if (kind == MolecularSurfaceKind::SolventExcluded) {
      // Excluded where the distance to the accessible surface (the nearest place the probe's
      // centre can be) exceeds the probe radius. The depth bound settles most nodes at once.
      progress.report(0.2, "excluded surface");
      const Progress sub = progress.subRange(0.2, 0.35);
      tbb::parallel_for(0, field.nodes[2], [&](int k) {
        for (int j = 0; j < field.nodes[1]; ++j) {
          std::int64_t hint = -1;  // the previous node's nearest sample
          for (int i = 0; i < field.nodes[0]; ++i) {
            float& v = field.values[field.index(i, j, k)];
            if (v <= 0) {
              v = outside;
            } else if (v >= float(band)) {
              v = inside;
            } else {
              const SphereUnion::Nearest n = accessible->nearest(field.position(i, j, k), band, &hint, probe - 1.01 * h);
              const double distance = n.found() ? n.distance : band;
              v = float(std::clamp(distance - probe, double(outside), double(inside)));
            }
          }
        }
        if ((k & 7) == 0) sub.throwIfCancelled();
      });
    } else {
      for (float& v : field.values) v = std::clamp(v, outside, inside);
    }
  }
  metrics.set("grid.nodes", std::vector<std::int64_t>{field.nodes[0], field.nodes[1], field.nodes[2]});
  metrics.set("grid.spacing", h);
  timer.lap("field");
  progress.throwIfCancelled();

  // 2. Extraction: snapped marching cubes, vertices onto the exact surface. `hint` is a sample
  // of the accessible surface near the point (see SphereUnion::nearest), or -1.
  std::function<Vec3(const Vec3&, std::int64_t& hint)> onSurface;
  if (kind == MolecularSurfaceKind::Gaussian) {
    onSurface = [&](Vec3 p, std::int64_t&) {
      for (int step = 0; step < 8; ++step) {  // Newton on log(density) = 0
        Vec3 g;
        const double rho = density->at(p, &g);
        if (!(rho > 0)) break;
        const double f = std::log(rho);
        const Vec3 grad = g / rho;
        const double g2 = grad.squaredNorm();
        if (g2 < 1e-24) break;
        Vec3 move = -(f / g2) * grad;
        if (move.norm() > h) move *= h / move.norm();
        p += move;
        if (std::abs(f) < 1e-10) break;
      }
      return p;
    };
  } else if (kind == MolecularSurfaceKind::SolventAccessible) {
    onSurface = [&](const Vec3& p, std::int64_t& hint) {
      const SphereUnion::Nearest n = accessible->nearest(p, 2 * h, &hint);
      return n.found() ? n.point : p;
    };
  } else {
    onSurface = [&](Vec3 p, std::int64_t& hint) {
      for (int step = 0; step < 3; ++step) {  // onto the probe sphere at the nearest probe position
        const SphereUnion::Nearest n = accessible->nearest(p, probe + 2 * h, &hint);
        if (!n.found()) break;
        const Vec3 away = p - n.point;
        const double d = away.norm();
        if (d < 1e-12) break;
        const Vec3 next = n.point + (probe / d) * away;
        // A step towards the nearest point keeps it the nearest one: no second query then.
        const bool settled = d >= probe || (next - p).norm() < 1e-9;
        p = next;
        if (settled) break;
      }
      return p;
    };
  }
  progress.report(0.35, "marching cubes");
  snapToNodes(field, 0.2);
  // Near the density's saddles (thin necks and handles) snaps are refused and cut points sit
  // almost on the nodes: spread them, or the slivers there (down to 0.001°) outlast the repair.
  if (kind == MolecularSurfaceKind::Gaussian) metrics.set("snap.spread", spreadCloseCuts(field, 0.2));
  TriangleArrays extracted = marchingCubes(field);
  field = {};
  if (extracted.triangles.empty()) throw StageFailure("no surface at this resolution; use a finer grid spacing");
  // Bubbles of a few grid cells are below the resolution; the remeshing would fold them flat.
  const double tiny = 2 * h * h * h;
  const std::size_t bubbles = keepComponents(extracted, [&](double v) { return std::abs(v) >= tiny; });
  metrics.set("bubbles_removed", bubbles);
  if (!o.keepCavities) {
    const std::size_t cavities = keepComponents(extracted, [](double v) { return v >= 0; });
    metrics.set("cavities_removed", cavities);
    if (cavities) result.log.push_back(std::to_string(cavities) + " inner cavity surfaces were removed");
  }
  if (extracted.triangles.empty()) throw StageFailure("no surface at this resolution; use a finer grid spacing");
  SurfaceMesh mesh = buildSurfaceMesh(extracted);
  extracted = {};
  // With improvement, the marching-cubes surface (within a fraction of a cell of the exact one)
  // is the reference, and the vertices go onto the exact surface once, at the end.
  std::size_t reverted = o.improve ? 0 : projectOntoSurface(mesh, onSurface);
  timer.lap("extraction");
  progress.throwIfCancelled();

  // 3. Quality: the remeshing module's smoothing, isotropic remeshing and angle repair, held
  // within half a cell of the extracted surface, then every vertex onto the exact surface again.
  if (o.improve) {
    TriangleArrays reference = toArrays(mesh, false);
    // The blobby surface is smooth: its extracted vertices projected onto it make a reference
    // that is exact at the vertices, so the final projection moves less and is undone less often.
    if (kind == MolecularSurfaceKind::Gaussian)
      tbb::parallel_for(std::size_t(0), reference.points.size(),
                        [&](std::size_t n) {
                          std::int64_t unused = -1;
                          reference.points[n] = onSurface(reference.points[n], unused);
                        });
    const TriangleBvh referenceBvh(reference.points, reference.triangles);
    const ShapeConstraint shape{&referenceBvh, 0.5 * h, &reference};
    // Marching cubes' vertices are bunched at the cell edges: a few smoothing steps spread them out.
    SmoothingOptions smoothing;
    smoothing.iterations = 3;
    const Progress smoothingProgress = progress.subRange(0.45, 0.55);
    smoothNormalBased(mesh, smoothing, shape, &smoothingProgress);
    timer.lap("smoothing");
    IsotropicOptions iso;
    iso.targetEdge = h;
    iso.iterations = 2;
    const Progress remeshProgress = progress.subRange(0.55, 0.75);
    remeshIsotropic(mesh, iso, shape, &remeshProgress);
    improveByFlips(mesh);
    timer.lap("remeshing");
    AngleRepairOptions repair;
    repair.minAngle = o.minAngle;
    repair.maxAngle = o.maxAngle;
    const Progress repairProgress = progress.subRange(0.75, 0.88);
    const SurfaceMesh beforeRepair = mesh;
    const AngleRepairReport rr = repairAngles(mesh, repair, shape, &repairProgress);
    collectGarbage(mesh);
    // The repair has been seen to leave non-manifold edges (at creases of accessible surfaces);
    // then its result is not used.
    const SurfaceQuality repaired = analyzeSurface(mesh);
    if (!repaired.closed || !repaired.manifold) {
      mesh = beforeRepair;
      result.log.push_back("the angle repair left " + std::to_string(repaired.nonManifoldEdges) +
                           " non-manifold edges; the surface before it is kept");
      metrics.set("repair.discarded", true);
    } else {
      metrics.set("repair.bad_before", rr.badBefore);
      metrics.set("repair.bad_after", rr.badAfter);
    }
    metrics.set("repair.passes", rr.passes);
    timer.lap("angle_repair");
    progress.report(0.88, "projecting onto the exact surface");
    reverted += projectOntoSurface(mesh, onSurface, o.minAngle, o.maxAngle);
    improveByFlips(mesh);  // flips keep the vertices on the surface
    timer.lap("projection");
  }
  metrics.set("projection.reverted", reverted);
  if (kind == MolecularSurfaceKind::SolventAccessible) {
    progress.report(0.95, "following the creases");
    const molecule::CreaseReport creases = molecule::followCreases(mesh, *accessible, h);
    metrics.set("creases.splits", creases.splits);
    metrics.set("creases.collapses", creases.collapses);
    metrics.set("creases.moves", creases.moves);
    metrics.set("creases.flips", creases.flips);
    metrics.set("creases.remesh_splits", creases.remeshSplits);
    metrics.set("creases.remesh_collapses", creases.remeshCollapses);
    metrics.set("creases.remesh_flips", creases.remeshFlips);
    metrics.set("creases.remesh_moves", creases.remeshMoves);
    metrics.set("creases.repairs", creases.repairs);
    collectGarbage(mesh);
    timer.lap("creases");
  }

  // 5. Check and measure. Parts the improvement folded flat (two triangles back to back) go.
  TriangleArrays out = toArrays(mesh, false);
  if (const std::size_t flat = keepComponents(out, [&](double v) { return std::abs(v) >= 1e-3 * tiny; })) {
    metrics.set("flat_parts_removed", flat);
    mesh = buildSurfaceMesh(out);
    out = toArrays(mesh, false);
  }
  // Where creases of an accessible surface meet in a crevice finer than the grid, a face can
  // end up through another: say so rather than hand on a surface that cuts itself. The crossing
  // test runs beside the (serial) measuring.
  SurfaceQuality q;
  std::size_t crossing = 0;
  tbb::parallel_invoke([&] { q = analyzeSurface(out.points, out.triangles); },
                       [&] { crossing = findSelfIntersections(out.points, out.triangles).size(); });
  if (!q.closed || !q.manifold || !q.consistentlyOriented)
    throw StageFailure("internal error: the molecular surface is not a closed oriented manifold (" +
                       std::to_string(q.boundaryEdges) + " border edges, " + std::to_string(q.nonManifoldEdges) +
                       " non-manifold edges)");
  if (q.volume <= 0) throw StageFailure("internal error: the molecular surface is oriented inward");
  addSurfaceMetrics(metrics, q, false);
  metrics.set("surface.self_intersections", crossing);
  if (crossing)
    result.warnings.push_back(std::to_string(crossing) +
                              " pairs of faces cross, in crevices finer than the grid: surface.repair lists them, "
                              "surface.remesh rebuilds the surface without crossings");
  char line[200];
  std::snprintf(line, sizeof line, "%s surface of %zu atoms: %zu triangles, area %.2f Å², volume %.2f Å³", nameOf(kind),
                atoms.size(), q.triangles, q.area, q.volume);
  result.log.push_back(line);
  result.mesh = std::move(mesh);
  progress.report(1.0);
  return result;
}

}  // namespace bimesh
