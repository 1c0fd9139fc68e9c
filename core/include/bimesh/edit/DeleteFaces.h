#pragma once
// Deleting faces: a selection, or faces chosen by rules (small parts, facing, outside a box).

#include <bimesh/core/Geometry.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace bimesh {

struct FaceDeletionRules {
  std::vector<char> selected;    // by face index; may be empty
  enum class Facing { Off, Towards, AwayFrom } facing = Facing::Off;
  Vec3 direction = Vec3::UnitZ();  // Towards: faces whose normal is within `angle` of it go;
  double angle = 30.0;             // AwayFrom: faces whose normal deviates by more go (degrees)
  std::optional<BoundingBox> keepBox;  // faces whose centre lies outside go
  // Applied last, to what the rules above leave: parts (connected through vertices) with fewer
  // faces, or less than this share of the total area (0..1), go.
  std::size_t minPartFaces = 0;
  double minPartArea = 0;
};

struct FaceDeletionReport {
  std::size_t selected = 0, facing = 0, outsideBox = 0;
  std::size_t smallParts = 0, smallPartFaces = 0;
  std::size_t deletedFaces = 0;
  std::size_t removedVertices = 0;  // left without faces
  std::size_t splitVertices = 0;    // where the remaining faces touched only at a vertex
};

// The surface without the faces the rules choose. Vertices left without faces go; a vertex where
// the remaining faces meet only at a point is split, so a manifold stays a manifold. The input's
// records of how the file differed (kSplitFromProperty, kFlippedProperty) are kept for the
// remaining faces, so saving still writes the file's orientation and vertex sharing.
SurfaceMesh deleteFaces(const SurfaceMesh& mesh, const FaceDeletionRules& rules, FaceDeletionReport* report = nullptr);

}  // namespace bimesh
