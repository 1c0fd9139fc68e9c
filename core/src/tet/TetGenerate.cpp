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

// Faces between a kept tet and nothing (boundary) or a tet of another region (interface), with
// their markers: 1 where all three vertices lie on the structure's surface, else 2.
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

// The worst dihedral angles of the tets around v with v moved to `at`.
struct StarAngles {
  double minAngle = 180, maxAngle = 0;
  bool inverted = false;
};

StarAngles starAngles(const TetMesh& mesh, const Incidence& inc, std::int32_t v, const Vec3& at) {
  StarAngles s;
  for (std::int32_t k = inc.offsets[v]; k < inc.offsets[v + 1]; ++k) {
    const Tet& t = mesh.tets[inc.tets[k]];
    Vec3 p[4];
    for (int j = 0; j < 4; ++j) p[j] = t[j] == v ? at : mesh.points[t[j]];
    if ((p[1] - p[0]).cross(p[2] - p[0]).dot(p[3] - p[0]) <= 0) s.inverted = true;
    const auto a = dihedralAngles(p[0], p[1], p[2], p[3]);
    for (double x : a) {
      s.minAngle = std::min(s.minAngle, x);
      s.maxAngle = std::max(s.maxAngle, x);
    }
  }
  return s;
}

// How far the star is inside [minTarget, maxTarget]: >= 1 inside, lower the worse.
double boundScore(const StarAngles& s, double minTarget, double maxTarget) {
  if (s.inverted) return -1;
  return std::min(s.minAngle / minTarget, (180.0 - s.maxAngle) / (180.0 - maxTarget));
}

struct SmoothingReport {
  std::size_t moves = 0, repairMoves = 0, badBefore = 0, badAfter = 0;
};

// Normal-based smoothing of the structure's surface vertices, restricted: a move (onto the input
// surface) is taken only if no tet around the vertex turns over, their smallest dihedral angle
// does not drop and their largest does not grow. Then the vertices of the tets still outside
// [minTarget, maxTarget] move where their stars are best (surface vertices along the input,
// interior ones freely); vertices on the outer boundary stay.
SmoothingReport smoothSurfaceVertices(TetMesh& mesh, const std::vector<char>& onStructure, const TriangleBvh& input,
                                      int iterations, double maxOffset, double minTarget, double maxTarget,
                                      const Progress& progress) {
  SmoothingReport report;
  const Incidence inc(mesh);
  std::vector<std::vector<std::int32_t>> vertexFaces(mesh.points.size());
  std::vector<char> fixed(mesh.points.size(), 0);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    if (mesh.faceMarkers[f] == kMarkerStructureSurface)
      for (auto v : mesh.faces[f]) vertexFaces[v].push_back(std::int32_t(f));
    else
      for (auto v : mesh.faces[f]) fixed[v] = 1;
  }
  auto nearInput = [&](const Vec3& p) { return input.closest(p, maxOffset * maxOffset).triangle >= 0; };
  for (int it = 0; it < iterations; ++it) {
    progress.throwIfCancelled();
    progress.report(0.5 * it / iterations);
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
      if (!onStructure[v] || vertexFaces[v].empty() || fixed[v]) continue;
      const Vec3 p = mesh.points[v];
      // Fit the face normals, plus half the tangential ring Laplacian.
      Vec3 normalMove = Vec3::Zero(), normal = Vec3::Zero(), ring = Vec3::Zero();
      int ringCount = 0;
      for (std::int32_t f : vertexFaces[v]) {
        const TetFace& face = mesh.faces[f];
        const Vec3 a = mesh.points[face[0]], b = mesh.points[face[1]], c = mesh.points[face[2]];
        const Vec3 n = (b - a).cross(c - a);
        normal += n;
        const Vec3 u = n.normalized();
        normalMove += u * u.dot((a + b + c) / 3.0 - p);
        for (auto w : face)
          if (std::size_t(w) != v) {
            ring += mesh.points[w];
            ++ringCount;
          }
      }
      normal.normalize();
      normalMove /= double(vertexFaces[v].size());
      const Vec3 lap = ring / double(ringCount) - p;
      Vec3 target = p + normalMove + 0.5 * (lap - normal * normal.dot(lap));
      const TriangleBvh::ClosestHit onInput = input.closest(target);
      if (onInput.triangle >= 0 && (onInput.point - target).norm() < maxOffset) target = onInput.point;
      const StarAngles before = starAngles(mesh, inc, std::int32_t(v), p);
      const StarAngles after = starAngles(mesh, inc, std::int32_t(v), target);
      if (after.inverted || after.minAngle < before.minAngle || after.maxAngle > before.maxAngle) continue;
      if (!nearInput(target)) continue;
      mesh.points[v] = target;
      ++report.moves;
    }
  }
  // The tets still outside the bounds.
  auto isBad = [&](const Tet& t) {
    const auto a = dihedralAngles(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    return *std::min_element(a.begin(), a.end()) < minTarget || *std::max_element(a.begin(), a.end()) > maxTarget;
  };
  for (const Tet& t : mesh.tets) report.badBefore += isBad(t);
  for (int pass = 0; pass < 10; ++pass) {
    progress.throwIfCancelled();
    progress.report(0.5 + 0.05 * pass);
    std::size_t moved = 0;
    for (const Tet& t : mesh.tets) {
      if (!isBad(t)) continue;
      for (auto v : t) {
        if (fixed[v]) continue;
        const Vec3 p = mesh.points[v];
        double best = boundScore(starAngles(mesh, inc, v, p), minTarget, maxTarget);
        Vec3 bestPoint = p;
        double size = 0;
        for (std::int32_t k = inc.offsets[v]; k < inc.offsets[v + 1]; ++k)
          for (auto w : mesh.tets[inc.tets[k]])
            if (w != v) size = std::max(size, (mesh.points[w] - p).norm());
        std::vector<Vec3> directions;
        if (onStructure[v]) {
          Vec3 normal = Vec3::Zero();
          for (std::int32_t f : vertexFaces[v]) {
            const TetFace& face = mesh.faces[f];
            normal += (mesh.points[face[1]] - mesh.points[face[0]]).cross(mesh.points[face[2]] - mesh.points[face[0]]);
          }
          if (normal.norm() == 0) continue;
          normal.normalize();
          const Vec3 u = normal.unitOrthogonal(), w = normal.cross(u);
          for (int k = 0; k < 8; ++k) directions.push_back(std::cos(k * M_PI / 4) * u + std::sin(k * M_PI / 4) * w);
        } else {
          for (int a = 0; a < 3; ++a)
            for (double sgn : {1.0, -1.0}) {
              Vec3 d = Vec3::Zero();
              d[a] = sgn;
              directions.push_back(d);
            }
        }
        for (double step = 0.2 * size; step > 0.005 * size; step *= 0.5) {
          bool improved = true;
          for (int rounds = 0; improved && rounds < 6; ++rounds) {
            improved = false;
            for (const Vec3& d : directions) {
              Vec3 q = bestPoint + step * d;
              if (onStructure[v]) {
                const TriangleBvh::ClosestHit h = input.closest(q);
                if (h.triangle >= 0 && (h.point - q).norm() < maxOffset) q = h.point;
                if (!nearInput(q)) continue;
              }
              const double sc = boundScore(starAngles(mesh, inc, v, q), minTarget, maxTarget);
              if (sc > best + 1e-9) {
                best = sc;
                bestPoint = q;
                improved = true;
              }
            }
          }
        }
        if (bestPoint != p) {
          mesh.points[v] = bestPoint;
          ++moved;
        }
      }
    }
    report.repairMoves += moved;
    if (moved == 0) break;
  }
  for (const Tet& t : mesh.tets) report.badAfter += isBad(t);
  return report;
}

}  // namespace

namespace {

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
  sd = {};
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
  points = {};
  tets = {};
  values = {};
  rep.inputPoint = {};

  // Markers, then the restricted smoothing of the structure's surface.
  std::vector<char> onStructure(mesh.points.size(), 0);
  for (std::size_t i = 0; i < mesh.points.size(); ++i) onStructure[i] = rep.surfaceVertex[i];
  markFaces(mesh, onStructure);
  const TriangleBvh inputBvh(surface.points, surface.triangles);
  const double finest = rootSize / double(1 << depth);
  const Progress smoothProgress = progress.subRange(0.8, 0.9);
  const SmoothingReport sm = smoothSurfaceVertices(mesh, onStructure, inputBvh, o.smoothingIterations, 0.5 * finest,
                                                   o.minDihedral, o.maxDihedral, smoothProgress);
  metrics.set("smoothing.moves", sm.moves);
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
