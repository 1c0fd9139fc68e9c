#pragma once
// Meshes of the solvent accessible surface along its creases. The surface is a union of
// spheres, creased where two meet. A triangle edge from one sphere to another cuts across the
// valley between them, and the area lost grows with the edge length (a first-order error, about
// 2 % of a protein's area at 0.5 Å edges). Such edges are split where the two spheres meet, then
// vertices are relaxed with each one kept on its own patch: on its sphere, on its crease, or
// fixed where three spheres meet. Then the surface is remeshed to the edge length with the
// creases as features (each vertex kept on its patch), and triangles outside the angle bounds
// are repaired by flips, collapses and moves within the patches. No step may make the surface
// cut through itself, and triangles that already do (from the projection) are untangled first.

#include "molecule/SphereUnion.h"

#include <bimesh/mesh/SurfaceMesh.h>

namespace bimesh::molecule {

struct CreaseReport {
  std::size_t splits = 0;     // edges split at a crease, or whose end moved onto it
  std::size_t collapses = 0;  // vertices merged into a crease vertex next to them
  std::size_t moves = 0;      // relaxation moves taken
  std::size_t flips = 0;      // flat triangles along a crease flipped away
  // The remeshing with the creases as features, after them:
  std::size_t remeshSplits = 0, remeshCollapses = 0, remeshFlips = 0, remeshMoves = 0;
  std::size_t repairs = 0;  // operations of its repair passes on triangles outside the bounds
};

// The mesh's vertices must lie on `surface` (projected); `h` is the mesh's edge length.
CreaseReport followCreases(SurfaceMesh& mesh, const SphereUnion& surface, double h);

}  // namespace bimesh::molecule
