#pragma once
// Refining and coarsening surfaces: isotropic remeshing to a target edge length (projected onto
// the input), Loop subdivision, and quality-constrained decimation with OpenMesh's Decimater
// (quadric error, normal deviation, aspect ratio, a Hausdorff bound and a minimum angle).
//
// On a face region only that region changes: the faces around stay exactly as they were, the
// region's border vertices and edges stay, and the triangles grade from the border's size into
// the new one (isotropic: the sizing blends from the border's edge length to the target over
// about two of the longer; Loop: the region is subdivided with its border kept, then graded the
// same way on the subdivided surface; decimation: a collapse may make no edge longer than the
// nearest border edge plus half its distance from the border). The reworked region stays on the
// input surface (Loop: on the subdivided one) and is angle-repaired to the same bounds as a whole
// surface (Loop too; a selected face alone at a border vertex, split, halves its angle there),
// never gets an edge the rest already has, and is checked not to cross itself or the faces
// around it (StageFailure when it would).

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <cstddef>
#include <string>
#include <vector>

namespace bimesh {

struct RefineOptions {
  enum class Method { Isotropic, Loop } method = Method::Isotropic;
  double targetEdge = 0;  // Isotropic: absolute length (> 0)
  int iterations = 6;     // Isotropic: remeshing rounds
  int levels = 1;         // Loop: subdivision steps (each one quadruples the faces)
  double minAngle = 30.0, maxAngle = 120.0;  // angle repair after remeshing (minAngle 0: none)
  double featureAngle = 180.0;  // edges sharper than this are kept as creases
  std::vector<char> region;     // faces to work on, by index; empty: all
};

struct CoarsenOptions {
  enum class Method { Decimate, Isotropic } method = Method::Decimate;
  std::size_t targetFaces = 0;  // 0: Decimate as far as the bounds allow; Isotropic uses targetEdge
  double targetEdge = 0;        // Isotropic, when targetFaces is 0
  double maxError = 0;          // no input point farther than this from the result (0: no bound)
  double minAngle = 20.0;       // no collapse makes an angle smaller (below what is there); 0: off
  double maxNormalDeviation = 45.0;  // degrees a face normal may turn over all collapses into it
  double maxAspectRatio = 5.0;  // Decimate: longest edge over its height no collapse makes a face exceed
  double featureAngle = 180.0;  // Isotropic: creases kept; Decimate: crease edges only collapse along
  std::vector<char> region;     // faces to work on, by index; empty: all (targetFaces counts the whole surface)
};

struct ResampleReport {
  std::size_t facesBefore = 0, facesAfter = 0;
  double minAngleBefore = 0, minAngleAfter = 0;
  std::vector<std::string> log;
  // Decimation: the two-sided Hausdorff distance to the input as measured at the end (-1: not
  // measured), and whether max_error and min_angle held; when not, warnings say which and by how much.
  double hausdorff = -1;
  bool boundsHeld = true;
  std::vector<std::string> warnings;
};

// Both return a manifold without input records (see inputRecordsNote); `region` faces must exist.
SurfaceMesh refineSurface(const SurfaceMesh& mesh, const RefineOptions& options, const Progress& progress,
                          ResampleReport* report = nullptr);
SurfaceMesh coarsenSurface(const SurfaceMesh& mesh, const CoarsenOptions& options, const Progress& progress,
                           ResampleReport* report = nullptr);

}  // namespace bimesh
