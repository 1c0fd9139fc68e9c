#include "molecule/Creases.h"

#include <bimesh/quality/Quality.h>
#include <bimesh/remesh/SurfaceImprove.h>

#include <tbb/parallel_for.h>

#include <algorithm>

namespace bimesh::molecule {
namespace {

// The spheres a vertex lies on (-1 for none): one inside a patch, two on a crease, three at a corner.
using Spheres = std::array<std::int32_t, 3>;

// Per vertex, as a mesh property so that it follows the vertices through garbage collection.
using PatchProperty = OpenMesh::VPropHandleT<Spheres>;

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
std::size_t splitAcrossCreases(SurfaceMesh& mesh, const SphereUnion& surface, double h, PatchProperty on) {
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
            const SphereUnion::Nearest c = surface.nearestOnCrease(middle, std::uint32_t(x), std::uint32_t(y));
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
        if (count(mesh.property(on, end)) == 1 && moveKeepsFan(mesh, end, n.point)) {
          mesh.set_point(end, SurfaceMesh::toPoint(n.point));
          mesh.property(on, end) = n.spheres;
          ++splits;
        }
        continue;
      }
      if (splitFolds(mesh, he, n.point)) continue;
      mesh.property(on, mesh.split(e, SurfaceMesh::toPoint(n.point))) = n.spheres;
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
std::size_t collapseNearCreases(SurfaceMesh& mesh, PatchProperty on, double h) {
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
      if (!keeps) continue;
      mesh.collapse(he);
      ++collapses;
      break;
    }
  }
  return collapses;
}

// A triangle whose three corners lie on one crease is flat along it; flipping its longest edge
// gives two triangles that each reach off the crease onto a sphere.
std::size_t flipFlatCreaseTriangles(SurfaceMesh& mesh, PatchProperty on) {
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
    if (shared < 2 || !mesh.is_flip_ok(edge)) continue;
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
    mesh.flip(edge);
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
                           const std::vector<SurfaceMesh::VertexHandle>& vertices, int iterations) {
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
      if (!valid || fanMinAngle(mesh, v, q) <= fanMinAngle(mesh, v, p)) continue;
      mesh.set_point(v, SurfaceMesh::toPoint(q));
      ++moves;
    }
    if (moves == before) break;
  }
  return moves;
}

}  // namespace

CreaseReport followCreases(SurfaceMesh& mesh, const SphereUnion& surface, double h) {
  PatchProperty on;
  mesh.add_property(on);
  tbb::parallel_for(std::size_t(0), mesh.n_vertices(), [&](std::size_t n) {
    const SurfaceMesh::VertexHandle v{int(n)};
    mesh.property(on, v) = surface.nearest(mesh.position(v), 2 * h).spheres;
  });
  CreaseReport report;
  report.splits = splitAcrossCreases(mesh, surface, h, on);
  report.collapses = collapseNearCreases(mesh, on, h);
  mesh.garbage_collection();
  // Flips only between nearly coplanar triangles: never across a crease.
  improveByFlips(mesh);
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
  report.moves = relaxOnPatches(mesh, surface, h, on, ring, 4);
  report.flips = flipFlatCreaseTriangles(mesh, on);
  improveByFlips(mesh);
  mesh.remove_property(on);
  return report;
}

}  // namespace bimesh::molecule
