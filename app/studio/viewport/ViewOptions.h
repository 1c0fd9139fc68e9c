#pragma once
// How the viewport draws models: display mode, shading, cross-section, slices of images.

#include <bimesh/core/Geometry.h>

#include <array>

namespace bimesh::studio {

enum class DisplayMode { Points, Edges, Faces, FacesAndEdges };
enum class Shading { Flat, Smooth };

// Keeps the half-space normal . p >= offset.
struct ClipPlane {
  bool enabled = false;
  Vec3 normal = Vec3::UnitX();
  double offset = 0.0;
  // Tet meshes show the whole tets on the kept side as solid cells instead of a hollow cut.
  bool cells = true;
  bool operator==(const ClipPlane& o) const {
    return enabled == o.enabled && normal == o.normal && offset == o.offset && cells == o.cells;
  }
  bool keeps(const Vec3& p) const { return normal.dot(p) >= offset; }
};

// The three orthogonal slices an image is shown by: a voxel index per axis (-1: the middle).
struct ImageSlices {
  std::array<int, 3> index{-1, -1, -1};
  bool visible = true;
  bool operator==(const ImageSlices&) const = default;
};

}  // namespace bimesh::studio
