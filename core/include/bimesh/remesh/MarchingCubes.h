#pragma once
// Marching cubes with snapping (BIMoS section 2.2).
//
// Nodes with f >= 0 are inside. The case table is generated from the cube faces: on each face the
// crossing points are joined so that inside corners are separated where a face is ambiguous, and
// the joined segments close into loops, one polygon each. Neighbouring cubes make the same choice
// on a shared face, so the surface has no cracks and is a closed, consistently oriented 2-manifold
// (normals point from inside to outside) whenever the grid border is outside.
//
// Snapping: a cut point closer than delta * spacing to a grid node sets that node to zero, so the
// surface passes through the node and the skinny triangles near it disappear. A snap is taken
// only if the surface in the eight cubes around the node keeps its topology (same Euler
// characteristic, no pinched vertex), so snapping never makes the output non-manifold.

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/remesh/ScalarGrid.h>

namespace bimesh {

struct SnapReport {
  std::size_t candidates = 0;  // nodes with a cut point within delta
  std::size_t snapped = 0;     // set to zero
  std::size_t refused = 0;     // left alone because snapping would change the local topology
  // (candidates that an earlier snap settled are neither snapped nor refused)
};

// Sets to zero every node that has a cut point on an incident grid edge within delta * spacing
// and can be snapped safely. Deterministic for any number of threads.
SnapReport snapToNodes(ScalarGrid& field, double delta, const Progress* progress = nullptr);

// After snapToNodes: moves the value of every node that still has a cut point within delta
// (its snap was refused) away from zero, sign kept, so that its cut points lie at least delta
// along their edges (and at most 1 - delta). The signs, and so the topology, do not change; the
// slivers of the close cuts go. Returns the number of nodes moved. Deterministic.
std::size_t spreadCloseCuts(ScalarGrid& field, double delta);

// Triangles of the surface f = 0 (inside: f >= 0), vertices welded: a cut point on a grid edge
// becomes one vertex shared by the cubes around the edge, and a zero node one vertex.
// Polygons are triangulated to maximise their smallest angle. Deterministic.
TriangleArrays marchingCubes(const ScalarGrid& field, const Progress* progress = nullptr);

}  // namespace bimesh
