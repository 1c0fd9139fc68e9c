#include <bimesh/edit/SurfaceEditing.h>

#include "util/UnionFind.h"

namespace bimesh {

using VH = SurfaceMesh::VertexHandle;
using FH = SurfaceMesh::FaceHandle;
using HH = SurfaceMesh::HalfedgeHandle;

std::vector<std::vector<HH>> boundaryLoops(const SurfaceMesh& mesh) {
  std::vector<std::vector<HH>> loops;
  std::vector<char> seen(mesh.n_halfedges(), 0);
  for (HH start : mesh.halfedges()) {
    if (seen[start.idx()] || !mesh.is_boundary(start) || mesh.status(mesh.edge_handle(start)).deleted()) continue;
    std::vector<HH> loop;
    HH h = start;
    do {
      seen[h.idx()] = 1;
      loop.push_back(h);
      h = mesh.next_halfedge_handle(h);
    } while (h != start && !seen[h.idx()] && loop.size() <= mesh.n_halfedges());
    loops.push_back(std::move(loop));
  }
  return loops;
}

FaceParts connectedParts(const SurfaceMesh& mesh) {
  util::UnionFind sets(mesh.n_vertices());
  for (FH f : mesh.faces()) {
    auto it = mesh.cfv_begin(f);
    const std::uint32_t a = std::uint32_t(it->idx());
    sets.unite(a, std::uint32_t((++it)->idx()));
    sets.unite(a, std::uint32_t((++it)->idx()));
  }
  FaceParts parts;
  parts.label.assign(mesh.n_faces(), -1);
  std::vector<std::int32_t> labelOfRoot(mesh.n_vertices(), -1);
  for (FH f : mesh.faces()) {
    std::int32_t& l = labelOfRoot[sets.find(std::uint32_t(mesh.cfv_begin(f)->idx()))];
    if (l < 0) l = parts.count++;
    parts.label[f.idx()] = l;
  }
  return parts;
}

SurfaceMesh withoutInputRecords(const SurfaceMesh& mesh) { return buildSurfaceMesh(toArrays(mesh, false)); }

std::string inputRecordsNote(const SurfaceMesh& mesh) {
  OpenMesh::VPropHandleT<int> splitFrom;
  OpenMesh::FPropHandleT<bool> flipped;
  std::size_t split = 0, reversed = 0;
  if (mesh.get_property_handle(splitFrom, SurfaceMesh::kSplitFromProperty))
    for (VH v : mesh.vertices()) split += mesh.property(splitFrom, v) >= 0;
  if (mesh.get_property_handle(flipped, SurfaceMesh::kFlippedProperty))
    for (FH f : mesh.faces()) reversed += mesh.property(flipped, f);
  std::string note;
  if (split)
    note = std::to_string(split) + " vertex copies that held the input's non-manifold spots stay separate vertices";
  if (reversed)
    note += (note.empty() ? "" : "; ") + std::to_string(reversed) +
            " faces the input had against their neighbours' orientation are written consistently";
  return note.empty() ? note : note + " (surface.repair and surface.orient do this deliberately)";
}

std::vector<char> growFaceMask(const SurfaceMesh& mesh, std::vector<char> mask, int rings) {
  mask.resize(mesh.n_faces(), 0);
  for (int r = 0; r < rings; ++r) {
    std::vector<char> next = mask;
    for (FH f : mesh.faces()) {
      if (!mask[f.idx()]) continue;
      for (VH v : mesh.fv_range(f))
        for (FH g : mesh.vf_range(v)) next[g.idx()] = 1;
    }
    mask.swap(next);
  }
  return mask;
}

SurfaceMesh extractPatch(const SurfaceMesh& mesh, const std::vector<char>& faceMask) {
  TriangleArrays arrays;
  std::vector<std::int32_t> copy(mesh.n_vertices(), -1), originOf;
  for (FH f : mesh.faces()) {
    if (std::size_t(f.idx()) >= faceMask.size() || !faceMask[f.idx()]) continue;
    Triangle t;
    int k = 0;
    for (VH v : mesh.fv_range(f)) {
      if (copy[v.idx()] < 0) {
        copy[v.idx()] = std::int32_t(arrays.points.size());
        arrays.points.push_back(mesh.position(v));
        originOf.push_back(v.idx());
      }
      t[k++] = copy[v.idx()];
    }
    arrays.triangles.push_back(t);
  }
  // Built from arrays: a piece may touch itself at a vertex, which the builder keeps apart.
  SurfaceMesh patch = buildSurfaceMesh(arrays);
  OpenMesh::VPropHandleT<int> splitFrom, origin;
  const bool split = patch.get_property_handle(splitFrom, SurfaceMesh::kSplitFromProperty);
  patch.add_property(origin, kOriginProperty);
  for (VH v : patch.vertices()) {
    int source = v.idx();
    while (split && std::size_t(source) >= originOf.size()) source = patch.property(splitFrom, VH(source));
    patch.property(origin, v) = originOf[source] + 1;
  }
  if (split) patch.remove_property(splitFrom);
  OpenMesh::FPropHandleT<bool> flipped;
  if (patch.get_property_handle(flipped, SurfaceMesh::kFlippedProperty)) patch.remove_property(flipped);
  return patch;
}

SurfaceMesh replaceFaces(const SurfaceMesh& mesh, const std::vector<char>& removed,
                         const std::vector<const SurfaceMesh*>& patches, std::size_t* splitVertices) {
  TriangleArrays arrays;
  arrays.points.reserve(mesh.n_vertices());
  for (std::size_t i = 0; i < mesh.n_vertices(); ++i)  // by handle index, compacted below
    arrays.points.push_back(mesh.position(VH(int(i))));
  for (FH f : mesh.faces()) {
    if (std::size_t(f.idx()) < removed.size() && removed[f.idx()]) continue;
    Triangle t;
    int k = 0;
    for (VH v : mesh.fv_range(f)) t[k++] = v.idx();
    arrays.triangles.push_back(t);
  }
  for (const SurfaceMesh* patch : patches) {
    OpenMesh::VPropHandleT<int> origin;
    const bool hasOrigin = patch->get_property_handle(origin, kOriginProperty);
    std::vector<std::int32_t> index(patch->n_vertices(), -1);
    for (VH v : patch->vertices()) {
      const int o = hasOrigin ? patch->property(origin, v) - 1 : -1;
      if (o >= 0 && std::size_t(o) < mesh.n_vertices()) {
        index[v.idx()] = o;
      } else {
        index[v.idx()] = std::int32_t(arrays.points.size());
        arrays.points.push_back(patch->position(v));
      }
    }
    for (FH f : patch->faces()) {
      Triangle t;
      int k = 0;
      for (VH v : patch->fv_range(f)) t[k++] = index[v.idx()];
      arrays.triangles.push_back(t);
    }
  }
  // Drop vertices without faces (and the deleted ones), keeping the order of the others.
  std::vector<std::int32_t> compact(arrays.points.size(), -1);
  for (const Triangle& t : arrays.triangles)
    for (std::int32_t v : t) compact[v] = 0;
  TriangleArrays out;
  for (std::size_t i = 0; i < arrays.points.size(); ++i) {
    if (compact[i] < 0) continue;
    compact[i] = std::int32_t(out.points.size());
    out.points.push_back(arrays.points[i]);
  }
  out.triangles.reserve(arrays.triangles.size());
  for (const Triangle& t : arrays.triangles) out.triangles.push_back({compact[t[0]], compact[t[1]], compact[t[2]]});
  SurfaceBuildReport report;
  SurfaceMesh result = buildSurfaceMesh(out, &report);
  if (splitVertices) *splitVertices = report.duplicatedVertices;
  if (report.duplicatedVertices || report.flippedFaces) return withoutInputRecords(result);
  return result;
}

std::size_t splitEdgesJoinedOutside(SurfaceMesh& patch, const SurfaceMesh& surface, const std::vector<char>& removed) {
  OpenMesh::VPropHandleT<int> origin;
  if (!patch.get_property_handle(origin, kOriginProperty)) return 0;
  auto keptFace = [&](HH h) {
    const FH f = surface.face_handle(h);
    return f.is_valid() && !(std::size_t(f.idx()) < removed.size() && removed[f.idx()]);
  };
  std::vector<SurfaceMesh::EdgeHandle> conflicts;
  for (auto e : patch.edges()) {
    if (patch.is_boundary(e)) continue;
    const HH h = patch.halfedge_handle(e, 0);
    const int a = patch.property(origin, patch.from_vertex_handle(h)) - 1;
    const int b = patch.property(origin, patch.to_vertex_handle(h)) - 1;
    if (a < 0 || b < 0) continue;
    const HH outside = surface.find_halfedge(surface.vertex_handle(a), surface.vertex_handle(b));
    if (outside.is_valid() && (keptFace(outside) || keptFace(surface.opposite_halfedge_handle(outside))))
      conflicts.push_back(e);
  }
  for (auto e : conflicts) {
    const HH h = patch.halfedge_handle(e, 0);
    const auto mid = 0.5 * (patch.point(patch.from_vertex_handle(h)) + patch.point(patch.to_vertex_handle(h)));
    patch.split_edge(e, patch.add_vertex(mid));
  }
  return conflicts.size();
}

}  // namespace bimesh
