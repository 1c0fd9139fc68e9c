#pragma once
// Face selections of a surface: combining picks with the current selection, growing,
// shrinking and inverting. Faces are the surface's face indices.

#include <bimesh/core/Data.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <cstdint>
#include <vector>

namespace bimesh::studio {

enum class SelectMode { Replace, Add, Remove };

// Sorted, without duplicates or deleted/out-of-range faces.
FaceSelection normalizedSelection(const SurfaceMesh& mesh, std::vector<std::int32_t> faces);
FaceSelection combineSelection(const SurfaceMesh& mesh, const FaceSelection& current,
                               const std::vector<std::int32_t>& picked, SelectMode mode);
// Adds every face that shares a vertex with a selected face.
FaceSelection growSelection(const SurfaceMesh& mesh, const FaceSelection& selection);
// Drops every selected face that shares a vertex with an unselected face.
FaceSelection shrinkSelection(const SurfaceMesh& mesh, const FaceSelection& selection);
FaceSelection invertSelection(const SurfaceMesh& mesh, const FaceSelection& selection);

}  // namespace bimesh::studio
