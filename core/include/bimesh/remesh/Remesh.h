#pragma once
// Surface remeshing of noisy surfaces (BIMoS section 2.2, and beyond it): signed distance on a
// cubic grid, snapped marching cubes, angle-safe normal-based smoothing, then isotropic
// remeshing and an angle repair pass on the smoothed surface. The result is closed, manifold and
// oriented outward whatever the input's defects (self-intersections, small holes, flipped or
// duplicated triangles).

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/stage/Metrics.h>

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

// Throws InputError for an empty input and StageFailure when no surface results (everything
// thinner than a cell, for instance).
RemeshResult remeshSurface(const SurfaceMesh& input, const RemeshOptions& options, const Progress& progress);

}  // namespace bimesh
