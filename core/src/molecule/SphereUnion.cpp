#include "molecule/SphereUnion.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace bimesh::molecule {
namespace {

constexpr double kTwoPi = 2 * M_PI;

// A buried piece [from, to] of a circle (radians, from in [0, 2 pi)), and the spheres whose
// surfaces bound it (they meet the circle at its ends).
struct Interval {
  double from, to;
  int startSphere, endSphere;
};

Vec3 arcPoint(const Arc& a, double t) { return a.centre + a.radius * (std::cos(t) * a.e1 + std::sin(t) * a.e2); }

}  // namespace

PointCells::PointCells(const std::vector<Vec3>& points, double cell) {
  if (points.empty()) return;
  BoundingBox box;
  for (const Vec3& p : points) box.extend(p);
  const Vec3 size = box.size();
  // At most ~16 M cells, whatever the spread of the points.
  cell_ = std::max({cell, 1e-9, std::cbrt(std::max(1.0, size.prod()) / double(1 << 24))});
  inverseCell_ = 1 / cell_;
  origin_ = box.min;
  for (int a = 0; a < 3; ++a) dims_[a] = int(std::floor(size[a] / cell_)) + 1;
  const std::size_t cells = std::size_t(dims_[0]) * dims_[1] * dims_[2];
  start_.assign(cells + 1, 0);
  std::vector<std::uint32_t> cellOf(points.size());
  for (std::size_t n = 0; n < points.size(); ++n) {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a) c[a] = std::min(dims_[a] - 1, int((points[n][a] - origin_[a]) / cell_));
    cellOf[n] = std::uint32_t((std::size_t(c[2]) * dims_[1] + c[1]) * dims_[0] + c[0]);
    ++start_[cellOf[n] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  order_.resize(points.size());
  sorted_.resize(points.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t n = 0; n < points.size(); ++n) {
    const std::uint32_t at = fill[cellOf[n]]++;
    order_[at] = std::uint32_t(n);
    sorted_[at] = points[n];
  }
}

SphereUnion::SphereUnion(std::vector<Sphere> spheres, double sampleSpacing, const Progress* progress)
    : spheres_(std::move(spheres)), spacing_(sampleSpacing) {
  const std::size_t n = spheres_.size();
  std::vector<Vec3> centres(n);
  for (std::size_t i = 0; i < n; ++i) {
    centres[i] = spheres_[i].center;
    maxRadius_ = std::max(maxRadius_, spheres_[i].radius);
  }
  // Cells of half the largest radius: queries reach a radius plus a few Å, and scan little beyond.
  sphereCells_ = PointCells(centres, std::max(0.5 * maxRadius_, 1e-6));

  // Spheres inside another one (or repeating one) have no surface and bury nothing new.
  visible_.assign(n, 1);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    const Sphere& s = spheres_[i];
    sphereCells_.forEachNear(s.center, s.radius + maxRadius_, [&](std::uint32_t j, const Vec3&) {
      if (j == i || !visible_[i]) return;
      const Sphere& t = spheres_[j];
      const double d = (t.center - s.center).norm();
      const bool inside = d + s.radius <= t.radius + 1e-12;
      const bool repeat = d <= 1e-12 && s.radius == t.radius;
      if (inside && (!repeat || j < i)) visible_[i] = 0;
    });
  });
  hidden_ = std::size_t(std::count(visible_.begin(), visible_.end(), 0));

  std::vector<std::vector<std::uint32_t>> lists(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    if (!visible_[i]) return;
    const Sphere& s = spheres_[i];
    sphereCells_.forEachNear(s.center, s.radius + maxRadius_, [&](std::uint32_t j, const Vec3&) {
      if (j != i && visible_[j] && (spheres_[j].center - s.center).norm() < s.radius + spheres_[j].radius) lists[i].push_back(j);
    });
    // Nearest first: they bury the most, so burial tests stop early.
    std::sort(lists[i].begin(), lists[i].end(), [&](std::uint32_t a, std::uint32_t b) {
      const double da = (spheres_[a].center - s.center).squaredNorm(), db = (spheres_[b].center - s.center).squaredNorm();
      return da < db || (da == db && a < b);
    });
  });
  neighbourStart_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) neighbourStart_[i + 1] = neighbourStart_[i] + std::uint32_t(lists[i].size());
  neighbours_.reserve(neighbourStart_[n]);
  for (const auto& l : lists) neighbours_.insert(neighbours_.end(), l.begin(), l.end());
  if (progress) progress->throwIfCancelled();
  buildArcs(progress);
  if (progress) progress->throwIfCancelled();
  buildSamples();
}

bool SphereUnion::buriedByNeighbour(const Vec3& q, int sphere) const {
  for (std::uint32_t n = neighbourStart_[sphere]; n < neighbourStart_[sphere + 1]; ++n) {
    const Sphere& t = spheres_[neighbours_[n]];
    const double r = t.radius - 1e-9;
    if ((q - t.center).squaredNorm() < r * r) return true;
  }
  return false;
}

void SphereUnion::buildArcs(const Progress* progress) {
  const std::size_t n = spheres_.size();
  std::vector<std::vector<Arc>> arcsOf(n);
  std::vector<std::vector<Vec3>> verticesOf(n);
  std::vector<std::vector<std::array<std::uint32_t, 3>>> vertexSpheresOf(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    if (!visible_[i]) return;
    if (progress && (i & 255) == 0) progress->throwIfCancelled();
    const Sphere& si = spheres_[i];
    std::vector<Interval> buried;
    for (std::uint32_t a = neighbourStart_[i]; a < neighbourStart_[i + 1]; ++a) {
      const std::uint32_t j = neighbours_[a];
      if (j < i) continue;  // each circle once
      const Sphere& sj = spheres_[j];
      const Vec3 axisVector = sj.center - si.center;
      const double d = axisVector.norm();
      const Vec3 axis = axisVector / d;
      const double h = (d * d + si.radius * si.radius - sj.radius * sj.radius) / (2 * d);
      const double rho2 = si.radius * si.radius - h * h;
      if (rho2 <= 1e-18) continue;  // touching in a point
      Arc circle;
      circle.centre = si.center + h * axis;
      circle.radius = std::sqrt(rho2);
      circle.axis = axis;
      circle.e1 = axis.unitOrthogonal();
      circle.e2 = axis.cross(circle.e1);
      circle.spheres = {std::uint32_t(i), j};
      buried.clear();
      bool whollyBuried = false;
      for (std::uint32_t b = neighbourStart_[i]; b < neighbourStart_[i + 1] && !whollyBuried; ++b) {
        const std::uint32_t k = neighbours_[b];
        if (k == j) continue;
        const Sphere& sk = spheres_[k];
        // |centre + rho u(t) - c_k|^2 < r_k^2  <=>  cos(t - phi) > C
        const Vec3 w = sk.center - circle.centre;
        const double reach = sk.radius + circle.radius;
        if (w.squaredNorm() >= reach * reach) continue;  // too far to touch the circle
        const double x = w.dot(circle.e1), y = w.dot(circle.e2);
        const double planar = std::hypot(x, y);
        const double excess = w.squaredNorm() + rho2 - sk.radius * sk.radius;
        if (planar < 1e-12) {
          whollyBuried = excess < 0;
          continue;
        }
        const double c = excess / (2 * circle.radius * planar);
        if (c >= 1) continue;
        if (c <= -1) {
          whollyBuried = true;
          continue;
        }
        const double half = std::acos(c);
        double from = std::atan2(y, x) - half;
        from -= kTwoPi * std::floor(from / kTwoPi);
        const double to = from + 2 * half;
        if (to <= kTwoPi) {
          buried.push_back({from, to, int(k), int(k)});
        } else {
          buried.push_back({from, kTwoPi, int(k), -1});
          buried.push_back({0, to - kTwoPi, -1, int(k)});
        }
      }
      if (whollyBuried) continue;
      if (buried.empty()) {
        circle.from = 0;
        circle.to = kTwoPi;
        circle.start = arcPoint(circle, circle.from);
        circle.finish = arcPoint(circle, circle.to);
        arcsOf[i].push_back(circle);
        continue;
      }
      // Merge the buried pieces; the gaps between them are exposed.
      std::sort(buried.begin(), buried.end(), [](const Interval& p, const Interval& q) { return p.from < q.from; });
      std::vector<Interval> merged{buried[0]};
      for (std::size_t m = 1; m < buried.size(); ++m) {
        Interval& last = merged.back();
        if (buried[m].from <= last.to) {
          if (buried[m].to > last.to) {
            last.to = buried[m].to;
            last.endSphere = buried[m].endSphere;
          }
        } else {
          merged.push_back(buried[m]);
        }
      }
      // A piece that runs over 2 pi continues the first one.
      if (merged.size() > 1 && merged.back().to >= kTwoPi && merged.front().from <= 0) {
        merged.front().from = merged.back().from - kTwoPi;
        merged.front().startSphere = merged.back().startSphere;
        merged.pop_back();
      }
      if (merged.size() == 1 && merged[0].to - merged[0].from >= kTwoPi) continue;
      for (std::size_t m = 0; m < merged.size(); ++m) {
        const Interval& before = merged[m];
        const Interval& after = merged[(m + 1) % merged.size()];
        Arc arc = circle;
        arc.from = before.to;
        arc.to = after.from + (m + 1 == merged.size() ? kTwoPi : 0);
        if (arc.to <= arc.from) continue;
        arc.start = arcPoint(arc, arc.from);
        arc.finish = arcPoint(arc, arc.to);
        arcsOf[i].push_back(arc);
        // Each point where three spheres meet ends arcs on three circles; keep it once.
        if (before.endSphere > int(j)) {
          verticesOf[i].push_back(arc.start);
          vertexSpheresOf[i].push_back({std::uint32_t(i), j, std::uint32_t(before.endSphere)});
        }
        if (after.startSphere > int(j)) {
          verticesOf[i].push_back(arc.finish);
          vertexSpheresOf[i].push_back({std::uint32_t(i), j, std::uint32_t(after.startSphere)});
        }
      }
    }
  });
  for (std::size_t i = 0; i < n; ++i) {
    arcs_.insert(arcs_.end(), arcsOf[i].begin(), arcsOf[i].end());
    vertices_.insert(vertices_.end(), verticesOf[i].begin(), verticesOf[i].end());
    vertexSpheres_.insert(vertexSpheres_.end(), vertexSpheresOf[i].begin(), vertexSpheresOf[i].end());
  }
  arcStart_.assign(n + 1, 0);
  for (const Arc& a : arcs_) ++arcStart_[a.spheres[0] + 1], ++arcStart_[a.spheres[1] + 1];
  for (std::size_t i = 0; i < n; ++i) arcStart_[i + 1] += arcStart_[i];
  arcsOfSphere_.resize(arcStart_[n]);
  std::vector<std::uint32_t> fill(arcStart_.begin(), arcStart_.end() - 1);
  for (std::size_t a = 0; a < arcs_.size(); ++a)
    for (std::uint32_t sphere : arcs_[a].spheres) arcsOfSphere_[fill[sphere]++] = std::uint32_t(a);
}

SphereUnion::Nearest SphereUnion::nearestOnCrease(const Vec3& p, std::uint32_t a, std::uint32_t b) const {
  Nearest best;
  if (a >= spheres_.size() || b >= spheres_.size()) return best;
  for (std::uint32_t k = arcStart_[a]; k < arcStart_[a + 1]; ++k) {
    const Arc& arc = arcs_[arcsOfSphere_[k]];
    if (arc.spheres[0] != b && arc.spheres[1] != b) continue;
    double distance;
    Vec3 point;
    if (patchDistance(p, {Patch::Arc, arcsOfSphere_[k]}, distance, point) && distance < best.distance) {
      best.distance = distance;
      best.point = point;
      best.spheres = {std::int32_t(arc.spheres[0]), std::int32_t(arc.spheres[1]), -1};
    }
  }
  return best;
}

void SphereUnion::buildSamples() {
  const std::size_t n = spheres_.size();
  // Spheres: a Fibonacci lattice, exposed points only. A sphere with exposed parts has arcs on
  // its boundary unless nothing overlaps it.
  std::vector<char> hasArcs(n, 0);
  for (const Arc& a : arcs_) hasArcs[a.spheres[0]] = hasArcs[a.spheres[1]] = 1;
  std::vector<std::vector<Vec3>> onSphere(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    if (!visible_[i] || (!hasArcs[i] && neighbourStart_[i + 1] > neighbourStart_[i])) return;
    const Sphere& s = spheres_[i];
    const int count = std::max(12, int(std::ceil(4 * M_PI * s.radius * s.radius / (spacing_ * spacing_))));
    const double golden = M_PI * (3 - std::sqrt(5.0));
    for (int k = 0; k < count; ++k) {
      const double z = 1 - (2 * k + 1) / double(count), r = std::sqrt(1 - z * z), t = golden * k;
      const Vec3 q = s.center + s.radius * Vec3(r * std::cos(t), r * std::sin(t), z);
      if (!buriedByNeighbour(q, int(i))) onSphere[i].push_back(q);
    }
  });
  for (std::size_t i = 0; i < n; ++i)
    for (const Vec3& q : onSphere[i]) {
      samples_.push_back(q);
      owners_.push_back({Patch::Sphere, std::uint32_t(i)});
    }
  for (std::size_t a = 0; a < arcs_.size(); ++a) {
    const Arc& arc = arcs_[a];
    const int count = std::max(2, int(std::ceil((arc.to - arc.from) * arc.radius / spacing_)) + 1);
    for (int k = 0; k < count; ++k) {
      samples_.push_back(arcPoint(arc, arc.from + (arc.to - arc.from) * k / (count - 1)));
      owners_.push_back({Patch::Arc, std::uint32_t(a)});
    }
  }
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    samples_.push_back(vertices_[v]);
    owners_.push_back({Patch::Vertex, std::uint32_t(v)});
  }
  // Queries reach about a probe radius and two spacings: cells of four spacings hold runs long
  // enough to be skipped whole (1CRN's SES: 17 % fewer instructions than cells of two).
  sampleCells_ = PointCells(samples_, std::max(4 * spacing_, 0.25 * maxRadius_));
  const std::size_t cells = sampleCells_.cellCount();
  cellRuns_.assign(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c) {
    cellRuns_[c] = std::uint32_t(runs_.size());
    const std::uint32_t end = sampleCells_.cellStart(c + 1);
    for (std::uint32_t begin = sampleCells_.cellStart(c); begin < end;) {
      const Owner owner = owners_[sampleCells_.indexAt(begin)];
      std::uint32_t stop = begin + 1;
      while (stop < end && owners_[sampleCells_.indexAt(stop)] == owner) ++stop;
      BoundingBox box;
      for (std::uint32_t n = begin; n < stop; ++n) box.extend(sampleCells_.pointAt(n));
      SampleRun run{box.center(), 0.0, begin, stop};
      for (std::uint32_t n = begin; n < stop; ++n) run.radius = std::max(run.radius, (sampleCells_.pointAt(n) - run.centre).norm());
      run.radius += 1e-9;  // so rounding never puts a sample outside
      runs_.push_back(run);
      begin = stop;
    }
  }
  cellRuns_[cells] = std::uint32_t(runs_.size());
}

std::array<std::int32_t, 3> SphereUnion::spheresOf(Owner owner) const {
  switch (owner.patch) {
    case Patch::Sphere: return {std::int32_t(owner.index), -1, -1};
    case Patch::Arc: return {std::int32_t(arcs_[owner.index].spheres[0]), std::int32_t(arcs_[owner.index].spheres[1]), -1};
    case Patch::Vertex: {
      const auto& v = vertexSpheres_[owner.index];
      return {std::int32_t(v[0]), std::int32_t(v[1]), std::int32_t(v[2])};
    }
  }
  return {-1, -1, -1};
}

bool SphereUnion::patchDistance(const Vec3& p, Owner owner, double& distance, Vec3& point) const {
  switch (owner.patch) {
    case Patch::Sphere: {  // the radial projection, if it is not inside a neighbour
      const Sphere& s = spheres_[owner.index];
      const Vec3 v = p - s.center;
      const double d = v.norm();
      if (d < 1e-12) return false;
      point = s.center + (s.radius / d) * v;
      distance = std::abs(d - s.radius);
      return !buriedByNeighbour(point, int(owner.index));
    }
    case Patch::Arc: {
      const Arc& arc = arcs_[owner.index];
      const Vec3 w = p - arc.centre;
      const Vec3 planar = w - w.dot(arc.axis) * arc.axis;
      const double r = planar.norm();
      if (r < 1e-12) {
        point = arc.start;
      } else {
        double t = std::atan2(planar.dot(arc.e2), planar.dot(arc.e1));
        t -= kTwoPi * std::floor((t - arc.from) / kTwoPi);  // into [from, from + 2 pi)
        if (t <= arc.to) {
          point = arc.centre + (arc.radius / r) * planar;
        } else {
          point = (p - arc.start).squaredNorm() <= (p - arc.finish).squaredNorm() ? arc.start : arc.finish;
        }
      }
      distance = (p - point).norm();
      return true;
    }
    case Patch::Vertex:
      point = vertices_[owner.index];
      distance = (p - point).norm();
      return true;
  }
  return false;
}

SphereUnion::Nearest SphereUnion::nearest(const Vec3& p, double radius, std::int64_t* hint, double closeEnough) const {
  Nearest best;
  auto boundAt = [&](std::int64_t sample, double distance2) {
    best.distance = std::sqrt(distance2);
    best.point = samples_[std::size_t(sample)];
    best.spheres = spheresOf(owners_[std::size_t(sample)]);
    best.bound = true;
    return best;
  };
  // The nearest sample is within the lattice's covering radius (< spacing) of the nearest
  // point's patch, so that patch has a sample within nearest + 2 spacings.
  double reach = radius + 2 * spacing_;
  if (hint && *hint >= 0) {
    const double hint2 = (samples_[std::size_t(*hint)] - p).squaredNorm();
    // Close enough already: no search (the usual case for neighbouring queries).
    if (hint2 < closeEnough * closeEnough) return boundAt(*hint, hint2);
    reach = std::min(reach, std::sqrt(hint2) + 2 * spacing_);
  }
  // The nearest sample, in a ball that grows until it holds one: the ball of `reach` would give
  // the same one (on a tie, the last in cell order) after scanning more. A hint's sample is in
  // the ball of its distance, so the search starts there.
  const double reach2 = reach * reach;
  double nearest2 = reach2, nearest = reach;
  std::int64_t nearestSample = -1;
  double r = std::min(reach, 2 * spacing_);
  if (hint && *hint >= 0) r = std::max(r, std::min(reach, std::sqrt((samples_[std::size_t(*hint)] - p).squaredNorm())));
  for (;; r = std::min(reach, 2 * r)) {
    const double r2 = std::min(r * r, reach2);
    sampleCells_.forEachRowNear(p, r, [&](std::size_t firstCell, std::size_t endCell) {
      for (std::uint32_t u = cellRuns_[firstCell]; u < cellRuns_[endCell]; ++u) {
        const SampleRun& run = runs_[u];
        const double within = run.radius + std::min(r, nearest);
        if ((run.centre - p).squaredNorm() > within * within) continue;
        for (std::uint32_t n = run.begin; n < run.end; ++n) {
          const double d2 = (sampleCells_.pointAt(n) - p).squaredNorm();
          if (d2 <= r2 && d2 <= nearest2) {
            nearest2 = d2;
            nearest = std::sqrt(d2);
            nearestSample = sampleCells_.indexAt(n);
          }
        }
      }
    });
    if (nearestSample >= 0 || r >= reach) break;
  }
  if (hint) *hint = nearestSample;
  if (nearestSample < 0) return best;
  if (nearest2 < closeEnough * closeEnough) return boundAt(nearestSample, nearest2);  // enough for the caller
  const double candidate = std::sqrt(nearest2) + 2 * spacing_;
  // The patches already measured, as (kind, index) keys; a bit per key's hash says at once that
  // most have not been.
  std::array<std::uint64_t, 24> seen;
  std::size_t seenCount = 0;
  std::uint64_t seenBits = 0;
  auto consider = [&](Owner o) {
    const std::uint64_t key = std::uint64_t(o.patch) << 32 | o.index;
    const std::uint64_t bit = std::uint64_t(1) << ((key * 0x9E3779B97F4A7C15ull) >> 58);
    if ((seenBits & bit) && std::find(seen.begin(), seen.begin() + seenCount, key) != seen.begin() + seenCount) return;
    seenBits |= bit;
    if (seenCount < seen.size()) seen[seenCount++] = key;
    double distance;
    Vec3 point;
    if (patchDistance(p, o, distance, point) && distance < best.distance && distance < radius) {
      best.distance = distance;
      best.point = point;
      best.spheres = spheresOf(o);
    }
  };
  // The patches with a sample within `candidate` (and `reach`), in cell order: one sample of a
  // run is enough.
  const double limit = std::min(candidate, reach), limit2 = std::min(reach2, candidate * candidate);
  sampleCells_.forEachRowNear(p, limit, [&](std::size_t firstCell, std::size_t endCell) {
    for (std::uint32_t u = cellRuns_[firstCell]; u < cellRuns_[endCell]; ++u) {
      const SampleRun& run = runs_[u];
      const double within = run.radius + limit;
      if ((run.centre - p).squaredNorm() > within * within) continue;
      for (std::uint32_t n = run.begin; n < run.end; ++n) {
        if ((sampleCells_.pointAt(n) - p).squaredNorm() > limit2) continue;
        const Owner o = owners_[sampleCells_.indexAt(n)];
        consider(o);
        // A sphere's exposed part may be too small to hold a sample of its own; its arcs have some.
        if (o.patch == Patch::Arc)
          for (std::uint32_t sphere : arcs_[o.index].spheres) consider({Patch::Sphere, sphere});
        break;
      }
    }
  });
  return best;
}

}  // namespace bimesh::molecule
