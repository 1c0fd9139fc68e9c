#pragma once
// What the surface editing tools share: border loops, connected parts, face masks, and patches —
// pieces of a surface worked on by themselves (their border fixed) and put back in place.

#include <bimesh/mesh/SurfaceMesh.h>

#include <cstdint>
#include <string>
#include <vector>

namespace bimesh {

// The loops of border halfedges (halfedges without a face), each in order along the border.
// The mesh's faces lie to the left of each loop's halfedges, the hole to the right.
std::vector<std::vector<SurfaceMesh::HalfedgeHandle>> boundaryLoops(const SurfaceMesh& mesh);

// Parts connected through shared vertices: a label per face index (deleted faces -1) and the count.
struct FaceParts {
  std::vector<std::int32_t> label;
  std::int32_t count = 0;
};
FaceParts connectedParts(const SurfaceMesh& mesh);

// The mesh as stored (consistently oriented, non-manifold spots kept apart) without the records
// of how the file differed (kSplitFromProperty, kFlippedProperty): saving it writes what the
// halfedge mesh holds. Deleted elements are dropped.
SurfaceMesh withoutInputRecords(const SurfaceMesh& mesh);

// A log line saying what saving `mesh` without its input records changes, or "" when nothing.
std::string inputRecordsNote(const SurfaceMesh& mesh);

// The faces of `mask` grown by `rings` rings of neighbouring faces (sharing a vertex).
std::vector<char> growFaceMask(const SurfaceMesh& mesh, std::vector<char> mask, int rings);

// A piece of a surface as a mesh of its own. Each vertex remembers the surface vertex it was
// copied from in kOriginProperty (int: surface vertex index + 1; 0, the value OpenMesh gives
// vertices added later, for new vertices), so a patch whose border is left alone can replace
// the faces it was cut from.
inline constexpr const char* kOriginProperty = "v:bimesh_origin";
SurfaceMesh extractPatch(const SurfaceMesh& mesh, const std::vector<char>& faceMask);

// The faces of `mesh` minus `removed`, plus the faces of every patch (vertices with an origin
// become that surface vertex, where the surface has it: a patch vertex that moves must have its
// origin cleared; the others new vertices), as a new mesh without input records;
// vertices left without faces are dropped. Where the result would not be a manifold, the
// vertices in the way are kept apart; `splitVertices` counts them (0 when every patch fits).
SurfaceMesh replaceFaces(const SurfaceMesh& mesh, const std::vector<char>& removed,
                         const std::vector<const SurfaceMesh*>& patches, std::size_t* splitVertices = nullptr);

// Edges inside a patch between two vertices that the surface already joins by an edge with a
// face not in `removed`: putting the patch back would give that edge three faces. Splits each
// such edge at its middle; returns how many.
std::size_t splitEdgesJoinedOutside(SurfaceMesh& patch, const SurfaceMesh& surface, const std::vector<char>& removed);

}  // namespace bimesh
