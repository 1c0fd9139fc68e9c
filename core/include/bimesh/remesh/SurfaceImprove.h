#pragma once
// Quality improvement of closed triangle surfaces: the angle-safe normal-based smoothing of the
// BIMoS paper, isotropic remeshing (split, collapse, flip, tangential relaxation, projection)
// and a repair pass aimed at hard angle bounds. All of them keep the surface within a distance
// bound of a reference surface, and none makes it non-manifold or folds a triangle over.

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <functional>

namespace bimesh {

class TriangleBvh;

// Where vertices may go: onto the reference surface (or as close as the move allows), and
// never farther than maxDistance from it.
struct ShapeConstraint {
  const TriangleBvh* reference = nullptr;  // none: moves are free
  double maxDistance = 0;                  // 0: no bound
  // The triangles the tree was built from: with them, projections stay on the sheet of the
  // reference that faces like the moving vertex (thin walls have two sheets close together).
  const TriangleArrays* referenceMesh = nullptr;
};

struct SmoothingOptions {
  int iterations = 10;
  // Normals of neighbouring faces that differ by more than this are not averaged (features).
  double featureAngle = 60.0;
  // Share of the tangential (Laplacian) move added to the normal-based move.
  double tangentialWeight = 0.5;
  // Accept a move only if the smallest angle of the vertex's fan does not drop (the paper's
  // rule); off for smoothing a reference surface, where only validity counts.
  bool keepAngles = true;
};

struct SmoothingReport {
  std::size_t moves = 0;    // accepted vertex moves over all iterations
  std::size_t refused = 0;  // moves refused by the validity, angle or distance tests
};

// Normal-based smoothing: face normals are averaged with their neighbours (feature-preserving),
// vertices move to fit them plus a tangential share, and a move is taken only if the fan stays
// valid (the paper's projection test: the new position projects into the wedge at every
// neighbour), no triangle turns over, and (keepAngles) the fan's smallest angle does not drop.
// Deterministic: vertices move in colour classes of non-adjacent vertices, in parallel.
SmoothingReport smoothNormalBased(SurfaceMesh& mesh, const SmoothingOptions& options,
                                  const ShapeConstraint& shape = {}, const Progress* progress = nullptr);

struct IsotropicOptions {
  double targetEdge = 1.0;
  int iterations = 5;
  double featureAngle = 180.0;  // edges sharper than this are creases and are kept (180: none)
  // Border edges are never split, so a patch remeshed on its own still fits the hole it came
  // from (border vertices never move or collapse anyway).
  bool keepBoundary = false;
  // Target edge length at a point, for graded meshes; empty: targetEdge everywhere.
  std::function<double(const Vec3&)> sizing;
  // Refuse a split, collapse, flip or move that makes faces cross more faces than before (checked
  // exactly where parts of the surface face each other within a few edges).
  bool avoidCrossings = false;
};

// Botsch-Kobbelt isotropic remeshing to a target edge length (or sizing field): split long
// edges, collapse short ones, flip towards valence 6, relax tangentially and project onto the
// reference. Creases
// (edges sharper than the feature angle) are kept: no flips across them, collapses only along
// them, crease vertices slide along their line and crease corners stay.
void remeshIsotropic(SurfaceMesh& mesh, const IsotropicOptions& options, const ShapeConstraint& shape,
                     const Progress* progress = nullptr);

struct AngleRepairOptions {
  double minAngle = 25.0;  // degrees
  double maxAngle = 120.0;
  int maxPasses = 30;
  double featureAngle = 180.0;  // creases: not flipped, collapsed only along, corners kept
  bool avoidCrossings = false;  // as in IsotropicOptions
};

struct AngleRepairReport {
  std::size_t badBefore = 0, badAfter = 0;  // triangles outside the bounds
  std::size_t flips = 0, collapses = 0, splits = 0, moves = 0;
  int passes = 0;
};

// Works on the triangles outside [minAngle, maxAngle] until none is left or no operation helps:
// edge flips, collapses of short edges, splits of long ones and vertex moves that maximise the
// smallest angle of a star; each one only if it makes the local worst angle better and keeps the
// shape constraint.
AngleRepairReport repairAngles(SurfaceMesh& mesh, const AngleRepairOptions& options, const ShapeConstraint& shape,
                               const Progress* progress = nullptr);

struct FitReport {
  std::size_t farBefore = 0, farAfter = 0;  // points farther than the tolerance
  std::size_t moves = 0, inserted = 0;
};

// Brings the surface within `tolerance` of every point (samples of the input it approximates)
// where that keeps every touched triangle inside the angle bounds: the nearest vertex moves
// towards a far point, or a vertex is inserted at the nearest surface point and moved. Catches
// the sub-cell features (spikes, sharp rims) a grid misses. Deterministic.
// `input` (the surface the points sample) keeps the moved triangles within tolerance of it too.
// bounds.avoidCrossings: no move makes faces cross more faces.
FitReport fitToPoints(SurfaceMesh& mesh, const std::vector<Vec3>& points, const TriangleBvh& input, double tolerance,
                      const AngleRepairOptions& bounds, const Progress* progress = nullptr);

// The mean length of the mesh's edges (0 without edges).
double meanEdgeLength(const SurfaceMesh& mesh);

// Flips edges that raise the smaller of the two triangles' minimum angles, where the two
// triangles are nearly coplanar (so the shape does not change). Returns the number of flips.
// avoidCrossings: as in IsotropicOptions.
std::size_t improveByFlips(SurfaceMesh& mesh, double maxDihedralChange = 15.0, bool avoidCrossings = false);

}  // namespace bimesh
