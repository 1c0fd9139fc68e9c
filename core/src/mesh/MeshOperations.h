#pragma once
// OpenMesh operations compiled with our flags. Debian's libOpenMeshCore is built with
// assertions: its garbage collection checks the type of every property access by building
// strings (twice as slow), and its connectivity tests check every handle they touch.

#include <bimesh/mesh/SurfaceMesh.h>

#include <deque>

namespace bimesh {

// Removes the deleted elements, renumbering the rest as OpenMesh does; nothing to do, and no
// cost of a full pass, when none is deleted. Containers of our own (deques) give an
// instantiation of our own, so the library's copy is not linked in its place.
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

// OpenMesh's is_flip_ok: not a border edge, and the two far corners of its faces differ and are
// not joined by an edge already.
inline bool flipAllowed(const SurfaceMesh& mesh, SurfaceMesh::EdgeHandle e) {
  if (mesh.is_boundary(e)) return false;
  const SurfaceMesh::VertexHandle c = mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.halfedge_handle(e, 0)));
  const SurfaceMesh::VertexHandle d = mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.halfedge_handle(e, 1)));
  if (c == d) return false;
  for (SurfaceMesh::VertexHandle w : mesh.vv_range(c))
    if (w == d) return false;
  return true;
}

}  // namespace bimesh
