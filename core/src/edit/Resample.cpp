#include <bimesh/core/Error.h>
#include <bimesh/edit/Resample.h>
#include <bimesh/edit/SurfaceEditing.h>
#include <bimesh/geometry/SelfIntersection.h>
#include <bimesh/geometry/SurfaceDistance.h>
#include <bimesh/geometry/TriangleBvh.h>
#include <bimesh/quality/Quality.h>
#include <bimesh/remesh/SurfaceImprove.h>

#include "mesh/MeshOperations.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalDeviationT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <deque>
#include <limits>
#include <set>
#include <unordered_map>

namespace bimesh {
namespace {

using VH = SurfaceMesh::VertexHandle;
using FH = SurfaceMesh::FaceHandle;
using HH = SurfaceMesh::HalfedgeHandle;
using EH = SurfaceMesh::EdgeHandle;

constexpr double kDeg = 180.0 / M_PI;

double minAngleOf(const SurfaceMesh& m) {
  double lo = 180;
  for (FH f : m.faces()) {
    auto it = m.cfv_begin(f);
    const Vec3 a = m.position(*it), b = m.position(*++it), c = m.position(*++it);
    const auto t = triangleAngles(a, b, c);
    lo = std::min({lo, t[0], t[1], t[2]});
  }
  return m.n_faces() ? lo : 0.0;
}

bool coversAll(const SurfaceMesh& m, const std::vector<char>& region) {
  if (region.empty()) return true;
  for (FH f : m.faces())
    if (std::size_t(f.idx()) >= region.size() || !region[f.idx()]) return false;
  return true;
}

bool coversNone(const SurfaceMesh& m, const std::vector<char>& region) {
  for (FH f : m.faces())
    if (std::size_t(f.idx()) < region.size() && region[f.idx()]) return false;
  return true;
}

std::size_t countOf(const std::vector<char>& region) {
  return std::size_t(std::count_if(region.begin(), region.end(), [](char c) { return c != 0; }));
}

// ---------------------------------------------------------------------------------------------
// Work on a region: the region's faces are cut out as a patch (its vertices remember where they
// came from), remeshed by themselves with their border fixed, and put back in place of the
// faces they were cut from. The faces around stay exactly as they were.

// The edges of a region's border (of a patch, or of a face mask on a surface) and, at any point,
// the nearest of them: its length and how far it is.
class BorderField {
public:
  void add(const Vec3& a, const Vec3& b) {
    const std::int32_t i = std::int32_t(segments_.points.size());
    segments_.triangles.push_back({i, i + 1, i + 1});  // a segment as a flat triangle (a, b, b)
    segments_.points.push_back(a);
    segments_.points.push_back(b);
    length_.push_back((b - a).norm());
  }
  void build() {
    if (!segments_.triangles.empty()) tree_ = TriangleBvh(segments_.points, segments_.triangles);
  }
  bool empty() const { return tree_.empty(); }
  // {distance to the border, length of the nearest border edge}
  std::pair<double, double> nearest(const Vec3& p) const {
    const TriangleBvh::ClosestHit hit = tree_.closest(p);
    return {std::sqrt(hit.distanceSquared), length_[hit.triangle]};
  }

  static BorderField ofPatch(const SurfaceMesh& patch) {
    BorderField field;
    for (const auto& loop : boundaryLoops(patch))
      for (HH h : loop) field.add(patch.position(patch.from_vertex_handle(h)), patch.position(patch.to_vertex_handle(h)));
    field.build();
    return field;
  }
  // The edges between a face of the region and a face (or the hole) outside it.
  static BorderField ofRegion(const SurfaceMesh& m, const std::vector<char>& region) {
    BorderField field;
    auto in = [&](FH f) { return f.is_valid() && region[f.idx()]; };
    for (HH h : m.halfedges())
      if (in(m.face_handle(h)) && !in(m.face_handle(m.opposite_halfedge_handle(h))))
        field.add(m.position(m.from_vertex_handle(h)), m.position(m.to_vertex_handle(h)));
    field.build();
    return field;
  }

private:
  TriangleArrays segments_;
  std::vector<double> length_;
  TriangleBvh tree_;
};

// Edge length wanted in a patch: the border's own length at the border, blending smoothly
// (smoothstep) into the target over about two of the longer of both.
class BlendedSizing {
public:
  BlendedSizing(const SurfaceMesh& patch, double target) : target_(target), border_(BorderField::ofPatch(patch)) {}
  double operator()(const Vec3& p) const {
    if (border_.empty()) return target_;
    const auto [distance, length] = border_.nearest(p);
    double s = std::clamp(distance / (2.0 * std::max(length, target_)), 0.0, 1.0);
    s = s * s * (3 - 2 * s);
    return length + (target_ - length) * s;
  }

private:
  double target_;
  BorderField border_;
};

// Guards. A patch's border vertices are the only ones it shares with the rest of the surface,
// so the one way a remeshed patch can fail to fit back is an edge inside it between two border
// vertices that the surface already joins outside (that edge would get three faces) or that are
// copies of one surface vertex. Each such pair gets a guard: a face of its own on the two
// vertices and a new one, all of its edges border edges. The remeshing never touches border
// edges and vertices, and it never makes an edge that exists already, so it never makes these.
constexpr int kGuardOrigin = -1;  // kOriginProperty of a guard's third vertex

std::size_t addGuards(SurfaceMesh& patch, const SurfaceMesh& surface) {
  OpenMesh::VPropHandleT<int> origin;
  if (!patch.get_property_handle(origin, kOriginProperty)) return 0;
  std::unordered_multimap<int, VH> copies;  // surface vertex -> its border vertices in the patch
  for (VH v : patch.vertices())
    if (patch.is_boundary(v) && patch.property(origin, v) > 0) copies.emplace(patch.property(origin, v) - 1, v);
  std::set<std::pair<int, int>> pairs;
  for (const auto& [o, v] : copies) {
    auto consider = [&, v = v](int surfaceVertex) {
      const auto [lo, hi] = copies.equal_range(surfaceVertex);
      for (auto it = lo; it != hi; ++it) {
        const VH w = it->second;
        if (w != v && !patch.find_halfedge(v, w).is_valid()) pairs.insert(std::minmax(v.idx(), w.idx()));
      }
    };
    consider(o);
    for (VH n : surface.vv_range(surface.vertex_handle(o))) consider(n.idx());
  }
  std::size_t added = 0;
  for (const auto& [i, j] : pairs) {
    const VH a = patch.vertex_handle(i), b = patch.vertex_handle(j);
    const Vec3 pa = patch.position(a), pb = patch.position(b);
    const Vec3 along = pb - pa;
    const Vec3 aside = along.norm() > 0 ? Vec3(along.unitOrthogonal()) : Vec3::UnitX();
    const VH g = patch.add_vertex(SurfaceMesh::toPoint(0.5 * (pa + pb) + 0.5 * std::max(along.norm(), 1e-9) * aside));
    patch.property(origin, g) = kGuardOrigin;
    if (!patch.add_face(a, b, g).is_valid() && !patch.add_face(b, a, g).is_valid())
      throw StageFailure("internal error: a guard face could not be added to the region");
    ++added;
  }
  return added;
}

void removeGuards(SurfaceMesh& patch) {
  OpenMesh::VPropHandleT<int> origin;
  if (!patch.get_property_handle(origin, kOriginProperty)) return;
  for (VH v : patch.vertices())
    if (patch.property(origin, v) == kGuardOrigin) patch.delete_vertex(v, false);
  collectGarbage(patch);
}

// Intersections between the triangles of `piece` and those of `kept`, and among the triangles
// of `piece` (beyond shared corners, by coordinates).
std::size_t crossings(const TriangleArrays& piece, const TriangleArrays& kept, const TriangleBvh& keptTree) {
  std::size_t count = findSelfIntersections(piece.points, piece.triangles).size();
  if (keptTree.empty()) return count;
  for (const Triangle& t : piece.triangles) {
    const std::array<Vec3, 3> c{piece.points[t[0]], piece.points[t[1]], piece.points[t[2]]};
    BoundingBox box;
    for (const Vec3& q : c) box.extend(q);
    keptTree.forEachInBox(box, [&](std::int32_t s) {
      const Triangle& u = kept.triangles[s];
      count += trianglesIntersect(c, {kept.points[u[0]], kept.points[u[1]], kept.points[u[2]]});
    });
  }
  return count;
}

// A region of a surface, cut out to be worked on and put back.
class Region {
public:
  // `before`: the selected faces as they were in the input, when the surface is a decimated
  // one (the crossings of the result are compared with theirs); default: the region's faces.
  Region(const SurfaceMesh& surface, std::vector<char> mask, const TriangleArrays* before = nullptr)
      : surface_(surface), mask_(std::move(mask)) {
    mask_.resize(surface.n_faces(), 0);
    if (before) original_ = *before;
  }

  // The region's faces as a patch of their own, with guards (see addGuards).
  SurfaceMesh cut() {
    SurfaceMesh patch = extractPatch(surface_, mask_);
    if (original_.triangles.empty()) original_ = toArrays(patch, false);
    // Only the border stays: inner vertices move, so they go back as new vertices.
    OpenMesh::VPropHandleT<int> origin;
    patch.get_property_handle(origin, kOriginProperty);
    for (VH v : patch.vertices())
      if (!patch.is_boundary(v)) patch.property(origin, v) = 0;
    addGuards(patch, surface_);
    return patch;
  }

  // The surface with the region's faces replaced by the patch's. Throws StageFailure when the
  // patch does not fit (it would make the surface non-manifold) or crosses the faces around it
  // or itself where the region did not.
  SurfaceMesh putBack(SurfaceMesh& patch, std::vector<std::string>* log = nullptr) {
    removeGuards(patch);
    std::size_t split = 0;
    SurfaceMesh result = replaceFaces(surface_, mask_, {&patch}, &split);
    if (split)
      throw StageFailure("internal error: the remeshed region does not fit back (" + std::to_string(split) + " vertices)");
    const TriangleArrays piece = toArrays(patch, false);
    // The faces kept around the region, near enough to meet it.
    BoundingBox box;
    for (const Vec3& p : piece.points) box.extend(p);
    for (const Vec3& p : original_.points) box.extend(p);
    const Vec3 margin = Vec3::Constant(1e-6 * std::max(box.diagonal(), 1e-300));
    box.extend(box.min - margin);
    box.extend(box.max + margin);
    TriangleArrays kept;
    kept.points.reserve(surface_.n_vertices());
    for (std::size_t i = 0; i < surface_.n_vertices(); ++i) kept.points.push_back(surface_.position(VH(int(i))));
    for (FH f : surface_.faces()) {
      if (mask_[f.idx()]) continue;
      Triangle t;
      int k = 0;
      BoundingBox own;
      for (VH v : surface_.fv_range(f)) {
        t[k++] = v.idx();
        own.extend(kept.points[v.idx()]);
      }
      if ((own.min.array() <= box.max.array()).all() && (own.max.array() >= box.min.array()).all())
        kept.triangles.push_back(t);
    }
    const TriangleBvh keptTree = kept.triangles.empty() ? TriangleBvh() : TriangleBvh(kept.points, kept.triangles);
    const std::size_t before = crossings(original_, kept, keptTree), after = crossings(piece, kept, keptTree);
    if (after > before)
      throw StageFailure("the reworked selection would cross itself or the surface around it (" +
                         std::to_string(after - before) +
                         " pairs of triangles); select a larger or smoother region, or work on the whole surface");
    if (log)
      log->push_back("worked on the " + std::to_string(original_.triangles.size()) + " selected faces (" +
                     std::to_string(piece.triangles.size()) + " now); the " +
                     std::to_string(surface_.n_faces() - countOf(mask_)) + " others are as they were");
    return result;
  }

private:
  const SurfaceMesh& surface_;
  std::vector<char> mask_;
  TriangleArrays original_;
};

// ---------------------------------------------------------------------------------------------

struct RemeshBounds {
  int iterations = 6;
  double minAngle = 30, maxAngle = 120, featureAngle = 180;
};

// The smallest and largest angle of a patch's faces, guards left out.
std::pair<double, double> patchAngles(const SurfaceMesh& patch) {
  OpenMesh::VPropHandleT<int> origin;
  const bool hasOrigin = patch.get_property_handle(origin, kOriginProperty);
  double lo = 180, hi = 0;
  for (FH f : patch.faces()) {
    std::array<Vec3, 3> p;
    int k = 0;
    bool guard = false;
    for (VH v : patch.fv_range(f)) {
      guard |= hasOrigin && patch.property(origin, v) == kGuardOrigin;
      p[k++] = patch.position(v);
    }
    if (guard) continue;
    const auto t = triangleAngles(p[0], p[1], p[2]);
    lo = std::min({lo, t[0], t[1], t[2]});
    hi = std::max({hi, t[0], t[1], t[2]});
  }
  return {lo, hi};
}

// Isotropic remeshing (to a target length or a sizing field), projected onto the reference,
// then angle repair. A patch keeps its border (so it fits the rest); a whole open surface may
// split its border edges.
void remeshOnto(SurfaceMesh& mesh, const TriangleArrays& reference, double target, const RemeshBounds& b,
                std::function<double(const Vec3&)> sizing, bool patch, const Progress& progress) {
  const TriangleBvh tree(reference.points, reference.triangles);
  const ShapeConstraint shape{&tree, 0, &reference};
  IsotropicOptions iso;
  iso.targetEdge = target;
  iso.iterations = b.iterations;
  iso.featureAngle = b.featureAngle;
  iso.keepBoundary = patch;
  iso.sizing = std::move(sizing);
  AngleRepairOptions repair;
  repair.minAngle = b.minAngle;
  repair.maxAngle = b.maxAngle;
  repair.featureAngle = b.featureAngle;
  // A patch gets up to two more short rounds where the border's fixed vertices left the repair
  // stuck.
  const int rounds = patch && b.minAngle > 0 ? 3 : 1;
  for (int round = 0; round < rounds; ++round) {
    if (round > 0) {
      const auto [lo, hi] = patchAngles(mesh);
      if (lo >= b.minAngle && hi <= b.maxAngle) break;
      iso.iterations = 2;
    }
    const double start = round == 0 ? 0.0 : 0.7 + 0.1 * round;
    const Progress remeshing = progress.subRange(start, round == 0 ? 0.6 : start + 0.05);
    const Progress repairing = progress.subRange(round == 0 ? 0.6 : start + 0.05, round == 0 ? 0.8 : start + 0.1);
    remeshIsotropic(mesh, iso, shape, &remeshing);
    if (b.minAngle > 0) repairAngles(mesh, repair, shape, &repairing);
  }
  collectGarbage(mesh);
}

// Faces of a patch whose three edges are all on its border (a selected face on its own) have
// no edge the remeshing may split: those longer than the target are split at their centroid.
void splitLoneFaces(SurfaceMesh& patch, double target) {
  OpenMesh::VPropHandleT<int> origin;
  patch.get_property_handle(origin, kOriginProperty);
  std::vector<FH> lone;
  for (FH f : patch.faces()) {
    bool allBorder = true, guard = false;
    double longest = 0;
    for (HH h : patch.fh_range(f)) {
      allBorder &= patch.is_boundary(patch.edge_handle(h));
      guard |= patch.property(origin, patch.to_vertex_handle(h)) == kGuardOrigin;
      longest = std::max(longest, double(patch.calc_edge_length(h)));
    }
    if (allBorder && !guard && longest > 4.0 / 3.0 * target) lone.push_back(f);
  }
  for (FH f : lone) patch.split(f, patch.add_vertex(patch.calc_face_centroid(f)));
}

// Isotropic remeshing of the mesh, or of one region of it: its border stays and the edge length
// blends from the border's into the target.
SurfaceMesh remeshRegion(SurfaceMesh mesh, const std::vector<char>& region, double target, const RemeshBounds& b,
                         const Progress& progress, std::vector<std::string>& log) {
  if (coversAll(mesh, region)) {
    const TriangleArrays reference = toArrays(mesh, false);
    remeshOnto(mesh, reference, target, b, {}, false, progress);
    return mesh;
  }
  Region work(mesh, region);
  SurfaceMesh patch = work.cut();
  const TriangleArrays reference = toArrays(patch, false);
  const BlendedSizing sizing(patch, target);
  splitLoneFaces(patch, target);
  remeshOnto(patch, reference, target, b, [&sizing](const Vec3& p) { return sizing(p); }, true, progress);
  return work.putBack(patch, &log);
}

// One step of Loop subdivision of a patch whose border stays: inner vertices and inner edges get
// Loop's masks (their whole stencil is in the patch), border vertices keep their place and
// border edges are not split, so a face on the border is split in three or two instead of four.
// Loop's moves fade in over `fade` rings from the border.
SurfaceMesh loopKeepingBorder(const SurfaceMesh& patch, int fade) {
  OpenMesh::VPropHandleT<int> origin;
  const bool hasOrigin = patch.get_property_handle(origin, kOriginProperty);
  const std::size_t nv = patch.n_vertices();
  std::vector<int> ring(nv, INT_MAX);
  std::deque<VH> queue;
  for (VH v : patch.vertices())
    if (patch.is_boundary(v)) {
      ring[v.idx()] = 0;
      queue.push_back(v);
    }
  while (!queue.empty()) {
    const VH v = queue.front();
    queue.pop_front();
    for (VH w : patch.vv_range(v))
      if (ring[w.idx()] == INT_MAX) {
        ring[w.idx()] = ring[v.idx()] + 1;
        queue.push_back(w);
      }
  }
  auto weight = [fade](double rings) { return std::clamp(rings / double(fade), 0.0, 1.0); };
  TriangleArrays out;
  out.points.resize(nv);
  for (VH v : patch.vertices()) {
    const Vec3 p = patch.position(v);
    if (patch.is_boundary(v)) {
      out.points[v.idx()] = p;
      continue;
    }
    const double n = double(patch.valence(v));
    const double c = 3.0 / 8.0 + 0.25 * std::cos(2.0 * M_PI / n);
    const double beta = (5.0 / 8.0 - c * c) / n;
    Vec3 sum = Vec3::Zero();
    for (VH w : patch.vv_range(v)) sum += patch.position(w);
    const Vec3 loop = (1.0 - n * beta) * p + beta * sum;
    out.points[v.idx()] = p + weight(ring[v.idx()]) * (loop - p);
  }
  std::vector<std::int32_t> edgePoint(patch.n_edges(), -1);
  for (EH e : patch.edges()) {
    if (patch.is_boundary(e)) continue;
    const HH h = patch.halfedge_handle(e, 0), o = patch.halfedge_handle(e, 1);
    const VH a = patch.from_vertex_handle(h), b = patch.to_vertex_handle(h);
    const Vec3 pa = patch.position(a), pb = patch.position(b);
    const Vec3 pc = patch.position(patch.to_vertex_handle(patch.next_halfedge_handle(h)));
    const Vec3 pd = patch.position(patch.to_vertex_handle(patch.next_halfedge_handle(o)));
    const Vec3 middle = 0.5 * (pa + pb), loop = 0.375 * (pa + pb) + 0.125 * (pc + pd);
    edgePoint[e.idx()] = std::int32_t(out.points.size());
    out.points.push_back(middle + weight(0.5 * (ring[a.idx()] + ring[b.idx()])) * (loop - middle));
  }
  auto shorter = [&](std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) {
    return (out.points[a] - out.points[b]).squaredNorm() <= (out.points[c] - out.points[d]).squaredNorm();
  };
  for (FH f : patch.faces()) {
    std::array<std::int32_t, 3> v, m;  // corners, and the new points of edges v[i] v[i+1]
    int k = 0;
    for (HH h : patch.fh_range(f)) {
      v[k] = patch.from_vertex_handle(h).idx();
      m[k++] = edgePoint[patch.edge_handle(h).idx()];
    }
    const int split = int(m[0] >= 0) + int(m[1] >= 0) + int(m[2] >= 0);
    if (split == 0) {
      out.triangles.push_back({v[0], v[1], v[2]});
    } else if (split == 3) {
      out.triangles.push_back({v[0], m[0], m[2]});
      out.triangles.push_back({v[1], m[1], m[0]});
      out.triangles.push_back({v[2], m[2], m[1]});
      out.triangles.push_back({m[0], m[1], m[2]});
    } else if (split == 2) {  // the border edge first: v0 v1, then m1 on v1 v2 and m2 on v2 v0
      const int r = m[0] < 0 ? 0 : m[1] < 0 ? 1 : 2;
      const std::int32_t a = v[r], b = v[(r + 1) % 3], c = v[(r + 2) % 3], mb = m[(r + 1) % 3], mc = m[(r + 2) % 3];
      out.triangles.push_back({c, mc, mb});
      if (shorter(a, mb, b, mc)) {
        out.triangles.push_back({a, b, mb});
        out.triangles.push_back({a, mb, mc});
      } else {
        out.triangles.push_back({a, b, mc});
        out.triangles.push_back({b, mb, mc});
      }
    } else {  // one inner edge, split: v0 m0 v1
      const int r = m[0] >= 0 ? 0 : m[1] >= 0 ? 1 : 2;
      const std::int32_t a = v[r], b = v[(r + 1) % 3], c = v[(r + 2) % 3], ma = m[r];
      out.triangles.push_back({a, ma, c});
      out.triangles.push_back({ma, b, c});
    }
  }
  SurfaceMesh result = buildSurfaceMesh(out);
  OpenMesh::VPropHandleT<int> resultOrigin;
  result.add_property(resultOrigin, kOriginProperty);
  for (VH v : result.vertices())
    result.property(resultOrigin, v) = hasOrigin && std::size_t(v.idx()) < nv ? patch.property(origin, VH(v.idx())) : 0;
  return result;
}

// Loop subdivision of a region: subdivided with its border kept (see loopKeepingBorder), then
// graded into the border by isotropic remeshing on the subdivided surface.
SurfaceMesh loopRegion(const SurfaceMesh& mesh, const std::vector<char>& region, int levels, const RemeshBounds& b,
                       const Progress& progress, std::vector<std::string>& log) {
  Region work(mesh, region);
  SurfaceMesh patch = work.cut();
  removeGuards(patch);  // added again below, for the remeshing
  const double target = meanEdgeLength(patch) / std::pow(2.0, levels);
  for (int level = 0; level < levels; ++level) {
    progress.throwIfCancelled();
    progress.report(0.2 * level / levels, "Loop subdivision");
    patch = loopKeepingBorder(patch, 2 << level);
  }
  addGuards(patch, mesh);
  const TriangleArrays reference = toArrays(patch, false);
  const BlendedSizing sizing(patch, target);
  remeshOnto(patch, reference, target, b, [&sizing](const Vec3& p) { return sizing(p); }, true,
             progress.subRange(0.2, 1.0));
  return work.putBack(patch, &log);
}

// ---------------------------------------------------------------------------------------------

// Refuses collapses that would make an angle smaller than the bound, unless the faces around
// already had a smaller one (then no new angle may be smaller than that).
template <class MeshT>
class ModMinAngleT : public OpenMesh::Decimater::ModBaseT<MeshT> {
public:
  DECIMATING_MODULE(ModMinAngleT, MeshT, MinAngle);
  explicit ModMinAngleT(MeshT& mesh) : Base(mesh, true), mesh_(Base::mesh()) {}
  void setMinAngle(double degrees) { bound_ = degrees; }

  float collapse_priority(const CollapseInfo& ci) override {
    double before = 180, after = 180;
    for (FH f : mesh_.vf_range(ci.v0)) {
      std::array<Vec3, 3> p;
      int k = 0, moved = -1;
      for (VH v : mesh_.fv_range(f)) {
        if (v == ci.v0) moved = k;
        p[k++] = mesh_.position(v);
      }
      before = std::min(before, smallest(p));
      if (f == ci.fl || f == ci.fr) continue;
      p[moved] = SurfaceMesh::toVec(ci.p1);
      after = std::min(after, smallest(p));
    }
    return after >= std::min(bound_, before) ? float(Base::LEGAL_COLLAPSE) : float(Base::ILLEGAL_COLLAPSE);
  }

private:
  static double smallest(const std::array<Vec3, 3>& p) {
    const auto t = triangleAngles(p[0], p[1], p[2]);
    return std::min({t[0], t[1], t[2]});
  }
  MeshT& mesh_;
  double bound_ = 20.0;
};

// The distance bound, both ways and through all collapses: every face keeps the input points
// that project onto it (its centroid and edge midpoints at the start, then every vertex a
// collapse removes, handed on to the nearest face of the new star), and a collapse is refused
// when any of the points of the faces it changes would end farther than the tolerance from the
// new faces, or when a new face's centroid or edge points would end farther from the input.
// (OpenMesh's ModHausdorff checks the removed vertices only, one way.)
template <class MeshT>
class ModCoverT : public OpenMesh::Decimater::ModBaseT<MeshT> {
public:
  DECIMATING_MODULE(ModCoverT, MeshT, Cover);
  explicit ModCoverT(MeshT& mesh) : Base(mesh, true), mesh_(Base::mesh()) { mesh_.add_property(points_); }
  ~ModCoverT() override { mesh_.remove_property(points_); }
  void setBound(const TriangleBvh* input, double tolerance) {
    input_ = input;
    tolerance_ = tolerance;
  }

  void initialize() override {
    for (FH f : mesh_.faces()) {
      auto& pts = mesh_.property(points_, f);
      pts.clear();
      Vec3 c = Vec3::Zero();
      for (VH v : mesh_.fv_range(f)) c += mesh_.position(v);
      pts.push_back(c / 3.0);
    }
    for (EH e : mesh_.edges()) {
      const HH h = mesh_.halfedge_handle(e, 0);
      FH f = mesh_.face_handle(h);
      if (!f.is_valid()) f = mesh_.face_handle(mesh_.opposite_halfedge_handle(h));
      const Vec3 a = mesh_.position(mesh_.from_vertex_handle(h)), b = mesh_.position(mesh_.to_vertex_handle(h));
      mesh_.property(points_, f).push_back(0.5 * (a + b));
    }
  }

  float collapse_priority(const CollapseInfo& ci) override {
    const double tol2 = tolerance_ * tolerance_;
    corners_.clear();
    points_around_.clear();
    const Vec3 p1 = SurfaceMesh::toVec(ci.p1);
    for (FH f : mesh_.vf_range(ci.v0)) {
      if (f == ci.fl || f == ci.fr) continue;
      std::array<Vec3, 3> p;
      int k = 0;
      int moved = 0;
      for (VH v : mesh_.fv_range(f)) {
        if (v == ci.v0) moved = k;
        p[k++] = v == ci.v0 ? p1 : mesh_.position(v);
      }
      std::rotate(p.begin(), p.begin() + moved, p.end());  // the moved corner first
      corners_.push_back(p);
    }
    // A face's points are tried against the face itself, moved, first: most stay near it.
    std::size_t own = 0;
    for (FH f : mesh_.vf_range(ci.v0)) {
      const bool kept = f != ci.fl && f != ci.fr;
      for (const Vec3& q : mesh_.property(points_, f)) {
        if (kept) {
          const auto& p = corners_[own];
          if ((closestPointOnTriangle(q, p[0], p[1], p[2]) - q).squaredNorm() <= tol2) continue;
        }
        if (nearestSquared(q) > tol2) return float(Base::ILLEGAL_COLLAPSE);
      }
      if (kept) ++own;
    }
    if (nearestSquared(SurfaceMesh::toVec(ci.p0)) > tol2) return float(Base::ILLEGAL_COLLAPSE);
    if (input_)
      for (const auto& p : corners_) {
        const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
        // p[0] is the moved corner; the edge opposite it does not change, and each edge to it
        // is the first one of exactly one face of the star.
        const std::array<Vec3, 3> checks{c, 0.5 * (p[0] + p[1]), 0.5 * (c + p[0])};
        for (const Vec3& q : checks)
          if (input_->closest(q, tol2).triangle < 0) return float(Base::ILLEGAL_COLLAPSE);
      }
    return float(Base::LEGAL_COLLAPSE);
  }

  void postprocess_collapse(const CollapseInfo& ci) override {
    points_around_.clear();
    std::vector<FH> faces;
    for (FH f : mesh_.vf_range(ci.v1)) {
      faces.push_back(f);
      auto& pts = mesh_.property(points_, f);
      points_around_.insert(points_around_.end(), pts.begin(), pts.end());
      pts.clear();
    }
    for (FH f : {ci.fl, ci.fr})
      if (f.is_valid()) {
        auto& pts = mesh_.property(points_, f);
        points_around_.insert(points_around_.end(), pts.begin(), pts.end());
        pts.clear();
      }
    points_around_.push_back(SurfaceMesh::toVec(ci.p0));
    if (faces.empty()) return;
    corners_.clear();
    for (FH f : faces) {
      std::array<Vec3, 3> p;
      int k = 0;
      for (VH v : mesh_.fv_range(f)) p[k++] = mesh_.position(v);
      corners_.push_back(p);
    }
    for (const Vec3& q : points_around_) {
      double best = std::numeric_limits<double>::infinity();
      std::size_t at = 0;
      for (std::size_t i = 0; i < corners_.size(); ++i) {
        const auto& p = corners_[i];
        const double d = (closestPointOnTriangle(q, p[0], p[1], p[2]) - q).squaredNorm();
        if (d < best) best = d, at = i;
      }
      mesh_.property(points_, faces[at]).push_back(q);
    }
  }

private:
  double nearestSquared(const Vec3& q) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : corners_) best = std::min(best, (closestPointOnTriangle(q, p[0], p[1], p[2]) - q).squaredNorm());
    return best;
  }
  MeshT& mesh_;
  OpenMesh::FPropHandleT<std::vector<Vec3>> points_;
  const TriangleBvh* input_ = nullptr;
  double tolerance_ = 0;
  std::vector<std::array<Vec3, 3>> corners_;
  std::vector<Vec3> points_around_;
};

// Decimating a region: the edges a collapse makes may be no longer than the region's border
// edge nearest to them plus a share of their distance from the border, so the triangles grow
// gradually from the border's size instead of jumping to the decimated size next to it.
template <class MeshT>
class ModGradingT : public OpenMesh::Decimater::ModBaseT<MeshT> {
public:
  DECIMATING_MODULE(ModGradingT, MeshT, Grading);
  explicit ModGradingT(MeshT& mesh) : Base(mesh, true), mesh_(Base::mesh()) {}
  void setBorder(const BorderField* border, double growth) {
    border_ = border;
    growth_ = growth;
  }

  float collapse_priority(const CollapseInfo& ci) override {
    if (!border_ || border_->empty()) return float(Base::LEGAL_COLLAPSE);
    const Vec3 p1 = SurfaceMesh::toVec(ci.p1);
    for (VH w : mesh_.vv_range(ci.v0)) {
      if (w == ci.v1) continue;
      const Vec3 q = mesh_.position(w);
      const auto [distance, length] = border_->nearest(0.5 * (p1 + q));
      if ((q - p1).norm() > length + growth_ * distance) return float(Base::ILLEGAL_COLLAPSE);
    }
    return float(Base::LEGAL_COLLAPSE);
  }

private:
  MeshT& mesh_;
  const BorderField* border_ = nullptr;
  double growth_ = 0.5;
};

class DecimationObserver : public OpenMesh::Decimater::Observer {
public:
  DecimationObserver(const Progress& progress, std::size_t expected)
      : Observer(std::max<std::size_t>(1, expected / 200)), progress_(progress), expected_(std::max<std::size_t>(1, expected)) {}
  void notify(std::size_t step) override { progress_.report(std::min(1.0, double(step) / double(expected_)), "decimating"); }
  bool abort() const override { return progress_.cancelled(); }

private:
  const Progress progress_;  // a copy: callers pass sub-ranges made on the spot
  std::size_t expected_;
};

void markCreases(SurfaceMesh& m, double featureAngle) {
  if (featureAngle >= 180) return;
  const double cosAngle = std::cos(featureAngle / kDeg);
  m.update_face_normals();
  for (auto e : m.edges()) {
    if (m.is_boundary(e)) continue;
    const FH a = m.face_handle(m.halfedge_handle(e, 0)), b = m.face_handle(m.halfedge_handle(e, 1));
    if ((m.normal(a) | m.normal(b)) >= cosAngle) continue;
    m.status(e).set_feature(true);
    m.status(m.to_vertex_handle(m.halfedge_handle(e, 0))).set_feature(true);
    m.status(m.to_vertex_handle(m.halfedge_handle(e, 1))).set_feature(true);
  }
}

// How fast the triangles of a decimated region may grow away from its border: an edge may be as
// long as the nearest border edge plus this share of its distance from the border.
constexpr double kRegionGrowth = 0.5;

SurfaceMesh decimateWithin(SurfaceMesh mesh, const CoarsenOptions& o, double tolerance, bool halveAngles,
                           const TriangleArrays& reference, const TriangleBvh& inputTree, const Progress& progress,
                           std::vector<std::string>& log) {
  const bool local = !coversAll(mesh, o.region);
  const TriangleArrays selectedBefore = local ? toArrays(extractPatch(mesh, o.region), false) : TriangleArrays();
  OpenMesh::FPropHandleT<bool> inRegion;
  mesh.add_property(inRegion);
  for (FH f : mesh.faces()) mesh.property(inRegion, f) = !local || o.region[f.idx()];
  if (local)  // the region's border and everything outside stay
    for (VH v : mesh.vertices())
      for (FH f : mesh.vf_range(v))
        if (!mesh.property(inRegion, f)) mesh.status(v).set_locked(true);
  const BorderField border = local ? BorderField::ofRegion(mesh, o.region) : BorderField();
  mesh.update_normals();
  markCreases(mesh, o.featureAngle);
  auto collapse = [&](SurfaceMesh& target, double angleBound) {
    using Decimater = OpenMesh::Decimater::DecimaterT<SurfaceMesh>;
    Decimater decimater(target);
    OpenMesh::Decimater::ModQuadricT<SurfaceMesh>::Handle quadric;
    decimater.add(quadric);
    decimater.module(quadric).unset_max_err();
    OpenMesh::Decimater::ModNormalDeviationT<SurfaceMesh>::Handle normals;
    decimater.add(normals);
    decimater.module(normals).set_normal_deviation(o.maxNormalDeviation);
    OpenMesh::Decimater::ModAspectRatioT<SurfaceMesh>::Handle aspect;
    decimater.add(aspect);
    decimater.module(aspect).set_aspect_ratio(float(o.maxAspectRatio));
    typename ModMinAngleT<SurfaceMesh>::Handle angles;
    if (angleBound > 0) {
      decimater.add(angles);
      decimater.module(angles).setMinAngle(angleBound);
    }
    typename ModGradingT<SurfaceMesh>::Handle grading;
    if (local) {
      decimater.add(grading);
      decimater.module(grading).setBorder(&border, kRegionGrowth);
    }
    typename ModCoverT<SurfaceMesh>::Handle cover;  // last: the dearest check
    if (tolerance > 0) {
      decimater.add(cover);
      decimater.module(cover).setBound(&inputTree, tolerance);
    }
    if (!decimater.initialize()) throw StageFailure("internal error: the decimater did not start");
    const std::size_t faces = target.n_faces();
    DecimationObserver observer(progress.subRange(0.0, 0.8), o.targetFaces && o.targetFaces < faces ? (faces - o.targetFaces) / 2 : faces / 2);
    decimater.set_observer(&observer);
    if (o.targetFaces) decimater.decimate_to_faces(0, o.targetFaces);
    else decimater.decimate(0);
    decimater.set_observer(nullptr);
    progress.throwIfCancelled();
    collectGarbage(target);
  };
  // On a regular, anisotropic grid every first collapse makes an angle below the bound, so the
  // angle module can refuse them all; then it allows half the bound, and the repair below lifts
  // the angles.
  const bool mayRetry = halveAngles && o.minAngle > 0 && o.targetFaces > 0;
  const SurfaceMesh original = mayRetry ? mesh : SurfaceMesh();
  collapse(mesh, o.minAngle);
  if (mayRetry && mesh.n_faces() > o.targetFaces * 11 / 10) {
    mesh = original;
    collapse(mesh, 0.5 * o.minAngle);
  }
  collectGarbage(mesh);
  for (VH v : mesh.vertices()) mesh.status(v).set_locked(false);
  for (auto e : mesh.edges()) mesh.status(e).set_feature(false);
  for (VH v : mesh.vertices()) mesh.status(v).set_feature(false);
  std::vector<char> region(mesh.n_faces(), 0);
  for (FH f : mesh.faces()) region[f.idx()] = mesh.property(inRegion, f);
  mesh.remove_property(inRegion);

  AngleRepairOptions repair;
  repair.minAngle = o.minAngle;
  repair.maxAngle = std::max(120.0, 180.0 - 2.0 * o.minAngle);
  repair.featureAngle = o.featureAngle;
  const ShapeConstraint shape{&inputTree, o.maxError, &reference};
  const Progress repairing = progress.subRange(0.8, 1.0);
  if (!local) {
    // Lift the angles still below the bound, on the input's surface and within the error bound.
    if (o.minAngle > 0) repairAngles(mesh, repair, shape, &repairing);
    collectGarbage(mesh);
    return mesh;
  }
  // The decimated region goes back into the input: the same faces around, checked for crossings.
  Region work(mesh, region, &selectedBefore);
  SurfaceMesh patch = work.cut();
  if (o.minAngle > 0) repairAngles(patch, repair, shape, &repairing);
  return work.putBack(patch, &log);
}

// The two-sided Hausdorff distance as the stage measures it (surfaceDistance, 50,000 samples).
double twoSidedDistance(const SurfaceMesh& m, const TriangleArrays& reference) {
  return surfaceDistance(toArrays(m, false), reference, 50000, 1).hausdorff;
}

// Decimation that keeps its bounds: the result is measured against the input (two-sided
// Hausdorff, smallest angle); when the angle repair or the samples between the tracked points
// let it break a bound, it is done again with a tighter internal tolerance, then without the
// halved angle bound of the second try (the bounds win over the face count). What still breaks
// a bound after the last try is reported as a warning, never passed silently.
SurfaceMesh decimate(const SurfaceMesh& mesh, const CoarsenOptions& o, const TriangleArrays& reference,
                     const TriangleBvh& inputTree, const Progress& progress, ResampleReport& rep) {
  const double angleWanted = o.minAngle > 0 ? std::min(o.minAngle, rep.minAngleBefore) : 0.0;
  struct Attempt {
    double share;  // of max_error, for the collapses' tolerance
    bool halveAngles;
  };
  static constexpr Attempt attempts[] = {{0.9, true}, {0.9, false}, {0.7, false}, {0.5, false}};
  constexpr int n = int(std::size(attempts));
  SurfaceMesh best;
  double bestError = 0, bestAngle = 0;
  std::vector<std::string> bestLog;
  bool have = false;
  for (int k = 0; k < n; ++k) {
    const double from = k == 0 ? 0.0 : 0.7 + 0.3 * (k - 1) / (n - 1), to = k == 0 ? 0.7 : 0.7 + 0.3 * k / (n - 1);
    std::vector<std::string> log;
    SurfaceMesh m = decimateWithin(mesh, o, attempts[k].share * o.maxError, attempts[k].halveAngles, reference,
                                   inputTree, progress.subRange(from, to), log);
    const double error = o.maxError > 0 ? twoSidedDistance(m, reference) : 0.0;
    const double angle = minAngleOf(m);
    const bool errorHeld = !(o.maxError > 0) || error <= o.maxError;
    const bool angleHeld = angle >= angleWanted - 1e-9;
    // Better: the error held rather than not, then the larger angle, then the smaller error.
    const bool bestHeld = have && (!(o.maxError > 0) || bestError <= o.maxError);
    const bool better = !have || (errorHeld != bestHeld ? errorHeld
                                                        : (angle != bestAngle ? angle > bestAngle : error < bestError));
    if (k > 0)
      rep.log.push_back("try " + std::to_string(k + 1) + " (tolerance " + std::to_string(attempts[k].share) +
                        " of max_error" + (attempts[k].halveAngles ? "" : ", full angle bound") + "): " +
                        std::to_string(m.n_faces()) + " faces, error " + std::to_string(error) + ", smallest angle " +
                        std::to_string(angle) + "°");
    if (better) {
      best = std::move(m);
      bestError = error;
      bestAngle = angle;
      bestLog = std::move(log);
      have = true;
    }
    if (errorHeld && angleHeld) break;
    if (k == 0)
      rep.log.push_back("the first try broke a bound (" + std::to_string(best.n_faces()) + " faces, error " +
                        std::to_string(error) + " of " + std::to_string(o.maxError) + ", smallest angle " +
                        std::to_string(angle) + "° of " + std::to_string(angleWanted) + "°): trying again tighter");
  }
  rep.log.insert(rep.log.end(), bestLog.begin(), bestLog.end());
  rep.hausdorff = o.maxError > 0 ? bestError : -1.0;
  if (o.maxError > 0 && bestError > o.maxError) {
    rep.boundsHeld = false;
    rep.warnings.push_back("the result is " + std::to_string(bestError) + " from the input, more than max_error " +
                           std::to_string(o.maxError));
  }
  if (bestAngle < angleWanted - 1e-9) {
    rep.boundsHeld = false;
    rep.warnings.push_back("the smallest angle is " + std::to_string(bestAngle) + "°, below min_angle " +
                           std::to_string(angleWanted) + "°");
  }
  return best;
}

void checkRegion(const SurfaceMesh& m, const std::vector<char>& region) {
  if (!region.empty() && coversNone(m, region)) throw InputError("the face selection is empty");
  if (!region.empty() && region.size() > m.n_faces())
    for (std::size_t i = m.n_faces(); i < region.size(); ++i)
      if (region[i])
        throw InputError("the face selection names face " + std::to_string(i) + ", which the surface does not have");
}

}  // namespace

SurfaceMesh refineSurface(const SurfaceMesh& input, const RefineOptions& options, const Progress& progress,
                          ResampleReport* report) {
  ResampleReport local;
  ResampleReport& rep = report ? *report : local;
  SurfaceMesh mesh = withoutInputRecords(input);
  checkRegion(mesh, options.region);
  RefineOptions o = options;
  if (!o.region.empty()) o.region.resize(mesh.n_faces(), 0);
  rep.facesBefore = mesh.n_faces();
  rep.minAngleBefore = minAngleOf(mesh);
  const RemeshBounds bounds{o.iterations, o.minAngle, o.maxAngle, o.featureAngle};
  if (o.method == RefineOptions::Method::Loop) {
    if (o.levels < 1) throw ParamError("Loop subdivision needs at least one level");
    if (!coversAll(mesh, o.region)) {
      mesh = loopRegion(mesh, o.region, o.levels, bounds, progress, rep.log);
    } else {
      OpenMesh::Subdivider::Uniform::LoopT<SurfaceMesh, double> loop;
      loop.attach(mesh);
      for (int level = 0; level < o.levels; ++level) {
        progress.throwIfCancelled();
        progress.report(std::size_t(level), std::size_t(o.levels), "Loop subdivision");
        loop(1);
      }
      loop.detach();
      collectGarbage(mesh);
    }
  } else {
    if (!(o.targetEdge > 0)) throw ParamError("target_edge must be above 0 for isotropic refinement");
    mesh = remeshRegion(std::move(mesh), o.region, o.targetEdge, bounds, progress, rep.log);
  }
  rep.facesAfter = mesh.n_faces();
  rep.minAngleAfter = minAngleOf(mesh);
  return mesh;
}

SurfaceMesh coarsenSurface(const SurfaceMesh& input, const CoarsenOptions& options, const Progress& progress,
                           ResampleReport* report) {
  ResampleReport local;
  ResampleReport& rep = report ? *report : local;
  SurfaceMesh mesh = withoutInputRecords(input);
  checkRegion(mesh, options.region);
  CoarsenOptions o = options;
  if (!o.region.empty()) o.region.resize(mesh.n_faces(), 0);
  rep.facesBefore = mesh.n_faces();
  rep.minAngleBefore = minAngleOf(mesh);
  if (o.targetFaces >= mesh.n_faces()) {
    rep.log.push_back("the surface has " + std::to_string(mesh.n_faces()) + " faces, not more than the " +
                      std::to_string(o.targetFaces) + " asked for: left as it is");
    rep.facesAfter = rep.facesBefore;
    rep.minAngleAfter = rep.minAngleBefore;
    return mesh;
  }
  const bool whole = coversAll(mesh, o.region);
  const std::size_t outside = whole ? 0 : mesh.n_faces() - countOf(o.region);
  if (o.targetFaces && o.targetFaces <= outside)
    throw ParamError("target_faces " + std::to_string(o.targetFaces) + " is not above the " + std::to_string(outside) +
                     " faces outside the selection (it counts the whole surface)");
  if (o.method == CoarsenOptions::Method::Isotropic) {
    double target = o.targetEdge;
    if (o.targetFaces) {
      // Faces of the region wanted, and the edge length that gives them (equilateral triangles).
      double area = 0;
      for (FH f : mesh.faces())
        if (whole || o.region[f.idx()]) area += mesh.calc_face_area(f);
      target = std::sqrt(4.0 * area / (std::sqrt(3.0) * double(o.targetFaces - outside)));
    }
    if (!(target > 0)) throw ParamError("isotropic coarsening needs target_faces or target_edge");
    const RemeshBounds bounds{6, o.minAngle, std::max(120.0, 180.0 - 2.0 * o.minAngle), o.featureAngle};
    mesh = remeshRegion(std::move(mesh), o.region, target, bounds, progress, rep.log);
  } else {
    const TriangleArrays reference = toArrays(mesh, false);
    const TriangleBvh tree(reference.points, reference.triangles);
    mesh = decimate(mesh, o, reference, tree, progress, rep);
    if (o.targetFaces && mesh.n_faces() > o.targetFaces * 11 / 10)
      rep.log.push_back("stopped at " + std::to_string(mesh.n_faces()) + " faces: further collapses would break the "
                        "error, normal, aspect, angle" + std::string(whole ? "" : " or grading") + " bounds");
  }
  rep.facesAfter = mesh.n_faces();
  rep.minAngleAfter = minAngleOf(mesh);
  return mesh;
}

}  // namespace bimesh
