#pragma once
// The one surface type of bimesh: an OpenMesh halfedge triangle mesh in double precision.

#include <bimesh/core/Geometry.h>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace bimesh {

struct SurfaceTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};

using Triangle = std::array<std::int32_t, 3>;

// Plain arrays of a surface: what files hold and what quality measures read.
struct TriangleArrays {
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
};

class SurfaceMesh : public OpenMesh::TriMesh_ArrayKernelT<SurfaceTraits> {
public:
  using Base = OpenMesh::TriMesh_ArrayKernelT<SurfaceTraits>;
  using Base::Base;

  // A halfedge mesh must be a consistently oriented 2-manifold; real files often are not. When
  // a file's surface is built, two properties record how it differs from the file, so that
  // measurements and saving can reproduce the file exactly (toArrays with asInput):
  // for a vertex duplicated because its fan was not a manifold disc, the vertex it was copied
  // from (int, -1 for the others)...
  static constexpr const char* kSplitFromProperty = "v:bimesh_split_from";
  // ...and for a face stored reversed to agree with its neighbours, true (bool).
  static constexpr const char* kFlippedProperty = "f:bimesh_flipped";

  static Vec3 toVec(const Point& p) { return Vec3(p[0], p[1], p[2]); }
  static Point toPoint(const Vec3& v) { return Point(v.x(), v.y(), v.z()); }
  Vec3 position(VertexHandle v) const { return toVec(point(v)); }
  Vec3 unitNormal(FaceHandle f) const;  // from the positions (not a stored normal property)

  BoundingBox bounds() const;
};

struct SurfaceBuildReport {
  std::size_t flippedFaces = 0;        // stored reversed to agree with their neighbours
  std::size_t duplicatedVertices = 0;  // copies made to hold non-manifold configurations
  std::size_t droppedDegenerate = 0;   // faces with a repeated vertex index
  std::size_t unreferencedVertices = 0;
};

// Builds a halfedge mesh from triangles. Each connected part is oriented consistently first,
// keeping the orientation most of its faces have (faces stored reversed are remembered in
// kFlippedProperty). Every triangle is kept: where a face cannot be added because an edge or
// vertex would become non-manifold (or it repeats an earlier face), the vertices in the way are
// duplicated (and remembered in kSplitFromProperty) instead of dropping the face. Only
// triangles with a repeated vertex index cannot be represented; they are counted. Throws
// InputError when an index is out of range.
SurfaceMesh buildSurfaceMesh(const TriangleArrays& arrays, SurfaceBuildReport* report = nullptr);
// The same into an empty mesh, e.g. one already on the heap: OpenMesh meshes cannot be moved,
// only copied, which for millions of faces costs a noticeable share of the build.
void buildSurfaceMesh(const TriangleArrays& arrays, SurfaceMesh& into, SurfaceBuildReport* report = nullptr);

// For triangles known to form closed, consistently oriented manifolds (an iso-surface): builds
// the halfedge mesh in linear time with few temporaries (12 bytes per corner and 4 per vertex,
// and only 4 per corner once the mesh is allocated), the same mesh buildSurfaceMesh builds from them, element for element.
// `point(v)` gives vertex v's position. Returns false, with the mesh untouched, when they are not
// such a surface: a side not matched by exactly one side running the other way, a vertex whose
// triangles are not one fan, a vertex no triangle uses. On success, `components` (when given)
// receives the number of connected parts.
bool buildClosedManifold(const std::vector<Triangle>& triangles, std::size_t vertexCount,
                         const std::function<Vec3(std::size_t)>& point, SurfaceMesh& into, std::size_t* components = nullptr);

// Points and triangles of the mesh (deleted elements skipped, indices compacted). With asInput,
// the differences recorded by buildSurfaceMesh are undone (split vertices welded, flipped faces
// reversed back), so the arrays are what the file held; without, they are the halfedge mesh as
// stored: consistently oriented where the input allowed it.
TriangleArrays toArrays(const SurfaceMesh& mesh, bool asInput = true);

}  // namespace bimesh
