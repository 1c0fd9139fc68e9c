#include <bimesh/edit/Orient.h>
#include <bimesh/edit/SurfaceEditing.h>
#include <bimesh/geometry/WindingNumber.h>

#include <algorithm>
#include <cmath>

#include "edit/Soup.h"

namespace bimesh {
namespace {

// Which way a part faces: > 0 outward, < 0 inward, 0 unknown.
double signedVolume(const TriangleArrays& a, const std::vector<std::uint32_t>& faces) {
  const Vec3 o = a.points[a.triangles[faces.front()][0]];
  double v = 0;
  for (std::uint32_t f : faces) {
    const Triangle& t = a.triangles[f];
    v += (a.points[t[0]] - o).dot((a.points[t[1]] - o).cross(a.points[t[2]] - o));
  }
  return v;
}

// The part's own winding number on both sides of its faces, summed and weighted by area, over up
// to 256 faces spread over the part. The jump across a face is always +1 from front to back, so
// only the level tells the way: about 1/2 where the part faces outward, -1/2 where inward.
double windingVote(const TriangleArrays& a, const std::vector<std::uint32_t>& faces) {
  std::vector<Triangle> own;
  own.reserve(faces.size());
  BoundingBox box;
  for (std::uint32_t f : faces) {
    own.push_back(a.triangles[f]);
    for (auto v : a.triangles[f]) box.extend(a.points[v]);
  }
  const FastWindingNumber winding(a.points, own);
  const double offset = 1e-4 * box.diagonal();
  const std::size_t step = std::max<std::size_t>(1, faces.size() / 256);
  double vote = 0;
  for (std::size_t i = 0; i < own.size(); i += step) {
    const Vec3 &p = a.points[own[i][0]], &q = a.points[own[i][1]], &r = a.points[own[i][2]];
    const Vec3 n = (q - p).cross(r - p);
    const double area = n.norm();
    if (!(area > 0)) continue;
    const Vec3 c = (p + q + r) / 3.0, u = n / area;
    vote += area * (winding(c - offset * u) + winding(c + offset * u));
  }
  return vote;
}

// How many of the closed parts (oriented outward, their winding number `closed`) enclose a part
// with `faces` (`turned` if they are to be reversed): their winding number just in front of its
// faces, where the part itself adds nothing. The median over up to 15 faces spread over the
// part, so that a face close to another part does not decide.
int enclosingParts(const TriangleArrays& a, const FastWindingNumber& closed, const std::vector<std::uint32_t>& faces,
                   bool turned) {
  std::vector<double> levels;
  const std::size_t step = std::max<std::size_t>(1, faces.size() / 15);
  for (std::size_t i = 0; i < faces.size(); i += step) {
    const Triangle& t = a.triangles[faces[i]];
    const Vec3 &p = a.points[t[0]], &q = a.points[t[1]], &r = a.points[t[2]];
    const Vec3 n = (turned ? -1.0 : 1.0) * (q - p).cross(r - p);
    const double area = n.norm();
    if (!(area > 0)) continue;
    // A small step in front of the face: its own part's winding there is about 0.
    levels.push_back(closed((p + q + r) / 3.0 + (1e-3 * std::sqrt(area) / area) * n));
  }
  if (levels.empty()) return 0;
  std::nth_element(levels.begin(), levels.begin() + std::ptrdiff_t(levels.size() / 2), levels.end());
  return int(std::lround(levels[levels.size() / 2]));
}

}  // namespace

SurfaceMesh orientSurface(const SurfaceMesh& mesh, const OrientOptions& options, const Progress* progress,
                          OrientReport* report) {
  OrientReport local;
  OrientReport& rep = report ? *report : local;
  rep = {};
  TriangleArrays arrays = toArrays(mesh, false);
  const soup::EdgeTable edges = soup::edgeTable(arrays.triangles);
  const soup::Joins joins = soup::manifoldJoins(arrays.triangles, edges);
  std::int32_t count = 0;
  const std::vector<std::int32_t> part = soup::partsThrough(arrays.triangles.size(), joins, count);
  std::vector<std::vector<std::uint32_t>> faces(count);
  for (std::uint32_t f = 0; f < part.size(); ++f) faces[part[f]].push_back(f);
  std::vector<char> open(count, 0);
  for (std::size_t e = 0; e < edges.edgeCount(); ++e)
    if (edges.uses(e) == 1) open[part[edges.sides[edges.begin[e]].face]] = 1;

  std::vector<char> turn(count, 0), undecided(count, 0);
  for (std::int32_t p = 0; p < count; ++p) {
    if (progress) {
      progress->throwIfCancelled();
      progress->report(std::size_t(p), std::size_t(count), "orienting");
    }
    const bool byVolume = options.test == OrientTest::Volume || (options.test == OrientTest::Auto && !open[p]);
    const double facing = byVolume ? signedVolume(arrays, faces[p]) : windingVote(arrays, faces[p]);
    rep.openParts += open[p];
    undecided[p] = facing == 0;
    rep.undecided += undecided[p];
    turn[p] = facing < 0;
  }
  rep.parts = std::size_t(count);
  // A closed part inside an odd number of others bounds a cavity of the solid they enclose: it
  // faces into the cavity, so that the surface bounds a volume (a part inside the cavity faces
  // out again).
  if (options.cavities) {
    std::vector<Triangle> closedFaces;
    for (std::int32_t p = 0; p < count; ++p)
      if (!open[p])
        for (std::uint32_t f : faces[p]) {
          Triangle t = arrays.triangles[f];
          if (turn[p]) std::swap(t[1], t[2]);
          closedFaces.push_back(t);
        }
    std::int32_t closedParts = 0;
    for (std::int32_t p = 0; p < count; ++p) closedParts += !open[p];
    if (closedParts > 1) {
      const FastWindingNumber closed(arrays.points, closedFaces);
      for (std::int32_t p = 0; p < count; ++p)
        if (!open[p] && !undecided[p] && enclosingParts(arrays, closed, faces[p], turn[p]) % 2 != 0) {
          turn[p] = !turn[p];
          ++rep.cavities;
        }
    }
  }
  for (std::int32_t p = 0; p < count; ++p) {
    if (options.inward && !undecided[p]) turn[p] = !turn[p];
    rep.partsTurned += turn[p];
  }

  OpenMesh::FPropHandleT<bool> flipped;
  const bool recorded = mesh.get_property_handle(flipped, SurfaceMesh::kFlippedProperty);
  std::size_t f = 0;
  for (auto fh : mesh.faces()) {
    const bool reversedInStore = recorded && mesh.property(flipped, fh);
    if (turn[part[f]]) std::swap(arrays.triangles[f][1], arrays.triangles[f][2]);
    rep.facesReversed += reversedInStore != bool(turn[part[f]]);
    ++f;
  }
  SurfaceBuildReport built;
  SurfaceMesh result = buildSurfaceMesh(arrays, &built);
  return built.duplicatedVertices || built.flippedFaces ? withoutInputRecords(result) : result;
}

}  // namespace bimesh
