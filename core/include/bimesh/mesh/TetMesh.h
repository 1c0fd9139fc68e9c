#pragma once
// A compact tetrahedral mesh: points, tets with region ids, and marked boundary/interface faces.
// Sized for millions of elements: 16 bytes per tet plus 4 for its region, 24 per point.

#include <bimesh/core/Geometry.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bimesh {

using Tet = std::array<std::int32_t, 4>;
using TetFace = std::array<std::int32_t, 3>;

// Conventional boundary markers (a FEM solver picks its boundary conditions by them).
enum BoundaryMarker : std::int32_t {
  kMarkerStructureSurface = 1,  // the surface of the meshed structure
  kMarkerOuterBoundary = 2,     // the outer bounding box or sphere of an exterior domain
};

// Conventional region ids.
enum RegionId : std::int32_t {
  kRegionInside = 1,   // inside the structure
  kRegionOutside = 2,  // between the structure and the outer boundary
};

struct TetMesh {
  std::vector<Vec3> points;
  // Positively oriented: (b - a) x (c - a) . (d - a) > 0.
  std::vector<Tet> tets;
  // One id per tet, or empty when the mesh has a single region (treated as kRegionInside).
  std::vector<std::int32_t> regions;
  // Boundary and interface faces with one marker each. Boundary faces are oriented outward of
  // their tet; interface faces outward of the lower region id.
  std::vector<TetFace> faces;
  std::vector<std::int32_t> faceMarkers;

  std::size_t pointCount() const { return points.size(); }
  std::size_t tetCount() const { return tets.size(); }
  std::int32_t region(std::size_t tet) const { return regions.empty() ? kRegionInside : regions[tet]; }
  BoundingBox bounds() const;

  // Signed volume of tet t (positive for the stored orientation convention).
  double signedVolume(std::size_t t) const;
};

// Local vertex indices of the face opposite vertex i of a tet, oriented outward for a
// positively oriented tet.
inline constexpr int kTetFaceVertices[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// For each tet and each local face i (opposite vertex i): the tet on the other side, or -1 on
// the boundary. Faces held by three or more tets are counted in *overShared (and linked to one
// of the others arbitrarily). Memory: the vertex-to-tet incidence (4 ints per tet).
std::vector<std::array<std::int32_t, 4>> tetNeighbors(const TetMesh& mesh,
                                                      std::size_t* overShared = nullptr);

// Faces that belong to exactly one tet, oriented outward.
std::vector<TetFace> boundaryFaces(const TetMesh& mesh);
// Faces shared by tets of two different regions, oriented outward of the lower region id.
std::vector<TetFace> interfaceFaces(const TetMesh& mesh);

// For every tet face: how many tets hold it. Returns the number of faces held by more than two
// tets (a non-conforming mesh) and fills boundary/interior counts.
struct FaceSharing {
  std::size_t boundary = 0;          // held by one tet
  std::size_t interior = 0;          // held by two tets
  std::size_t overShared = 0;        // held by three or more: the mesh is broken
};
FaceSharing countFaceSharing(const TetMesh& mesh);

// Makes faces/faceMarkers hold the boundary faces (marker `marker`) when the mesh has none.
void ensureBoundaryFaces(TetMesh& mesh, std::int32_t marker = kMarkerStructureSurface);

// Flips every tet when most are negatively oriented (files from tools with the other
// convention). Returns true when it flipped.
bool orientPositively(TetMesh& mesh);

// Throws InputError (with `what` in the message) when indices are out of range, coordinates are
// not finite, or region/marker arrays have the wrong size.
void validateTetMesh(const TetMesh& mesh, const std::string& what);

}  // namespace bimesh
