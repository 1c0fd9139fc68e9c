#pragma once
// The triangles the viewport draws for one piece of data, with what each triangle shows: a
// surface's faces; a tet mesh's boundary, or with a cross-section the boundary of the tets on
// the kept side (solid cells); the elements picked in a histogram. Plain C++ so it runs in
// worker threads and in tests.

#include "viewport/ViewOptions.h"

#include <bimesh/core/Data.h>
#include <bimesh/mesh/TetMesh.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace bimesh::studio {

struct QualityReport;

struct DisplayTriangles {
  std::vector<std::array<float, 3>> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::int32_t> elements;  // per triangle: the face or tet it belongs to
  std::vector<std::uint8_t> interior;  // per triangle: 1 for a tet face exposed by the cut
  std::vector<float> values;           // per triangle: a quality value, when asked for
};

using TetAdjacency = std::vector<std::array<std::int32_t, 4>>;

DisplayTriangles surfaceTriangles(const SurfaceMesh& mesh, const QualityReport* quality);
// `neighbors` from tetNeighbors(); with an enabled clip plane in cells mode, the tets whose
// centroid is kept are drawn as cells.
DisplayTriangles tetTriangles(const TetMesh& mesh, const TetAdjacency& neighbors, const ClipPlane& clip,
                              const QualityReport* quality);
// The faces of the listed elements: triangles of a surface, or all four faces of tets.
DisplayTriangles elementTriangles(const Data& data, const std::vector<std::int32_t>& elements);

// Points to draw as dots (molecules' atoms, or nothing).
std::vector<std::array<float, 3>> dataPoints(const Data& data);

}  // namespace bimesh::studio
