#include <bimesh/core/Error.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <OpenMesh/Core/System/omstream.hh>
#include <tbb/parallel_sort.h>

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

// Orients every edge-connected part consistently across its manifold edges, keeping the
// orientation the majority of its faces have.
Orientation orientConsistently(const std::vector<Triangle>& F, const std::vector<char>& valid) {
  struct EdgeRef {
    std::uint64_t key;
    std::uint32_t face;
    bool forward;
  };
  std::vector<EdgeRef> edges;
  edges.reserve(3 * F.size());
  for (std::uint32_t f = 0; f < F.size(); ++f) {
    if (!valid[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = F[f][k], b = F[f][(k + 1) % 3];
      edges.push_back({a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a), f, a < b});
    }
  }
  // A total order, so the parallel sort gives the same result every time.
  tbb::parallel_sort(edges.begin(), edges.end(), [](const EdgeRef& x, const EdgeRef& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });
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
  Orientation o;
  o.flip.assign(F.size(), 0);
  std::vector<std::uint32_t> order;  // breadth-first, part by part
  order.reserve(F.size());
  std::vector<char> seen(F.size(), 0);
  for (std::uint32_t seed = 0; seed < F.size(); ++seed) {
    if (!valid[seed] || seen[seed]) continue;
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

}  // namespace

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
  const Orientation orient = orientConsistently(F, valid);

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
  if (!flippedFaces.empty()) {
    OpenMesh::FPropHandleT<bool> flipped;
    mesh.add_property(flipped, SurfaceMesh::kFlippedProperty);
    for (auto fh : mesh.faces()) mesh.property(flipped, fh) = false;
    for (auto fh : flippedFaces) mesh.property(flipped, fh) = true;
    rep.flippedFaces = flippedFaces.size();
  }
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
