#pragma once
// Surface remeshing of noisy surfaces (BIMoS section 2.2, and beyond it): signed distance on a
// cubic grid, snapped marching cubes, angle-safe normal-based smoothing, then isotropic
// remeshing and an angle repair pass on the smoothed surface. The result is closed, manifold and
// oriented outward whatever the input's defects (self-intersections, small holes, flipped or
// duplicated triangles).

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/stage/Metrics.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bimesh {

struct RemeshOptions {
  int resolution = 128;     // cells along the longest side of the bounding box; 0: automatic, from
                            // the input's thinnest walls and gaps (128 to 512)
  double cellSize = 0;      // absolute cell size; overrides resolution when > 0
  double delta = 0.2;       // snap cut points closer than delta * cell to a node
  int smoothingIterations = 10;
  bool improve = true;      // isotropic remeshing and angle repair after the paper's pipeline
  double minAngle = 25.0;   // bounds the repair aims at (degrees)
  double maxAngle = 120.0;
  double targetEdge = 0;    // of the isotropic remeshing; 0: the cell size
  bool keepLargestOnly = false;
  bool measure = true;      // Hausdorff distance and volume against the input in the metrics
};

struct RemeshResult {
  SurfaceMesh mesh;
  Metrics metrics;
  std::vector<std::string> log;
};

// What resolution = 0 chooses: 1.5 cells across the input's thinnest wall or gap between facing
// sheets (rays along the triangle normals), 128 to 512 cells. `thinnest` gets that distance
// when it is within reach of the 128-cell grid (infinity otherwise).
int automaticResolution(const SurfaceMesh& input, double* thinnest = nullptr);

// The input's farthest distance from the result where a grid of `cell` can hold the input:
// over samples of the input (`samples` spread by area, then every vertex) that have a ball one
// cell across on each side, inside and outside the winding number's solid, each touching the
// sample and clear of the input. Sheets and gaps thinner than a cell, and flaps with the same
// side both ways (inside the solid, or doubled), are left out: `unresolvedBeyondCell` counts
// those farther than a cell from the result.
struct ResolvedDistance {
  double inputToOutput = 0;
  std::size_t unresolvedBeyondCell = 0;
};
ResolvedDistance inputToOutputWhereResolved(const TriangleArrays& input, const TriangleArrays& output, double cell,
                                            std::size_t samples, std::uint64_t seed = 0);

// Throws InputError for an empty input and StageFailure when no surface results (everything
// thinner than a cell, for instance).
RemeshResult remeshSurface(const SurfaceMesh& input, const RemeshOptions& options, const Progress& progress);

}  // namespace bimesh
