#include "selection/FaceSelectionOps.h"

#include <algorithm>

namespace bimesh::studio {

namespace {

std::vector<char> maskOf(const SurfaceMesh& mesh, const FaceSelection& s) {
  std::vector<char> mask(mesh.n_faces(), 0);
  for (std::int32_t f : s.faces)
    if (f >= 0 && std::size_t(f) < mask.size()) mask[f] = 1;
  return mask;
}

FaceSelection fromMask(const SurfaceMesh& mesh, const std::vector<char>& mask) {
  FaceSelection out;
  for (std::size_t f = 0; f < mask.size(); ++f)
    if (mask[f] && !mesh.status(SurfaceMesh::FaceHandle(int(f))).deleted()) out.faces.push_back(std::int32_t(f));
  return out;
}

}  // namespace

FaceSelection normalizedSelection(const SurfaceMesh& mesh, std::vector<std::int32_t> faces) {
  FaceSelection s;
  s.faces = std::move(faces);
  return fromMask(mesh, maskOf(mesh, s));
}

FaceSelection combineSelection(const SurfaceMesh& mesh, const FaceSelection& current,
                               const std::vector<std::int32_t>& picked, SelectMode mode) {
  std::vector<char> mask = mode == SelectMode::Replace ? std::vector<char>(mesh.n_faces(), 0) : maskOf(mesh, current);
  for (std::int32_t f : picked)
    if (f >= 0 && std::size_t(f) < mask.size()) mask[f] = mode == SelectMode::Remove ? 0 : 1;
  return fromMask(mesh, mask);
}

FaceSelection growSelection(const SurfaceMesh& mesh, const FaceSelection& selection) {
  const std::vector<char> mask = maskOf(mesh, selection);
  std::vector<char> grown = mask;
  for (std::int32_t f : selection.faces) {
    if (f < 0 || std::size_t(f) >= mask.size()) continue;
    for (auto v : mesh.fv_range(SurfaceMesh::FaceHandle(f)))
      for (auto g : mesh.vf_range(v)) grown[g.idx()] = 1;
  }
  return fromMask(mesh, grown);
}

FaceSelection shrinkSelection(const SurfaceMesh& mesh, const FaceSelection& selection) {
  const std::vector<char> mask = maskOf(mesh, selection);
  std::vector<char> shrunk = mask;
  for (std::int32_t f : selection.faces) {
    if (f < 0 || std::size_t(f) >= mask.size()) continue;
    bool touchesOutside = false;
    for (auto v : mesh.fv_range(SurfaceMesh::FaceHandle(f)))
      for (auto g : mesh.vf_range(v))
        if (!mask[g.idx()]) touchesOutside = true;
    if (touchesOutside) shrunk[f] = 0;
  }
  return fromMask(mesh, shrunk);
}

FaceSelection invertSelection(const SurfaceMesh& mesh, const FaceSelection& selection) {
  std::vector<char> mask = maskOf(mesh, selection);
  for (char& c : mask) c = !c;
  return fromMask(mesh, mask);
}

}  // namespace bimesh::studio
