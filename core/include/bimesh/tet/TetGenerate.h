#pragma once
// Quality-guaranteed tetrahedral meshes of the inside of a closed surface, of its outside up to
// a bounding box or sphere, or of both at once (BIMoS section 2.3): an adaptive octree, the BCC
// lattice on it, signed distances at the lattice nodes, marching tetrahedra with snapping and the
// lambda rule, and a restricted smoothing of the surface vertices that never lowers the smallest
// dihedral angle of the tets it touches.

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/mesh/TetMesh.h>
#include <bimesh/stage/Metrics.h>

#include <string>
#include <vector>

namespace bimesh {

struct TetGenerateOptions {
  enum class Domain { Inside, Outside, Both };
  enum class Outer { Box, Sphere };
  Domain domain = Domain::Inside;
  Outer outer = Outer::Box;
  double outerScale = 2.0;   // size of the outer box or sphere against the structure's
  int maxDepth = 0;          // 0: from the surface (finest cell near its typical edge), 5 to 8
  double curvatureAngle = 20.0;
  double delta = 0.2;        // snapping, as a share of the edge
  int smoothingIterations = 5;
  // Bounds the last pass aims at: vertices of tets outside them move to better places.
  double minDihedral = 10.0, maxDihedral = 155.0;
  bool measure = true;       // Hausdorff distance and volume against the input in the metrics
};

struct TetGenerateResult {
  TetMesh mesh;
  Metrics metrics;
  std::vector<std::string> log;
};

TetGenerateResult generateTets(const SurfaceMesh& surface, const TetGenerateOptions& options, const Progress& progress);

}  // namespace bimesh
