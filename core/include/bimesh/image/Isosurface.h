#pragma once
// Iso-surfaces of 3D images (the BIMoS image module): a level set of an intensity image, or the
// boundary of some labels of a segmentation, as a closed, manifold, outward-oriented surface in
// the image's physical coordinates. Pre-processing: crop, downsample, Gaussian smoothing, keep
// the largest region, fill cavities. Extraction is VTK's flying edges, run over slabs of the
// padded image so that memory stays near the image's own size.

#include <bimesh/core/Progress.h>
#include <bimesh/image/ImageVolume.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/stage/Metrics.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bimesh {

// Voxel index ranges, inclusive.
struct IndexBox {
  std::array<int, 3> lo{0, 0, 0};
  std::array<int, 3> hi{0, 0, 0};
};

struct IsosurfaceOptions {
  // Intensity images: the level; none takes the image's recommended level (a map header's
  // contour), else Otsu's threshold. Inside is at or above the level.
  std::optional<double> level;
  bool otsu = false;  // with no level: Otsu's threshold even when the image recommends a level
  // Label images: the labels whose union is inside. Empty on a label image with no level: every
  // non-zero label.
  std::vector<int> labels;
  std::optional<IndexBox> crop;     // of the input image
  int downsample = 1;               // block averaging by this factor along each axis
  Vec3 sigma = Vec3::Zero();        // Gaussian smoothing, in voxels of the downsampled image
  bool largestComponent = false;    // keep the largest face-connected inside region
  bool fillCavities = false;        // fill outside regions that do not reach the border
  std::size_t slabVoxels = std::size_t(1) << 24;  // voxels per extraction slab (4 bytes each)
};

struct IsosurfaceResult {
  std::shared_ptr<SurfaceMesh> mesh;  // on the heap: OpenMesh meshes copy, never move
  double level = 0;  // the level used (0.5 for labels)
  Metrics metrics;
  std::vector<std::string> log;
};

// Throws InputError for an empty image, ParamError for options that do not fit the image (a
// crop outside it, labels on an intensity image) and StageFailure when nothing is inside.
IsosurfaceResult extractIsosurface(const ImageVolume& image, const IsosurfaceOptions& options, const Progress& progress);

// Otsu's threshold of the image's values (256-bin histogram over the finite values).
double otsuLevel(const ImageVolume& image);
// The voxel index box holding a world-coordinate box (clamped to the image), or none when the
// box misses the image.
std::optional<IndexBox> indexBoxOf(const ImageVolume& image, const BoundingBox& world);

}  // namespace bimesh
