#pragma once
// The boundary of a union of spheres, exactly: the exposed parts of the spheres, the exposed
// arcs of the circles where two spheres meet and the points where three meet. With the atoms
// grown by the probe radius this is the solvent accessible surface, and the distance to it
// from inside is what the solvent excluded surface is made of (the probe's centre can be
// anywhere outside, so a point is excluded when it is farther than the probe radius from there).

#include <bimesh/core/Progress.h>
#include <bimesh/molecule/AtomRadii.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace bimesh::molecule {

// Points in uniform cubic cells, for "which are near q" queries. The points are kept in cell
// order, so a query reads them from contiguous memory.
class PointCells {
public:
  PointCells() = default;
  PointCells(const std::vector<Vec3>& points, double cell);

  // Calls f(firstCell, endCell) for each row of cells (numbered x fastest, so a row's cells are
  // consecutive) holding the cells whose boxes a ball of `radius` around q may touch.
  template <class F>
  void forEachRowNear(const Vec3& q, double radius, F&& f) const {
    if (order_.empty()) return;
    // A little wider than the ball, so rounding never drops a cell it touches.
    const double r = radius * (1 + 1e-12) + 1e-9, r2 = r * r;
    std::array<int, 3> lo, hi;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max(0, int(std::floor((q[a] - r - origin_[a]) * inverseCell_)));
      hi[a] = std::min(dims_[a] - 1, int(std::floor((q[a] + r - origin_[a]) * inverseCell_)));
      if (lo[a] > hi[a]) return;
    }
    // Without SSE4.1 (the baseline target), std::floor is a library call: this is the hot loop.
    auto cellBelow = [](double x) {
      const int i = int(x);
      return x < double(i) ? i - 1 : i;
    };
    // The distance from q to a slab of cells along one axis (0 inside it).
    auto gap = [&](int a, int c) {
      const double low = origin_[a] + c * cell_, high = low + cell_;
      return q[a] < low ? low - q[a] : q[a] > high ? q[a] - high : 0.0;
    };
    for (int k = lo[2]; k <= hi[2]; ++k) {
      const double dz = gap(2, k), dz2 = dz * dz;
      for (int j = lo[1]; j <= hi[1]; ++j) {
        const double dy = gap(1, j), across2 = r2 - dz2 - dy * dy;
        if (across2 < 0) continue;
        const double across = std::sqrt(across2);
        const int i0 = std::max(lo[0], cellBelow((q[0] - across - origin_[0]) * inverseCell_));
        const int i1 = std::min(hi[0], cellBelow((q[0] + across - origin_[0]) * inverseCell_));
        if (i0 > i1) continue;
        const std::size_t row = (std::size_t(k) * dims_[1] + j) * dims_[0];
        f(row + i0, row + i1 + 1);
      }
    }
  }

  // Calls f(index, point) for every point in the cells that a ball of `radius` around q may
  // touch (callers test the distance themselves).
  template <class F>
  void forEachNear(const Vec3& q, double radius, F&& f) const {
    forEachRowNear(q, radius, [&](std::size_t firstCell, std::size_t endCell) {
      for (std::uint32_t n = start_[firstCell]; n < start_[endCell]; ++n) f(order_[n], sorted_[n]);
    });
  }

  std::size_t cellCount() const { return start_.empty() ? 0 : start_.size() - 1; }
  // The points of cell c are at positions [cellStart(c), cellStart(c + 1)) of the cell order.
  std::uint32_t cellStart(std::size_t c) const { return start_[c]; }
  std::uint32_t indexAt(std::uint32_t position) const { return order_[position]; }
  const Vec3& pointAt(std::uint32_t position) const { return sorted_[position]; }

private:
  Vec3 origin_ = Vec3::Zero();
  double cell_ = 1, inverseCell_ = 1;
  std::array<int, 3> dims_{0, 0, 0};
  std::vector<std::uint32_t> start_;  // per cell, into order_ (one more entry at the end)
  std::vector<std::uint32_t> order_;  // point indices sorted by cell
  std::vector<Vec3> sorted_;          // the points in that order
};

// A piece of a circle where two spheres meet: centre + radius * (cos t * e1 + sin t * e2) for
// t in [from, to] (to may exceed 2 pi; a whole circle has from = 0, to = 2 pi).
struct Arc {
  Vec3 centre, e1, e2, axis;
  Vec3 start, finish;  // the points at from and to
  double radius = 0, from = 0, to = 0;
  std::array<std::uint32_t, 2> spheres{0, 0};  // the two spheres it lies on
};

// Nearest-point queries go through points sampled on the boundary (about `sampleSpacing`
// apart): the samples near the query name the patches that can hold the nearest point, whose
// exact distances are then computed. The answer is exact; the samples only narrow the search.
class SphereUnion {
public:
  SphereUnion(std::vector<Sphere> spheres, double sampleSpacing, const Progress* progress = nullptr);

  const std::vector<Sphere>& spheres() const { return spheres_; }
  double maxRadius() const { return maxRadius_; }
  std::size_t arcCount() const { return arcs_.size(); }
  std::size_t vertexCount() const { return vertices_.size(); }
  std::size_t hiddenCount() const { return hidden_; }
  std::size_t sampleCount() const { return samples_.size(); }

  struct Nearest {
    double distance = std::numeric_limits<double>::infinity();
    Vec3 point = Vec3::Zero();
    bool bound = false;  // the distance to a boundary point closer than asked, not the nearest
    // The spheres the point lies on: one inside a sphere's exposed part, two on an arc, three
    // at a vertex (-1 for none).
    std::array<std::int32_t, 3> spheres{-1, -1, -1};
    bool found() const { return distance < std::numeric_limits<double>::infinity(); }
  };
  // Whether q, a point on sphere `sphere`, is outside every other sphere.
  bool exposedOn(const Vec3& q, std::uint32_t sphere) const { return !buriedByNeighbour(q, int(sphere)); }
  // The nearest point to p of the arcs where spheres a and b meet (none when their circle is
  // buried or they do not meet).
  Nearest nearestOnCrease(const Vec3& p, std::uint32_t a, std::uint32_t b) const;
  // The nearest boundary point to p if one is within `radius`. `hint`, when not null, is a
  // sample index from a query at a nearby point (or -1): it narrows the search, and is updated.
  // When a boundary point is within `closeEnough` (the hint's sample, else the nearest sample),
  // that one is returned, marked bound: not necessarily the nearest.
  Nearest nearest(const Vec3& p, double radius, std::int64_t* hint = nullptr, double closeEnough = 0) const;

private:
  // What a sample lies on: a sphere, an arc or a vertex (index into spheres_, arcs_, vertices_).
  enum class Patch : std::uint8_t { Sphere, Arc, Vertex };
  struct Owner {
    Patch patch;
    std::uint32_t index;
    bool operator==(const Owner&) const = default;
  };

  bool buriedByNeighbour(const Vec3& q, int sphere) const;
  void buildArcs(const Progress* progress);
  void buildSamples();
  // Exact distance from p to a patch and the nearest point of it; false when the patch does
  // not hold the nearest point (a sphere point inside a neighbour).
  bool patchDistance(const Vec3& p, Owner owner, double& distance, Vec3& point) const;
  std::array<std::int32_t, 3> spheresOf(Owner owner) const;

  std::vector<Sphere> spheres_;
  std::vector<char> visible_;              // not inside another sphere (nor a repeat of one)
  std::vector<std::uint32_t> neighbourStart_, neighbours_;  // visible overlapping spheres, per sphere
  std::vector<Arc> arcs_;
  std::vector<std::uint32_t> arcStart_, arcsOfSphere_;  // arcs on each sphere (CSR)
  std::vector<Vec3> vertices_;
  std::vector<std::array<std::uint32_t, 3>> vertexSpheres_;  // the three spheres meeting at each vertex
  std::vector<Vec3> samples_;
  std::vector<Owner> owners_;
  // The samples of one cell that lie on one patch (consecutive in the cell order), in a ball:
  // a query skips the whole run when the ball is too far.
  struct SampleRun {
    Vec3 centre;
    double radius;
    std::uint32_t begin, end;  // positions in sampleCells_' order
  };
  std::vector<SampleRun> runs_;
  std::vector<std::uint32_t> cellRuns_;  // per cell, its first run (one more entry at the end)
  PointCells sphereCells_, sampleCells_;
  double spacing_ = 0.5;
  double maxRadius_ = 0;
  std::size_t hidden_ = 0;
};

}  // namespace bimesh::molecule
