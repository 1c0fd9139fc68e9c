#pragma once
// Hole filling (after Liepa, "Filling holes in meshes", SGP 2003): each border loop is
// triangulated by the minimum-weight triangulation that minimises the largest dihedral angle,
// then the area; the patch is refined by centroid splits and Delaunay flips to the edge length
// around the hole and faired: its inner vertices solve L^3 x = 0 (minimum variation: the patch
// continues the surface's curvature), L^2 x = 0 (thin plate: its tangents) or L x = 0 (membrane)
// with the cotangent Laplacian and the surface around the hole as boundary condition. Then it is
// remeshed on its faired shape and its angles are repaired. A patch that would cross the surface
// (or itself) is tried again with a lower order, then flat, and left out when even that crosses.

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <cstddef>
#include <string>
#include <vector>

namespace bimesh {

enum class Fairing {
  Auto,              // minimum variation, or membrane where the surface meets the hole at a crease
  MinimumVariation,  // tri-Laplacian: curvature-continuous with the surface
  ThinPlate,         // bi-Laplacian: tangent-continuous with the surface
  Membrane,   // Laplacian: the least-area patch on its border
  None,       // the refined triangulation as it is
};

struct HoleFillOptions {
  std::size_t maxEdges = 1000;  // loops with more border edges stay open
  double maxDiameter = 0;       // loops whose bounding box diagonal is longer stay open (0: any)
  Fairing fairing = Fairing::Auto;
  bool refine = true;           // to the edge length around the hole; off: the triangulation only
  double minAngle = 25.0;       // bounds the angle repair of each patch aims at (degrees)
  double maxAngle = 120.0;
  double creaseAngle = 60.0;    // Auto: surface faces this much steeper than the patch make a crease
  bool avoidIntersections = true;
};

struct HoleReport {
  enum class Status {
    Filled,
    TooManyEdges,
    TooWide,
    NotSimple,       // the border passes twice through a vertex
    NonManifoldRim,  // the border runs through a non-manifold spot of the input
    NoTriangulation, // every triangulation would repeat an edge the surface has
    WouldIntersect,  // every patch tried crosses the surface (or itself)
  };
  Status status = Status::Filled;
  std::size_t edges = 0;
  double perimeter = 0, diameter = 0;
  Vec3 center = Vec3::Zero();
  std::size_t facesAdded = 0, verticesAdded = 0;
  double minAngle = 0;   // of the patch's triangles
  Fairing fairing = Fairing::None;  // what the patch got
};

const char* toString(HoleReport::Status status);
const char* toString(Fairing fairing);
// One line for logs: "hole 3 (42 edges, 1.2 across): filled with 96 faces, thin plate, min angle 31.2°".
std::string describe(const HoleReport& hole, std::size_t index);

struct HoleFillResult {
  SurfaceMesh mesh;
  std::vector<HoleReport> holes;  // in the order of the loops found
};

// Fills the holes of the surface as stored (without input records; see inputRecordsNote).
HoleFillResult fillHoles(const SurfaceMesh& mesh, const HoleFillOptions& options, const Progress& progress);

// Solves L^order x = 0 (cotangent Laplacian, order 1 to 3) for the points marked free, the others
// fixed. The triangles must hold the whole star of every free point and of its neighbours.
// Returns false (points unchanged) when the system cannot be solved.
bool fairPoints(std::vector<Vec3>& points, const std::vector<Triangle>& triangles, const std::vector<char>& free,
                int order);

}  // namespace bimesh
