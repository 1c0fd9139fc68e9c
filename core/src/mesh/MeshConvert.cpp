#include <bimesh/mesh/MeshConvert.h>

namespace bimesh {

SurfaceMesh tetFacesAsSurface(const TetMesh& mesh, std::optional<std::int32_t> marker) {
  const std::vector<TetFace> boundary = mesh.faces.empty() ? boundaryFaces(mesh) : std::vector<TetFace>{};
  const std::vector<TetFace>& faces = mesh.faces.empty() ? boundary : mesh.faces;
  TriangleArrays arrays;
  std::vector<std::int32_t> index(mesh.points.size(), -1);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (marker && !mesh.faces.empty() && mesh.faceMarkers[f] != *marker) continue;
    Triangle t;
    for (int k = 0; k < 3; ++k) {
      std::int32_t& i = index[faces[f][k]];
      if (i < 0) {
        i = std::int32_t(arrays.points.size());
        arrays.points.push_back(mesh.points[faces[f][k]]);
      }
      t[k] = i;
    }
    arrays.triangles.push_back(t);
  }
  return buildSurfaceMesh(arrays);
}

TriangleArrays tetBoundaryArrays(const TetMesh& mesh) {
  TriangleArrays out;
  out.points = mesh.points;
  out.triangles = boundaryFaces(mesh);
  return out;
}

}  // namespace bimesh
