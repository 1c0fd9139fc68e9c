#pragma once
// OpenMesh's garbage collection, compiled with our flags. Debian's libOpenMeshCore is built with
// assertions: their type check of every property access builds strings, which makes its copy
// twice as slow. Containers of our own (deques) give an instantiation of our own, so the
// library's copy is not linked in its place.

#include <bimesh/mesh/SurfaceMesh.h>

#include <deque>

namespace bimesh {

// Removes the deleted elements (renumbering the rest, as OpenMesh does); nothing to do, and no
// cost of a full pass, when none is deleted.
inline void collectGarbage(SurfaceMesh& mesh) {
  auto anyDeleted = [&](auto range) {
    for (auto x : range)
      if (mesh.status(x).deleted()) return true;
    return false;
  };
  if (!anyDeleted(mesh.all_vertices()) && !anyDeleted(mesh.all_faces()) && !anyDeleted(mesh.all_edges())) return;
  std::deque<SurfaceMesh::VertexHandle*> vertices;
  std::deque<SurfaceMesh::HalfedgeHandle*> halfedges;
  std::deque<SurfaceMesh::FaceHandle*> faces;
  mesh.garbage_collection(vertices, halfedges, faces, true, true, true);
}

}  // namespace bimesh
