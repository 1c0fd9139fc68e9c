// OFF (Object File Format): ASCII with optional C/N/ST prefixes, and OFF BINARY.

#include "io/Formats.h"

#include "util/Text.h"

namespace bimesh::io {
namespace {

MeshArrays readBinaryOff(std::string_view bytes, std::size_t dataStart, const std::string& file) {
  BinaryReader r(bytes, file, dataStart, /*bigEndian=*/true);
  const std::int32_t nv = r.read<std::int32_t>("the vertex count"), nf = r.read<std::int32_t>("the face count");
  r.read<std::int32_t>("the edge count");
  if (nv < 0 || nf < 0) r.fail("negative vertex or face count");
  if (std::uint64_t(nv) * 12 > r.remaining()) r.fail("declares " + std::to_string(nv) + " vertices, more than the file holds");
  MeshArrays m;
  m.points.resize(nv);
  for (std::int32_t i = 0; i < nv; ++i) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = r.read<float>("vertex coordinates");
    checkFinite(p, i, file);
    m.points[i] = p;
  }
  std::vector<std::int32_t> poly;
  for (std::int32_t f = 0; f < nf; ++f) {
    const std::int32_t n = r.read<std::int32_t>("a face size");
    if (n < 3 || n > 1000000) r.fail("face " + std::to_string(f) + " has " + std::to_string(n) + " vertices");
    poly.resize(n);
    for (auto& v : poly) v = r.read<std::int32_t>("face indices");
    const std::int32_t colors = r.read<std::int32_t>("a face color count");
    if (colors < 0 || colors > 4) r.fail("face " + std::to_string(f) + " has " + std::to_string(colors) + " color values");
    r.skip(std::size_t(colors) * 4, "face colors");
    fanTriangulate(poly, m.triangles);
  }
  return m;
}

}  // namespace

MeshArrays readOff(std::string_view bytes, const std::string& file) {
  TextScanner s(bytes, file, '#');
  std::string_view head = s.peek();
  bool hasHeader = true;
  std::int64_t probe;
  if (util::parseInt(head, probe)) {
    hasHeader = false;  // some writers omit the keyword
  } else {
    head = s.token();
    std::string_view kw = head;
    if (util::startsWith(kw, "ST")) kw.remove_prefix(2);
    if (util::startsWith(kw, "C")) kw.remove_prefix(1);
    if (util::startsWith(kw, "N")) kw.remove_prefix(1);
    if (util::startsWith(kw, "4") || util::startsWith(kw, "n"))
      s.fail("'" + std::string(head) + "' files (other than 3 dimensions) are not supported");
    if (kw != "OFF") s.fail("not an OFF file: it starts with '" + std::string(head.substr(0, 20)) + "' instead of OFF");
    if (s.moreOnLine() && s.peek() == "BINARY") {
      s.token();
      s.skipLine();
      return readBinaryOff(bytes, s.offset(), file);
    }
  }
  const std::size_t nv = s.count("the vertex count", 6);
  const std::size_t nf = s.count("the face count", 4);
  if (s.moreOnLine()) s.integer();  // edge count, unused
  s.skipLine();

  MeshArrays m;
  if (!hasHeader) m.warnings.push_back("the file has no OFF keyword; read as OFF by its counts");
  m.points.resize(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    Vec3 p;
    p.x() = s.real();
    p.y() = s.real();
    p.z() = s.real();
    checkFinite(p, i, s);
    m.points[i] = p;
    s.skipLine();  // colours, normals or texture coordinates
  }
  m.triangles.reserve(nf);
  std::vector<std::int32_t> poly;
  std::size_t polygons = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    const std::int64_t n = s.integer();
    if (n < 3) s.fail("face " + std::to_string(f) + " has " + std::to_string(n) + " vertices (at least 3 are needed)");
    if (n > std::int64_t(nv) + 1) s.fail("face " + std::to_string(f) + " has " + std::to_string(n) + " vertices, more than the mesh has");
    poly.resize(std::size_t(n));
    for (auto& v : poly) {
      const std::int64_t idx = s.integer();
      if (idx < 0 || idx >= std::int64_t(nv))
        s.fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(idx) + ", but there are " +
               std::to_string(nv) + " vertices");
      v = std::int32_t(idx);
    }
    if (n > 3) ++polygons;
    fanTriangulate(poly, m.triangles);
    s.skipLine();  // face colours
  }
  if (polygons) m.warnings.push_back(std::to_string(polygons) + " polygons with more than 3 vertices were split into triangles");
  return m;
}

std::string writeOff(const MeshArrays& m) {
  ByteWriter w;
  w.out.reserve(m.points.size() * 40 + m.triangles.size() * 24);
  w.text("OFF\n");
  w.number(m.points.size());
  w.text(" ");
  w.number(m.triangles.size());
  w.text(" 0\n");
  for (const Vec3& p : m.points) {
    w.number(p.x());
    w.text(" ");
    w.number(p.y());
    w.text(" ");
    w.number(p.z());
    w.text("\n");
  }
  for (const Triangle& t : m.triangles) {
    w.text("3 ");
    w.number(t[0]);
    w.text(" ");
    w.number(t[1]);
    w.text(" ");
    w.number(t[2]);
    w.text("\n");
  }
  return std::move(w.out);
}

}  // namespace bimesh::io
