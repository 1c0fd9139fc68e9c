#pragma once
// The grey images of an image's orthogonal slices and where they lie: what the viewport textures
// its slice quads with. No Qt3D here, so the tests check it without a GL context.

#include "viewport/ViewOptions.h"

#include <bimesh/core/Geometry.h>

#include <QImage>

#include <array>

namespace bimesh {
struct ImageVolume;
}

namespace bimesh::studio {

// Values at or below lo are black, at or above hi white.
struct GreyWindow {
  double lo = 0, hi = 1;
};

// Label images: their whole range. Intensities: from the 1st percentile to the contour level the
// header recommends (a map's inside is white, as its iso-surface encloses it), else to the 99th
// percentile. Percentiles from at most about 250 000 samples.
GreyWindow greyWindow(const ImageVolume& image);

// The voxel index of a slice along `axis` (0: x, 1: y, 2: z): -1 or out of range is the middle.
int sliceIndex(const ImageVolume& image, int axis, int index);
ImageSlices resolvedSlices(const ImageVolume& image, const ImageSlices& slices);

// The two index axes a slice along `axis` spans: its image's columns and rows.
std::array<int, 2> sliceAxes(int axis);

// The slice's grey image (Grayscale8): column c, row r is the voxel whose index along
// sliceAxes(axis)[0] is c and along [1] is r.
QImage sliceImage(const ImageVolume& image, int axis, int index, const GreyWindow& window);

// The world positions of the slice's corners, at the centres of the corner voxels, in the order
// (0, 0), (last column, 0), (last column, last row), (0, last row).
std::array<Vec3, 4> sliceCorners(const ImageVolume& image, int axis, int index);

}  // namespace bimesh::studio
