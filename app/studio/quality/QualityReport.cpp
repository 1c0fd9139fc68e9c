#include "quality/QualityReport.h"

#include <bimesh/mesh/MeshConvert.h>

#include <QCoreApplication>
#include <QStringList>

#include <cmath>
#include <limits>

namespace bimesh::studio {

namespace {

// The context lupdate files these texts under (the enclosing namespace: there is no class here).
QString tr(const char* text, const char* comment = nullptr, int n = -1) {
  return QCoreApplication::translate("bimesh::studio", text, comment, n);
}
QString deg(double v) { return QString::number(v, 'f', 2) + QChar(0x00B0); }
QString count(std::size_t n) { return QString::number(qulonglong(n)); }
QString num(double v) { return QString::number(v, 'g', 6); }

// Whether a tet mesh's boundary is watertight: a solver needs it closed and manifold, and a
// pinched edge (two parts of the boundary meeting along one edge) is easy to miss in the view.
QString boundaryShape(const TetMesh& tets) {
  const TriangleArrays boundary = tetBoundaryArrays(tets);
  const SurfaceQuality q = analyzeSurface(boundary.points, boundary.triangles);
  if (q.closed && q.manifold) return tr("closed, manifold, %n part(s)", nullptr, int(q.components));
  QStringList problems;
  if (q.boundaryEdges > 0) problems << tr("%n border edge(s)", nullptr, int(q.boundaryEdges));
  if (q.nonManifoldEdges > 0) problems << tr("%n non-manifold edge(s)", nullptr, int(q.nonManifoldEdges));
  if (q.nonManifoldVertices > 0) problems << tr("%n non-manifold vertex(es)", nullptr, int(q.nonManifoldVertices));
  problems << tr("%n part(s)", nullptr, int(q.components));
  return tr("NOT watertight: %1").arg(problems.join(QStringLiteral(", ")));
}

void finish(QualityReport& r) {
  r.histogram = Histogram::make(0.0, 180.0, 180);
  r.min = std::numeric_limits<double>::infinity();
  r.max = -r.min;
  const std::size_t n = r.elementMin.size();
  for (std::size_t e = 0; e < n; ++e) {
    float lo = std::numeric_limits<float>::infinity();
    for (int k = 0; k < r.anglesPerElement; ++k) {
      const float a = r.angles[e * r.anglesPerElement + k];
      if (!std::isfinite(a)) continue;
      r.histogram.add(a);
      lo = std::min(lo, a);
      r.min = std::min(r.min, double(a));
      r.max = std::max(r.max, double(a));
    }
    r.elementMin[e] = std::isfinite(lo) ? lo : std::numeric_limits<float>::quiet_NaN();
  }
  if (!std::isfinite(r.min)) r.min = r.max = 0;
}

}  // namespace

std::shared_ptr<const QualityReport> computeQuality(const Data& data, const Progress& progress) {
  auto r = std::make_shared<QualityReport>();
  r->kind = data.kind();
  r->identity = data.identity();
  if (auto mesh = data.get<SurfaceMesh>()) {
    r->anglesPerElement = 3;
    r->angles.assign(mesh->n_faces() * 3, std::numeric_limits<float>::quiet_NaN());
    r->elementMin.assign(mesh->n_faces(), 0.f);
    std::size_t done = 0;
    for (auto f : mesh->faces()) {
      if (++done % 65536 == 0) {
        progress.throwIfCancelled();
        progress.report(0.5 * double(done) / double(mesh->n_faces()));
      }
      Vec3 p[3];
      int k = 0;
      for (auto v : mesh->fv_range(f)) p[k++ % 3] = mesh->position(v);
      const auto a = triangleAngles(p[0], p[1], p[2]);
      for (int i = 0; i < 3; ++i) r->angles[std::size_t(f.idx()) * 3 + i] = float(a[i]);
    }
    finish(*r);
    progress.report(0.6, "measuring the surface");
    const TriangleArrays arrays = toArrays(*mesh, true);
    const SurfaceQuality q = analyzeSurface(arrays.points, arrays.triangles);
    r->facts = {{tr("Triangles"), count(q.triangles)},
                {tr("Vertices"), count(q.vertices)},
                {tr("Minimum angle"), deg(q.minAngle)},
                {tr("Maximum angle"), deg(q.maxAngle)},
                {tr("Radius ratio (min / mean)"), num(q.minRadiusRatio) + " / " + num(q.meanRadiusRatio)},
                {tr("Degenerate triangles"), count(q.degenerateTriangles)},
                {tr("Area"), num(q.area)},
                {tr("Enclosed volume"), num(q.volume)},
                {tr("Closed"), q.closed ? tr("yes") : tr("no (%1 border edges)").arg(count(q.boundaryEdges))},
                {tr("Manifold"), q.manifold ? tr("yes") : tr("no")},
                {tr("Components"), count(q.components)},
                {tr("Genus"), q.genus ? QString::number(*q.genus) : tr("—")}};
    return r;
  }
  if (auto tets = data.get<TetMesh>()) {
    r->anglesPerElement = 6;
    const std::size_t n = tets->tets.size();
    r->angles.resize(n * 6);
    r->elementMin.assign(n, 0.f);
    for (std::size_t t = 0; t < n; ++t) {
      if (t % 65536 == 0) {
        progress.throwIfCancelled();
        progress.report(0.5 * double(t) / double(std::max<std::size_t>(n, 1)));
      }
      const Tet& c = tets->tets[t];
      const auto a = dihedralAngles(tets->points[c[0]], tets->points[c[1]], tets->points[c[2]], tets->points[c[3]]);
      for (int i = 0; i < 6; ++i) r->angles[t * 6 + i] = float(a[i]);
    }
    finish(*r);
    progress.report(0.6, "measuring the tetrahedra");
    const TetQuality q = analyzeTets(*tets);
    progress.report(0.8, "measuring the boundary");
    const QString boundary = boundaryShape(*tets);
    QString regions;
    for (const auto& [id, cnt] : q.regions) regions += (regions.isEmpty() ? QString() : QStringLiteral(", ")) + QStringLiteral("%1: %2").arg(id).arg(cnt);
    r->facts = {{tr("Tetrahedra"), count(q.tets)},
                {tr("Vertices"), count(q.verticesUsed)},
                {tr("Minimum dihedral"), deg(q.minDihedral)},
                {tr("Maximum dihedral"), deg(q.maxDihedral)},
                {tr("1st percentile of tet minimum"), deg(q.p01MinDihedral)},
                {tr("Tets under 10°"), count(q.under10)},
                {tr("Radius ratio (min / mean)"), num(q.minRadiusRatio) + " / " + num(q.meanRadiusRatio)},
                {tr("Inverted / degenerate"), count(q.inverted) + " / " + count(q.degenerate)},
                {tr("Volume"), num(q.volume)},
                {tr("Boundary faces"), count(q.boundaryFaces)},
                {tr("Boundary"), boundary},
                {tr("Regions (id: tets)"), regions.isEmpty() ? tr("—") : regions}};
    return r;
  }
  return nullptr;
}

std::vector<std::int32_t> elementsWithAngleIn(const QualityReport& r, double lo, double hi) {
  std::vector<std::int32_t> out;
  const std::size_t n = r.elementMin.size();
  for (std::size_t e = 0; e < n; ++e)
    for (int k = 0; k < r.anglesPerElement; ++k) {
      const float a = r.angles[e * r.anglesPerElement + k];
      // The last bin includes its upper end, like Histogram::add.
      if (a >= lo && (a < hi || (hi >= 180.0 && a <= hi))) {
        out.push_back(std::int32_t(e));
        break;
      }
    }
  return out;
}

}  // namespace bimesh::studio
