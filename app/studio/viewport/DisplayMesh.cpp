#include "viewport/DisplayMesh.h"

#include "quality/QualityReport.h"

#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/molecule/Molecule.h>

#include <limits>

namespace bimesh::studio {

namespace {

std::array<float, 3> toFloat(const Vec3& p) { return {float(p.x()), float(p.y()), float(p.z())}; }

// Compacts the points used by the triangles, so points and edges show only what is drawn.
class PointCompactor {
public:
  PointCompactor(std::size_t pointCount, DisplayTriangles& out) : map_(pointCount, kNone), out_(out) {}
  std::uint32_t operator()(std::int32_t p, const Vec3& position) {
    std::uint32_t& m = map_[std::size_t(p)];
    if (m == kNone) {
      m = std::uint32_t(out_.positions.size());
      out_.positions.push_back(toFloat(position));
    }
    return m;
  }

private:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> map_;
  DisplayTriangles& out_;
};

float valueOf(const QualityReport* q, std::size_t element) {
  return q && element < q->elementMin.size() ? q->elementMin[element] : std::numeric_limits<float>::quiet_NaN();
}

void addTetFace(const TetMesh& mesh, std::size_t t, int local, PointCompactor& compact, DisplayTriangles& out,
                bool interior, const QualityReport* quality) {
  const Tet& tet = mesh.tets[t];
  std::array<std::uint32_t, 3> tri;
  for (int k = 0; k < 3; ++k) {
    const std::int32_t p = tet[kTetFaceVertices[local][k]];
    tri[k] = compact(p, mesh.points[std::size_t(p)]);
  }
  out.triangles.push_back(tri);
  out.elements.push_back(std::int32_t(t));
  out.interior.push_back(interior ? 1 : 0);
  if (quality) out.values.push_back(valueOf(quality, t));
}

}  // namespace

DisplayTriangles surfaceTriangles(const SurfaceMesh& mesh, const QualityReport* quality) {
  DisplayTriangles out;
  out.positions.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) out.positions.push_back(toFloat(mesh.position(v)));
  out.triangles.reserve(mesh.n_faces());
  out.elements.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> tri{};
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      if (k < 3) tri[k] = std::uint32_t(v.idx());
      ++k;
    }
    if (k != 3) continue;
    out.triangles.push_back(tri);
    out.elements.push_back(f.idx());
    if (quality) out.values.push_back(valueOf(quality, std::size_t(f.idx())));
  }
  out.interior.assign(out.triangles.size(), 0);
  return out;
}

DisplayTriangles tetTriangles(const TetMesh& mesh, const TetAdjacency& neighbors, const ClipPlane& clip,
                              const QualityReport* quality) {
  DisplayTriangles out;
  PointCompactor compact(mesh.points.size(), out);
  const std::size_t n = mesh.tets.size();
  const bool cut = clip.enabled && clip.cells;
  std::vector<std::uint8_t> kept;
  if (cut) {
    kept.resize(n);
    for (std::size_t t = 0; t < n; ++t) {
      const Tet& c = mesh.tets[t];
      const Vec3 centroid = 0.25 * (mesh.points[c[0]] + mesh.points[c[1]] + mesh.points[c[2]] + mesh.points[c[3]]);
      kept[t] = clip.keeps(centroid) ? 1 : 0;
    }
  }
  for (std::size_t t = 0; t < n; ++t) {
    if (cut && !kept[t]) continue;
    for (int local = 0; local < 4; ++local) {
      const std::int32_t other = neighbors[t][local];
      if (other < 0) addTetFace(mesh, t, local, compact, out, false, quality);
      else if (cut && !kept[std::size_t(other)]) addTetFace(mesh, t, local, compact, out, true, quality);
    }
  }
  return out;
}

DisplayTriangles elementTriangles(const Data& data, const std::vector<std::int32_t>& elements) {
  DisplayTriangles out;
  if (auto mesh = data.get<SurfaceMesh>()) {
    PointCompactor compact(mesh->n_vertices(), out);
    for (std::int32_t e : elements) {
      if (e < 0 || std::size_t(e) >= mesh->n_faces()) continue;
      const SurfaceMesh::FaceHandle f(e);
      if (mesh->status(f).deleted()) continue;
      std::array<std::uint32_t, 3> tri{};
      int k = 0;
      for (auto v : mesh->fv_range(f))
        if (k < 3) tri[k++] = compact(v.idx(), mesh->position(v));
      out.triangles.push_back(tri);
      out.elements.push_back(e);
    }
  } else if (auto tets = data.get<TetMesh>()) {
    PointCompactor compact(tets->points.size(), out);
    for (std::int32_t e : elements) {
      if (e < 0 || std::size_t(e) >= tets->tets.size()) continue;
      for (int local = 0; local < 4; ++local) addTetFace(*tets, std::size_t(e), local, compact, out, false, nullptr);
    }
  }
  out.interior.assign(out.triangles.size(), 0);
  return out;
}

std::vector<std::array<float, 3>> dataPoints(const Data& data) {
  std::vector<std::array<float, 3>> out;
  if (auto mol = data.get<Molecule>()) {
    out.reserve(mol->atoms.size());
    for (const Atom& a : mol->atoms) out.push_back(toFloat(a.position));
  }
  return out;
}

}  // namespace bimesh::studio
