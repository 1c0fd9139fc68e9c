#include "molecule/Creases.h"
#include "mesh/MeshOperations.h"

#include <bimesh/quality/Quality.h>
#include <bimesh/geometry/SelfIntersection.h>
#include <bimesh/remesh/SurfaceImprove.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <optional>
#include <limits>

namespace bimesh::molecule {
namespace {

// The spheres a vertex lies on (-1 for none): one inside a patch, two on a crease, three at a corner.
using Spheres = std::array<std::int32_t, 3>;

// Per vertex, as a mesh property so that it follows the vertices through garbage collection.
using PatchProperty = OpenMesh::VPropHandleT<Spheres>;

// Sphere indices ascending, the -1s last, so that equal patches compare equal.
Spheres sortedSpheres(Spheres s) {
  std::sort(s.begin(), s.end(), [](std::int32_t x, std::int32_t y) { return y < 0 ? x >= 0 : x >= 0 && x < y; });
  return s;
}

int count(const Spheres& s) { return int(std::count_if(s.begin(), s.end(), [](std::int32_t x) { return x >= 0; })); }

// Whether an edge between vertices on these spheres stays on one of them; unknown shares with all.
bool share(const Spheres& a, const Spheres& b) {
  if (a[0] < 0 || b[0] < 0) return true;
  for (std::int32_t x : a)
    for (std::int32_t y : b)
      if (x >= 0 && x == y) return true;
  return false;
}

Vec3 faceNormal(const SurfaceMesh& mesh, SurfaceMesh::FaceHandle f) {
  auto fv = mesh.cfv_iter(f);
  const Vec3 a = mesh.position(*fv), b = mesh.position(*++fv), c = mesh.position(*++fv);
  return Vec3((b - a).cross(c - a));
}

// Whether a change would make the surface cut through itself. Local checks (no triangle turns
// over) miss triangles that are not neighbours: in a crevice the grid did not resolve, the two
// sides lie a fraction of an edge apart, and a move, split, collapse or flip on one side can
// push a triangle through the other. The triangles are listed in a grid of cells of two edges
// over the mesh's box (clamped at its border), and each one's current bounding box is kept: a
// change lists the triangles it alters in the cells their new box reaches and their old one
// did not. Entries of triangles that have moved or gone since are told apart by that box.
class ClashGuard {
public:
  using VH = SurfaceMesh::VertexHandle;
  using FH = SurfaceMesh::FaceHandle;
  using HH = SurfaceMesh::HalfedgeHandle;
  using Corners = std::array<Vec3, 3>;

  ClashGuard(SurfaceMesh& mesh, double cell) : mesh_(mesh), cell_(cell) { rebuild(); }

  // After garbage collection (faces renumbered) or changes made elsewhere: the grid is laid
  // over the mesh's box again and the triangles sorted into it.
  void rebuild() {
    BoundingBox box;
    for (auto v : mesh_.vertices()) box.extend(mesh_.position(v));
    if (box.empty()) box.extend(Vec3::Zero());
    // At most ~16 M cells; moves beyond the box land in its border cells.
    const Vec3 size = box.size() + Vec3::Constant(4 * cell_);
    cellSize_ = std::max({2 * cell_, 1e-9, std::cbrt(size.prod() / double(1 << 24))});
    origin_ = box.min - Vec3::Constant(2 * cellSize_);
    for (int k = 0; k < 3; ++k) dims_[std::size_t(k)] = int(std::floor(size[k] / cellSize_)) + 1;
    const std::size_t cells = std::size_t(dims_[0]) * std::size_t(dims_[1]) * std::size_t(dims_[2]);
    faces_.assign(mesh_.n_faces(), FaceEntry{});
    ranges_.assign(mesh_.n_faces(), CellRange{});
    for (auto f : mesh_.faces()) {
      const auto box = bounds(corners(f));
      faces_[std::size_t(f.idx())].box = FloatBox(box);
      ranges_[std::size_t(f.idx())] = cellRange(box);
    }
    start_.assign(cells + 1, 0);
    for (auto f : mesh_.faces()) forCells(ranges_[std::size_t(f.idx())], [&](std::size_t c) { ++start_[c + 1]; });
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    listed_.resize(start_[cells]);
    // Filled with start_[c] as the cursor, which leaves it at the start of c + 1.
    for (auto f : mesh_.faces())
      forCells(ranges_[std::size_t(f.idx())], [&](std::size_t c) { listed_[start_[c]++] = std::uint32_t(f.idx()); });
    for (std::size_t c = cells; c > 0; --c) start_[c] = start_[c - 1];
    start_[0] = 0;
    added_.assign(cells, -1);
    addedNodes_.clear();
  }
  void addAround(VH v) {
    for (auto f : mesh_.vf_range(v)) add(f);
  }
  void add(FH f) {
    const std::size_t n = std::size_t(f.idx());
    if (faces_.size() <= n) {
      faces_.resize(n + 1, FaceEntry{});
      ranges_.resize(n + 1, CellRange{});
    }
    const auto box = bounds(corners(f));
    faces_[n].box = FloatBox(box);
    const CellRange range = cellRange(box), listed = ranges_[n];
    for (int z = range.lo[2]; z <= range.hi[2]; ++z)
      for (int y = range.lo[1]; y <= range.hi[1]; ++y)
        for (int x = range.lo[0]; x <= range.hi[0]; ++x) {
          if (listed.contains({x, y, z})) continue;  // listed there already
          const std::size_t c = (std::size_t(z) * std::size_t(dims_[1]) + std::size_t(y)) * std::size_t(dims_[0]) + std::size_t(x);
          addedNodes_.push_back({f.idx(), added_[c]});
          added_[c] = std::int32_t(addedNodes_.size() - 1);
        }
    ranges_[n] = range;
  }

  // v moved to q.
  bool moveClashes(VH v, const Vec3& q) {
    std::vector<Corners> made;
    std::vector<FH> replaced;
    for (auto f : mesh_.vf_range(v)) {
      replaced.push_back(f);
      made.push_back(corners(f, v, q));
    }
    return clashes(made, replaced);
  }
  // The edge of he (a to b) split at q.
  bool splitClashes(HH he, const Vec3& q) {
    const HH opposite = mesh_.opposite_halfedge_handle(he);
    const Vec3 a = mesh_.position(mesh_.from_vertex_handle(he)), b = mesh_.position(mesh_.to_vertex_handle(he));
    const Vec3 c = mesh_.position(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(he)));
    const Vec3 d = mesh_.position(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(opposite)));
    return clashes({{a, q, c}, {q, b, c}, {b, q, d}, {q, a, d}}, {mesh_.face_handle(he), mesh_.face_handle(opposite)});
  }
  // The from-vertex of he collapsed into its to-vertex, which goes to `to`.
  bool collapseClashes(HH he, const Vec3& to) {
    const VH a = mesh_.from_vertex_handle(he), b = mesh_.to_vertex_handle(he);
    const FH gone1 = mesh_.face_handle(he), gone2 = mesh_.opposite_face_handle(he);
    std::vector<Corners> made;
    std::vector<FH> replaced;
    for (VH v : {a, b})
      for (auto f : mesh_.vf_range(v)) {
        replaced.push_back(f);
        if (f == gone1 || f == gone2) continue;
        made.push_back(corners(f, v, to));
      }
    return clashes(made, replaced);
  }
  bool flipClashes(SurfaceMesh::EdgeHandle e) {
    const HH he = mesh_.halfedge_handle(e, 0), opposite = mesh_.opposite_halfedge_handle(he);
    const Vec3 a = mesh_.position(mesh_.from_vertex_handle(he)), b = mesh_.position(mesh_.to_vertex_handle(he));
    const Vec3 c = mesh_.position(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(he)));
    const Vec3 d = mesh_.position(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(opposite)));
    return clashes({{c, a, d}, {d, b, c}}, {mesh_.face_handle(he), mesh_.face_handle(opposite)});
  }

  Corners corners(FH f) const {
    auto fv = mesh_.cfv_iter(f);
    const Vec3 a = mesh_.position(*fv), b = mesh_.position(*++fv), c = mesh_.position(*++fv);
    return {a, b, c};
  }
  // f's corners with v at q.
  Corners corners(FH f, VH v, const Vec3& q) const {
    Corners t;
    int k = 0;
    for (auto w : mesh_.fv_range(f)) t[std::size_t(k++)] = w == v ? q : mesh_.position(w);
    return t;
  }
  static std::pair<Vec3, Vec3> bounds(const Corners& t) {
    return {t[0].cwiseMin(t[1]).cwiseMin(t[2]), t[0].cwiseMax(t[1]).cwiseMax(t[2])};
  }
  static bool overlap(const std::pair<Vec3, Vec3>& x, const std::pair<Vec3, Vec3>& y) {
    return (x.first.array() <= y.second.array()).all() && (y.first.array() <= x.second.array()).all();
  }

  // Whether a triangle of `made` meets another one of them or one of the mesh's, but for the
  // `replaced` ones, other than in the corners they share.
  bool clashes(const std::vector<Corners>& made, const std::vector<FH>& replaced) { return countClashes(made, replaced, 1) > 0; }

  // The pairs of triangles that meet, of `made` among themselves and with the mesh's but for the
  // `replaced` ones, counted up to `limit`.
  std::size_t countClashes(const std::vector<Corners>& made, const std::vector<FH>& replaced, std::size_t limit) {
    std::size_t found = 0;
    for (std::size_t i = 0; i < made.size(); ++i)
      for (std::size_t j = i + 1; j < made.size(); ++j)
        if (trianglesIntersect(made[i], made[j]) && ++found >= limit) return found;
    if (made.empty()) return found;
    if (faces_.size() < mesh_.n_faces()) {
      faces_.resize(mesh_.n_faces(), FaceEntry{});
      ranges_.resize(mesh_.n_faces(), CellRange{});
    }
    if (stamp_ > std::numeric_limits<std::uint32_t>::max() - 2) {  // stamps would repeat
      for (FaceEntry& entry : faces_) entry.mark = 0;
      stamp_ = 0;
    }
    const std::uint32_t skip = ++stamp_;
    for (FH f : replaced) faces_[std::size_t(f.idx())].mark = skip;
    // The mesh's triangles near any of `made`, each once, against each of `made` near it.
    std::vector<std::pair<Vec3, Vec3>>& boxes = madeBoxes_;
    boxes.clear();
    madeFloatBoxes_.clear();
    std::pair<Vec3, Vec3> all = bounds(made[0]);
    for (const Corners& t : made) {
      boxes.push_back(bounds(t));
      madeFloatBoxes_.emplace_back(boxes.back());
      all = {all.first.cwiseMin(boxes.back().first), all.second.cwiseMax(boxes.back().second)};
    }
    const FloatBox near(all);
    const std::uint32_t tested = ++stamp_;
    auto test = [&](std::uint32_t n) {
      FaceEntry& entry = faces_[n];
      if (entry.mark == skip || entry.mark == tested) return false;
      entry.mark = tested;
      const FH f{int(n)};
      if (!entry.box.overlaps(near) || mesh_.status(f).deleted()) return false;
      // Its filed box (rounded outward) against each new triangle's first: most faces near the
      // new ones as a whole are near none of them, and need not be read.
      bool nearOne = false;
      for (std::size_t i = 0; i < made.size() && !nearOne; ++i) nearOne = entry.box.overlaps(madeFloatBoxes_[i]);
      if (!nearOne) return false;
      const Corners other = corners(f);
      const auto box = bounds(other);
      for (std::size_t i = 0; i < made.size(); ++i)
        if (overlap(boxes[i], box) && trianglesIntersect(made[i], other) && ++found >= limit) return true;
      return false;
    };
    forCells(cellRange(all), [&](std::size_t c) {
      if (found >= limit) return;
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k)
        if (test(listed_[k])) return;
      for (std::int32_t k = added_[c]; k >= 0; k = addedNodes_[std::size_t(k)].next)
        if (test(std::uint32_t(addedNodes_[std::size_t(k)].face))) return;
    });
    return found;
  }

  // The clashes of the triangles around v now, and with v at q.
  std::pair<std::size_t, std::size_t> moveClashCounts(VH v, const Vec3& q) {
    std::vector<Corners> now, then;
    std::vector<FH> fan;
    for (auto f : mesh_.vf_range(v)) {
      fan.push_back(f);
      now.push_back(corners(f));
      then.push_back(corners(f, v, q));
    }
    const std::size_t before = countClashes(now, fan, 1000);
    return {before, countClashes(then, fan, before + 1)};
  }
  // The clashes of the triangles around he's ends now, and after its collapse to `to`.
  std::pair<std::size_t, std::size_t> collapseClashCounts(HH he, const Vec3& to) {
    const VH a = mesh_.from_vertex_handle(he), b = mesh_.to_vertex_handle(he);
    const FH gone1 = mesh_.face_handle(he), gone2 = mesh_.opposite_face_handle(he);
    std::vector<Corners> now, then;
    std::vector<FH> replaced;
    for (VH v : {a, b})
      for (auto f : mesh_.vf_range(v)) {
        if (std::find(replaced.begin(), replaced.end(), f) != replaced.end()) continue;
        replaced.push_back(f);
        now.push_back(corners(f));
        if (f != gone1 && f != gone2) then.push_back(corners(f, v, to));
      }
    const std::size_t before = countClashes(now, replaced, 1000);
    return {before, countClashes(then, replaced, before + 1)};
  }

private:
  // Cells [lo, hi] per axis.
  struct CellRange {
    std::array<int, 3> lo{0, 0, 0}, hi{-1, -1, -1};
    bool contains(const std::array<int, 3>& c) const {
      return lo[0] <= c[0] && c[0] <= hi[0] && lo[1] <= c[1] && c[1] <= hi[1] && lo[2] <= c[2] && c[2] <= hi[2];
    }
  };
  // A box in floats rounded outward (a quick first test; the exact one follows).
  struct FloatBox {
    std::array<float, 3> lo{kHuge, kHuge, kHuge}, hi{-kHuge, -kHuge, -kHuge};  // empty: overlaps nothing
    FloatBox() = default;
    explicit FloatBox(const std::pair<Vec3, Vec3>& box) {
      for (std::size_t k = 0; k < 3; ++k) {
        lo[k] = float(box.first[int(k)]);
        if (double(lo[k]) > box.first[int(k)]) lo[k] = std::nextafter(lo[k], -kHuge);
        hi[k] = float(box.second[int(k)]);
        if (double(hi[k]) < box.second[int(k)]) hi[k] = std::nextafter(hi[k], kHuge);
      }
    }
    bool overlaps(const FloatBox& o) const {
      return lo[0] <= o.hi[0] && o.lo[0] <= hi[0] && lo[1] <= o.hi[1] && o.lo[1] <= hi[1] && lo[2] <= o.hi[2] && o.lo[2] <= hi[2];
    }
  };
  static constexpr float kHuge = std::numeric_limits<float>::infinity();
  struct FaceEntry {
    FloatBox box;            // its current bounding box
    std::uint32_t mark = 0;  // stamp of the last query that tested it
  };
  struct AddedNode {
    int face;
    std::int32_t next;  // the cell's next added face, or -1
  };

  CellRange cellRange(const std::pair<Vec3, Vec3>& box) const {
    CellRange r;
    for (std::size_t k = 0; k < 3; ++k) {
      auto at = [&](double x) { return int(std::clamp(std::floor((x - origin_[int(k)]) / cellSize_), 0.0, double(dims_[k] - 1))); };
      r.lo[k] = at(box.first[int(k)]);
      r.hi[k] = at(box.second[int(k)]);
    }
    return r;
  }
  template <class F>
  void forCells(const CellRange& r, F&& f) const {
    for (int z = r.lo[2]; z <= r.hi[2]; ++z)
      for (int y = r.lo[1]; y <= r.hi[1]; ++y) {
        const std::size_t row = (std::size_t(z) * std::size_t(dims_[1]) + std::size_t(y)) * std::size_t(dims_[0]);
        for (int x = r.lo[0]; x <= r.hi[0]; ++x) f(row + std::size_t(x));
      }
  }

  SurfaceMesh& mesh_;
  double cell_;
  double cellSize_ = 1;
  Vec3 origin_ = Vec3::Zero();
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<FaceEntry> faces_;
  std::vector<CellRange> ranges_;  // per face, the cells it is listed in
  std::vector<std::pair<Vec3, Vec3>> madeBoxes_;
  std::vector<FloatBox> madeFloatBoxes_;
  std::vector<std::uint32_t> start_, listed_;  // per cell, the faces listed at the last rebuild (CSR)
  std::vector<std::int32_t> added_;            // per cell, the last face added since, into addedNodes_
  std::vector<AddedNode> addedNodes_;
  std::uint32_t stamp_ = 0;
};

// Whether moving v to q keeps every triangle around it facing the same way.
bool moveKeepsFan(SurfaceMesh& mesh, SurfaceMesh::VertexHandle v, const Vec3& q) {
  const SurfaceMesh::Point p = mesh.point(v);
  std::vector<Vec3> before;
  for (auto f : mesh.vf_range(v)) before.push_back(faceNormal(mesh, f));
  mesh.set_point(v, SurfaceMesh::toPoint(q));
  bool keeps = true;
  std::size_t k = 0;
  for (auto f : mesh.vf_range(v)) keeps = keeps && faceNormal(mesh, f).dot(before[k++]) > 0;
  mesh.set_point(v, p);
  return keeps;
}

// Whether splitting the edge of halfedge he (a to b) at q would turn over one of the four new
// triangles against the triangle it comes from.
bool splitFolds(const SurfaceMesh& mesh, SurfaceMesh::HalfedgeHandle he, const Vec3& q) {
  const auto opposite = mesh.opposite_halfedge_handle(he);
  const Vec3 a = mesh.position(mesh.from_vertex_handle(he)), b = mesh.position(mesh.to_vertex_handle(he));
  const Vec3 c = mesh.position(mesh.to_vertex_handle(mesh.next_halfedge_handle(he)));
  const Vec3 d = mesh.position(mesh.to_vertex_handle(mesh.next_halfedge_handle(opposite)));
  auto normal = [](const Vec3& x, const Vec3& y, const Vec3& z) { return Vec3((y - x).cross(z - x)); };
  const Vec3 abc = normal(a, b, c), bad = normal(b, a, d);
  return normal(a, q, c).dot(abc) <= 0 || normal(q, b, c).dot(abc) <= 0 || normal(b, q, d).dot(bad) <= 0 ||
         normal(q, a, d).dot(bad) <= 0;
}

// Splits edges between vertices on different spheres where the spheres meet (the bottom of the
// valley), else at what the edge passes over, for a few rounds.
std::size_t splitAcrossCreases(SurfaceMesh& mesh, const SphereUnion& surface, double h, PatchProperty on, ClashGuard& guard) {
  std::size_t splits = 0;
  for (int round = 0; round < 4; ++round) {
    std::vector<SurfaceMesh::EdgeHandle> crossing;
    for (auto e : mesh.edges()) {
      const auto he = mesh.halfedge_handle(e, 0);
      if (!share(mesh.property(on, mesh.to_vertex_handle(he)), mesh.property(on, mesh.from_vertex_handle(he)))) crossing.push_back(e);
    }
    if (crossing.empty()) break;
    for (auto e : crossing) {
      const auto he = mesh.halfedge_handle(e, 0);
      const auto a = mesh.from_vertex_handle(he), b = mesh.to_vertex_handle(he);
      if (share(mesh.property(on, a), mesh.property(on, b))) continue;
      // Two triangles glued back to back (a flat pocket the remeshing can leave): splitting
      // their edge would join four triangles at one edge.
      if (mesh.to_vertex_handle(mesh.next_halfedge_handle(he)) ==
          mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(he))))
        continue;
      const Vec3 pa = mesh.position(a), pb = mesh.position(b), middle = 0.5 * (pa + pb);
      // Where the two spheres meet (the bottom of the valley between them), else whatever the
      // edge passes over.
      SphereUnion::Nearest n;
      for (std::int32_t x : mesh.property(on, a))
        for (std::int32_t y : mesh.property(on, b))
          if (x >= 0 && y >= 0) {
            // From where the edge crosses the plane of the spheres' circle, the circle's nearest
            // point is straight above the edge: a split there does not fold to one side.
            const Sphere& sx = surface.spheres()[std::size_t(x)];
            const Sphere& sy = surface.spheres()[std::size_t(y)];
            auto power = [&](const Vec3& p) {
              return (p - sx.center).squaredNorm() - sx.radius * sx.radius - (p - sy.center).squaredNorm() + sy.radius * sy.radius;
            };
            const double fa = power(pa), fb = power(pb);
            const Vec3 crossing = fa * fb < 0 ? Vec3(pa + (fa / (fa - fb)) * (pb - pa)) : middle;
            const SphereUnion::Nearest c = surface.nearestOnCrease(crossing, std::uint32_t(x), std::uint32_t(y));
            if (c.distance < n.distance) n = c;
          }
      const double length = (pa - pb).norm();
      if (!n.found() || n.distance > length) n = surface.nearest(middle, 2 * h + length);
      if (!n.found()) continue;
      // A crease point next to an end: that end moves onto the crease instead (a split there
      // would leave a sliver).
      const bool nearA = (n.point - pa).norm() < 0.15 * length, nearB = (n.point - pb).norm() < 0.15 * length;
      if (nearA || nearB) {
        const auto end = nearA ? a : b;
        if (count(mesh.property(on, end)) == 1 && moveKeepsFan(mesh, end, n.point) && !guard.moveClashes(end, n.point)) {
          mesh.set_point(end, SurfaceMesh::toPoint(n.point));
          guard.addAround(end);
          mesh.property(on, end) = sortedSpheres(n.spheres);
          ++splits;
        }
        continue;
      }
      if (splitFolds(mesh, he, n.point) || guard.splitClashes(he, n.point)) continue;
      const auto made = mesh.split(e, SurfaceMesh::toPoint(n.point));
      mesh.property(on, made) = sortedSpheres(n.spheres);
      guard.addAround(made);
      ++splits;
    }
  }
  return splits;
}


// Whether every sphere of a is one of b's.
bool within(const Spheres& a, const Spheres& b) {
  for (std::int32_t x : a)
    if (x >= 0 && std::find(b.begin(), b.end(), x) == b.end()) return false;
  return true;
}

// A vertex very close to a crease vertex on its patch (or, on a crease, to the next crease
// vertex along it) is merged into it: the triangles between them are slivers.
std::size_t collapseNearCreases(SurfaceMesh& mesh, PatchProperty on, double h, ClashGuard& guard) {
  std::size_t collapses = 0;
  for (auto x : mesh.vertices()) {
    const int n = count(mesh.property(on, x));
    if (mesh.status(x).deleted() || n == 0 || n == 3) continue;
    for (auto he : mesh.voh_range(x)) {
      const auto m = mesh.to_vertex_handle(he);
      if (count(mesh.property(on, m)) < 2 || !within(mesh.property(on, x), mesh.property(on, m)) ||
          (mesh.position(m) - mesh.position(x)).norm() > 0.3 * h)
        continue;
      if (!mesh.is_collapse_ok(he)) continue;
      // The triangles that stay around x must keep facing the same way with x at m.
      const auto gone1 = mesh.face_handle(he), gone2 = mesh.opposite_face_handle(he);
      const SurfaceMesh::Point p = mesh.point(x);
      std::vector<std::pair<SurfaceMesh::FaceHandle, Vec3>> before;
      for (auto f : mesh.vf_range(x))
        if (f != gone1 && f != gone2) before.emplace_back(f, faceNormal(mesh, f));
      mesh.set_point(x, mesh.point(m));
      bool keeps = true;
      for (const auto& [f, n] : before) keeps = keeps && faceNormal(mesh, f).dot(n) > 0;
      mesh.set_point(x, p);
      if (!keeps || guard.collapseClashes(he, mesh.position(m))) continue;
      mesh.collapse(he);
      guard.addAround(m);
      ++collapses;
      break;
    }
  }
  return collapses;
}

// A triangle whose three corners lie on one crease is flat along it; flipping its longest edge
// gives two triangles that each reach off the crease onto a sphere.
std::size_t flipFlatCreaseTriangles(SurfaceMesh& mesh, PatchProperty on, ClashGuard& guard) {
  std::size_t flips = 0;
  for (auto f : mesh.faces()) {
    SurfaceMesh::HalfedgeHandle longest;
    double length = -1;
    Spheres common = {-1, -1, -1};
    bool allOnCrease = true;
    for (auto he : mesh.fh_range(f)) {
      const Spheres& s = mesh.property(on, mesh.to_vertex_handle(he));
      allOnCrease = allOnCrease && count(s) >= 2;
      if (common[0] < 0) common = s;
      const double l = (mesh.position(mesh.to_vertex_handle(he)) - mesh.position(mesh.from_vertex_handle(he))).norm();
      if (l > length) {
        length = l;
        longest = he;
      }
    }
    if (!allOnCrease) continue;
    // The corners share two spheres: one crease.
    int shared = 0;
    for (std::int32_t x : common) {
      bool everywhere = x >= 0;
      for (auto v : mesh.fv_range(f)) {
        const Spheres& s = mesh.property(on, v);
        everywhere = everywhere && std::find(s.begin(), s.end(), x) != s.end();
      }
      shared += everywhere;
    }
    const auto edge = mesh.edge_handle(longest);
    if (shared < 2 || !flipAllowed(mesh, edge)) continue;
    const auto opposite = mesh.opposite_halfedge_handle(longest);
    const Vec3 a = mesh.position(mesh.from_vertex_handle(longest)), b = mesh.position(mesh.to_vertex_handle(longest));
    const Vec3 c = mesh.position(mesh.to_vertex_handle(mesh.next_halfedge_handle(longest)));
    const Vec3 d = mesh.position(mesh.to_vertex_handle(mesh.next_halfedge_handle(opposite)));
    const Vec3 before = (b - a).cross(c - a) + (a - b).cross(d - b);
    // After the flip: (c, a, d) and (d, b, c); both must face as before and be better.
    const Vec3 n1 = (a - c).cross(d - c), n2 = (b - d).cross(c - d);
    if (n1.dot(before) <= 0 || n2.dot(before) <= 0) continue;
    auto worst = [](const Vec3& x, const Vec3& y, const Vec3& z) {
      const auto t = triangleAngles(x, y, z);
      return std::min({t[0], t[1], t[2]});
    };
    if (std::min(worst(c, a, d), worst(d, b, c)) <= std::min(worst(a, b, c), worst(b, a, d))) continue;
    if (guard.flipClashes(edge)) continue;
    mesh.flip(edge);
    guard.add(mesh.face_handle(mesh.halfedge_handle(edge, 0)));
    guard.add(mesh.face_handle(mesh.halfedge_handle(edge, 1)));
    ++flips;
  }
  return flips;
}

// The smallest angle of the triangles around v, with v at q.
double fanMinAngle(const SurfaceMesh& mesh, SurfaceMesh::VertexHandle v, const Vec3& q) {
  double smallest = 180;
  for (auto h : mesh.voh_range(v)) {
    if (mesh.is_boundary(h)) continue;
    const Vec3 b = mesh.position(mesh.to_vertex_handle(h));
    const Vec3 c = mesh.position(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
    const auto angles = triangleAngles(q, b, c);
    smallest = std::min({smallest, angles[0], angles[1], angles[2]});
  }
  return smallest;
}

// Moves vertices towards the centroid of their neighbours, each kept on its own patch; a move is
// taken when no triangle turns over and the fan's smallest angle grows.
std::size_t relaxOnPatches(SurfaceMesh& mesh, const SphereUnion& surface, double h, PatchProperty on,
                           const std::vector<SurfaceMesh::VertexHandle>& vertices, int iterations, ClashGuard& guard) {
  std::size_t moves = 0;
  const auto& spheres = surface.spheres();
  for (int it = 0; it < iterations; ++it) {
    std::size_t before = moves;
    for (auto v : vertices) {
      const Spheres& s = mesh.property(on, v);
      const int n = count(s);
      if (n == 0 || n == 3) continue;  // unknown, or a corner: stays
      Vec3 centroid = Vec3::Zero();
      int neighbours = 0;
      for (auto w : mesh.vv_range(v)) {
        centroid += mesh.position(w);
        ++neighbours;
      }
      if (neighbours == 0) continue;
      centroid /= neighbours;
      const Vec3 p = mesh.position(v);
      Vec3 q;
      if (n == 1) {
        const Sphere& sphere = spheres[std::size_t(s[0])];
        const Vec3 d = centroid - sphere.center;
        if (d.norm() < 1e-12) continue;
        q = sphere.center + (sphere.radius / d.norm()) * d;
        if (!surface.exposedOn(q, std::uint32_t(s[0]))) continue;
      } else {
        const SphereUnion::Nearest c = surface.nearestOnCrease(centroid, std::uint32_t(s[0]), std::uint32_t(s[1]));
        if (!c.found()) continue;
        q = c.point;
      }
      if ((q - p).norm() > 0.5 * h || (q - p).norm() < 1e-9) continue;
      bool valid = true;
      for (auto f : mesh.vf_range(v)) {
        const Vec3 old = faceNormal(mesh, f);
        mesh.set_point(v, SurfaceMesh::toPoint(q));
        const Vec3 moved = faceNormal(mesh, f);
        mesh.set_point(v, SurfaceMesh::toPoint(p));
        if (moved.dot(old) <= 0) {
          valid = false;
          break;
        }
      }
      if (!valid || fanMinAngle(mesh, v, q) <= fanMinAngle(mesh, v, p) || guard.moveClashes(v, q)) continue;
      mesh.set_point(v, SurfaceMesh::toPoint(q));
      guard.addAround(v);
      ++moves;
    }
    if (moves == before) break;
  }
  return moves;
}

// ---- Remeshing with the creases as features ----
// After the splits the vertices sit on the creases, but the triangles around them are whatever
// the splits left (slivers next to every crease vertex). This remeshes the surface to the
// target edge length the way isotropic remeshing does (split, collapse, flip, relax), with
// every vertex kept on its own patch of the exact surface: sphere vertices on their sphere's
// exposed part, crease vertices on their crease, corners where they are. Edges along a crease
// (both ends on it) are features: never flipped, and collapsed only along the crease. Vertices
// at crevices the grid did not resolve (an edge to a vertex on none of their spheres) stay:
// moving or collapsing them loses the crevice's area.

// The spheres a and b both lie on.
Spheres commonOf(const Spheres& a, const Spheres& b) {
  Spheres common = {-1, -1, -1};
  int n = 0;
  for (std::int32_t x : a)
    if (x >= 0 && std::find(b.begin(), b.end(), x) != b.end()) common[n++] = x;
  return common;
}

// min(smallest angle, largest angle's distance from 180 scaled so that 120 scores as 25): one
// number for "how bad", 25 at both default bounds, 50 for an equilateral triangle.
double score(const std::array<double, 3>& angles) {
  const double smallest = std::min({angles[0], angles[1], angles[2]}), largest = std::max({angles[0], angles[1], angles[2]});
  return std::min(smallest, (180 - largest) * (25.0 / 60.0));
}

class CreaseRemesher {
public:
  CreaseRemesher(SurfaceMesh& mesh, const SphereUnion& surface, PatchProperty on, double target)
      : mesh_(mesh), surface_(surface), on_(on), target_(target), guard_(mesh, target) {}

  CreaseReport run(int iterations) {
    untangle();
    for (int it = 0; it < iterations; ++it) {
      flipCrossing();
      splitLong();
      collapseShort();
      flip(false);
      relax(false);
    }
    for (int pass = 0; pass < 4; ++pass) {
      const std::size_t before = report_.repairs;
      mergeNearlyCoincident();
      flip(true);
      collapseBad();
      relax(true);
      if (report_.repairs == before) break;
    }
    return report_;
  }

private:
  using VH = SurfaceMesh::VertexHandle;
  using HH = SurfaceMesh::HalfedgeHandle;

  const Spheres& label(VH v) const { return mesh_.property(on_, v); }
  Vec3 pos(VH v) const { return mesh_.position(v); }

  // p moved onto the patch `s` names, or none (a corner does not move; a sphere point inside a
  // neighbour is not on the surface).
  std::optional<Vec3> place(const Spheres& s, const Vec3& p) const {
    const int n = count(s);
    if (n == 1) {
      const Sphere& sphere = surface_.spheres()[std::size_t(s[0])];
      const Vec3 d = p - sphere.center;
      if (d.norm() < 1e-12) return std::nullopt;
      const Vec3 q = sphere.center + (sphere.radius / d.norm()) * d;
      if (!surface_.exposedOn(q, std::uint32_t(s[0]))) return std::nullopt;
      return q;
    }
    if (n == 2) {
      const SphereUnion::Nearest c = surface_.nearestOnCrease(p, std::uint32_t(s[0]), std::uint32_t(s[1]));
      if (!c.found()) return std::nullopt;
      return c.point;
    }
    return std::nullopt;
  }

  // Whether triangle (a, b, c) faces like `reference` and, when its corners share a sphere,
  // away from that sphere's centre (the surface's outward side).
  bool facesRight(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& reference, const Spheres& common,
                  double outFloor = 0.2) const {
    const Vec3 n = (b - a).cross(c - a);
    if (!(n.squaredNorm() > 1e-30) || n.dot(reference) <= 0) return false;
    return common[0] < 0 || outward(a, b, c, common) >= outFloor;
  }
  // The cosine between triangle (a, b, c)'s normal and the radial direction of the first of
  // `common`'s spheres.
  double outward(const Vec3& a, const Vec3& b, const Vec3& c, const Spheres& common) const {
    if (common[0] < 0) return 1;
    const Vec3 n = (b - a).cross(c - a);
    const Vec3 out = (a + b + c) / 3 - surface_.spheres()[std::size_t(common[0])].center;
    return n.normalized().dot(out.normalized());
  }
  // The floor of facesRight for a triangle that replaces (a, b, c): below 0.2 when that one is
  // already as steep (in a crevice the mesh spans), so that the steep ones can still be repaired.
  // A little below its own: a fan folded against its sphere (cosines near -1, equal but for
  // rounding) then lets its needles go.
  double outFloorFor(const Vec3& a, const Vec3& b, const Vec3& c, const Spheres& common) const {
    return std::min(0.2, outward(a, b, c, common) - 0.03);
  }

  Spheres commonOf3(VH a, VH b, VH c) const { return commonOf(commonOf(label(a), label(b)), label(c)); }

  // The triangles around v as (v, b, c) in order, with their normals.
  struct Corner {
    VH b, c;
    Vec3 normal;
  };
  std::vector<Corner> fan(VH v) const {
    std::vector<Corner> corners;
    for (auto he : mesh_.voh_range(v)) {
      if (mesh_.is_boundary(he)) continue;
      const VH b = mesh_.to_vertex_handle(he), c = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(he));
      corners.push_back({b, c, (pos(b) - pos(v)).cross(pos(c) - pos(v))});
    }
    return corners;
  }

  // The worst score of v's fan with v at q, or -1 when a triangle would face wrongly.
  double fanScore(VH v, const Vec3& q, const std::vector<Corner>& corners) const {
    double worst = 180;
    for (const Corner& k : corners) {
      const Vec3 b = pos(k.b), c = pos(k.c);
      const Spheres common = commonOf3(v, k.b, k.c);
      if (!facesRight(q, b, c, k.normal, common, outFloorFor(pos(v), b, c, common))) return -1;
      worst = std::min(worst, score(triangleAngles(q, b, c)));
    }
    return worst;
  }

  double currentFanScore(VH v) const {
    double worst = 180;
    for (const Corner& k : fan(v)) worst = std::min(worst, score(triangleAngles(pos(v), pos(k.b), pos(k.c))));
    return worst;
  }

  // Whether v has an edge to a vertex on none of its spheres: it borders a crevice the mesh
  // spans, whose shape moves would change.
  bool bordersCrevice(VH v) const {
    for (VH w : mesh_.vv_range(v))
      if (!share(label(v), label(w))) return true;
    return false;
  }

  bool isFeature(VH a, VH b) const { return count(commonOf(label(a), label(b))) >= 2; }

  void splitLong() {
    const double longEdge = 4.0 / 3.0 * target_;
    std::vector<SurfaceMesh::EdgeHandle> edges;
    for (auto e : mesh_.edges())
      if (!mesh_.status(e).deleted() && mesh_.calc_edge_length(e) > longEdge) edges.push_back(e);
    for (auto e : edges) {
      const HH he = mesh_.halfedge_handle(e, 0), opposite = mesh_.opposite_halfedge_handle(he);
      const VH a = mesh_.from_vertex_handle(he), b = mesh_.to_vertex_handle(he);
      const VH c = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(he)), d = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(opposite));
      if (c == d) continue;
      Spheres common = commonOf(label(a), label(b));
      if (count(common) == 0) continue;
      if (count(common) == 3) common[2] = -1;
      const Vec3 middle = 0.5 * (pos(a) + pos(b));
      std::optional<Vec3> q = place(common, middle);
      Spheres s = common;
      if (!q) {
        const SphereUnion::Nearest n = surface_.nearest(middle, target_);
        if (!n.found()) continue;
        q = n.point;
        s = sortedSpheres(n.spheres);
      }
      // Every new edge must stay on one sphere, and the new vertex must not land on an end.
      bool ok = true;
      for (VH w : {a, b, c, d}) ok = ok && count(commonOf(s, label(w))) > 0 && (pos(w) - *q).norm() > 0.2 * target_;
      if (!ok || splitFolds(mesh_, he, *q) || guard_.splitClashes(he, *q)) continue;
      const VH made = mesh_.split(e, SurfaceMesh::toPoint(*q));
      mesh_.property(on_, made) = s;
      guard_.addAround(made);
      ++report_.remeshSplits;
    }
  }

  // Collapses a into b (a goes) to `to` when every triangle left keeps facing right and its
  // edges stay shorter than maxEdge; `floor`: the worst score the new triangles may have.
  bool tryCollapse(HH he, const Vec3& to, double maxEdge, double floor) {
    if (!mesh_.is_collapse_ok(he)) return false;
    const VH a = mesh_.from_vertex_handle(he), b = mesh_.to_vertex_handle(he);
    const SurfaceMesh::FaceHandle gone1 = mesh_.face_handle(he), gone2 = mesh_.opposite_face_handle(he);
    double worst = 180;
    for (VH v : {a, b})
      for (auto he2 : mesh_.voh_range(v)) {
        const SurfaceMesh::FaceHandle f = mesh_.face_handle(he2);
        if (!f.is_valid() || f == gone1 || f == gone2) continue;
        const VH x = mesh_.to_vertex_handle(he2), y = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(he2));
        const Vec3 px = pos(x), py = pos(y);
        const Vec3 reference = (px - pos(v)).cross(py - pos(v));
        if ((px - to).norm() > maxEdge || (py - to).norm() > maxEdge) return false;
        // With v gone into b, the corner's spheres are b's.
        const Spheres common = commonOf(commonOf(label(b), label(x)), label(y));
        if (!facesRight(to, px, py, reference, common, outFloorFor(pos(v), px, py, common))) return false;
        worst = std::min(worst, score(triangleAngles(to, px, py)));
      }
    if (worst < floor || guard_.collapseClashes(he, to)) return false;
    mesh_.collapse(he);
    mesh_.set_point(b, SurfaceMesh::toPoint(to));
    guard_.addAround(b);
    return true;
  }

  // Where a collapse of a into b puts b: a vertex on a patch b lies on; the midpoint when both
  // are on the same patch. None when a's spheres are not all b's (a would leave its patch).
  std::optional<Vec3> collapseTarget(VH a, VH b) const {
    if (!within(label(a), label(b)) || count(label(a)) == 0) return std::nullopt;
    if (label(a) == label(b) && count(label(b)) < 3)
      if (auto q = place(label(b), 0.5 * (pos(a) + pos(b)))) return q;
    return pos(b);
  }

  void collapseShort() {
    const double shortEdge = 0.8 * target_, longEdge = 4.0 / 3.0 * target_;
    for (auto e : mesh_.edges()) {
      if (mesh_.status(e).deleted() || mesh_.calc_edge_length(e) >= shortEdge) continue;
      for (int side = 0; side < 2; ++side) {
        const HH he = mesh_.halfedge_handle(e, side);
        const VH a = mesh_.from_vertex_handle(he), b = mesh_.to_vertex_handle(he);
        const auto to = collapseTarget(a, b);
        if (!to || bordersCrevice(a)) continue;
        const double before = std::min(currentFanScore(a), currentFanScore(b));
        if (tryCollapse(he, *to, longEdge, std::min(before, 25.0))) {
          ++report_.remeshCollapses;
          break;
        }
      }
    }
    collectGarbage(mesh_);
    guard_.rebuild();
  }

  int valenceOf(VH v) const { return int(mesh_.valence(v)); }

  // Flips non-feature edges whose four corners share a sphere and whose new edge stays on one
  // sphere without following a crease. forAngles: when the pair's worst score grows; else when
  // the valences come nearer 6 and the worst score stays at least 25 (or does not drop).
  void flip(bool forAngles) {
    for (auto e : mesh_.edges()) {
      if (mesh_.status(e).deleted() || mesh_.is_boundary(e)) continue;
      const HH he = mesh_.halfedge_handle(e, 0), opposite = mesh_.opposite_halfedge_handle(he);
      const VH a = mesh_.from_vertex_handle(he), b = mesh_.to_vertex_handle(he);
      const VH c = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(he)), d = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(opposite));
      if (isFeature(a, b)) continue;
      const Spheres cd = commonOf(label(c), label(d));
      if (count(cd) != 1 || count(commonOf(commonOf(label(a), label(b)), cd)) == 0) continue;
      if (!forAngles) {
        auto deviation = [](int valence) { return std::abs(valence - 6); };
        const int now = deviation(valenceOf(a)) + deviation(valenceOf(b)) + deviation(valenceOf(c)) + deviation(valenceOf(d));
        const int then = deviation(valenceOf(a) - 1) + deviation(valenceOf(b) - 1) + deviation(valenceOf(c) + 1) +
                         deviation(valenceOf(d) + 1);
        if (then >= now) continue;
      }
      const Vec3 pa = pos(a), pb = pos(b), pc = pos(c), pd = pos(d);
      const Vec3 reference = (pb - pa).cross(pc - pa) + (pa - pb).cross(pd - pb);
      const Spheres cda = commonOf(cd, label(a)), cdb = commonOf(cd, label(b));
      const double outFloor = std::min(outFloorFor(pa, pb, pc, cda), outFloorFor(pb, pa, pd, cdb));
      if (!facesRight(pc, pa, pd, reference, cda, outFloor) || !facesRight(pd, pb, pc, reference, cdb, outFloor))
        continue;
      const double before = std::min(score(triangleAngles(pa, pb, pc)), score(triangleAngles(pb, pa, pd)));
      const double after = std::min(score(triangleAngles(pc, pa, pd)), score(triangleAngles(pd, pb, pc)));
      if (forAngles ? after <= before + 1e-6 : after < std::min(before, 25.0)) continue;
      if (!flipAllowed(mesh_, e) || guard_.flipClashes(e)) continue;
      mesh_.flip(e);
      guard_.add(mesh_.face_handle(mesh_.halfedge_handle(e, 0)));
      guard_.add(mesh_.face_handle(mesh_.halfedge_handle(e, 1)));
      if (forAngles) ++report_.repairs;
      ++report_.remeshFlips;
    }
  }

  // An edge between vertices on no common sphere cuts across the valley between them; where the
  // other diagonal of its two triangles follows the crease (or stays on one sphere), it is flipped.
  void flipCrossing() {
    for (auto e : mesh_.edges()) {
      if (mesh_.status(e).deleted() || mesh_.is_boundary(e)) continue;
      const HH he = mesh_.halfedge_handle(e, 0), opposite = mesh_.opposite_halfedge_handle(he);
      const VH a = mesh_.from_vertex_handle(he), b = mesh_.to_vertex_handle(he);
      const VH c = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(he)), d = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(opposite));
      if (share(label(a), label(b)) || !share(label(c), label(d)) || !flipAllowed(mesh_, e)) continue;
      const Vec3 pa = pos(a), pb = pos(b), pc = pos(c), pd = pos(d);
      const Vec3 reference = (pb - pa).cross(pc - pa) + (pa - pb).cross(pd - pb);
      if (!facesRight(pc, pa, pd, reference, commonOf3(c, a, d)) || !facesRight(pd, pb, pc, reference, commonOf3(d, b, c)) ||
          guard_.flipClashes(e))
        continue;
      mesh_.flip(e);
      guard_.add(mesh_.face_handle(mesh_.halfedge_handle(e, 0)));
      guard_.add(mesh_.face_handle(mesh_.halfedge_handle(e, 1)));
      ++report_.remeshFlips;
    }
  }

  // Where relaxing moves v: the centroid of its neighbours on its sphere, or of its neighbours
  // along its crease, on its patch.
  std::optional<Vec3> relaxTarget(VH v) const {
    const Spheres& s = label(v);
    const int n = count(s);
    if (n == 0 || n == 3) return std::nullopt;
    Vec3 all = Vec3::Zero(), along = Vec3::Zero();
    int nAll = 0, nAlong = 0;
    for (VH w : mesh_.vv_range(v)) {
      all += pos(w);
      ++nAll;
      if (n == 2 && within(s, label(w))) {
        along += pos(w);
        ++nAlong;
      }
    }
    if (nAll == 0) return std::nullopt;
    const Vec3 centroid = n == 2 && nAlong == 2 ? Vec3(along / 2) : Vec3(all / nAll);
    return place(s, centroid);
  }

  // forAngles: only vertices of triangles outside the bounds, moved when their fan's worst score
  // grows (the move tried at full and half length); else every vertex, when the fan's worst
  // score stays at least 25 (or does not drop).
  void relax(bool forAngles) {
    for (VH v : mesh_.vertices()) {
      if (mesh_.status(v).deleted()) continue;
      if (!forAngles && bordersCrevice(v)) continue;
      const double before = currentFanScore(v);
      if (forAngles && before >= 25) continue;
      const auto q = relaxTarget(v);
      if (!q) continue;
      const std::vector<Corner> corners = fan(v);
      bool moved = false;
      for (double share : {1.0, 0.5}) {
        auto p = share == 1.0 ? q : place(label(v), pos(v) + share * (*q - pos(v)));
        if (!p || (*p - pos(v)).norm() < 1e-9) continue;
        const double after = fanScore(v, *p, corners);
        if ((forAngles ? after > before + 1e-6 : after >= std::min(before, 25.0)) && !guard_.moveClashes(v, *p)) {
          mesh_.set_point(v, SurfaceMesh::toPoint(*p));
          guard_.addAround(v);
          moved = true;
          break;
        }
      }
      if (moved) {
        ++report_.remeshMoves;
        if (forAngles) ++report_.repairs;
      }
    }
  }

  // Vertices a small fraction of an edge apart (where crease arcs or corners nearly meet, or
  // at crevices) make slivers whatever the rest does: one goes into the other when the
  // triangles left face as before, even if they are no better than the slivers' neighbours.
  void mergeNearlyCoincident() {
    for (auto e : mesh_.edges()) {
      if (mesh_.status(e).deleted() || mesh_.calc_edge_length(e) >= 0.15 * target_) continue;
      for (int side = 0; side < 2; ++side) {
        const HH h = mesh_.halfedge_handle(e, side);
        const VH a = mesh_.from_vertex_handle(h), b = mesh_.to_vertex_handle(h);
        // So close, a may leave its crease or corner: it stays within the edge of it.
        auto to = collapseTarget(a, b);
        if (!to && count(label(b)) > 0) to = pos(b);
        if (to && tryCollapse(h, *to, 2 * target_, 0)) {
          ++report_.remeshCollapses;
          ++report_.repairs;
          break;
        }
      }
    }
    collectGarbage(mesh_);
    guard_.rebuild();
  }

  // Triangles that cut through others (the projection onto the exact surface can lay the two
  // sides of a crevice finer than the grid onto one sphere): their vertices are moved along
  // their patch, or their edges collapsed, where that leaves fewer such pairs.
  void untangle() {
    for (int round = 0; round < 6; ++round) {
      std::vector<Vec3> points(mesh_.n_vertices());
      for (VH v : mesh_.vertices()) points[std::size_t(v.idx())] = pos(v);
      std::vector<Triangle> triangles;
      std::vector<SurfaceMesh::FaceHandle> faceOf;
      for (auto f : mesh_.faces()) {
        auto fv = mesh_.cfv_iter(f);
        const int a = fv->idx(), b = (++fv)->idx(), c = (++fv)->idx();
        triangles.push_back({a, b, c});
        faceOf.push_back(f);
      }
      const auto pairs = findSelfIntersections(points, triangles);
      if (pairs.empty()) return;
      std::vector<SurfaceMesh::FaceHandle> tangled;
      for (const auto& [i, j] : pairs) {
        tangled.push_back(faceOf[std::size_t(i)]);
        tangled.push_back(faceOf[std::size_t(j)]);
      }
      std::size_t changes = 0;
      for (auto f : tangled) {
        if (mesh_.status(f).deleted()) continue;
        bool done = false;
        for (VH v : mesh_.fv_range(f)) {
          const auto q = relaxTarget(v);
          if (!q || fanScore(v, *q, fan(v)) < 0) continue;
          const auto [before, after] = guard_.moveClashCounts(v, *q);
          if (before == 0 || after >= before) continue;
          mesh_.set_point(v, SurfaceMesh::toPoint(*q));
          guard_.addAround(v);
          done = true;
          break;
        }
        for (auto he : mesh_.fh_range(f)) {
          if (done) break;
          for (HH h : {HH(he), HH(mesh_.opposite_halfedge_handle(he))}) {
            const VH a = mesh_.from_vertex_handle(h), b = mesh_.to_vertex_handle(h);
            auto to = collapseTarget(a, b);
            if (!to && count(label(a)) == 1) to = pos(b);
            if (!to || !mesh_.is_collapse_ok(h) || !collapseFacesRight(h, *to)) continue;
            const auto [before, after] = guard_.collapseClashCounts(h, *to);
            if (before == 0 || after >= before) continue;
            mesh_.collapse(h);
            mesh_.set_point(b, SurfaceMesh::toPoint(*to));
            guard_.addAround(b);
            done = true;
            break;
          }
        }
        changes += done;
        report_.repairs += done;
      }
      collectGarbage(mesh_);
      guard_.rebuild();
      if (changes == 0) return;
    }
  }

  // Whether the triangles left by collapsing he's from-vertex into its to-vertex, at `to`, face
  // as before.
  bool collapseFacesRight(HH he, const Vec3& to) const {
    const VH a = mesh_.from_vertex_handle(he), b = mesh_.to_vertex_handle(he);
    const SurfaceMesh::FaceHandle gone1 = mesh_.face_handle(he), gone2 = mesh_.opposite_face_handle(he);
    for (VH v : {a, b})
      for (auto he2 : mesh_.voh_range(v)) {
        const SurfaceMesh::FaceHandle f = mesh_.face_handle(he2);
        if (!f.is_valid() || f == gone1 || f == gone2) continue;
        const VH x = mesh_.to_vertex_handle(he2), y = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(he2));
        const Vec3 reference = (pos(x) - pos(v)).cross(pos(y) - pos(v));
        if (!facesRight(to, pos(x), pos(y), reference, commonOf(commonOf(label(b), label(x)), label(y)))) return false;
      }
    return true;
  }

  // Triangles outside the bounds: a collapse of one of their edges (within the patches) that
  // makes the neighbourhood's worst score better.
  void collapseBad() {
    std::vector<SurfaceMesh::FaceHandle> bad;
    for (auto f : mesh_.faces()) {
      auto fv = mesh_.cfv_iter(f);
      const Vec3 a = pos(*fv), b = pos(*++fv), c = pos(*++fv);
      if (score(triangleAngles(a, b, c)) < 25) bad.push_back(f);
    }
    for (auto f : bad) {
      if (mesh_.status(f).deleted()) continue;
      bool done = false;
      for (auto he : mesh_.fh_range(f)) {
        if (done) break;
        for (HH h : {HH(he), HH(mesh_.opposite_halfedge_handle(he))}) {
          const VH a = mesh_.from_vertex_handle(h), b = mesh_.to_vertex_handle(h);
          auto to = collapseTarget(a, b);
          // Across a crevice the mesh does not follow anyway: a sphere vertex may go.
          if (!to && !share(label(a), label(b)) && count(label(a)) == 1) to = pos(b);
          if (!to) continue;
          const double before = std::min(currentFanScore(a), currentFanScore(b));
          if (tryCollapse(h, *to, 2 * target_, before + 1e-6)) {
            ++report_.remeshCollapses;
            ++report_.repairs;
            done = true;
            break;
          }
        }
      }
    }
    collectGarbage(mesh_);
    guard_.rebuild();
  }

  SurfaceMesh& mesh_;
  const SphereUnion& surface_;
  PatchProperty on_;
  double target_;
  CreaseReport report_;
  ClashGuard guard_;
};

}  // namespace

CreaseReport followCreases(SurfaceMesh& mesh, const SphereUnion& surface, double h) {
  PatchProperty on;
  mesh.add_property(on);
  tbb::parallel_for(std::size_t(0), mesh.n_vertices(), [&](std::size_t n) {
    const SurfaceMesh::VertexHandle v{int(n)};
    mesh.property(on, v) = sortedSpheres(surface.nearest(mesh.position(v), 2 * h).spheres);
  });
  CreaseReport report;
  ClashGuard guard(mesh, h);
  report.splits = splitAcrossCreases(mesh, surface, h, on, guard);
  report.collapses = collapseNearCreases(mesh, on, h, guard);
  collectGarbage(mesh);
  // Flips only between nearly coplanar triangles: never across a crease.
  improveByFlips(mesh);
  guard.rebuild();
  // Relax the crease vertices and two rings around them: the rest was relaxed by the remeshing.
  std::vector<char> near(mesh.n_vertices(), 0);
  std::vector<SurfaceMesh::VertexHandle> ring;
  for (auto v : mesh.vertices())
    if (count(mesh.property(on, v)) >= 2) {
      near[v.idx()] = 1;
      ring.push_back(v);
    }
  for (int r = 0; r < 2; ++r) {
    const std::size_t end = ring.size();
    for (std::size_t k = 0; k < end; ++k)
      for (auto w : mesh.vv_range(ring[k]))
        if (!near[w.idx()]) {
          near[w.idx()] = 1;
          ring.push_back(w);
        }
  }
  report.moves = relaxOnPatches(mesh, surface, h, on, ring, 4, guard);
  report.flips = flipFlatCreaseTriangles(mesh, on, guard);
  improveByFlips(mesh);
  const CreaseReport remeshed = CreaseRemesher(mesh, surface, on, h).run(2);
  report.remeshSplits = remeshed.remeshSplits;
  report.remeshCollapses = remeshed.remeshCollapses;
  report.remeshFlips = remeshed.remeshFlips;
  report.remeshMoves = remeshed.remeshMoves;
  report.repairs = remeshed.repairs;
  mesh.remove_property(on);
  return report;
}

}  // namespace bimesh::molecule
