#include <bimesh/core/Error.h>
#include <bimesh/mesh/TetMesh.h>

#include <cmath>

namespace bimesh {

BoundingBox TetMesh::bounds() const {
  BoundingBox b;
  for (const Vec3& p : points) b.extend(p);
  return b;
}

double TetMesh::signedVolume(std::size_t t) const {
  const Tet& k = tets[t];
  const Vec3& a = points[k[0]];
  return (points[k[1]] - a).cross(points[k[2]] - a).dot(points[k[3]] - a) / 6.0;
}

namespace {

// Vertex -> incident tets, in compressed rows.
struct Incidence {
  std::vector<std::int32_t> offsets, tets;
  explicit Incidence(const TetMesh& m) : offsets(m.points.size() + 1, 0) {
    for (const Tet& t : m.tets)
      for (std::int32_t v : t) ++offsets[v + 1];
    for (std::size_t i = 1; i < offsets.size(); ++i) offsets[i] += offsets[i - 1];
    tets.resize(offsets.back());
    std::vector<std::int32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t t = 0; t < m.tets.size(); ++t)
      for (std::int32_t v : m.tets[t]) tets[fill[v]++] = std::int32_t(t);
  }
};

bool contains(const Tet& t, std::int32_t v) { return t[0] == v || t[1] == v || t[2] == v || t[3] == v; }

}  // namespace

std::vector<std::array<std::int32_t, 4>> tetNeighbors(const TetMesh& mesh, std::size_t* overShared) {
  const Incidence inc(mesh);
  std::vector<std::array<std::int32_t, 4>> nb(mesh.tets.size(), {-1, -1, -1, -1});
  std::size_t over = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const Tet& tet = mesh.tets[t];
    for (int i = 0; i < 4; ++i) {
      if (nb[t][i] != -1) continue;
      const std::int32_t a = tet[kTetFaceVertices[i][0]], b = tet[kTetFaceVertices[i][1]],
                         c = tet[kTetFaceVertices[i][2]];
      // Scan the star of the face's vertex with the fewest tets.
      std::int32_t pivot = a;
      for (std::int32_t v : {b, c})
        if (inc.offsets[v + 1] - inc.offsets[v] < inc.offsets[pivot + 1] - inc.offsets[pivot]) pivot = v;
      int found = 0;
      bool firstHolder = true;  // count an over-shared face once, at its lowest tet
      for (std::int32_t k = inc.offsets[pivot]; k < inc.offsets[pivot + 1]; ++k) {
        const std::int32_t o = inc.tets[k];
        if (std::size_t(o) == t) continue;
        const Tet& other = mesh.tets[o];
        if (!contains(other, a) || !contains(other, b) || !contains(other, c)) continue;
        if (std::size_t(o) < t) firstHolder = false;
        if (++found > 1) continue;
        nb[t][i] = o;
        for (int j = 0; j < 4; ++j) {
          if (other[j] != a && other[j] != b && other[j] != c) {
            if (nb[o][j] == -1) nb[o][j] = std::int32_t(t);
            break;
          }
        }
      }
      if (found > 1 && firstHolder) ++over;
    }
  }
  if (overShared) *overShared = over;
  return nb;
}

std::vector<TetFace> boundaryFaces(const TetMesh& mesh) {
  const auto nb = tetNeighbors(mesh);
  std::vector<TetFace> out;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (int i = 0; i < 4; ++i) {
      if (nb[t][i] >= 0) continue;
      const Tet& k = mesh.tets[t];
      out.push_back({k[kTetFaceVertices[i][0]], k[kTetFaceVertices[i][1]], k[kTetFaceVertices[i][2]]});
    }
  }
  return out;
}

std::vector<TetFace> interfaceFaces(const TetMesh& mesh) {
  std::vector<TetFace> out;
  if (mesh.regions.empty()) return out;
  const auto nb = tetNeighbors(mesh);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (int i = 0; i < 4; ++i) {
      const std::int32_t o = nb[t][i];
      if (o < 0 || mesh.regions[t] >= mesh.regions[o]) continue;
      const Tet& k = mesh.tets[t];
      out.push_back({k[kTetFaceVertices[i][0]], k[kTetFaceVertices[i][1]], k[kTetFaceVertices[i][2]]});
    }
  }
  return out;
}

FaceSharing countFaceSharing(const TetMesh& mesh) {
  FaceSharing s;
  const auto nb = tetNeighbors(mesh, &s.overShared);
  std::size_t halfInterior = 0;
  for (const auto& n : nb)
    for (std::int32_t o : n) (o < 0 ? s.boundary : halfInterior) += 1;
  s.interior = halfInterior / 2;
  return s;
}

void ensureBoundaryFaces(TetMesh& mesh, std::int32_t marker) {
  if (!mesh.faces.empty()) return;
  mesh.faces = boundaryFaces(mesh);
  mesh.faceMarkers.assign(mesh.faces.size(), marker);
}

bool orientPositively(TetMesh& mesh) {
  std::size_t negative = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    if (mesh.signedVolume(t) < 0) ++negative;
  if (2 * negative <= mesh.tets.size()) return false;
  for (Tet& t : mesh.tets) std::swap(t[2], t[3]);
  for (TetFace& f : mesh.faces) std::swap(f[1], f[2]);
  return true;
}

void validateTetMesh(const TetMesh& mesh, const std::string& what) {
  const std::size_t n = mesh.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!mesh.points[i].allFinite())
      throw InputError(what + ": vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
  }
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (std::int32_t v : mesh.tets[t]) {
      if (v < 0 || std::size_t(v) >= n)
        throw InputError(what + ": tetrahedron " + std::to_string(t) + " refers to vertex " + std::to_string(v) +
                         ", but there are " + std::to_string(n) + " vertices");
    }
  }
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    for (std::int32_t v : mesh.faces[f]) {
      if (v < 0 || std::size_t(v) >= n)
        throw InputError(what + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                         ", but there are " + std::to_string(n) + " vertices");
    }
  }
  if (!mesh.regions.empty() && mesh.regions.size() != mesh.tets.size())
    throw InputError(what + ": " + std::to_string(mesh.regions.size()) + " region ids for " +
                     std::to_string(mesh.tets.size()) + " tetrahedra");
  if (mesh.faceMarkers.size() != mesh.faces.size())
    throw InputError(what + ": " + std::to_string(mesh.faceMarkers.size()) + " face markers for " +
                     std::to_string(mesh.faces.size()) + " faces");
}

}  // namespace bimesh
