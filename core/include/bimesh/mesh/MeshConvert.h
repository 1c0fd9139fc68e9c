#pragma once
// Conversions between the mesh types.

#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/mesh/TetMesh.h>

#include <optional>

namespace bimesh {

// The marked faces of a tet mesh (all, or those with `marker`) as a surface, with its own
// compact vertex numbering. A tet mesh without marked faces gives its boundary.
SurfaceMesh tetFacesAsSurface(const TetMesh& mesh, std::optional<std::int32_t> marker = std::nullopt);

// The boundary of the tets (faces held by one tet) as arrays over the tet mesh's points.
TriangleArrays tetBoundaryArrays(const TetMesh& mesh);

}  // namespace bimesh
