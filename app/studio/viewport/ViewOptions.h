#pragma once
// How the viewport draws models: display mode, shading, cross-section.

#include <bimesh/core/Geometry.h>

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

}  // namespace bimesh::studio
