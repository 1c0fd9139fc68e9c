#pragma once
// The structure's surface in a tet mesh cut by marching tets (BIMoS section 2.3.4): its faces and
// markers, and the work on its vertices after the cut. The paper's restricted normal-based
// smoothing, then what makes the surface triangles good as well (angles near [25°, 120°], where
// the cut leaves many below 15°): moves of the surface vertices within the input surface to the
// best worst angle of their triangles, flips of surface edges at the snapped lattice nodes that
// carry too many triangles for any placement, and last the repair of tets outside the dihedral
// bounds. No step lets a tet turn over or leave [minDihedral, maxDihedral] (or get worse, if it
// was outside already), and surface vertices stay within maxOffset of the input.

#include <bimesh/core/Progress.h>
#include <bimesh/geometry/TriangleBvh.h>
#include <bimesh/mesh/TetMesh.h>

#include <cstddef>
#include <vector>

namespace bimesh::tet {

// Faces between a tet and nothing (boundary) or a tet of another region (interface), with their
// markers: kMarkerStructureSurface where all three vertices lie on the structure's surface, else
// kMarkerOuterBoundary.
void markFaces(TetMesh& mesh, const std::vector<char>& onStructure);

struct SurfaceOptions {
  int smoothingIterations = 5;       // normal-based smoothing sweeps
  double maxOffset = 0;              // how far a surface vertex may be from the input
  double minDihedral = 10, maxDihedral = 155;
};

struct SurfaceReport {
  std::size_t smoothingMoves = 0, angleMoves = 0, flips = 0, repairMoves = 0;
  std::size_t badBefore = 0, badAfter = 0;  // tets outside the dihedral bounds before and after the repair
};

// All of the above on a mesh with markFaces done; faces are marked again after flips.
SurfaceReport improveSurface(TetMesh& mesh, const std::vector<char>& onStructure, const TriangleBvh& input,
                             const SurfaceOptions& options, const Progress& progress);

}  // namespace bimesh::tet
