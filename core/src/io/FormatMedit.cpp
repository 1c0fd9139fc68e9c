// Medit (INRIA) ASCII .mesh: Vertices, Triangles, Tetrahedra with references (markers).

#include "io/Formats.h"

#include "util/Text.h"

namespace bimesh::io {
namespace {

// Sections bimesh does not use, with the number of values per entry, so they can be skipped.
int valuesPerEntry(std::string_view kw) {
  static const std::pair<const char*, int> kSkip[] = {
      {"Edges", 3},          {"Corners", 1},          {"Ridges", 1},         {"RequiredVertices", 1},
      {"RequiredEdges", 1},  {"RequiredTriangles", 1}, {"Normals", 3},       {"NormalAtVertices", 2},
      {"Tangents", 3},       {"TangentAtVertices", 2}, {"Hexahedra", 9},     {"Prisms", 7},
      {"Pyramids", 6},       {"Identifier", 0},        {"Geometry", 0},      {"Quadrilaterals", 5},
      {"RequiredQuadrilaterals", 1}, {"VertexOnGeometricVertex", 2}, {"VertexOnGeometricEdge", 3},
      {"EdgeOnGeometricEdge", 2}, {"Crack", 2},    {"SubDomainFromMesh", 4}};
  for (const auto& [name, n] : kSkip)
    if (kw == name) return n;
  return -1;
}

}  // namespace

MeshArrays readMedit(std::string_view bytes, const std::string& file) {
  TextScanner s(bytes, file, '#');
  if (s.token() != "MeshVersionFormatted") s.fail("not a Medit mesh: it does not start with MeshVersionFormatted");
  s.integer();
  MeshArrays m;
  std::size_t quads = 0, skippedVolumes = 0;
  bool end = false;
  while (!end && !s.atEnd()) {
    const std::string_view kw = s.token();
    if (kw == "Dimension") {
      const std::int64_t d = s.integer();
      if (d != 3) s.fail("only 3-dimensional meshes are supported (Dimension " + std::to_string(d) + ")");
    } else if (kw == "Vertices") {
      const std::size_t n = s.count("the vertex count", 8);
      m.points.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        Vec3 p;
        p.x() = s.real();
        p.y() = s.real();
        p.z() = s.real();
        checkFinite(p, i, s);
        m.points[i] = p;
        s.integer();  // reference
      }
    } else if (kw == "Triangles") {
      const std::size_t n = s.count("the triangle count", 8);
      m.triangles.reserve(m.triangles.size() + n);
      for (std::size_t i = 0; i < n; ++i) {
        Triangle t;
        for (auto& v : t) v = std::int32_t(s.integer(1, std::int64_t(m.points.size()), "triangle vertex") - 1);
        m.triangles.push_back(t);
        m.triangleMarkers.push_back(std::int32_t(s.integer()));
      }
    } else if (kw == "Tetrahedra") {
      const std::size_t n = s.count("the tetrahedron count", 10);
      m.tets.reserve(n);
      for (std::size_t i = 0; i < n; ++i) {
        Tet t;
        for (auto& v : t) v = std::int32_t(s.integer(1, std::int64_t(m.points.size()), "tetrahedron vertex") - 1);
        m.tets.push_back(t);
        m.tetRegions.push_back(std::int32_t(s.integer()));
      }
    } else if (kw == "End") {
      end = true;
    } else if (const int per = valuesPerEntry(kw); per >= 0) {
      if (per == 0) {
        s.skipLine();
        continue;
      }
      const std::size_t n = s.count("a section count", 2 * std::size_t(per));
      if (kw == "Quadrilaterals") quads += n;
      if (kw == "Hexahedra" || kw == "Prisms" || kw == "Pyramids") skippedVolumes += n;
      for (std::size_t i = 0; i < n * std::size_t(per); ++i) s.real();
    } else {
      s.fail("unknown section '" + std::string(kw.substr(0, 30)) + "'");
    }
  }
  if (!end) m.warnings.push_back("the file has no End keyword (it may be truncated)");
  if (quads) m.warnings.push_back(std::to_string(quads) + " quadrilaterals were skipped");
  if (skippedVolumes) m.warnings.push_back(std::to_string(skippedVolumes) + " hexahedra, prisms or pyramids were skipped");
  return m;
}

std::string writeMedit(const MeshArrays& m) {
  ByteWriter w;
  w.text("MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n");
  w.number(m.points.size());
  w.text("\n");
  for (const Vec3& p : m.points) {
    w.number(p.x()); w.text(" "); w.number(p.y()); w.text(" "); w.number(p.z());
    w.text(" 0\n");
  }
  if (!m.triangles.empty()) {
    w.text("\nTriangles\n");
    w.number(m.triangles.size());
    w.text("\n");
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      const Triangle& t = m.triangles[i];
      w.number(t[0] + 1); w.text(" "); w.number(t[1] + 1); w.text(" "); w.number(t[2] + 1); w.text(" ");
      w.number(m.triangleMarkers.empty() ? 1 : m.triangleMarkers[i]);
      w.text("\n");
    }
  }
  if (!m.tets.empty()) {
    w.text("\nTetrahedra\n");
    w.number(m.tets.size());
    w.text("\n");
    for (std::size_t i = 0; i < m.tets.size(); ++i) {
      const Tet& t = m.tets[i];
      w.number(t[0] + 1); w.text(" "); w.number(t[1] + 1); w.text(" "); w.number(t[2] + 1); w.text(" ");
      w.number(t[3] + 1); w.text(" ");
      w.number(m.tetRegions.empty() ? 1 : m.tetRegions[i]);
      w.text("\n");
    }
  }
  w.text("\nEnd\n");
  return std::move(w.out);
}

}  // namespace bimesh::io
