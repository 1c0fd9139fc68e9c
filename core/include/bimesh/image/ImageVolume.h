#pragma once
// A 3D scalar image in physical coordinates: world = origin + direction * (index .* spacing).

#include <bimesh/core/Geometry.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace bimesh {

struct ImageVolume {
  std::array<int, 3> dims{0, 0, 0};
  Vec3 spacing = Vec3::Ones();
  Vec3 origin = Vec3::Zero();
  Eigen::Matrix3d direction = Eigen::Matrix3d::Identity();  // columns: the index axes in world
  std::vector<float> voxels;                                 // x fastest, then y, then z

  bool isLabelImage = false;               // integer labels of a segmentation, not intensities
  std::optional<double> recommendedLevel;  // e.g. the contour level a map's header gives
  std::string unit = "";                   // physical unit of the coordinates ("Å", "mm")

  std::size_t voxelCount() const { return std::size_t(dims[0]) * dims[1] * dims[2]; }
  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * dims[1] + j) * dims[0] + i;
  }
  float at(int i, int j, int k) const { return voxels[index(i, j, k)]; }
  Vec3 worldPoint(double i, double j, double k) const {
    return origin + direction * Vec3(i * spacing.x(), j * spacing.y(), k * spacing.z());
  }
  BoundingBox bounds() const;
};

}  // namespace bimesh
