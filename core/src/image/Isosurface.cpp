// Iso-surfaces of images. The field is read where it lies (the input's voxels, mapped to a 0/1
// indicator for labels) unless cropping, downsampling or smoothing make a working copy. Flying
// edges runs over slabs of the padded field, one slab in memory at a time; slabs share their
// boundary plane, whose vertices are welded by their exact coordinates. That is safe because no
// value is left within `delta` of the level: every cut point then sits strictly inside its edge,
// far more than a float's rounding from a grid node, so no two edges give the same coordinates.
//
// Memory, for big maps: one slab buffer (reused, VTK reads it in place), the triangles and the
// vertices as VTK's floats while extracting, and the halfedge mesh built straight from them as
// the closed manifold it is (buildClosedManifold: no general sort of the sides, no second
// analysis of the topology). Big arrays ask for huge pages: touching fresh 4 KiB pages one by one
// costs more than filling them, especially in a virtual machine.

#include <bimesh/image/Isosurface.h>

#include <bimesh/core/Error.h>
#include <bimesh/quality/Quality.h>

#include "geometry/HugePages.h"
#include "util/PhaseTimer.h"
#include "util/Text.h"

#include <vtkCellArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <deque>
#include <unordered_map>

namespace bimesh {
namespace {

// The field to extract: values with the geometry of their grid.
struct Field {
  ImageVolume geometry;        // dims, spacing, origin, direction (voxels unused)
  const float* values = nullptr;
  std::vector<float> storage;  // when the field is a working copy
  bool indicator = false;      // values are labels: inside when in `labels` (all non-zero if empty)
  std::vector<int> labels;     // sorted

  std::size_t count() const { return geometry.voxelCount(); }
  bool inLabels(float v) const {
    if (labels.empty()) return v != 0;
    if (v != std::nearbyint(v)) return false;
    return std::binary_search(labels.begin(), labels.end(), int(v));
  }
  // The value at voxel n as the surface sees it: 0/1 for labels.
  float at(std::size_t n) const {
    const float v = values[n];
    return indicator ? (inLabels(v) ? 1.0f : 0.0f) : v;
  }
};

int axisCount(int n, int factor) { return (n + factor - 1) / factor; }

// Crop, downsample (block average) and map labels to 0/1 in one pass, into a new field.
void makeWorkingCopy(Field& f, const ImageVolume& image, const IndexBox& box, int factor) {
  std::array<int, 3> dims;
  for (int a = 0; a < 3; ++a) dims[a] = axisCount(box.hi[a] - box.lo[a] + 1, factor);
  ImageVolume& g = f.geometry;
  g.dims = dims;
  g.spacing = image.spacing * factor;
  g.direction = image.direction;
  const double centre = 0.5 * (factor - 1);  // a block's value sits at its centre
  g.origin = image.worldPoint(box.lo[0] + centre, box.lo[1] + centre, box.lo[2] + centre);
  f.storage.assign(g.voxelCount(), 0.0f);
  const Field source = f;  // maps labels of the input
  tbb::parallel_for(0, dims[2], [&](int k) {
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        double sum = 0;
        int n = 0;
        for (int c = 0; c < factor; ++c) {
          const int z = box.lo[2] + k * factor + c;
          if (z > box.hi[2]) break;
          for (int b = 0; b < factor; ++b) {
            const int y = box.lo[1] + j * factor + b;
            if (y > box.hi[1]) break;
            for (int a = 0; a < factor; ++a) {
              const int x = box.lo[0] + i * factor + a;
              if (x > box.hi[0]) break;
              const float v = source.at(image.index(x, y, z));
              if (std::isfinite(v)) {
                sum += v;
                ++n;
              }
            }
          }
        }
        f.storage[g.index(i, j, k)] = n ? float(sum / n) : NAN;
      }
  });
  f.values = f.storage.data();
  f.indicator = false;  // labels are now 0/1 (or fractions where blocks straddle a boundary)
}

// Separable Gaussian smoothing in place, sigma in voxels per axis; borders repeat the edge value.
void smooth(Field& f, const Vec3& sigma, const Progress& progress) {
  const auto& d = f.geometry.dims;
  for (int axis = 0; axis < 3; ++axis) {
    if (!(sigma[axis] > 0)) continue;
    const int radius = std::max(1, int(std::ceil(3 * sigma[axis])));
    std::vector<float> kernel(2 * radius + 1);
    double total = 0;
    for (int r = -radius; r <= radius; ++r) total += kernel[r + radius] = float(std::exp(-0.5 * r * r / (sigma[axis] * sigma[axis])));
    for (float& w : kernel) w = float(w / total);
    const int n = d[axis];
    const std::size_t stride = axis == 0 ? 1 : axis == 1 ? std::size_t(d[0]) : std::size_t(d[0]) * d[1];
    const int other1 = axis == 0 ? 1 : 0, other2 = axis == 2 ? 1 : 2;
    tbb::parallel_for(0, d[other2], [&](int q) {
      std::vector<float> line(n), out(n);
      for (int p = 0; p < d[other1]; ++p) {
        std::array<int, 3> start{0, 0, 0};
        start[other1] = p;
        start[other2] = q;
        const std::size_t base = f.geometry.index(start[0], start[1], start[2]);
        for (int t = 0; t < n; ++t) line[t] = f.storage[base + t * stride];
        for (int t = 0; t < n; ++t) {
          double acc = 0;
          for (int r = -radius; r <= radius; ++r) acc += kernel[r + radius] * line[std::clamp(t + r, 0, n - 1)];
          out[t] = float(acc);
        }
        for (int t = 0; t < n; ++t) f.storage[base + t * stride] = out[t];
      }
    });
    progress.throwIfCancelled();
  }
}

struct Range {
  double lo = INFINITY, hi = -INFINITY;
};

Range rangeOf(const Field& f) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, f.count(), std::size_t(1) << 16), Range{},
      [&](const tbb::blocked_range<std::size_t>& range, Range r) {
        for (std::size_t n = range.begin(); n < range.end(); ++n) {
          const float v = f.at(n);
          if (!std::isfinite(v)) continue;
          r.lo = std::min(r.lo, double(v));
          r.hi = std::max(r.hi, double(v));
        }
        return r;
      },
      [](Range a, const Range& b) { return Range{std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; });
}

double otsu(const Field& f, const Range& r) {
  if (!(r.hi > r.lo)) return r.lo;
  constexpr int kBins = 256;
  const double scale = kBins / (r.hi - r.lo);
  // Counts in parallel: integers, so the sums do not depend on the order.
  using Counts = std::vector<std::uint64_t>;
  const Counts counts = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, f.count(), std::size_t(1) << 16), Counts(kBins, 0),
      [&](const tbb::blocked_range<std::size_t>& range, Counts c) {
        for (std::size_t n = range.begin(); n < range.end(); ++n) {
          const float v = f.at(n);
          if (std::isfinite(v)) ++c[std::min(kBins - 1, int((v - r.lo) * scale))];
        }
        return c;
      },
      [](Counts a, const Counts& b) {
        for (int i = 0; i < kBins; ++i) a[i] += b[i];
        return a;
      });
  const std::vector<double> hist(counts.begin(), counts.end());
  double total = 0, sumAll = 0;
  for (int b = 0; b < kBins; ++b) {
    total += hist[b];
    sumAll += b * hist[b];
  }
  double weightBelow = 0, sumBelow = 0, best = -1;
  int bestBin = 0;
  for (int b = 0; b < kBins - 1; ++b) {
    weightBelow += hist[b];
    sumBelow += b * hist[b];
    const double weightAbove = total - weightBelow;
    if (weightBelow == 0 || weightAbove == 0) continue;
    const double meanBelow = sumBelow / weightBelow, meanAbove = (sumAll - sumBelow) / weightAbove;
    const double between = weightBelow * weightAbove * (meanBelow - meanAbove) * (meanBelow - meanAbove);
    if (between > best) {
      best = between;
      bestBin = b;
    }
  }
  return r.lo + (bestBin + 1) / scale;  // the upper edge of the last bin below
}

// Region edits on a mask of the field: bit 0 inside, bit 1 reached by a flood, bit 2 kept.
enum : std::uint8_t { kInside = 1, kReached = 2, kKept = 4 };

class RegionMask {
public:
  RegionMask(const Field& f, double level) : dims_(f.geometry.dims), mask_(f.count(), 0) {
    for (std::size_t n = 0; n < mask_.size(); ++n) {
      const float v = f.at(n);
      if (std::isfinite(v) && v >= level) mask_[n] = kInside;
    }
  }

  // Marks the face-connected inside region with the most voxels as kept; returns the number of
  // inside regions.
  std::size_t keepLargest(const Progress& progress) {
    std::size_t regions = 0, bestSize = 0, bestSeed = 0;
    for (std::size_t n = 0; n < mask_.size(); ++n) {
      if (mask_[n] != kInside) continue;
      const std::size_t size = flood(n, kInside, kReached);
      ++regions;
      if (size > bestSize) {
        bestSize = size;
        bestSeed = n;
      }
      if ((regions & 1023) == 0) progress.throwIfCancelled();
    }
    if (regions) flood(bestSeed, kInside | kReached, kKept);
    for (std::uint8_t& m : mask_) {
      if ((m & kInside) && !(m & kKept)) m = 0;  // removed: now outside
      else m &= std::uint8_t(~kReached);
    }
    return regions;
  }

  // Outside voxels that no face-connected path links to the border become inside; returns their count.
  std::size_t fillCavities() {
    const auto& d = dims_;
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i) {
          const bool border = i == 0 || j == 0 || k == 0 || i == d[0] - 1 || j == d[1] - 1 || k == d[2] - 1;
          const std::size_t n = (std::size_t(k) * d[1] + j) * d[0] + i;
          if (border && mask_[n] == 0) flood(n, 0, kReached);
          if (!border && i == 1) i = d[0] - 2;  // only the border faces seed the flood
        }
    std::size_t filled = 0;
    for (std::uint8_t& m : mask_) {
      if (m == 0) {
        m = kInside;
        ++filled;
      }
      m &= std::uint8_t(~kReached);
    }
    return filled;
  }

  // Whether voxel n changed side: removed from inside, or a filled cavity.
  bool flipped(std::size_t n, bool wasInside) const { return wasInside != bool(mask_[n] & kInside); }

private:
  // Marks with `mark` the face-connected voxels whose mask equals `match`, from `seed`.
  std::size_t flood(std::size_t seed, std::uint8_t match, std::uint8_t mark) {
    const auto& d = dims_;
    std::deque<std::size_t> queue{seed};
    mask_[seed] |= mark;
    std::size_t size = 0;
    const std::size_t sx = 1, sy = std::size_t(d[0]), sz = std::size_t(d[0]) * d[1];
    while (!queue.empty()) {
      const std::size_t n = queue.front();
      queue.pop_front();
      ++size;
      const int i = int(n % d[0]), j = int((n / sy) % d[1]), k = int(n / sz);
      auto visit = [&](bool ok, std::size_t m) {
        if (ok && mask_[m] == match) {
          mask_[m] |= mark;
          queue.push_back(m);
        }
      };
      visit(i > 0, n - sx);
      visit(i + 1 < d[0], n + sx);
      visit(j > 0, n - sy);
      visit(j + 1 < d[1], n + sy);
      visit(k > 0, n - sz);
      visit(k + 1 < d[2], n + sz);
    }
    return size;
  }

  std::array<int, 3> dims_;
  std::vector<std::uint8_t> mask_;
};

// No value within delta of the level (see the top of the file); padding, and non-finite values,
// well below it.
struct Sanitizer {
  double level, delta;
  float pad;

  float clean(double v) const {
    if (std::abs(v - level) < delta) v = v >= level ? level + delta : level - delta;
    return float(v);
  }
  float operator()(float v) const { return std::isfinite(v) ? clean(v) : pad; }
};

// Values of the padded field as flying edges sees them.
class PaddedSampler {
public:
  PaddedSampler(const Field& f, const Sanitizer& rule, const RegionMask* mask) : f_(f), rule_(rule), mask_(mask) {}

  // Padded index (i, j, k): the field's voxel (i - 1, j - 1, k - 1), or the padding.
  float operator()(int i, int j, int k) const {
    const auto& d = f_.geometry.dims;
    if (i < 1 || j < 1 || k < 1 || i > d[0] || j > d[1] || k > d[2]) return rule_.pad;
    const std::size_t n = f_.geometry.index(i - 1, j - 1, k - 1);
    double v = f_.at(n);
    if (!std::isfinite(v)) return rule_.pad;
    if (mask_ && mask_->flipped(n, v >= rule_.level)) v = 2 * rule_.level - v;  // mirrored to the other side
    return rule_.clean(v);
  }

private:
  const Field& f_;
  Sanitizer rule_;
  const RegionMask* mask_;
};

// The surface as flying edges gives it: vertices in padded index coordinates within their slab
// (floats, as VTK computes them), and for each slab its first vertex and first plane.
struct Extraction {
  std::vector<std::array<float, 3>> points;
  std::vector<Triangle> triangles;
  std::vector<std::pair<std::size_t, int>> slabStarts;  // (first vertex, first padded plane z0)
  std::size_t slabs = 0;

  // Vertex v in field index coordinates (padded index - 1), in double as before: exact sums.
  Vec3 index(std::size_t v) const {
    const auto slab = std::upper_bound(slabStarts.begin(), slabStarts.end(), std::pair<std::size_t, int>(v, INT_MAX)) - 1;
    const auto& p = points[v];
    return Vec3(double(p[0]) - 1, double(p[1]) - 1, slab->second + double(p[2]) - 1);
  }
};

// v.size() may grow by `more`: capacity grows geometrically, on huge pages (untouched capacity
// costs address space, not memory).
template <class T>
void makeRoom(std::vector<T>& v, std::size_t more) {
  if (v.size() + more <= v.capacity()) return;
  std::vector<T> bigger;  // advised before the elements move in (reserve on v would copy first)
  detail::reserveHuge(bigger, std::max({v.size() + more, 2 * v.capacity(), std::size_t(1) << 16}));
  bigger.insert(bigger.end(), v.begin(), v.end());
  v.swap(bigger);
}

// Flying edges over slabs of the padded field, one slab buffer reused; vertices in slab
// coordinates (see Extraction).
Extraction extractSlabs(const Field& f, const PaddedSampler& sample, const Sanitizer* direct, double level,
                        std::size_t slabVoxels, const Progress& progress) {
  const auto& d = f.geometry.dims;
  const int px = d[0] + 2, py = d[1] + 2, pz = d[2] + 2;
  const std::size_t plane = std::size_t(px) * py;
  const int planes = int(std::clamp<std::size_t>(slabVoxels / plane, 2, std::size_t(pz)));
  std::vector<float> buffer;
  detail::reserveHuge(buffer, plane * planes);
  buffer.resize(plane * planes);
  Extraction out;
  std::unordered_map<std::uint64_t, std::int32_t> sharedPlane;  // (x, y) bits -> vertex, of the last slab's top
  auto key = [](float x, float y) { return (std::uint64_t(std::bit_cast<std::uint32_t>(x)) << 32) | std::bit_cast<std::uint32_t>(y); };
  std::vector<std::int32_t> index;
  for (int z0 = 0; z0 < pz - 1;) {
    const int z1 = std::min(z0 + planes - 1, pz - 1);
    const int nz = z1 - z0 + 1;
    float* v = buffer.data();
    tbb::parallel_for(0, nz, [&](int k) {
      float* slice = v + std::size_t(k) * plane;
      const int z = z0 + k;
      if (!direct) {
        for (int j = 0; j < py; ++j)
          for (int i = 0; i < px; ++i) slice[std::size_t(j) * px + i] = sample(i, j, z);
        return;
      }
      // Plain values: whole rows of the field, through the same rule as the sampler.
      if (z < 1 || z > d[2]) {
        std::fill(slice, slice + plane, direct->pad);
        return;
      }
      std::fill(slice, slice + px, direct->pad);
      std::fill(slice + plane - px, slice + plane, direct->pad);
      for (int j = 1; j <= d[1]; ++j) {
        float* row = slice + std::size_t(j) * px;
        const float* from = f.values + f.geometry.index(0, j - 1, z - 1);
        row[0] = row[px - 1] = direct->pad;
        for (int i = 0; i < d[0]; ++i) row[i + 1] = (*direct)(from[i]);
      }
    });
    // VTK reads the buffer in place (save = 1: it is ours, VTK does not free it).
    vtkNew<vtkFloatArray> values;
    values->SetArray(v, vtkIdType(plane) * nz, 1);
    vtkNew<vtkImageData> slab;
    slab->SetDimensions(px, py, nz);
    slab->GetPointData()->SetScalars(values);
    vtkNew<vtkFlyingEdges3D> fe;
    fe->SetInputData(slab);
    fe->SetValue(0, level);
    fe->ComputeNormalsOff();
    fe->ComputeGradientsOff();
    fe->ComputeScalarsOff();
    fe->InterpolateAttributesOff();
    fe->Update();
    vtkPolyData* poly = fe->GetOutput();
    const vtkIdType np = poly->GetNumberOfPoints();
    vtkFloatArray* floats = np ? vtkFloatArray::SafeDownCast(poly->GetPoints()->GetData()) : nullptr;
    auto pointAt = [&](vtkIdType p) -> std::array<float, 3> {
      if (floats) {
        const float* x = floats->GetPointer(3 * p);
        return {x[0], x[1], x[2]};
      }
      double x[3];
      poly->GetPoint(p, x);
      return {float(x[0]), float(x[1]), float(x[2])};
    };
    index.resize(static_cast<std::size_t>(np));
    std::unordered_map<std::uint64_t, std::int32_t> top;
    std::size_t bottomMatched = 0;
    out.slabStarts.emplace_back(out.points.size(), z0);
    makeRoom(out.points, std::size_t(np));
    for (vtkIdType p = 0; p < np; ++p) {
      const std::array<float, 3> x = pointAt(p);
      if (x[2] == 0 && z0 > 0) {
        const auto it = sharedPlane.find(key(x[0], x[1]));
        if (it == sharedPlane.end())
          throw StageFailure("internal error: a vertex on the boundary between two slabs has no partner");
        index[p] = it->second;
        ++bottomMatched;
        continue;
      }
      index[p] = std::int32_t(out.points.size());
      out.points.push_back(x);
      if (x[2] == float(nz - 1) && z1 < pz - 1) top.emplace(key(x[0], x[1]), index[p]);
    }
    if (z0 > 0 && bottomMatched != sharedPlane.size())
      throw StageFailure("internal error: the slabs disagree on their shared plane (" + std::to_string(bottomMatched) + " of " +
                         std::to_string(sharedPlane.size()) + " vertices matched)");
    // The triangles, read from the cell array's own storage.
    auto addCells = [&](const auto* offsets, const auto* connectivity, vtkIdType cells) {
      makeRoom(out.triangles, std::size_t(cells));
      for (vtkIdType c = 0; c < cells; ++c) {
        if (offsets[c + 1] - offsets[c] != 3) continue;
        const auto* ids = connectivity + offsets[c];
        out.triangles.push_back({index[ids[0]], index[ids[1]], index[ids[2]]});
      }
    };
    vtkCellArray* polys = poly->GetPolys();
    if (polys->GetNumberOfCells() > 0) {
      if (polys->IsStorage64Bit())
        addCells(polys->GetOffsetsArray64()->GetPointer(0), polys->GetConnectivityArray64()->GetPointer(0), polys->GetNumberOfCells());
      else
        addCells(polys->GetOffsetsArray32()->GetPointer(0), polys->GetConnectivityArray32()->GetPointer(0), polys->GetNumberOfCells());
    }
    sharedPlane = std::move(top);
    ++out.slabs;
    progress.report(double(z1) / double(pz - 1), "extracting the surface");
    progress.throwIfCancelled();
    z0 = z1;
  }
  return out;
}

}  // namespace

double otsuLevel(const ImageVolume& image) {
  Field f;
  f.geometry.dims = image.dims;
  f.values = image.voxels.data();
  return otsu(f, rangeOf(f));
}

std::optional<IndexBox> indexBoxOf(const ImageVolume& image, const BoundingBox& world) {
  if (world.empty() || image.voxelCount() == 0) return std::nullopt;
  const Eigen::Matrix3d toIndex = (image.direction * image.spacing.asDiagonal()).inverse();
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner((c & 1) ? world.max.x() : world.min.x(), (c & 2) ? world.max.y() : world.min.y(),
                      (c & 4) ? world.max.z() : world.min.z());
    const Vec3 idx = toIndex * (corner - image.origin);
    lo = lo.cwiseMin(idx);
    hi = hi.cwiseMax(idx);
  }
  IndexBox box;
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = std::max(0, int(std::ceil(lo[a] - 1e-9)));
    box.hi[a] = std::min(image.dims[a] - 1, int(std::floor(hi[a] + 1e-9)));
    if (box.lo[a] > box.hi[a]) return std::nullopt;
  }
  return box;
}

IsosurfaceResult extractIsosurface(const ImageVolume& image, const IsosurfaceOptions& o, const Progress& progress) {
  IsosurfaceResult result;
  Metrics& metrics = result.metrics;
  util::PhaseTimer timer(metrics);
  auto lap = [&](const char* phase) { timer.lap(phase); };
  if (image.voxelCount() == 0 || image.voxels.size() != image.voxelCount()) throw InputError("the image has no voxels");
  if (o.downsample < 1) throw ParamError("downsample: the factor must be at least 1");
  const bool labelMode = !o.labels.empty() || (image.isLabelImage && !o.level);
  if (!o.labels.empty() && o.level) throw ParamError("give either a level or labels, not both");

  // 1. The field: the input's voxels, or a cropped / downsampled / smoothed working copy.
  Field f;
  f.geometry.dims = image.dims;
  f.geometry.spacing = image.spacing;
  f.geometry.origin = image.origin;
  f.geometry.direction = image.direction;
  f.values = image.voxels.data();
  f.indicator = labelMode;
  f.labels = o.labels;
  std::sort(f.labels.begin(), f.labels.end());
  IndexBox box{{0, 0, 0}, {image.dims[0] - 1, image.dims[1] - 1, image.dims[2] - 1}};
  if (o.crop) {
    for (int a = 0; a < 3; ++a) {
      if (o.crop->lo[a] > o.crop->hi[a]) throw ParamError("crop: the box is empty along axis " + std::to_string(a + 1));
      box.lo[a] = std::max(0, o.crop->lo[a]);
      box.hi[a] = std::min(image.dims[a] - 1, o.crop->hi[a]);
      if (box.lo[a] > box.hi[a]) throw ParamError("crop: the box lies outside the image");
    }
  }
  const bool cropped = box.lo != std::array<int, 3>{0, 0, 0} ||
                       box.hi != std::array<int, 3>{image.dims[0] - 1, image.dims[1] - 1, image.dims[2] - 1};
  const bool smoothing = (o.sigma.array() > 0).any();
  if (cropped || o.downsample > 1 || smoothing) {
    progress.report(0.0, "preparing the image");
    makeWorkingCopy(f, image, box, o.downsample);
    if (smoothing) smooth(f, o.sigma, progress.subRange(0.0, 0.2));
  }
  metrics.set("field.dims", std::vector<std::int64_t>{f.geometry.dims[0], f.geometry.dims[1], f.geometry.dims[2]});
  progress.throwIfCancelled();
  lap("prepare");

  // 2. The level.
  const Range range = rangeOf(f);
  if (!(range.hi >= range.lo)) throw InputError("the image holds no finite values");
  double level;
  std::string levelSource;
  if (labelMode) {
    level = 0.5;
    levelSource = f.labels.empty() ? "all non-zero labels" : "labels";
  } else if (o.level) {
    level = *o.level;
    levelSource = "given";
  } else if (image.recommendedLevel && !o.otsu && !smoothing && o.downsample == 1) {
    level = *image.recommendedLevel;
    levelSource = "the header's recommended contour";
  } else {
    level = otsu(f, range);
    // The header's contour belongs to the map's own values, which smoothing and averaging change
    // (a smoothed map's peaks can stay below it).
    levelSource = image.recommendedLevel && !o.otsu ? "Otsu's threshold of the smoothed or downsampled map; the header's "
                                                      "contour belongs to the original values"
                                                    : "Otsu's threshold";
  }
  result.level = level;
  metrics.set("level", level);
  result.log.push_back("level " + util::formatDouble(level) + " (" + levelSource + "); values range from " +
                       util::formatDouble(range.lo) + " to " + util::formatDouble(range.hi));
  if (range.hi < level)
    throw StageFailure(labelMode ? std::string("no voxel carries the labels asked for")
                                 : "no voxel is at or above the level " + util::formatDouble(level) + " (the values range from " +
                                       util::formatDouble(range.lo) + " to " + util::formatDouble(range.hi) + ")");

  // 3. Region edits.
  std::optional<RegionMask> mask;
  if (o.largestComponent || o.fillCavities) {
    progress.report(0.2, "finding regions");
    mask.emplace(f, level);
    if (o.largestComponent) {
      const std::size_t regions = mask->keepLargest(progress);
      metrics.set("regions", regions);
      if (regions > 1) result.log.push_back("kept the largest of " + std::to_string(regions) + " separate regions");
    }
    if (o.fillCavities) {
      const std::size_t filled = mask->fillCavities();
      metrics.set("cavity_voxels_filled", filled);
      if (filled) result.log.push_back(std::to_string(filled) + " voxels of enclosed cavities were filled");
    }
  }
  progress.throwIfCancelled();
  lap("level");  // with the regions

  // 4. Extraction: no value within delta of the level (see the top of the file), padding outside.
  const int largestSide = std::max({f.geometry.dims[0], f.geometry.dims[1], f.geometry.dims[2]}) + 2;
  const double delta = std::max({(range.hi - range.lo) * std::max(largestSide, 64) * std::ldexp(1.0, -20),
                                 std::abs(level) * std::ldexp(1.0, -20), 1e-30});
  const double pad = level - std::max(range.hi - level, 2 * delta);
  const Sanitizer rule{level, delta, float(pad)};
  const PaddedSampler sample(f, rule, mask ? &*mask : nullptr);
  // Plain values (no labels to map, no regions edited) are copied into the slabs row by row.
  const Sanitizer* direct = f.indicator || mask ? nullptr : &rule;
  Extraction ex = extractSlabs(f, sample, direct, level, o.slabVoxels, progress.subRange(0.25, 0.85));
  mask.reset();
  metrics.set("slabs", ex.slabs);
  lap("extract");
  if (ex.triangles.empty()) throw StageFailure("the surface is empty");

  // 5. Physical coordinates, outward orientation, the mesh.
  progress.report(0.85, "building the mesh");
  const ImageVolume& g = f.geometry;
  auto world = [&](std::size_t v) {
    const Vec3 p = ex.index(v);
    return g.worldPoint(p.x(), p.y(), p.z());
  };
  // Flying edges orients triangles outward in index space; a mirroring direction turns them.
  if (g.direction.determinant() < 0)
    for (Triangle& t : ex.triangles) std::swap(t[1], t[2]);
  result.mesh = std::make_shared<SurfaceMesh>();
  SurfaceQuality q;
  std::size_t components = 0, duplicated = 0;
  if (buildClosedManifold(ex.triangles, ex.points.size(), world, *result.mesh, &components)) {
    // Built as a closed, consistently oriented manifold: its topology is known.
    ex.points = decltype(ex.points)();  // freed (`= {}` would only clear it)
    lap("mesh");
    std::vector<Vec3> points;
    detail::reserveHuge(points, result.mesh->n_vertices());
    points.resize(result.mesh->n_vertices());
    tbb::parallel_for(std::size_t(0), points.size(),
                      [&](std::size_t v) { points[v] = result.mesh->position(SurfaceMesh::VertexHandle(int(v))); });
    measureTriangles(points, ex.triangles, q);
    q.vertices = points.size();
    q.edges = result.mesh->n_edges();
    q.components = components;
    q.euler = std::int64_t(q.vertices) - std::int64_t(q.edges) + std::int64_t(q.triangles);
    q.closed = q.manifold = q.consistentlyOriented = q.orientable = true;
    const std::int64_t twiceGenus = 2 * std::int64_t(q.components) - q.euler;
    if (twiceGenus >= 0 && twiceGenus % 2 == 0) q.genus = twiceGenus / 2;
  } else {
    // Not a closed manifold as it stands (a bug, or an unused vertex): built as any triangle soup
    // and measured, to say how.
    TriangleArrays arrays;
    arrays.points.resize(ex.points.size());
    tbb::parallel_for(std::size_t(0), arrays.points.size(), [&](std::size_t v) { arrays.points[v] = world(v); });
    ex.points = decltype(ex.points)();  // freed (`= {}` would only clear it)
    arrays.triangles = std::move(ex.triangles);
    SurfaceBuildReport report;
    buildSurfaceMesh(arrays, *result.mesh, &report);
    lap("mesh");
    q = analyzeSurface(arrays.points, arrays.triangles);
    duplicated = report.duplicatedVertices;
  }
  lap("check");
  addSurfaceMetrics(metrics, q, false);
  if (!q.closed || !q.manifold || duplicated)
    throw StageFailure("internal error: the iso-surface is not a closed manifold (" + std::to_string(q.boundaryEdges) +
                       " border edges, " + std::to_string(q.nonManifoldEdges) + " non-manifold edges)");
  result.log.push_back(std::to_string(q.triangles) + " triangles in " + std::to_string(q.components) + " parts, area " +
                       util::formatDouble(q.area) + (image.unit.empty() ? "" : " " + image.unit + "²"));
  progress.report(1.0);
  return result;
}

}  // namespace bimesh
