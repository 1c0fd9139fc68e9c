#include <bimesh/edit/DeleteFaces.h>

#include "edit/Soup.h"
#include "util/UnionFind.h"

#include <cmath>

namespace bimesh {
namespace {

using VH = SurfaceMesh::VertexHandle;
using FH = SurfaceMesh::FaceHandle;

constexpr double kDeg = 180.0 / M_PI;

}  // namespace

SurfaceMesh deleteFaces(const SurfaceMesh& mesh, const FaceDeletionRules& rules, FaceDeletionReport* report) {
  FaceDeletionReport local;
  FaceDeletionReport& rep = report ? *report : local;
  rep = {};
  OpenMesh::VPropHandleT<int> splitFrom;
  OpenMesh::FPropHandleT<bool> flipped;
  const bool hasSplit = mesh.get_property_handle(splitFrom, SurfaceMesh::kSplitFromProperty);
  const bool hasFlipped = mesh.get_property_handle(flipped, SurfaceMesh::kFlippedProperty);
  auto originOf = [&](int v) {  // the vertex the file had, for a copy made at a non-manifold spot
    for (int guard = 0; hasSplit && guard < 64; ++guard) {
      const int o = mesh.property(splitFrom, VH(v));
      if (o < 0 || std::size_t(o) >= mesh.n_vertices()) break;
      v = o;
    }
    return v;
  };

  std::vector<char> remove(mesh.n_faces(), 0);
  const Vec3 direction = rules.direction.normalized();
  const double cosAngle = std::cos(rules.angle / kDeg);
  for (FH f : mesh.faces()) {
    auto it = mesh.cfv_begin(f);
    const Vec3 a = mesh.position(*it), b = mesh.position(*++it), c = mesh.position(*++it);
    if (std::size_t(f.idx()) < rules.selected.size() && rules.selected[f.idx()]) {
      remove[f.idx()] = 1;
      ++rep.selected;
      continue;
    }
    if (rules.facing != FaceDeletionRules::Facing::Off) {
      Vec3 n = (b - a).cross(c - a);
      if (hasFlipped && mesh.property(flipped, f)) n = -n;  // as the file has it
      if (n.norm() > 0) {
        const bool towards = n.normalized().dot(direction) >= cosAngle;
        if (towards == (rules.facing == FaceDeletionRules::Facing::Towards)) {
          remove[f.idx()] = 1;
          ++rep.facing;
          continue;
        }
      }
    }
    if (rules.keepBox) {
      const Vec3 centre = (a + b + c) / 3.0;
      const BoundingBox& box = *rules.keepBox;
      if ((centre.array() < box.min.array()).any() || (centre.array() > box.max.array()).any()) {
        remove[f.idx()] = 1;
        ++rep.outsideBox;
      }
    }
  }

  if (rules.minPartFaces > 0 || rules.minPartArea > 0) {
    util::UnionFind sets(mesh.n_vertices());
    for (VH v : mesh.vertices()) sets.unite(std::uint32_t(v.idx()), std::uint32_t(originOf(v.idx())));
    for (FH f : mesh.faces()) {
      if (remove[f.idx()]) continue;
      auto it = mesh.cfv_begin(f);
      const std::uint32_t a = std::uint32_t(it->idx());
      sets.unite(a, std::uint32_t((++it)->idx()));
      sets.unite(a, std::uint32_t((++it)->idx()));
    }
    std::vector<std::size_t> faces(mesh.n_vertices(), 0);
    std::vector<double> area(mesh.n_vertices(), 0.0);
    double total = 0;
    for (FH f : mesh.faces()) {
      if (remove[f.idx()]) continue;
      const std::uint32_t root = sets.find(std::uint32_t(mesh.cfv_begin(f)->idx()));
      const double a = mesh.calc_face_area(f);
      ++faces[root];
      area[root] += a;
      total += a;
    }
    std::vector<char> small(mesh.n_vertices(), 0);
    for (std::size_t r = 0; r < faces.size(); ++r) {
      if (faces[r] == 0) continue;
      small[r] = faces[r] < rules.minPartFaces || area[r] < rules.minPartArea * total;
      if (small[r]) {
        ++rep.smallParts;
        rep.smallPartFaces += faces[r];
      }
    }
    for (FH f : mesh.faces())
      if (!remove[f.idx()] && small[sets.find(std::uint32_t(mesh.cfv_begin(f)->idx()))]) remove[f.idx()] = 1;
  }

  // The remaining faces as stored, vertices by handle index.
  TriangleArrays arrays;
  std::vector<char> reversed;
  for (std::size_t i = 0; i < mesh.n_vertices(); ++i) arrays.points.push_back(mesh.position(VH(int(i))));
  for (FH f : mesh.faces()) {
    if (remove[f.idx()]) {
      ++rep.deletedFaces;
      continue;
    }
    Triangle t;
    int k = 0;
    for (VH v : mesh.fv_range(f)) t[k++] = v.idx();
    arrays.triangles.push_back(t);
    reversed.push_back(hasFlipped && mesh.property(flipped, f));
  }
  // Fans that now meet only at a vertex get their own vertex. Where the input already had such
  // a vertex, the copies stay recorded as one file vertex.
  std::vector<std::int32_t> copiedFrom;
  soup::splitFans(arrays, soup::manifoldJoins(arrays.triangles, soup::edgeTable(arrays.triangles)), &copiedFrom);
  const std::size_t stored = mesh.n_vertices();
  std::vector<int> fileVertex(arrays.points.size());  // the file vertex each point stands for
  for (std::size_t i = 0; i < arrays.points.size(); ++i) {
    if (i < stored) {
      fileVertex[i] = originOf(int(i));
    } else {
      const int source = copiedFrom[i - stored];
      const bool wasShared = !mesh.is_manifold(VH(source));
      if (!wasShared) ++rep.splitVertices;
      fileVertex[i] = wasShared ? originOf(source) : int(i);
    }
  }
  std::vector<std::int32_t> index(arrays.points.size(), -1);
  for (const Triangle& t : arrays.triangles)
    for (std::int32_t v : t) index[v] = 0;
  TriangleArrays out;
  std::vector<int> keptFileVertex;
  for (std::size_t i = 0; i < arrays.points.size(); ++i) {
    if (index[i] < 0) {
      if (i < stored && !mesh.status(VH(int(i))).deleted()) ++rep.removedVertices;
      continue;
    }
    index[i] = std::int32_t(out.points.size());
    out.points.push_back(arrays.points[i]);
    keptFileVertex.push_back(fileVertex[i]);
  }
  for (const Triangle& t : arrays.triangles) out.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});

  SurfaceMesh result = buildSurfaceMesh(out);
  // Records: the first kept point of each file vertex stands for it, the others are its copies.
  std::vector<int> representative(arrays.points.size() + stored, -1);
  std::vector<int> records(result.n_vertices(), -1);
  bool anySplit = false;
  for (std::size_t i = 0; i < keptFileVertex.size(); ++i) {
    int& rep0 = representative[keptFileVertex[i]];
    if (rep0 < 0) rep0 = int(i);
    else {
      records[i] = rep0;
      anySplit = true;
    }
  }
  OpenMesh::VPropHandleT<int> outSplit;
  if (result.get_property_handle(outSplit, SurfaceMesh::kSplitFromProperty)) result.remove_property(outSplit);
  if (anySplit) {
    result.add_property(outSplit, SurfaceMesh::kSplitFromProperty);
    for (VH v : result.vertices()) result.property(outSplit, v) = records[v.idx()];
  }
  OpenMesh::FPropHandleT<bool> outFlipped;
  if (result.get_property_handle(outFlipped, SurfaceMesh::kFlippedProperty)) result.remove_property(outFlipped);
  if (hasFlipped) {
    result.add_property(outFlipped, SurfaceMesh::kFlippedProperty);
    std::size_t f = 0;
    for (FH fh : result.faces()) result.property(outFlipped, fh) = reversed[f++] != 0;
  }
  return result;
}

}  // namespace bimesh
