#pragma once
// Feature-preserving smoothing: bilateral normal filtering (Zheng, Fu, Au and Tai 2011) with
// the vertex update of Sun et al. (2007), or the angle-safe normal-based smoothing of the BIMoS
// paper; optionally restoring the enclosed volume afterwards. Border vertices stay.

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <cstddef>
#include <vector>

namespace bimesh {

struct SmoothOptions {
  enum class Method { Bilateral, NormalBased } method = Method::Bilateral;
  int iterations = 5;
  // Bilateral: the range of normal differences that still averages (|n_i - n_j|, 0..2); edges
  // where normals differ by much more (sharp features) stay sharp.
  double sharpness = 0.35;
  double featureAngle = 60.0;  // NormalBased: neighbouring normals further apart are not averaged
  bool keepAngles = true;      // NormalBased: no move may lower the smallest angle of a fan
  bool preserveVolume = true;  // move along the normals afterwards to restore the volume
  std::vector<char> region;    // faces to smooth (their inner vertices move); empty: all
};

struct SmoothReport {
  std::size_t moves = 0, refused = 0;
  double volumeBefore = 0, volumeAfter = 0;  // signed, of the faces smoothed
};

// A manifold without input records (see inputRecordsNote), with the same connectivity.
SurfaceMesh smoothSurface(const SurfaceMesh& mesh, const SmoothOptions& options, const Progress& progress,
                          SmoothReport* report = nullptr);

}  // namespace bimesh
