#pragma once
// Two-sided distance between triangle surfaces, measured as meshcheck measures it: each surface
// is sampled (area-weighted random points plus every vertex) and every sample's exact distance
// to the other surface is taken. Deterministic for a seed, whatever the thread count (the
// random numbers are this library's, not numpy's: values agree with meshcheck statistically).

#include <bimesh/core/Geometry.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <cstdint>
#include <vector>

namespace bimesh {

struct SurfaceDistanceResult {
  double hausdorff = 0;  // max(maxAtoB, maxBtoA)
  double mean = 0;       // mean of both sides' mean sample distances
  double maxAtoB = 0;    // farthest sample of a from b
  double maxBtoA = 0;
};

// `samples` points drawn uniformly over the area of the triangles, followed by every point a
// triangle uses, in index order.
std::vector<Vec3> sampleSurface(const TriangleArrays& surface, std::size_t samples, std::uint64_t seed = 0);

// A surface without triangles is infinitely far from any sample; one without samples measures 0.
// Throws InputError when a triangle refers to a point that does not exist.
SurfaceDistanceResult surfaceDistance(const TriangleArrays& a, const TriangleArrays& b, std::size_t samples = 100000,
                                      std::uint64_t seed = 0);

// Only the largest distance of from's samples to to.
double oneSidedMax(const TriangleArrays& from, const TriangleArrays& to, std::size_t samples = 100000,
                   std::uint64_t seed = 0);

}  // namespace bimesh
