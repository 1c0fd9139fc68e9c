#include <bimesh/core/Error.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include "geometry/HugePages.h"
#include "util/TriangleSides.h"
#include "util/UnionFind.h"

#include <OpenMesh/Core/System/omstream.hh>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace bimesh {

BoundingBox SurfaceMesh::bounds() const {
  BoundingBox b;
  for (auto v : vertices()) b.extend(position(v));
  return b;
}

namespace {

// OpenMesh reports every refused face on its error stream; refusals are expected here.
class QuietOpenMesh {
public:
  QuietOpenMesh() { omerr().disable(); }
  ~QuietOpenMesh() { omerr().enable(); }
};

struct Orientation {
  std::vector<char> flip;  // per face: store reversed
};

// A triangle side as the file has it: its vertices as a key (low << 32 | high), its face, which
// side of the face (k: from corner k to corner k + 1), and whether it runs low to high.
struct EdgeRef {
  std::uint64_t key;
  std::uint32_t face;
  std::uint8_t side;
  bool forward;
};

// The sides of the valid faces, sorted by key, then face and side.
std::vector<EdgeRef> sortedSides(const std::vector<Triangle>& F, const std::vector<char>& valid, std::size_t vertexCount) {
  return util::sortedTriangleSides<EdgeRef>(
      F, vertexCount, [&](std::uint32_t f) { return valid[f] != 0; },
      [](std::uint32_t f, int k, std::uint32_t a, std::uint32_t b) {
        return EdgeRef{util::sideKey(a, b), f, std::uint8_t(k), a < b};
      });
}

// Orients every edge-connected part consistently across its manifold edges, keeping the
// orientation the majority of its faces have.
Orientation orientConsistently(const std::vector<Triangle>& F, const std::vector<EdgeRef>& edges) {
  Orientation o;
  o.flip.assign(F.size(), 0);
  // Most files are oriented already: nothing to search then.
  bool consistent = true;
  for (std::size_t i = 0; consistent && i + 1 < edges.size(); ++i)
    if (edges[i].key == edges[i + 1].key && (i + 2 == edges.size() || edges[i + 2].key != edges[i].key) &&
        (i == 0 || edges[i - 1].key != edges[i].key))
      consistent = edges[i].forward != edges[i + 1].forward;
  if (consistent) return o;
  // Neighbours across manifold edges; `same` when both traverse the edge the same way.
  std::vector<std::uint32_t> offsets(F.size() + 1, 0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (f, g | same << 31)
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    if (j - i == 2) {
      const std::uint32_t same = edges[i].forward == edges[i + 1].forward ? 1u << 31 : 0u;
      pairs.push_back({edges[i].face, edges[i + 1].face | same});
      pairs.push_back({edges[i + 1].face, edges[i].face | same});
    }
    i = j;
  }
  for (const auto& p : pairs) ++offsets[p.first + 1];
  for (std::size_t i = 1; i < offsets.size(); ++i) offsets[i] += offsets[i - 1];
  std::vector<std::uint32_t> adj(pairs.size());
  {
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (const auto& p : pairs) adj[fill[p.first]++] = p.second;
  }
  std::vector<std::uint32_t> order;  // breadth-first, part by part
  order.reserve(F.size());
  std::vector<char> seen(F.size(), 0);
  std::vector<char> hasSide(F.size(), 0);
  for (const EdgeRef& e : edges) hasSide[e.face] = 1;
  for (std::uint32_t seed = 0; seed < F.size(); ++seed) {
    if (!hasSide[seed] || seen[seed]) continue;
    const std::size_t begin = order.size();
    seen[seed] = 1;
    order.push_back(seed);
    for (std::size_t q = begin; q < order.size(); ++q) {
      const std::uint32_t f = order[q];
      for (std::uint32_t k = offsets[f]; k < offsets[f + 1]; ++k) {
        const std::uint32_t g = adj[k] & 0x7fffffffu;
        if (seen[g]) continue;  // a conflict here means the part is not orientable
        seen[g] = 1;
        o.flip[g] = char(o.flip[f] ^ (adj[k] >> 31));
        order.push_back(g);
      }
    }
    std::size_t flipped = 0;
    for (std::size_t q = begin; q < order.size(); ++q) flipped += std::size_t(o.flip[order[q]]);
    if (2 * flipped > order.size() - begin)
      for (std::size_t q = begin; q < order.size(); ++q) o.flip[order[q]] ^= 1;
  }
  return o;
}


// The common case, every file a mesher wrote: once oriented, each edge has one face on each
// side (or one, on a border) and each vertex's faces form one fan. Then the halfedges are linked
// directly, in linear time, instead of face by face (OpenMesh's add_face searches each vertex's
// fan, and for millions of faces that dominates reading and iso-surfacing). Returns false, with
// the mesh untouched, when the surface is not like that; the general path handles it.
bool buildManifold(const TriangleArrays& arrays, const std::vector<char>& valid, std::vector<EdgeRef> edges,
                   const Orientation& orient, SurfaceMesh& mesh) {
  const std::vector<Triangle>& F = arrays.triangles;
  const std::size_t n = arrays.points.size();
  constexpr std::uint32_t kNone = ~0u;
  if (3 * F.size() >= kNone || n >= kNone) return false;
  // Corners c = 3 f + k of the oriented faces; corner c is also the halfedge from its vertex to
  // the next corner's.
  auto orientedSide = [&](const EdgeRef& e) { return 3 * e.face + (orient.flip[e.face] ? 2u - e.side : e.side); };
  auto vertexAt = [&](std::uint32_t c) {
    const std::uint32_t f = c / 3, k = c % 3;
    return std::uint32_t(F[f][orient.flip[f] && k != 0 ? 3 - k : k]);
  };
  std::vector<std::uint32_t> opposite(3 * F.size(), kNone);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    if (j - i > 2) return false;
    if (j - i == 2) {
      const bool forwardI = edges[i].forward != bool(orient.flip[edges[i].face]);
      const bool forwardJ = edges[i + 1].forward != bool(orient.flip[edges[i + 1].face]);
      if (forwardI == forwardJ) return false;  // the part could not be oriented
      const std::uint32_t a = orientedSide(edges[i]), b = orientedSide(edges[i + 1]);
      opposite[a] = b;
      opposite[b] = a;
    }
    i = j;
  }
  edges = std::vector<EdgeRef>();  // the biggest array here: gone before the mesh takes its memory (`= {}` would keep it)
  // Each vertex's faces must be one fan: walking around it from its border side (if it has
  // one) must meet every face at it.
  auto next = [](std::uint32_t c) { return c - c % 3 + (c + 1) % 3; };
  auto previous = [](std::uint32_t c) { return c - c % 3 + (c + 2) % 3; };
  // Per vertex: a corner at it, the border side leaving it and the one entering it (if any).
  std::vector<std::uint32_t> anyOut(n, kNone), borderOut(n, kNone), borderIn(n, kNone), faceCount(n, 0);
  for (std::uint32_t f = 0; f < F.size(); ++f) {
    if (!valid[f]) continue;
    for (std::uint32_t c = 3 * f; c < 3 * f + 3; ++c) {
      const std::uint32_t v = vertexAt(c);
      ++faceCount[v];
      if (anyOut[v] == kNone) anyOut[v] = c;
      if (opposite[c] == kNone) {
        const std::uint32_t w = vertexAt(next(c));
        if (borderOut[v] != kNone || borderIn[w] != kNone) return false;  // two border sides: fans meet there
        borderOut[v] = c;
        borderIn[w] = c;
      }
    }
  }
  const bool oneFanEach = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 16384), true,
      [&](const tbb::blocked_range<std::size_t>& range, bool ok) {
        for (std::size_t v = range.begin(); ok && v < range.end(); ++v) {
          if (anyOut[v] == kNone) continue;
          const std::uint32_t start = borderOut[v] != kNone ? borderOut[v] : anyOut[v];
          std::uint32_t c = start, visited = 0;
          while (true) {
            if (++visited > faceCount[v]) break;
            const std::uint32_t p = opposite[previous(c)];
            if (p == kNone || p == start) break;
            c = p;
          }
          ok = visited == faceCount[v];
        }
        return ok;
      },
      [](bool a, bool b) { return a && b; });
  if (!oneFanEach) return false;

  // Edges numbered as add_face would create them: face by face, side by side; faces in file
  // order. Then every element is written in place (in parallel: each write is its own slot).
  std::vector<std::uint32_t> halfedgeOf(3 * F.size(), kNone), faceIndex(F.size(), kNone);
  std::uint32_t edgeCount = 0, facesKept = 0;
  for (std::uint32_t c = 0; c < 3 * F.size(); ++c) {
    if (!valid[c / 3]) continue;
    if (c % 3 == 0) faceIndex[c / 3] = facesKept++;
    if (halfedgeOf[c] != kNone) continue;
    halfedgeOf[c] = 2 * edgeCount;
    if (opposite[c] != kNone) halfedgeOf[opposite[c]] = 2 * edgeCount + 1;
    ++edgeCount;
  }
  mesh.resize(n, edgeCount, facesKept);
  using VH = SurfaceMesh::VertexHandle;
  auto halfedge = [&](std::uint32_t c) { return SurfaceMesh::HalfedgeHandle(int(halfedgeOf[c])); };
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) { mesh.set_point(VH(int(v)), SurfaceMesh::toPoint(arrays.points[v])); });
  tbb::parallel_for(std::uint32_t(0), std::uint32_t(F.size()), [&](std::uint32_t f) {
    if (!valid[f]) return;
    const SurfaceMesh::FaceHandle fh(int(faceIndex[f]));
    mesh.set_halfedge_handle(fh, halfedge(3 * f + 2));  // as add_face: its vertices start at corner 0
    for (std::uint32_t c = 3 * f; c < 3 * f + 3; ++c) {
      const auto h = halfedge(c);
      mesh.set_vertex_handle(h, VH(int(vertexAt(next(c)))));
      mesh.set_face_handle(h, fh);
      mesh.set_next_halfedge_handle(h, halfedge(next(c)));
      // c runs a -> b with no face beyond: its far side runs b -> a.
      if (opposite[c] == kNone) mesh.set_vertex_handle(mesh.opposite_halfedge_handle(h), VH(int(vertexAt(c))));
    }
  });
  // A border vertex's outgoing halfedge is its border one, as OpenMesh expects.
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) {
    if (anyOut[v] == kNone) return;
    mesh.set_halfedge_handle(VH(int(v)), borderIn[v] == kNone ? halfedge(anyOut[v]) : mesh.opposite_halfedge_handle(halfedge(borderIn[v])));
  });
  // Border halfedges link up around each hole: the far side of c (b -> a) goes on out of a.
  tbb::parallel_for(std::uint32_t(0), std::uint32_t(3 * F.size()), [&](std::uint32_t c) {
    if (!valid[c / 3] || opposite[c] != kNone) return;
    mesh.set_next_halfedge_handle(mesh.opposite_halfedge_handle(halfedge(c)), mesh.halfedge_handle(VH(int(vertexAt(c)))));
  });
  return true;
}

// mesh.resize(n, e, f) for an empty mesh, with the big arrays advised to huge pages before
// anything touches them: element arrays are written once, right after allocation, and touching
// fresh 4 KiB pages one by one costs more than the writing itself.
void resizeOnHugePages(SurfaceMesh& mesh, std::size_t n, std::size_t e, std::size_t f) {
  mesh.resize(1, 1, 1);  // one element each, so that the storage's start can be asked for
  mesh.reserve(n, e, f);
  detail::adviseHugePages(&mesh.vertex(SurfaceMesh::VertexHandle(0)), n * sizeof(SurfaceMesh::Vertex));
  detail::adviseHugePages(&mesh.edge(SurfaceMesh::EdgeHandle(0)), e * sizeof(SurfaceMesh::Edge));
  detail::adviseHugePages(&mesh.face(SurfaceMesh::FaceHandle(0)), f * sizeof(SurfaceMesh::Face));
  auto advise = [](auto begin, auto end) {
    for (auto it = begin; it != end; ++it) {
      if (auto* p = dynamic_cast<OpenMesh::PropertyT<OpenMesh::Vec3d>*>(*it))
        detail::adviseHugePages(p->data_vector().data(), p->data_vector().capacity() * sizeof(OpenMesh::Vec3d));
      else if (auto* p = dynamic_cast<OpenMesh::PropertyT<OpenMesh::Attributes::StatusInfo>*>(*it))
        detail::adviseHugePages(p->data_vector().data(), p->data_vector().capacity() * sizeof(OpenMesh::Attributes::StatusInfo));
    }
  };
  advise(mesh.vprops_begin(), mesh.vprops_end());
  advise(mesh.eprops_begin(), mesh.eprops_end());
  advise(mesh.hprops_begin(), mesh.hprops_end());
  advise(mesh.fprops_begin(), mesh.fprops_end());
  mesh.resize(n, e, f);
}
}  // namespace

bool buildClosedManifold(const std::vector<Triangle>& F, std::size_t n, const std::function<Vec3(std::size_t)>& point,
                         SurfaceMesh& mesh, std::size_t* components) {
  if (mesh.n_vertices() != 0) throw std::logic_error("buildClosedManifold: the mesh to build into is not empty");
  constexpr std::uint32_t kNone = ~0u;
  const std::size_t corners = 3 * F.size();
  if (F.empty() || corners >= kNone || n >= kNone || corners % 2 != 0) return false;
  for (const Triangle& t : F)
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || std::size_t(t[k]) >= n) return false;
  // Corner c = 3 f + k is also the side (halfedge) from its vertex to the next corner's.
  auto vertexAt = [&](std::uint32_t c) { return std::uint32_t(F[c / 3][c % 3]); };
  auto next = [](std::uint32_t c) { return c - c % 3 + (c + 1) % 3; };
  auto previous = [](std::uint32_t c) { return c - c % 3 + (c + 2) % 3; };

  // Per vertex: how many corners it has, and its first one (its halfedge out, as buildManifold
  // picks it).
  std::vector<std::uint32_t> valence = detail::filledHuge(n, 0u), firstOut = detail::filledHuge(n, kNone);
  for (std::uint32_t c = 0; c < corners; ++c) {
    const std::uint32_t v = vertexAt(c);
    if (valence[v]++ == 0) firstOut[v] = c;
  }
  if (std::find(valence.begin(), valence.end(), 0u) != valence.end()) return false;  // a vertex no triangle uses
  // The sides bucketed by their lower vertex (a counting sort): bucket a from `start[a]` to
  // `start[a + 1]`, each side with its corner (top bit: it runs from high to low) and its higher
  // vertex. Both sides of an edge land in the same small bucket.
  constexpr std::uint32_t kDown = 1u << 31;
  if (corners >= kDown) return false;
  struct Side {
    std::uint32_t corner, high;
  };
  std::vector<std::uint32_t> start = detail::filledHuge(n + 1, 0u);
  for (std::uint32_t c = 0; c < corners; ++c) ++start[std::min(vertexAt(c), vertexAt(next(c))) + 1];
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<Side> sides;
  detail::reserveHuge(sides, corners);
  sides.resize(corners);
  {
    std::vector<std::uint32_t> fill = detail::filledHuge(n, 0u);
    std::copy(start.begin(), start.end() - 1, fill.begin());
    for (std::uint32_t c = 0; c < corners; ++c) {
      const std::uint32_t a = vertexAt(c), b = vertexAt(next(c));
      sides[fill[std::min(a, b)]++] = a < b ? Side{c, b} : Side{c | kDown, a};
    }
  }
  // The opposite of each side: every edge must have exactly two sides, running opposite ways.
  std::vector<std::uint32_t> halfedge;  // first the opposite corner, then the halfedge
  detail::reserveHuge(halfedge, corners);
  halfedge.resize(corners);
  const bool paired = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 4096), true,
      [&](const tbb::blocked_range<std::size_t>& range, bool ok) {
        for (std::size_t v = range.begin(); ok && v < range.end(); ++v) {
          const std::uint32_t lo = start[v], hi = start[v + 1];
          for (std::uint32_t i = lo; ok && i < hi; ++i) {
            std::uint32_t partner = kNone, count = 0;
            for (std::uint32_t j = lo; j < hi; ++j)
              if (sides[j].high == sides[i].high && j != i) {
                partner = j;
                ++count;
              }
            ok = count == 1 && (sides[i].corner & kDown) != (sides[partner].corner & kDown) && sides[i].high != v;
            if (ok) halfedge[sides[i].corner & ~kDown] = sides[partner].corner & ~kDown;
          }
        }
        return ok;
      },
      [](bool x, bool y) { return x && y; });
  if (!paired) return false;
  // Each vertex's corners must form one fan: walking around it meets them all.
  const bool fans = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 16384), true,
      [&](const tbb::blocked_range<std::size_t>& range, bool ok) {
        for (std::size_t v = range.begin(); ok && v < range.end(); ++v) {
          const std::uint32_t count = valence[v], first = firstOut[v];
          std::uint32_t c = first, visited = 0;
          do {
            if (++visited > count) break;
            c = halfedge[previous(c)];
          } while (c != first);
          ok = visited == count;
        }
        return ok;
      },
      [](bool x, bool y) { return x && y; });
  if (!fans) return false;
  // The parts: vertices joined by edges (each edge once: the side running low to high).
  if (components) {
    util::UnionFind parts(n);
    for (std::size_t v = 0; v < n; ++v)
      for (std::uint32_t i = start[v]; i < start[v + 1]; ++i)
        if (!(sides[i].corner & kDown)) parts.unite(std::uint32_t(v), sides[i].high);
    *components = 0;
    for (std::size_t v = 0; v < n; ++v) *components += parts.find(std::uint32_t(v)) == v;
  }
  sides = std::vector<Side>();  // freed (`sides = {}` would only clear it), and the others too
  start = std::vector<std::uint32_t>();
  valence = std::vector<std::uint32_t>();
  // Edges numbered as buildManifold (and add_face) numbers them: face by face, side by side. In
  // place: a corner whose opposite comes later starts an edge; one whose opposite came earlier
  // takes that corner's halfedge, already written over its opposite.
  std::uint32_t edges = 0;
  for (std::uint32_t c = 0; c < corners; ++c) {
    const std::uint32_t o = halfedge[c];
    halfedge[c] = o > c ? 2 * edges++ : halfedge[o] ^ 1u;
  }
  if (2 * std::size_t(edges) != corners) return false;  // cannot happen once every side is paired

  resizeOnHugePages(mesh, n, edges, F.size());
  using VH = SurfaceMesh::VertexHandle;
  using HH = SurfaceMesh::HalfedgeHandle;
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) {
    mesh.set_point(VH(int(v)), SurfaceMesh::toPoint(point(v)));
    mesh.set_halfedge_handle(VH(int(v)), HH(int(halfedge[firstOut[v]])));
  });
  tbb::parallel_for(std::uint32_t(0), std::uint32_t(F.size()), [&](std::uint32_t f) {
    const SurfaceMesh::FaceHandle fh{int(f)};
    mesh.set_halfedge_handle(fh, HH{int(halfedge[3 * f + 2])});  // as add_face: its vertices start at corner 0
    for (std::uint32_t c = 3 * f; c < 3 * f + 3; ++c) {
      const HH h{int(halfedge[c])};
      mesh.set_vertex_handle(h, VH(int(vertexAt(next(c)))));
      mesh.set_face_handle(h, fh);
      mesh.set_next_halfedge_handle(h, HH(int(halfedge[next(c)])));
    }
  });
  return true;
}

Vec3 SurfaceMesh::unitNormal(FaceHandle f) const {
  auto it = cfv_begin(f);
  const Vec3 a = position(*it), b = position(*++it), c = position(*++it);
  return unitTriangleNormal(a, b, c);
}

SurfaceMesh buildSurfaceMesh(const TriangleArrays& arrays, SurfaceBuildReport* report) {
  SurfaceMesh mesh;
  buildSurfaceMesh(arrays, mesh, report);
  return mesh;
}

void buildSurfaceMesh(const TriangleArrays& arrays, SurfaceMesh& mesh, SurfaceBuildReport* report) {
  if (mesh.n_vertices() != 0) throw std::logic_error("buildSurfaceMesh: the mesh to build into is not empty");
  SurfaceBuildReport local;
  SurfaceBuildReport& rep = report ? *report : local;
  rep = {};

  const std::size_t n = arrays.points.size();
  const std::vector<Triangle>& F = arrays.triangles;
  std::vector<char> valid(F.size(), 1);
  for (std::size_t f = 0; f < F.size(); ++f) {
    const Triangle& t = F[f];
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || std::size_t(t[k]) >= n)
        throw InputError("triangle " + std::to_string(f) + " refers to vertex " + std::to_string(t[k]) +
                         ", but there are only " + std::to_string(n) + " vertices");
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      valid[f] = 0;
      ++rep.droppedDegenerate;
    }
  }
  std::vector<EdgeRef> sides = sortedSides(F, valid, n);
  const Orientation orient = orientConsistently(F, sides);
  auto recordFlippedFaces = [&](const std::vector<SurfaceMesh::FaceHandle>& flippedFaces) {
    if (flippedFaces.empty()) return;
    OpenMesh::FPropHandleT<bool> flipped;
    mesh.add_property(flipped, SurfaceMesh::kFlippedProperty);
    for (auto fh : mesh.faces()) mesh.property(flipped, fh) = false;
    for (auto fh : flippedFaces) mesh.property(flipped, fh) = true;
    rep.flippedFaces = flippedFaces.size();
  };
  if (buildManifold(arrays, valid, std::move(sides), orient, mesh)) {
    std::vector<SurfaceMesh::FaceHandle> flippedFaces;
    int face = 0;
    for (std::size_t f = 0; f < F.size(); ++f)
      if (valid[f]) {
        if (orient.flip[f]) flippedFaces.emplace_back(face);
        ++face;
      }
    recordFlippedFaces(flippedFaces);
    for (auto v : mesh.vertices()) rep.unreferencedVertices += !mesh.halfedge_handle(v).is_valid();
    return;
  }

  mesh.reserve(n, 3 * F.size() / 2, F.size());
  std::vector<SurfaceMesh::VertexHandle> handles(n);
  for (std::size_t i = 0; i < n; ++i) handles[i] = mesh.add_vertex(SurfaceMesh::toPoint(arrays.points[i]));

  OpenMesh::VPropHandleT<int> splitFrom;
  bool haveSplitProperty = false;
  std::vector<SurfaceMesh::FaceHandle> flippedFaces;
  std::vector<bool> used(n, false);

  QuietOpenMesh quiet;
  // Faces are added in file order, so that face i of the mesh is face i of the file.
  for (std::uint32_t f = 0; f < F.size(); ++f) {
    if (!valid[f]) continue;
    Triangle t = F[f];
    if (orient.flip[f]) std::swap(t[1], t[2]);
    SurfaceMesh::VertexHandle vh[3] = {handles[t[0]], handles[t[1]], handles[t[2]]};
    SurfaceMesh::FaceHandle added = mesh.add_face(vh[0], vh[1], vh[2]);
    if (added.is_valid()) {
      for (int k = 0; k < 3; ++k) used[t[k]] = true;
    } else {
      // The face would make an edge or vertex non-manifold: copy the vertices in the way
      // (interior vertices, and one end of every edge that already has a face on this side).
      int mask = 0;
      for (int k = 0; k < 3; ++k)
        if (!mesh.is_boundary(vh[k])) mask |= 1 << k;
      for (int k = 0; k < 3; ++k) {
        const int next = (k + 1) % 3;
        auto h = mesh.find_halfedge(vh[k], vh[next]);
        if (h.is_valid() && !mesh.is_boundary(h) && !(mask & ((1 << k) | (1 << next)))) mask |= 1 << k;
      }
      if (mask == 0) mask = 7;  // refused for another reason (fan re-linking): isolate the face
      SurfaceMesh::VertexHandle trial[3] = {vh[0], vh[1], vh[2]};
      auto copyVertices = [&](int bits) {
        for (int k = 0; k < 3; ++k) {
          if ((bits & (1 << k)) && trial[k] == vh[k]) {
            trial[k] = mesh.add_vertex(mesh.point(vh[k]));
            ++rep.duplicatedVertices;
          }
        }
      };
      copyVertices(mask);
      added = mesh.add_face(trial[0], trial[1], trial[2]);
      if (!added.is_valid()) {
        copyVertices(7);  // fresh copies of all three always fit
        added = mesh.add_face(trial[0], trial[1], trial[2]);
      }
      if (!haveSplitProperty) {
        mesh.add_property(splitFrom, SurfaceMesh::kSplitFromProperty);
        for (auto v : mesh.vertices()) mesh.property(splitFrom, v) = -1;
        haveSplitProperty = true;
      }
      for (int k = 0; k < 3; ++k) {
        if (trial[k] != vh[k]) mesh.property(splitFrom, trial[k]) = vh[k].idx();
        else used[t[k]] = true;
      }
    }
    if (orient.flip[f]) flippedFaces.push_back(added);
  }
  recordFlippedFaces(flippedFaces);
  for (std::size_t i = 0; i < n; ++i)
    if (!used[i]) ++rep.unreferencedVertices;
}

TriangleArrays toArrays(const SurfaceMesh& mesh, bool asInput) {
  TriangleArrays out;
  std::vector<std::int32_t> index(mesh.n_vertices(), -1);
  OpenMesh::VPropHandleT<int> splitFrom;
  OpenMesh::FPropHandleT<bool> flipped;
  const bool weld = asInput && mesh.get_property_handle(splitFrom, SurfaceMesh::kSplitFromProperty);
  const bool unflip = asInput && mesh.get_property_handle(flipped, SurfaceMesh::kFlippedProperty);
  out.points.reserve(mesh.n_vertices());
  auto originOf = [&](SurfaceMesh::VertexHandle v) {
    const int origin = mesh.property(splitFrom, v);
    return origin >= 0 && std::size_t(origin) < mesh.n_vertices() && !mesh.status(mesh.vertex_handle(origin)).deleted()
               ? origin : -1;
  };
  for (auto v : mesh.vertices()) {
    if (weld && originOf(v) >= 0) continue;  // numbered below, after its origin
    index[v.idx()] = std::int32_t(out.points.size());
    out.points.push_back(mesh.position(v));
  }
  if (weld) {
    for (auto v : mesh.vertices()) {
      if (index[v.idx()] >= 0) continue;
      int origin = originOf(v);
      while (origin >= 0 && index[origin] < 0) origin = originOf(mesh.vertex_handle(origin));
      if (origin >= 0) {
        index[v.idx()] = index[origin];
      } else {
        index[v.idx()] = std::int32_t(out.points.size());
        out.points.push_back(mesh.position(v));
      }
    }
  }
  out.triangles.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    Triangle t;
    int k = 0;
    for (auto v : mesh.fv_range(f)) t[k++] = index[v.idx()];
    if (unflip && mesh.property(flipped, f)) std::swap(t[1], t[2]);
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace bimesh
