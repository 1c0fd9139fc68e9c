// Wavefront OBJ: vertices and faces; texture coordinates, normals, groups and materials are
// skipped.

#include "io/Formats.h"

#include "util/Text.h"

namespace bimesh::io {

MeshArrays readObj(std::string_view bytes, const std::string& file) {
  TextScanner s(bytes, file, '#');
  MeshArrays m;
  std::vector<std::int32_t> poly;
  std::size_t polygons = 0, lines = 0, unknown = 0, small = 0;
  std::string firstUnknown;
  while (!s.atEnd()) {
    const std::string_view kw = s.token();
    if (kw == "v") {
      Vec3 p;
      p.x() = s.real();
      p.y() = s.real();
      p.z() = s.real();
      checkFinite(p, m.points.size(), s);
      m.points.push_back(p);
      s.skipLine();  // optional w or vertex colours
    } else if (kw == "f") {
      poly.clear();
      while (s.moreOnLine()) {
        const std::string_view ref = s.token();
        const std::string_view first = ref.substr(0, ref.find('/'));
        std::int64_t idx;
        if (!util::parseInt(first, idx) || idx == 0) s.fail("bad face vertex reference '" + std::string(ref.substr(0, 30)) + "'");
        // Negative indices count back from the last vertex defined so far.
        const std::int64_t resolved = idx > 0 ? idx - 1 : std::int64_t(m.points.size()) + idx;
        if (resolved < 0) s.fail("face vertex reference " + std::to_string(idx) + " points before the first vertex");
        poly.push_back(std::int32_t(resolved));
      }
      s.skipLine();
      if (poly.size() > 3) ++polygons;
      if (!fanTriangulate(poly, m.triangles)) ++small;
    } else if (kw == "l" || kw == "p") {
      ++lines;
      s.skipLine();
    } else if (kw == "vt" || kw == "vn" || kw == "vp" || kw == "g" || kw == "o" || kw == "s" || kw == "usemtl" ||
               kw == "mtllib" || kw == "cstype" || kw == "deg") {
      s.skipLine();
    } else {
      if (!unknown++) firstUnknown = std::string(kw.substr(0, 20));
      s.skipLine();
    }
  }
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (auto v : m.triangles[f])
      if (std::size_t(v) >= m.points.size())
        failInput(file, "face " + std::to_string(f) + " refers to vertex " + std::to_string(v + 1) +
                            " (1-based), but there are " + std::to_string(m.points.size()) + " vertices");
  if (polygons) m.warnings.push_back(std::to_string(polygons) + " polygons with more than 3 vertices were split into triangles");
  if (small) m.warnings.push_back(std::to_string(small) + " faces with fewer than 3 vertices were skipped");
  if (lines) m.warnings.push_back(std::to_string(lines) + " line and point elements were skipped");
  if (unknown) m.warnings.push_back(std::to_string(unknown) + " lines with unknown statements (first: '" + firstUnknown + "') were skipped");
  return m;
}

std::string writeObj(const MeshArrays& m) {
  ByteWriter w;
  w.text("# written by bimesh\n");
  for (const Vec3& p : m.points) {
    w.text("v ");
    w.number(p.x()); w.text(" "); w.number(p.y()); w.text(" "); w.number(p.z());
    w.text("\n");
  }
  for (const Triangle& t : m.triangles) {
    w.text("f ");
    w.number(t[0] + 1); w.text(" "); w.number(t[1] + 1); w.text(" "); w.number(t[2] + 1);
    w.text("\n");
  }
  return std::move(w.out);
}

}  // namespace bimesh::io
