#pragma once
// Marching tetrahedra with snapping (BIMoS sections 2.3.2-2.3.4). Every lattice node carries a
// value (positive on the side to keep). A node with a cut point closer than delta * edge is set
// to zero; each tet is then kept, dropped, or cut into its positive (and, for two-sided domains,
// negative) polyhedron along all the +/-/0 stencils. The polyhedra are split into tets with the
// lambda rule on their quadrilateral faces (lambda1 < lambda2: diagonal p2-b, else p1-c), which
// both tets sharing a face evaluate alike, so the mesh stays conforming; a cone from one vertex
// is used where it exists, else from the polyhedron's centroid.

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/TetMesh.h>

#include <cstdint>
#include <vector>

namespace bimesh {

struct CutOptions {
  double delta = 0.2;
  bool keepNegative = false;     // keep the negative side too, as region `negativeRegion`
  std::int32_t positiveRegion = kRegionInside;
  std::int32_t negativeRegion = kRegionOutside;
};

struct CutReport {
  std::size_t snapped = 0;        // nodes set to zero
  std::size_t cutTets = 0;        // lattice tets cut by the surface
  std::size_t steinerPoints = 0;  // polyhedra that needed their centroid
  std::vector<char> surfaceVertex;  // per output point: on the cut surface (a cut point or zero node)
  std::vector<std::int32_t> inputPoint;  // per output point: the input point it is, or -1 (new)
};

// Cuts the tets (a lattice, or a mesh cut before) by the zero set of `values` (one per point,
// modified by the snapping). Returns tets with regions; faces and markers are left to the caller.
TetMesh cutTets(const std::vector<Vec3>& points, const std::vector<Tet>& tets, std::vector<double>& values,
                const CutOptions& options, CutReport* report = nullptr, const Progress* progress = nullptr);

}  // namespace bimesh
