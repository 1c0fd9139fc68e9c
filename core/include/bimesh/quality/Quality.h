#pragma once
// Quality and quantities of surface and tetrahedral meshes. The numbers follow the same
// definitions as shared/tools/meshcheck.py (tested to agree on real meshes).

#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/mesh/TetMesh.h>
#include <bimesh/stage/Metrics.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace bimesh {

// Counts of values in equal bins over [lo, hi].
struct Histogram {
  double lo = 0.0, hi = 180.0;
  std::vector<std::int64_t> counts;
  static Histogram make(double lo, double hi, int bins) {
    Histogram h;
    h.lo = lo;
    h.hi = hi;
    h.counts.assign(bins, 0);
    return h;
  }
  void add(double value);
  double binWidth() const { return (hi - lo) / double(counts.size()); }
  std::int64_t total() const;
};

struct SurfaceQuality {
  std::size_t vertices = 0;        // vertices referenced by a triangle
  std::size_t triangles = 0;
  double minAngle = 0, maxAngle = 0;  // degrees, over all corners
  Histogram angleHistogram;           // all corners, 1° bins
  Histogram minAngleHistogram;        // per-triangle minimum angle, 1° bins
  double minRadiusRatio = 0, meanRadiusRatio = 0;  // 2r/R: 1 for equilateral
  std::size_t degenerateTriangles = 0;  // zero area (collinear or repeated vertices)
  double area = 0;
  double volume = 0;  // signed: positive when closed and oriented outward
  std::size_t edges = 0;
  std::size_t boundaryEdges = 0;       // held by one triangle
  std::size_t nonManifoldEdges = 0;    // held by three or more
  std::size_t inconsistentEdges = 0;   // two triangles traverse it in the same direction
  std::size_t nonManifoldVertices = 0; // fan is not a single disc or half-disc
  std::size_t components = 0;          // connected by shared vertices
  std::int64_t euler = 0;              // V - E + F (referenced vertices)
  bool closed = false;                 // every edge held by exactly two triangles
  bool manifold = false;               // closed or not: no non-manifold edge or vertex
  bool consistentlyOriented = false;   // no edge traversed twice the same way
  bool orientable = false;             // could be oriented consistently (no Moebius band)
  std::optional<std::int64_t> genus;   // when closed, manifold and orientable: sum over parts
};

struct TetQuality {
  std::size_t tets = 0;
  std::size_t verticesUsed = 0;
  double minDihedral = 0, maxDihedral = 0;  // degrees, over all six edges of every tet
  double p01MinDihedral = 0;  // 1st percentile of the per-tet minimum dihedral
  std::size_t under10 = 0;    // tets whose minimum dihedral is below 10°
  Histogram dihedralHistogram;     // all dihedrals, 1° bins
  Histogram minDihedralHistogram;  // per-tet minimum dihedral, 1° bins
  double minRadiusRatio = 0, meanRadiusRatio = 0;  // 3r/R: 1 for the regular tet
  std::size_t inverted = 0;   // orientation against the majority, or zero volume
  std::size_t degenerate = 0; // |volume| tiny against the cube of the longest edge
  double volume = 0;          // sum of |tet volumes|
  double minVolume = 0, maxVolume = 0;
  std::size_t boundaryFaces = 0;
  std::size_t facesSharedByMoreThanTwo = 0;
  std::vector<std::pair<std::int32_t, std::size_t>> regions;  // region id, tet count
};

SurfaceQuality analyzeSurface(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles);
SurfaceQuality analyzeSurface(const SurfaceMesh& mesh);
// The per-triangle half of analyzeSurface, for callers that know the topology already (a surface
// built as a closed manifold): sets triangles, the angles and their histograms, the radius
// ratios, degenerateTriangles, area and volume of `q`, to the same values analyzeSurface gives.
void measureTriangles(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles, SurfaceQuality& q);
TetQuality analyzeTets(const TetMesh& mesh);

// Three corner angles of a triangle, degrees (matches meshcheck: degenerate corners give 90°).
std::array<double, 3> triangleAngles(const Vec3& a, const Vec3& b, const Vec3& c);
// Six dihedral angles of a tet, degrees, at edges (01, 02, 03, 12, 13, 23), and their cosines
// (in [-1, 1]; the smallest angle has the largest cosine).
std::array<double, 6> dihedralCosines(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
std::array<double, 6> dihedralAngles(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
double minDihedralAngle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Metrics under "surface." and "tets." with the key names of `bimesh quality --json`.
void addSurfaceMetrics(Metrics& metrics, const SurfaceQuality& q, bool histograms);
void addTetMetrics(Metrics& metrics, const TetQuality& q, bool histograms);

}  // namespace bimesh
