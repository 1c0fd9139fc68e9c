// MCell / meshalyzer text surfaces ("Vertex id x y z", "Face id a b c", ids 1-based and
// arbitrary), the format EM neuro-meshes come in.

#include "io/Formats.h"

#include "util/Text.h"

#include <unordered_map>

namespace bimesh::io {

bool looksLikeMcellMesh(std::string_view bytes) {
  TextScanner s(bytes.substr(0, std::min<std::size_t>(bytes.size(), 4096)), "", '#');
  const std::string_view t = s.tryToken();
  return t == "Vertex" || t == "Face";
}

MeshArrays readMcellMesh(std::string_view bytes, const std::string& file) {
  TextScanner s(bytes, file, '#');
  MeshArrays m;
  std::unordered_map<std::int64_t, std::int32_t> ids;
  struct RawFace {
    std::int64_t id, v[3];
    std::size_t line;
  };
  std::vector<RawFace> faces;
  std::size_t badLines = 0, firstBadLine = 0;
  // Line by line: a damaged line (truncated, garbled) is skipped and counted, not fatal.
  std::vector<std::string_view> tok;
  while (!s.atEnd()) {
    const std::size_t line = s.line();
    tok = util::splitWhitespace(s.restOfLine());
    if (tok.empty()) continue;
    if (tok[0] == "Vertex" && tok.size() >= 5) {
      std::int64_t id;
      Vec3 p;
      if (util::parseInt(tok[1], id) && util::parseDouble(tok[2], p.x()) && util::parseDouble(tok[3], p.y()) &&
          util::parseDouble(tok[4], p.z()) && (tok.size() == 5 || tok[5].front() == '{')) {
        if (!p.allFinite()) failInput(file, "line " + std::to_string(line) + ": vertex " + std::to_string(id) + " has a coordinate that is not a finite number");
        if (!ids.emplace(id, std::int32_t(m.points.size())).second)
          failInput(file, "line " + std::to_string(line) + ": vertex id " + std::to_string(id) + " is defined twice");
        m.points.push_back(p);
        continue;
      }
    } else if (tok[0] == "Face" && tok.size() >= 5) {
      RawFace f;
      f.line = line;
      if (util::parseInt(tok[1], f.id) && util::parseInt(tok[2], f.v[0]) && util::parseInt(tok[3], f.v[1]) &&
          util::parseInt(tok[4], f.v[2]) && (tok.size() == 5 || tok[5].front() == '{')) {
        faces.push_back(f);
        continue;
      }
    } else if (tok[0] == "Edge" || tok[0] == "Corner") {
      continue;
    }
    if (!badLines++) firstBadLine = line;
  }
  if (badLines)
    m.warnings.push_back(std::to_string(badLines) + " lines are not valid Vertex or Face records (first: line " +
                         std::to_string(firstBadLine) + "); they were skipped");
  // Faces may reference vertex ids the file never defines (a known defect of this format's
  // exporters): such faces cannot be placed, so they are skipped and reported, with an example.
  std::size_t dangling = 0;
  std::int64_t exampleFace = 0, exampleVertex = 0;
  std::unordered_map<std::int64_t, char> missing;
  for (const RawFace& f : faces) {
    Triangle t;
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      auto it = ids.find(f.v[k]);
      if (it == ids.end()) {
        if (ok && !dangling) {
          exampleFace = f.id;
          exampleVertex = f.v[k];
        }
        ok = false;
        missing[f.v[k]] = 1;
      } else {
        t[k] = it->second;
      }
    }
    if (ok) m.triangles.push_back(t);
    else ++dangling;
  }
  if (dangling) {
    if (m.triangles.empty())
      failInput(file, "all " + std::to_string(faces.size()) + " faces refer to vertex ids that are not defined");
    m.warnings.push_back(std::to_string(dangling) + " of " + std::to_string(faces.size()) + " faces refer to " +
                         std::to_string(missing.size()) + " vertex ids that the file does not define (e.g. face " +
                         std::to_string(exampleFace) + " uses vertex " + std::to_string(exampleVertex) +
                         "); those faces were skipped, leaving holes");
  }
  return m;
}

}  // namespace bimesh::io
