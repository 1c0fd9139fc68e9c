#pragma once
// Tetrahedral mesh smoothing and improvement (BIMoS section 2.4, and beyond it).
//
// Inner vertices move by Chen's optimal Delaunay triangulation formula (eq. 2). Boundary and
// interface vertices minimise the same ODT energy on their tangent plane, whose normal is the
// area-weighted normal of the boundary faces around them: there the energy is exactly
// quadratic (the cubic terms vanish, eqs. 3-7) and the star's volume does not change to first
// order; the result is projected back onto the original boundary. Vertices on creases (sharp
// boundary edges, or where two markers meet) slide along the crease; crease corners stay.
// A move is taken only if no tet around the vertex turns over and (by default) the star's worst
// dihedral angles do not get worse. With `improve`, the worst tets are then worked on with
// 2-3 and 3-2 flips, edge removal (also of boundary edges between nearly flat boundary faces,
// which trades them for faces on a new edge; the face list and markers follow), a max-min
// optimisation of vertex positions, and (unless `insertVertices` is off) the split of an inner
// edge of a bad tet with three or four vertices on the boundary, at a new vertex placed by max-min.

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/TetMesh.h>
#include <bimesh/stage/Metrics.h>

namespace bimesh {

struct TetSmoothOptions {
  int iterations = 10;
  bool moveInner = true;
  bool moveBoundary = true;
  bool keepWorstAngles = true;  // refuse moves that lower the star's minimum dihedral or raise its maximum
  double featureAngle = 40.0;   // boundary edges sharper than this are creases
  // How far a boundary vertex may leave the original boundary faces, against the diagonal.
  double maxBoundaryDeviation = 0.001;
  bool improve = false;         // flips, edge removal and max-min optimisation after the sweeps
  double targetMinAngle = 25.0; // the improvement works on tets below this (or above targetMaxAngle)
  double targetMaxAngle = 130.0;
  // Once a tet meets the targets, the improvement still raises its smallest dihedral towards
  // this (never trading the targets for it): the bulk, not only the worst, gets better (the
  // 1st percentile reaches 30°). 0: only the targets.
  double bulkMinAngle = 31.0;
  int improvePasses = 20;
  // The improvement may add inner vertices (boundary and existing vertices are kept either way).
  bool insertVertices = true;
};

struct TetSmoothResult {
  TetMesh mesh;
  Metrics metrics;
};

// Throws InputError when the mesh has inverted tets or faces shared by more than two tets.
TetSmoothResult smoothTets(const TetMesh& input, const TetSmoothOptions& options, const Progress& progress);

// Chen's ODT position for an inner vertex x0 with the given star (tets containing x0, any
// orientation). Exposed for tests.
Vec3 odtInnerPosition(const std::vector<Vec3>& points, const std::vector<Tet>& star, std::int32_t vertex);

}  // namespace bimesh
