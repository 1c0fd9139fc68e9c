#include <bimesh/core/Error.h>
#include <bimesh/geometry/SurfaceDistance.h>
#include <bimesh/geometry/TriangleBvh.h>
#include <bimesh/mesh/MeshConvert.h>
#include <bimesh/quality/Quality.h>
#include <bimesh/remesh/SignedDistance.h>
#include <bimesh/tet/BccLattice.h>
#include <bimesh/tet/MarchingTets.h>
#include <bimesh/tet/Octree.h>
#include <bimesh/tet/TetGenerate.h>

#include "tet/TetSurface.h"
#include "util/PhaseTimer.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>

namespace bimesh {
namespace {

using util::PhaseTimer;

double meanEdge(const TriangleArrays& s) {
  double sum = 0;
  for (const Triangle& t : s.triangles)
    for (int k = 0; k < 3; ++k) sum += (s.points[t[k]] - s.points[t[(k + 1) % 3]]).norm();
  return s.triangles.empty() ? 0.0 : sum / (3.0 * double(s.triangles.size()));
}

// One run at the options' depth (0: from the surface); `boundaryManifold` tells whether the
// structure's boundary came out closed and manifold.
TetGenerateResult generateOnce(const SurfaceMesh& input, const TetGenerateOptions& o, const Progress& progress,
                               bool& boundaryManifold) {
  using Domain = TetGenerateOptions::Domain;
  TetGenerateResult result;
  Metrics& metrics = result.metrics;
  PhaseTimer timer(metrics);
  if (input.n_faces() == 0) throw InputError("the surface has no triangles");
  const TriangleArrays surface = toArrays(input, false);
  BoundingBox box;
  for (const Vec3& p : surface.points) box.extend(p);
  const double extent = box.size().maxCoeff();
  if (!(extent > 0)) throw InputError("the surface is flat or a single point");

  // The octree's cube: the structure with a margin, or the outer box or sphere.
  const bool outside = o.domain != Domain::Inside;
  const bool sphere = outside && o.outer == TetGenerateOptions::Outer::Sphere;
  const Vec3 centre = box.center();
  const double sphereRadius = o.outerScale * 0.5 * box.diagonal();
  int depth = o.maxDepth;
  double rootSize = outside ? (sphere ? 2.0 * sphereRadius * 1.02 : o.outerScale * extent) : extent;
  if (depth <= 0) {
    // The finest cell near the surface's typical edge length.
    const double edge = std::max(meanEdge(surface), 1e-12 * extent);
    depth = std::clamp(int(std::lround(std::log2(rootSize / edge))), 5, 8);
  }
  if (!outside) rootSize = extent * (1.0 + 6.0 / double(1 << depth));  // three finest cells of margin
  const Vec3 origin = centre - Vec3::Constant(0.5 * rootSize);
  metrics.set("octree.depth", depth);
  metrics.set("octree.finest_cell", rootSize / double(1 << depth));

  OctreeOptions octreeOptions;
  octreeOptions.maxDepth = depth;
  octreeOptions.curvatureAngle = o.curvatureAngle;
  octreeOptions.minSurfaceDepth = std::min(depth, 3);
  const Progress octreeProgress = progress.subRange(0.0, 0.1);
  Octree octree = Octree::build(surface, origin, rootSize, octreeOptions, &octreeProgress);
  if (sphere) {
    // The outer sphere needs cells a sixteenth of its radius or smaller where it passes.
    const double want = sphereRadius / 16.0;
    octree.refineWhere(
        [&](const Octant& c) {
          const BoundingBox b = octree.box(c);
          if (octree.cellSize(c.level) <= want) return false;
          const Vec3 nearest = centre.cwiseMax(b.min).cwiseMin(b.max);
          double farthest = 0;
          for (int k = 0; k < 8; ++k)
            farthest = std::max(farthest, (Vec3((k & 1) ? b.max.x() : b.min.x(), (k & 2) ? b.max.y() : b.min.y(),
                                                 (k & 4) ? b.max.z() : b.min.z()) - centre).norm());
          return (nearest - centre).norm() <= sphereRadius && farthest >= sphereRadius;
        },
        depth);
  }
  metrics.set("octree.leaves", octree.leaves().size());
  timer.lap("octree");

  const Progress latticeProgress = progress.subRange(0.1, 0.25);
  BccLattice lattice = buildBccLattice(octree, outside && !sphere, &latticeProgress);
  metrics.set("lattice.points", lattice.points.size());
  metrics.set("lattice.tets", lattice.tets.size());
  const double latticeSeconds = timer.lap("lattice");

  // Signed distances at the nodes (positive inside the structure).
  progress.report(0.25, "signed distances");
  // Held only while distances are needed: its trees are a good share of the peak memory.
  auto distance = std::make_unique<const SignedDistanceField>(surface);
  const Progress distanceProgress = progress.subRange(0.25, 0.55);
  std::vector<double> sd;
  distance->evaluate(lattice.points, sd, &distanceProgress);
  timer.lap("distance");

  std::vector<Vec3> points = std::move(lattice.points);
  std::vector<Tet> tets = std::move(lattice.tets);
  CutOptions cut;
  cut.delta = o.delta;
  std::size_t snapped = 0, steiner = 0;
  const double cutStart = latticeSeconds;
  const auto cutClock = std::chrono::steady_clock::now();
  if (sphere) {
    // First the outer sphere (keep its inside), then the structure.
    std::vector<double> g(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) g[i] = sphereRadius - (points[i] - centre).norm();
    CutReport rep;
    TetMesh ball = cutTets(points, tets, g, cut, &rep, &progress);
    snapped += rep.snapped;
    steiner += rep.steinerPoints;
    std::vector<double> sdBall(ball.points.size());
    std::vector<Vec3> fresh;
    std::vector<std::size_t> freshIndex;
    for (std::size_t i = 0; i < ball.points.size(); ++i) {
      if (rep.inputPoint[i] >= 0) {
        sdBall[i] = sd[rep.inputPoint[i]];
      } else {
        fresh.push_back(ball.points[i]);
        freshIndex.push_back(i);
      }
    }
    std::vector<double> sdFresh;
    distance->evaluate(fresh, sdFresh);
    for (std::size_t k = 0; k < fresh.size(); ++k) sdBall[freshIndex[k]] = sdFresh[k];
    points = std::move(ball.points);
    tets = std::move(ball.tets);
    sd = std::move(sdBall);
  }
  // The structure: keep its inside, its outside, or both as two regions.
  distance.reset();
  std::vector<double> values(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) values[i] = o.domain == Domain::Outside ? -sd[i] : sd[i];
  sd = decltype(sd)();  // freed (`= {}` would only clear it)
  cut.keepNegative = o.domain == Domain::Both;
  cut.positiveRegion = o.domain == Domain::Outside ? kRegionOutside : kRegionInside;
  cut.negativeRegion = kRegionOutside;
  CutReport rep;
  const Progress cutProgress = progress.subRange(0.55, 0.8);
  TetMesh mesh = cutTets(points, tets, values, cut, &rep, &cutProgress);
  const double cutSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - cutClock).count();
  snapped += rep.snapped;
  steiner += rep.steinerPoints;
  metrics.set("cut.snapped", snapped);
  metrics.set("cut.cut_tets", rep.cutTets);
  metrics.set("cut.steiner_points", steiner);
  metrics.set("lattice_and_cut_tets_per_second", double(mesh.tets.size()) / std::max(1e-9, cutStart + cutSeconds));
  timer.lap("cut");
  if (mesh.tets.empty())
    throw StageFailure("no tetrahedra: the domain is empty at this depth (the structure may be thinner than a cell of " +
                       std::to_string(rootSize / double(1 << depth)) + "); raise max_depth");
  // Freed, not cleared (`= {}` keeps a vector's memory), before the surface work.
  points = decltype(points)();
  tets = decltype(tets)();
  values = decltype(values)();
  rep.inputPoint = decltype(rep.inputPoint)();

  // Markers, then the work on the structure's surface: smoothing, angles, flips, repair.
  std::vector<char> onStructure(mesh.points.size(), 0);
  for (std::size_t i = 0; i < mesh.points.size(); ++i) onStructure[i] = rep.surfaceVertex[i];
  tet::markFaces(mesh, onStructure);
  const TriangleBvh inputBvh(surface.points, surface.triangles);
  const double finest = rootSize / double(1 << depth);
  tet::SurfaceOptions so;
  so.smoothingIterations = o.smoothingIterations;
  so.maxOffset = 0.5 * finest;
  so.minDihedral = o.minDihedral;
  so.maxDihedral = o.maxDihedral;
  const tet::SurfaceReport sm = tet::improveSurface(mesh, onStructure, inputBvh, so, progress.subRange(0.8, 0.9));
  metrics.set("smoothing.moves", sm.smoothingMoves);
  metrics.set("smoothing.angle_moves", sm.angleMoves);
  metrics.set("smoothing.flips", sm.flips);
  metrics.set("repair.moves", sm.repairMoves);
  metrics.set("repair.bad_before", sm.badBefore);
  metrics.set("repair.bad_after", sm.badAfter);
  timer.lap("smoothing");

  // Quality and accuracy.
  progress.report(0.9, "measuring");
  addTetMetrics(metrics, analyzeTets(mesh), true);
  const SurfaceMesh boundary = tetFacesAsSurface(mesh, kMarkerStructureSurface);
  const TriangleArrays boundaryArrays = toArrays(boundary, false);
  const SurfaceQuality boundaryQuality = analyzeSurface(boundaryArrays.points, boundaryArrays.triangles);
  boundaryManifold = boundaryQuality.closed && boundaryQuality.manifold;
  addSurfaceMetrics(metrics, boundaryQuality, true);
  if (o.measure) {
    const SurfaceDistanceResult d = surfaceDistance(boundaryArrays, surface, 50000, 1);
    metrics.set("hausdorff", d.hausdorff);
    metrics.set("hausdorff_finest_cells", d.hausdorff / finest);
    const SurfaceQuality in = analyzeSurface(surface.points, surface.triangles);
    if (in.closed && std::abs(in.volume) > 0 && o.domain == Domain::Inside) {
      double volume = 0;
      for (std::size_t t = 0; t < mesh.tets.size(); ++t) volume += mesh.signedVolume(t);
      metrics.set("volume_ratio", volume / std::abs(in.volume));
    }
  }
  timer.lap("measure");
  result.mesh = std::move(mesh);
  return result;
}

}  // namespace

TetGenerateResult generateTets(const SurfaceMesh& input, const TetGenerateOptions& o, const Progress& progress) {
  bool manifold = false;
  TetGenerateResult result = generateOnce(input, o, progress, manifold);
  // Where the structure is thinner than a cell, its boundary can pinch: two parts meeting at an
  // edge or a vertex. With the depth chosen here, a finer octree (up to the automatic maximum)
  // resolves it; with a depth the user gave, the log says so.
  int depth = int(result.metrics.number("octree.depth"));
  while (!manifold && o.maxDepth <= 0 && depth < 8) {
    progress.throwIfCancelled();
    TetGenerateOptions finer = o;
    finer.maxDepth = depth + 1;
    result.log.push_back("the boundary pinched at octree depth " + std::to_string(depth) +
                         " (the structure is thinner than a cell somewhere); depth " + std::to_string(depth + 1) + " used");
    std::vector<std::string> log = std::move(result.log);
    result = generateOnce(input, finer, progress, manifold);
    result.log.insert(result.log.begin(), log.begin(), log.end());
    depth = finer.maxDepth;
  }
  if (!manifold)
    result.log.push_back("warning: the structure's boundary is not a closed manifold (it pinches where the structure is "
                         "thinner than a cell of depth " + std::to_string(depth) + "); a larger max_depth resolves it");
  return result;
}

}  // namespace bimesh
