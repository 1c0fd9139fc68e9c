#include <bimesh/core/Error.h>
#include <bimesh/edit/FaceList.h>

#include "util/Text.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace bimesh {
namespace {

std::int32_t faceId(std::int64_t value, const std::string& source) {
  if (value < 0 || value > std::int64_t(INT32_MAX))
    throw InputError(source + ": face id " + std::to_string(value) + " is out of range");
  return std::int32_t(value);
}

std::vector<std::int32_t> fromJson(std::string_view text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": not valid JSON (" + e.what() + ")");
  }
  if (j.is_object()) {
    if (!j.contains("faces")) throw InputError(source + ": a JSON object needs a \"faces\" array");
    j = j["faces"];
  }
  if (!j.is_array()) throw InputError(source + ": expected a JSON array of face ids");
  std::vector<std::int32_t> faces;
  faces.reserve(j.size());
  for (const auto& item : j) {
    if (!item.is_number_integer()) throw InputError(source + ": face ids must be integers, got " + item.dump());
    faces.push_back(faceId(item.get<std::int64_t>(), source));
  }
  return faces;
}

}  // namespace

std::vector<std::int32_t> parseFaceList(std::string_view text, const std::string& source) {
  const std::string_view body = util::trim(text);
  if (!body.empty() && (body.front() == '[' || body.front() == '{')) return fromJson(body, source);
  std::vector<std::int32_t> faces;
  std::string cleaned;
  cleaned.reserve(body.size());
  bool comment = false;
  for (char c : body) {
    if (c == '#') comment = true;
    if (c == '\n') comment = false;
    cleaned.push_back(comment || c == ',' || c == ';' ? ' ' : c);
  }
  for (std::string_view word : util::splitWhitespace(cleaned)) {
    const auto dash = word.find('-', 1);
    std::int64_t lo = 0, hi = 0;
    if (dash == std::string_view::npos) {
      if (!util::parseInt(word, lo)) throw InputError(source + ": '" + std::string(word) + "' is not a face id");
      faces.push_back(faceId(lo, source));
      continue;
    }
    if (!util::parseInt(word.substr(0, dash), lo) || !util::parseInt(word.substr(dash + 1), hi) || hi < lo)
      throw InputError(source + ": '" + std::string(word) + "' is not a range of face ids (first-last)");
    faceId(lo, source);
    faceId(hi, source);
    for (std::int64_t f = lo; f <= hi; ++f) faces.push_back(std::int32_t(f));
  }
  return faces;
}

std::vector<std::int32_t> readFaceList(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open the face list");
  std::ostringstream text;
  text << in.rdbuf();
  return parseFaceList(text.str(), path.string());
}

std::vector<char> faceMask(const SurfaceMesh& mesh, const std::vector<std::int32_t>& faces, const std::string& source) {
  std::vector<char> mask(mesh.n_faces(), 0);
  for (std::int32_t f : faces) {
    if (f < 0 || std::size_t(f) >= mesh.n_faces() || mesh.status(SurfaceMesh::FaceHandle(f)).deleted())
      throw InputError(source + " refers to face " + std::to_string(f) + ", but the surface has " +
                       std::to_string(mesh.n_faces()) + " faces");
    mask[f] = 1;
  }
  return mask;
}

}  // namespace bimesh
