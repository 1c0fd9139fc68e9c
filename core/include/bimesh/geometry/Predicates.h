#pragma once
// Exact geometric predicates: the sign is always right, whatever the rounding of the inputs'
// differences. A floating-point filter answers almost every call; only nearly degenerate
// configurations fall back to exact expansion arithmetic (Shewchuk's error-free transforms).

#include <bimesh/core/Geometry.h>

namespace bimesh {

// +1 when d lies on the side of the plane through a, b, c that the normal (b - a) x (c - a)
// points to, -1 on the other side, 0 when the four points are coplanar.
int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// +1 when a, b, c turn counterclockwise in the plane, -1 clockwise, 0 when collinear.
int orient2d(double ax, double ay, double bx, double by, double cx, double cy);

}  // namespace bimesh
