#pragma once
// Model transforms (translate, rotate, scale) are edits of the data, not of the camera: they
// make a new surface or tet mesh and leave the input untouched.

#include <bimesh/core/Data.h>

#include <Eigen/Core>

namespace bimesh::studio {

// An affine transform of a surface or tet mesh. A mirroring transform keeps surfaces
// outward-oriented and tets positively oriented. Throws InputError for other kinds of data.
Data transformData(const Data& data, const Eigen::Matrix4d& transform);

// translate * rotate(about `center`, Euler angles in degrees, X then Y then Z) * scale(about `center`).
Eigen::Matrix4d makeTransform(const Eigen::Vector3d& translation, const Eigen::Vector3d& rotationDegrees,
                              const Eigen::Vector3d& scale, const Eigen::Vector3d& center);

}  // namespace bimesh::studio
