#include "viewport/SliceImages.h"

#include <bimesh/image/ImageVolume.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace bimesh::studio {

GreyWindow greyWindow(const ImageVolume& image) {
  const std::size_t n = std::min(image.voxelCount(), image.voxels.size());
  if (n == 0) return {};
  const std::size_t step = std::max<std::size_t>(1, n / 250000);
  std::vector<float> samples;
  samples.reserve(n / step + 1);
  for (std::size_t i = 0; i < n; i += step)
    if (std::isfinite(image.voxels[i])) samples.push_back(image.voxels[i]);
  if (samples.empty()) return {};
  auto quantile = [&](double q) {
    auto it = samples.begin() + std::ptrdiff_t(q * double(samples.size() - 1));
    std::nth_element(samples.begin(), it, samples.end());
    return double(*it);
  };
  GreyWindow w;
  if (image.isLabelImage) {
    const auto [lo, hi] = std::minmax_element(samples.begin(), samples.end());
    w = {double(*lo), double(*hi)};
  } else {
    w.lo = quantile(0.01);
    w.hi = image.recommendedLevel && *image.recommendedLevel > w.lo ? *image.recommendedLevel : quantile(0.99);
  }
  if (!(w.hi > w.lo)) {  // a constant image: mid grey
    w.lo -= 1;
    w.hi += 1;
  }
  return w;
}

int sliceIndex(const ImageVolume& image, int axis, int index) {
  const int n = image.dims[std::size_t(axis)];
  return index >= 0 && index < n ? index : n / 2;
}

ImageSlices resolvedSlices(const ImageVolume& image, const ImageSlices& slices) {
  ImageSlices out = slices;
  for (int a = 0; a < 3; ++a) out.index[std::size_t(a)] = sliceIndex(image, a, slices.index[std::size_t(a)]);
  return out;
}

std::array<int, 2> sliceAxes(int axis) {
  switch (axis) {
    case 0: return {1, 2};
    case 1: return {0, 2};
    default: return {0, 1};
  }
}

QImage sliceImage(const ImageVolume& image, int axis, int index, const GreyWindow& window) {
  const auto [u, v] = sliceAxes(axis);
  const int cols = image.dims[std::size_t(u)], rows = image.dims[std::size_t(v)];
  if (cols <= 0 || rows <= 0 || image.voxels.size() < image.voxelCount()) return {};
  const int s = sliceIndex(image, axis, index);
  QImage out(cols, rows, QImage::Format_Grayscale8);
  const double scale = 255.0 / (window.hi - window.lo);
  std::array<int, 3> ijk{};
  ijk[std::size_t(axis)] = s;
  for (int r = 0; r < rows; ++r) {
    uchar* line = out.scanLine(r);
    ijk[std::size_t(v)] = r;
    for (int c = 0; c < cols; ++c) {
      ijk[std::size_t(u)] = c;
      const double g = (double(image.at(ijk[0], ijk[1], ijk[2])) - window.lo) * scale;
      line[c] = uchar(std::isfinite(g) ? std::clamp(g, 0.0, 255.0) + 0.5 : 0.0);
    }
  }
  return out;
}

std::array<Vec3, 4> sliceCorners(const ImageVolume& image, int axis, int index) {
  const auto [u, v] = sliceAxes(axis);
  const int s = sliceIndex(image, axis, index);
  const double lastU = std::max(0, image.dims[std::size_t(u)] - 1), lastV = std::max(0, image.dims[std::size_t(v)] - 1);
  auto corner = [&](double cu, double cv) {
    std::array<double, 3> ijk{};
    ijk[std::size_t(axis)] = s;
    ijk[std::size_t(u)] = cu;
    ijk[std::size_t(v)] = cv;
    return image.worldPoint(ijk[0], ijk[1], ijk[2]);
  };
  return {corner(0, 0), corner(lastU, 0), corner(lastU, lastV), corner(0, lastV)};
}

}  // namespace bimesh::studio
