#include <bimesh/core/Error.h>
#include <bimesh/edit/Smooth.h>
#include <bimesh/edit/SurfaceEditing.h>
#include <bimesh/remesh/SurfaceImprove.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace bimesh {
namespace {

using VH = SurfaceMesh::VertexHandle;
using FH = SurfaceMesh::FaceHandle;

std::array<Vec3, 3> corners(const SurfaceMesh& m, FH f) {
  auto it = m.cfv_begin(f);
  const Vec3 a = m.position(*it), b = m.position(*++it), c = m.position(*++it);
  return {a, b, c};
}

Vec3 areaNormal(const std::array<Vec3, 3>& p) { return (p[1] - p[0]).cross(p[2] - p[0]); }

double signedVolume(const SurfaceMesh& m) {
  double v = 0;
  for (FH f : m.faces()) {
    const auto p = corners(m, f);
    v += p[0].dot(p[1].cross(p[2])) / 6.0;
  }
  return v;
}

// Moves v to q unless a face of its fan would turn over or lose most of its area.
bool moveKeepsFan(SurfaceMesh& m, VH v, const Vec3& q) {
  const Vec3 p = m.position(v);
  std::vector<Vec3> before;
  for (FH f : m.vf_range(v)) before.push_back(areaNormal(corners(m, f)));
  m.set_point(v, SurfaceMesh::toPoint(q));
  std::size_t i = 0;
  for (FH f : m.vf_range(v)) {
    const Vec3 now = areaNormal(corners(m, f));
    if (now.dot(before[i]) <= 0.1 * before[i].squaredNorm() && before[i].squaredNorm() > 0) {
      m.set_point(v, SurfaceMesh::toPoint(p));
      return false;
    }
    ++i;
  }
  return true;
}

void bilateralSmooth(SurfaceMesh& m, const SmoothOptions& o, const Progress& progress, SmoothReport& rep) {
  const std::size_t nf = m.n_faces();
  // Neighbours of each face: the faces sharing a vertex with it.
  std::vector<std::vector<std::uint32_t>> neighbours(nf);
  tbb::parallel_for(std::size_t(0), nf, [&](std::size_t i) {
    const FH f = FH(int(i));
    for (VH v : m.fv_range(f))
      for (FH g : m.vf_range(v))
        if (std::find(neighbours[i].begin(), neighbours[i].end(), std::uint32_t(g.idx())) == neighbours[i].end())
          neighbours[i].push_back(std::uint32_t(g.idx()));
  });
  std::vector<Vec3> normal(nf), centre(nf), filtered(nf);
  std::vector<double> area(nf);
  const double rangeScale = 1.0 / (2.0 * o.sharpness * o.sharpness);
  for (int it = 0; it < o.iterations; ++it) {
    progress.throwIfCancelled();
    progress.report(std::size_t(it), std::size_t(o.iterations), "bilateral normal filtering");
    double spacing = 0;
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < nf; ++i) {
      const auto p = corners(m, FH(int(i)));
      const Vec3 n = areaNormal(p);
      area[i] = 0.5 * n.norm();
      normal[i] = area[i] > 0 ? Vec3(n / (2 * area[i])) : Vec3::Zero();
      centre[i] = (p[0] + p[1] + p[2]) / 3.0;
    }
    for (std::size_t i = 0; i < nf; ++i)
      for (FH g : m.ff_range(FH(int(i)))) {
        spacing += (centre[i] - centre[g.idx()]).norm();
        ++pairs;
      }
    spacing = pairs ? spacing / double(pairs) : 1.0;
    const double spaceScale = 1.0 / (2.0 * spacing * spacing);
    filtered = normal;
    for (int pass = 0; pass < 3; ++pass) {
      std::vector<Vec3> next(nf);
      tbb::parallel_for(std::size_t(0), nf, [&](std::size_t i) {
        Vec3 sum = Vec3::Zero();
        for (std::uint32_t j : neighbours[i]) {
          const double ws = std::exp(-(centre[i] - centre[j]).squaredNorm() * spaceScale);
          const double wr = std::exp(-(filtered[i] - filtered[j]).squaredNorm() * rangeScale);
          sum += area[j] * ws * wr * filtered[j];
        }
        const double len = sum.norm();
        next[i] = len > 0 ? Vec3(sum / len) : filtered[i];
      });
      filtered.swap(next);
    }
    // Vertices move so that their faces take the filtered normals (Sun et al.).
    for (int step = 0; step < 10; ++step) {
      progress.throwIfCancelled();
      for (VH v : m.vertices()) {
        if (m.is_boundary(v)) continue;
        const Vec3 p = m.position(v);
        Vec3 move = Vec3::Zero();
        int faces = 0;
        for (FH f : m.vf_range(v)) {
          const auto c = corners(m, f);
          const Vec3& n = filtered[f.idx()];
          move += n * n.dot((c[0] + c[1] + c[2]) / 3.0 - p);
          ++faces;
        }
        if (faces == 0 || move.squaredNorm() == 0) continue;
        if (moveKeepsFan(m, v, p + move / double(faces))) ++rep.moves;
        else ++rep.refused;
      }
    }
  }
}

// Moves the inner vertices along their normals until the signed volume is `target` again.
void restoreVolume(SurfaceMesh& m, double target) {
  for (int round = 0; round < 4; ++round) {
    double movable = 0;
    std::vector<Vec3> normals(m.n_vertices(), Vec3::Zero());
    for (FH f : m.faces()) {
      const auto p = corners(m, f);
      const Vec3 n = areaNormal(p);
      for (VH v : m.fv_range(f)) normals[v.idx()] += n;
    }
    for (VH v : m.vertices())
      if (!m.is_boundary(v)) movable += 0.5 * normals[v.idx()].norm() / 3.0;
    const double delta = movable > 0 ? (target - signedVolume(m)) / movable : 0.0;
    if (std::abs(delta) == 0) return;
    for (VH v : m.vertices()) {
      if (m.is_boundary(v) || normals[v.idx()].squaredNorm() == 0) continue;
      m.set_point(v, m.point(v) + SurfaceMesh::toPoint(delta * normals[v.idx()].normalized()));
    }
  }
}

void smoothPiece(SurfaceMesh& m, const SmoothOptions& o, const Progress& progress, SmoothReport& rep) {
  rep.volumeBefore = signedVolume(m);
  if (o.method == SmoothOptions::Method::Bilateral) {
    bilateralSmooth(m, o, progress.subRange(0.0, 0.95), rep);
  } else {
    SmoothingOptions normalBased;
    normalBased.iterations = o.iterations;
    normalBased.featureAngle = o.featureAngle;
    normalBased.keepAngles = o.keepAngles;
    const Progress smoothing = progress.subRange(0.0, 0.95);
    const SmoothingReport r = smoothNormalBased(m, normalBased, {}, &smoothing);
    rep.moves = r.moves;
    rep.refused = r.refused;
  }
  if (o.preserveVolume) restoreVolume(m, rep.volumeBefore);
  rep.volumeAfter = signedVolume(m);
}

}  // namespace

SurfaceMesh smoothSurface(const SurfaceMesh& input, const SmoothOptions& o, const Progress& progress, SmoothReport* report) {
  SmoothReport local;
  SmoothReport& rep = report ? *report : local;
  rep = {};
  SurfaceMesh mesh = withoutInputRecords(input);
  bool all = true, any = false;
  for (FH f : mesh.faces()) {
    const bool in = o.region.empty() || (std::size_t(f.idx()) < o.region.size() && o.region[f.idx()]);
    all &= in;
    any |= in;
  }
  if (!any) throw InputError("the face selection is empty");
  if (all) {
    smoothPiece(mesh, o, progress, rep);
    return mesh;
  }
  // Only the region: smoothed as a patch whose border stays; its vertices are the surface's, so
  // the new positions go straight back (the connectivity is the same).
  SurfaceMesh patch = extractPatch(mesh, o.region);
  smoothPiece(patch, o, progress, rep);
  OpenMesh::VPropHandleT<int> origin;
  patch.get_property_handle(origin, kOriginProperty);
  for (VH v : patch.vertices())
    if (const int source = patch.property(origin, v) - 1; source >= 0) mesh.set_point(VH(source), patch.point(v));
  return mesh;
}

}  // namespace bimesh
