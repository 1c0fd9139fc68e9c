// STL: binary and ASCII. Facets share no vertices in STL; exactly equal corners are merged.

#include "io/Formats.h"

#include "util/Text.h"

namespace bimesh::io {
namespace {

MeshArrays finish(std::vector<Vec3>&& corners) {
  MeshArrays m;
  std::vector<std::int32_t> index;
  m.points = mergeExactDuplicates(corners, index);
  m.triangles.resize(corners.size() / 3);
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    m.triangles[f] = {index[3 * f], index[3 * f + 1], index[3 * f + 2]};
  return m;
}

MeshArrays readBinaryStl(std::string_view bytes, const std::string& file) {
  BinaryReader r(bytes, file, 80, false);
  const std::uint32_t n = r.read<std::uint32_t>("the triangle count");
  if (84 + 50ull * n != bytes.size())
    r.fail("binary STL declares " + std::to_string(n) + " triangles (" + std::to_string(84 + 50ull * n) +
           " bytes), but the file has " + std::to_string(bytes.size()) + " bytes");
  std::vector<Vec3> corners(3 * std::size_t(n));
  for (std::uint32_t f = 0; f < n; ++f) {
    r.skip(12, "a facet normal");
    for (int k = 0; k < 3; ++k) {
      Vec3 p;
      for (int c = 0; c < 3; ++c) p[c] = r.read<float>("facet vertices");
      checkFinite(p, 3 * f + k, file);
      corners[3 * f + k] = p;
    }
    r.skip(2, "the facet attribute");
  }
  return finish(std::move(corners));
}

MeshArrays readAsciiStl(std::string_view bytes, const std::string& file) {
  TextScanner s(bytes, file);
  std::vector<Vec3> corners;
  std::size_t solids = 0;
  while (!s.atEnd()) {
    s.expect("solid");
    s.restOfLine();  // the solid's name
    ++solids;
    while (true) {
      const std::string_view kw = s.token();
      if (kw == "endsolid") {
        s.restOfLine();
        break;
      }
      if (kw != "facet") s.fail("expected 'facet' or 'endsolid', found '" + std::string(kw.substr(0, 30)) + "'");
      s.expect("normal");
      s.real();
      s.real();
      s.real();
      s.expect("outer");
      s.expect("loop");
      for (int k = 0; k < 3; ++k) {
        s.expect("vertex");
        Vec3 p;
        p.x() = s.real();
        p.y() = s.real();
        p.z() = s.real();
        checkFinite(p, corners.size(), s);
        corners.push_back(p);
      }
      s.expect("endloop");
      s.expect("endfacet");
    }
  }
  MeshArrays m = finish(std::move(corners));
  if (solids > 1) m.warnings.push_back("the file holds " + std::to_string(solids) + " solids; they were read as one mesh");
  return m;
}

}  // namespace

MeshArrays readStl(std::string_view bytes, const std::string& file) {
  if (bytes.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (84 + 50ull * n == bytes.size()) return readBinaryStl(bytes, file);
  }
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  if (util::startsWith(bytes.substr(i), "solid")) return readAsciiStl(bytes, file);
  if (bytes.size() < 84) failInput(file, "too short for a binary STL file (" + std::to_string(bytes.size()) + " bytes)");
  return readBinaryStl(bytes, file);
}

std::string writeStl(const MeshArrays& m, bool binary) {
  ByteWriter w(false);
  auto normal = [&](const Triangle& t) {
    Vec3 n = (m.points[t[1]] - m.points[t[0]]).cross(m.points[t[2]] - m.points[t[0]]);
    const double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
  };
  if (binary) {
    std::string header = "binary STL written by bimesh";
    header.resize(80, ' ');
    w.text(header);
    w.put(std::uint32_t(m.triangles.size()));
    w.out.reserve(84 + 50 * m.triangles.size());
    for (const Triangle& t : m.triangles) {
      const Vec3 n = normal(t);
      for (int c = 0; c < 3; ++c) w.put(float(n[c]));
      for (auto v : t)
        for (int c = 0; c < 3; ++c) w.put(float(m.points[v][c]));
      w.put(std::uint16_t(0));
    }
  } else {
    w.text("solid bimesh\n");
    for (const Triangle& t : m.triangles) {
      const Vec3 n = normal(t);
      w.text("facet normal ");
      w.number(n.x()); w.text(" "); w.number(n.y()); w.text(" "); w.number(n.z());
      w.text("\n outer loop\n");
      for (auto v : t) {
        w.text("  vertex ");
        w.number(m.points[v].x()); w.text(" "); w.number(m.points[v].y()); w.text(" "); w.number(m.points[v].z());
        w.text("\n");
      }
      w.text(" endloop\nendfacet\n");
    }
    w.text("endsolid bimesh\n");
  }
  return std::move(w.out);
}

}  // namespace bimesh::io
