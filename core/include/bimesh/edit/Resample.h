#pragma once
// Refining and coarsening surfaces: isotropic remeshing to a target edge length (projected onto
// the input), Loop subdivision, and quality-constrained decimation with OpenMesh's Decimater
// (quadric error, normal deviation, aspect ratio, a Hausdorff bound and a minimum angle). On a
// face region only that region changes; its border stays and the edge length blends from the
// border's into the target.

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
  std::vector<char> region;
};

struct ResampleReport {
  std::size_t facesBefore = 0, facesAfter = 0;
  double minAngleBefore = 0, minAngleAfter = 0;
  std::vector<std::string> log;
};

// Both return a manifold without input records (see inputRecordsNote); `region` faces must exist.
SurfaceMesh refineSurface(const SurfaceMesh& mesh, const RefineOptions& options, const Progress& progress,
                          ResampleReport* report = nullptr);
SurfaceMesh coarsenSurface(const SurfaceMesh& mesh, const CoarsenOptions& options, const Progress& progress,
                           ResampleReport* report = nullptr);

}  // namespace bimesh
