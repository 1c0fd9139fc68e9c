#pragma once
// The body-centred cubic lattice on a balanced octree (BIMoS section 2.3.1): tetrahedra across
// every face shared by two leaves. Between leaves of one size, each face edge gives the tet of the
// two cell centres and the edge (or two, through the edge's midpoint when a finer leaf has a node
// there); between a leaf and its coarser neighbour, the small face is split into two triangles
// and each triangle gives one tet with each centre. The result is conforming: every interior face
// belongs to exactly two tets.

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/TetMesh.h>
#include <bimesh/tet/Octree.h>

#include <cstdint>
#include <vector>

namespace bimesh {

struct BccLattice {
  std::vector<Vec3> points;
  std::vector<Tet> tets;               // positively oriented
  std::vector<std::uint64_t> keys;     // integer position of each point (for stable ids)
  std::vector<char> onBoundary;        // point lies on the root cube's boundary
  double finestCell = 0;
};

// With boundaryFaces, the leaf faces on the root cube are tiled too (fans from the face centres),
// so that the lattice fills the whole cube; without, it stops at the last cell centres.
BccLattice buildBccLattice(const Octree& octree, bool boundaryFaces, const Progress* progress = nullptr);

}  // namespace bimesh
