// TetGen .node/.ele/.face files (0- or 1-based, with region attributes and boundary markers).

#include "io/Formats.h"

#include "util/Text.h"

#include <unordered_map>

namespace bimesh::io {
namespace {

std::filesystem::path withExtension(const std::filesystem::path& base, const char* ext) {
  return std::filesystem::path(base.string() + ext);
}

struct NodeTable {
  std::unordered_map<std::int64_t, std::int32_t> index;
  std::int32_t lookup(std::int64_t id, const TextScanner& s, const char* what) const {
    auto it = index.find(id);
    if (it == index.end()) s.fail(std::string(what) + " refers to node " + std::to_string(id) + ", which the .node file does not define");
    return it->second;
  }
};

}  // namespace

MeshArrays readTetgen(const std::filesystem::path& base) {
  MeshArrays m;
  NodeTable nodes;
  {
    const auto path = withExtension(base, ".node");
    const std::string bytes = readWholeFile(path);
    TextScanner s(bytes, displayName(path), '#');
    const std::size_t n = s.count("the node count", 8);
    const std::int64_t dim = s.integer();
    if (dim != 3) s.fail("only 3-dimensional nodes are supported (dimension " + std::to_string(dim) + ")");
    const std::size_t attributes = s.count("the attribute count", 0);
    const std::int64_t markers = s.integer(0, 1, "the boundary marker flag");
    m.points.resize(n);
    nodes.index.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::int64_t id = s.integer();
      Vec3 p;
      p.x() = s.real();
      p.y() = s.real();
      p.z() = s.real();
      checkFinite(p, i, s);
      m.points[i] = p;
      for (std::size_t a = 0; a < attributes + std::size_t(markers); ++a) s.real();
      if (!nodes.index.emplace(id, std::int32_t(i)).second) s.fail("node " + std::to_string(id) + " is defined twice");
    }
  }
  const auto elePath = withExtension(base, ".ele"), facePath = withExtension(base, ".face");
  std::error_code ec;
  const bool haveEle = std::filesystem::exists(elePath, ec), haveFace = std::filesystem::exists(facePath, ec);
  if (!haveEle && !haveFace)
    failInput(displayName(base) + ".node", "there is no .ele or .face file beside it");
  if (haveEle) {
    const std::string bytes = readWholeFile(elePath);
    TextScanner s(bytes, displayName(elePath), '#');
    const std::size_t n = s.count("the tetrahedron count", 10);
    const std::int64_t perTet = s.integer();
    if (perTet != 4 && perTet != 10) s.fail("tetrahedra with " + std::to_string(perTet) + " nodes are not supported (4 or 10)");
    const std::size_t attributes = s.count("the attribute count", 0);
    m.tets.resize(n);
    if (attributes) m.tetRegions.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      s.integer();
      Tet t;
      for (auto& v : t) v = nodes.lookup(s.integer(), s, "a tetrahedron");
      for (std::int64_t k = 4; k < perTet; ++k) s.integer();
      m.tets[i] = t;
      for (std::size_t a = 0; a < attributes; ++a) {
        const double value = s.real();
        if (a == 0) m.tetRegions[i] = std::int32_t(value);
      }
    }
  }
  if (haveFace) {
    const std::string bytes = readWholeFile(facePath);
    TextScanner s(bytes, displayName(facePath), '#');
    const std::size_t n = s.count("the face count", 8);
    const std::int64_t markers = s.integer(0, 1, "the boundary marker flag");
    m.triangles.resize(n);
    if (markers) m.triangleMarkers.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      s.integer();
      Triangle t;
      for (auto& v : t) v = nodes.lookup(s.integer(), s, "a face");
      m.triangles[i] = t;
      if (markers) m.triangleMarkers[i] = std::int32_t(s.integer());
      // TetGen may append the two adjacent tets (-nn); they are not needed.
      while (s.moreOnLine()) s.token();
    }
  }
  return m;
}

void writeTetgen(const std::filesystem::path& base, const MeshArrays& m) {
  ByteWriter node, ele, face;
  node.number(m.points.size());
  node.text(" 3 0 0\n");
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    node.number(i);
    for (int c = 0; c < 3; ++c) {
      node.text(" ");
      node.number(m.points[i][c]);
    }
    node.text("\n");
  }
  ele.number(m.tets.size());
  ele.text(m.tetRegions.empty() ? " 4 0\n" : " 4 1\n");
  for (std::size_t i = 0; i < m.tets.size(); ++i) {
    ele.number(i);
    for (auto v : m.tets[i]) {
      ele.text(" ");
      ele.number(v);
    }
    if (!m.tetRegions.empty()) {
      ele.text(" ");
      ele.number(m.tetRegions[i]);
    }
    ele.text("\n");
  }
  face.number(m.triangles.size());
  face.text(" 1\n");
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    face.number(i);
    for (auto v : m.triangles[i]) {
      face.text(" ");
      face.number(v);
    }
    face.text(" ");
    face.number(m.triangleMarkers.empty() ? 1 : m.triangleMarkers[i]);
    face.text("\n");
  }
  writeFileAtomically(withExtension(base, ".node"), node.out);
  if (!m.tets.empty()) {
    writeFileAtomically(withExtension(base, ".ele"), ele.out);
  } else {
    // A surface: an .ele left from an earlier save would turn it back into that old tet mesh.
    std::error_code ec;
    std::filesystem::remove(withExtension(base, ".ele"), ec);
  }
  writeFileAtomically(withExtension(base, ".face"), face.out);
}

}  // namespace bimesh::io
