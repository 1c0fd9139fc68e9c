// surface.refine and surface.coarsen on a face selection: only the selected faces change, the
// result is a valid closed manifold without self-intersections, the angle bounds hold in the
// region and around it, and it stays on the input surface.

#include "EditTestSupport.h"

#include <bimesh/edit/Resample.h>
#include <bimesh/edit/SurfaceEditing.h>

#include <map>
#include <random>
#include <set>

using namespace bimesh;

namespace {

std::vector<char> regionOf(const SurfaceMesh& m, const std::function<bool(const Vec3&)>& in) {
  std::vector<char> r(m.n_faces(), 0);
  for (auto f : m.faces()) {
    Vec3 c = Vec3::Zero();
    for (auto v : m.fv_range(f)) c += m.position(v);
    r[f.idx()] = in(c / 3.0);
  }
  return r;
}

std::size_t countOf(const std::vector<char>& region) { return std::size_t(std::count(region.begin(), region.end(), 1)); }

// A face by its corner positions, starting at the smallest (the orientation kept).
using FaceKey = std::array<double, 9>;
FaceKey keyOf(const SurfaceMesh& m, SurfaceMesh::FaceHandle f) {
  std::array<std::array<double, 3>, 3> c;
  int k = 0;
  for (auto v : m.fv_range(f)) c[k++] = {m.point(v)[0], m.point(v)[1], m.point(v)[2]};
  const int first = int(std::min_element(c.begin(), c.end()) - c.begin());
  FaceKey key;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) key[3 * i + j] = c[(first + i) % 3][j];
  return key;
}

struct Change {
  std::size_t keptMissing = 0;        // faces outside the region that are not in the result
  std::vector<std::size_t> newFaces;  // faces of the result that are not faces kept from outside
};

Change compare(const SurfaceMesh& input, const std::vector<char>& region, const SurfaceMesh& result) {
  std::map<FaceKey, int> kept;
  for (auto f : input.faces())
    if (!region[f.idx()]) ++kept[keyOf(input, f)];
  Change c;
  for (auto f : result.faces()) {
    const auto it = kept.find(keyOf(result, f));
    if (it != kept.end() && it->second > 0) --it->second;
    else c.newFaces.push_back(std::size_t(f.idx()));
  }
  for (const auto& [k, n] : kept) c.keptMissing += std::size_t(n);
  return c;
}

double minAngleOf(const SurfaceMesh& m) {
  const TriangleArrays a = toArrays(m, false);
  std::vector<std::size_t> all(a.triangles.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return test::minAngleOfFaces(a, all);
}

// What every local result must be: closed, manifold, no self-intersections, the faces outside
// the region untouched, the new faces at least `minAngle`, close to the input.
Change expectLocalResult(const SurfaceMesh& input, const std::vector<char>& region, const SurfaceMesh& result,
                         double minAngle, double maxHausdorff) {
  const SurfaceQuality q = test::expectValid(result, true);
  const TriangleArrays a = toArrays(result, false);
  EXPECT_EQ(countSelfIntersections(a.points, a.triangles), 0u);
  const Change c = compare(input, region, result);
  EXPECT_EQ(c.keptMissing, 0u) << "faces outside the selection changed";
  EXPECT_GE(test::minAngleOfFaces(a, c.newFaces), minAngle) << "in the region";
  EXPECT_GE(q.minAngle, std::min(minAngle, minAngleOf(input))) << "anywhere";
  EXPECT_LE(test::relativeHausdorff(input, result), maxHausdorff);
  return c;
}

double meanEdgeOfFaces(const SurfaceMesh& m, const std::vector<std::size_t>& faces,
                       const std::function<bool(const Vec3&)>& where) {
  double sum = 0;
  int n = 0;
  for (std::size_t f : faces)
    for (auto h : m.fh_range(SurfaceMesh::FaceHandle(int(f)))) {
      const Vec3 a = m.position(m.from_vertex_handle(h)), b = m.position(m.to_vertex_handle(h));
      if (!where(0.5 * (a + b))) continue;
      sum += (b - a).norm();
      ++n;
    }
  return n ? sum / n : 0.0;
}

// The mean length of the edges of new faces that touch the region's border, over the mean
// length of the border's edges: near 1 when the triangles grade from the border's size.
double besideBorderRatio(const SurfaceMesh& input, const std::vector<char>& region, const SurfaceMesh& result,
                         const std::vector<std::size_t>& newFaces) {
  std::set<std::array<double, 3>> border;
  double borderSum = 0;
  int borderEdges = 0;
  for (auto h : input.halfedges()) {
    const auto f = input.face_handle(h), g = input.face_handle(input.opposite_halfedge_handle(h));
    if (!f.is_valid() || !g.is_valid() || !region[f.idx()] || region[g.idx()]) continue;
    for (auto v : {input.from_vertex_handle(h), input.to_vertex_handle(h)})
      border.insert({input.point(v)[0], input.point(v)[1], input.point(v)[2]});
    borderSum += input.calc_edge_length(h);
    ++borderEdges;
  }
  double sum = 0;
  int n = 0;
  for (std::size_t f : newFaces) {
    bool touches = false;
    for (auto v : result.fv_range(SurfaceMesh::FaceHandle(int(f))))
      touches |= border.count({result.point(v)[0], result.point(v)[1], result.point(v)[2]}) > 0;
    if (!touches) continue;
    for (auto h : result.fh_range(SurfaceMesh::FaceHandle(int(f)))) {
      sum += result.calc_edge_length(h);
      ++n;
    }
  }
  return n && borderEdges ? (sum / n) / (borderSum / borderEdges) : 0.0;
}

}  // namespace

TEST(Refine, ACapOfASphereOnly) {
  const SurfaceMesh sphere = buildSurfaceMesh(test::icosphere(3));  // edges about 0.1
  RefineOptions o;
  o.targetEdge = 0.03;
  o.region = regionOf(sphere, [](const Vec3& c) { return c.z() > 0.5; });
  ResampleReport rep;
  const SurfaceMesh m = refineSurface(sphere, o, test::quietProgress(), &rep);
  const Change c = expectLocalResult(sphere, o.region, m, 30.0, 0.003);
  // The cap is refined to the target at its middle, blending into the border's length.
  EXPECT_GT(c.newFaces.size(), 5 * countOf(o.region));
  EXPECT_NEAR(meanEdgeOfFaces(m, c.newFaces, [](const Vec3& p) { return p.z() > 0.85; }), 0.03, 0.006);
  // Beside the border (edges of 0.15 on average) the triangles are still about its size, not the
  // target's (0.2 of it).
  EXPECT_GT(besideBorderRatio(sphere, o.region, m, c.newFaces), 0.6);
  for (auto v : m.vertices()) EXPECT_NEAR(m.position(v).norm(), 1.0, 0.01);
  ASSERT_FALSE(rep.log.empty());
  EXPECT_NE(rep.log.back().find("selected faces"), std::string::npos) << rep.log.back();
}

TEST(Refine, ABandOfATorusAndTwoPartsAtOnce) {
  // 96 x 32 grid: right triangles of 33.7° at least. The selection has two pieces, each
  // reaching around the tube.
  const SurfaceMesh torus = buildSurfaceMesh(test::torus(3, 1, 96, 32));
  RefineOptions o;
  o.targetEdge = 0.06;
  o.region = regionOf(torus, [](const Vec3& c) { return std::abs(c.y()) < 1.0; });
  const SurfaceMesh m = refineSurface(torus, o, test::quietProgress());
  const Change c = expectLocalResult(torus, o.region, m, 30.0, 0.003);
  EXPECT_GT(c.newFaces.size(), 3 * countOf(o.region));
  const SurfaceQuality q = analyzeSurface(m);
  ASSERT_TRUE(q.genus);
  EXPECT_EQ(*q.genus, 1);
}

TEST(Refine, RaggedSelectionsFitBack) {
  // Faces picked at random around a band: a border with spikes, one-face necks and holes, and
  // border vertices joined by edges outside; two faces meeting only at a vertex.
  const SurfaceMesh sphere = buildSurfaceMesh(test::icosphere(3));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<char> region = regionOf(sphere, [](const Vec3& c) { return c.z() > -0.3 && c.z() < 0.4; });
  for (auto f : sphere.faces())
    if (u(rng) < 0.25) region[f.idx()] = !region[f.idx()];
  RefineOptions o;
  o.targetEdge = 0.04;
  o.region = region;
  // Where a spike of the selection has one face at a border vertex (about 54° here), refining it
  // splits that angle: 27° is the best there is.
  expectLocalResult(sphere, o.region, refineSurface(sphere, o, test::quietProgress()), 25.0, 0.003);

  // Two faces of one fan that share only their corner: the selection touches itself there. Each
  // is on its own (all its edges on the border) and is split from its centroid.
  const auto v = *sphere.vertices().begin();
  std::vector<SurfaceMesh::FaceHandle> fan(sphere.vf_range(v).begin(), sphere.vf_range(v).end());
  ASSERT_GE(fan.size(), 5u);
  o.region.assign(sphere.n_faces(), 0);
  o.region[fan[0].idx()] = o.region[fan[2].idx()] = 1;
  const SurfaceMesh m = refineSurface(sphere, o, test::quietProgress());
  const Change c = expectLocalResult(sphere, o.region, m, 25.0, 0.003);
  EXPECT_GE(c.newFaces.size(), 6u);
}

TEST(Refine, LoopOnACap) {
  const SurfaceMesh sphere = buildSurfaceMesh(test::icosphere(2));  // edges about 0.2
  RefineOptions o;
  o.method = RefineOptions::Method::Loop;
  o.levels = 2;
  o.region = regionOf(sphere, [](const Vec3& c) { return c.z() > 0.3; });
  const SurfaceMesh m = refineSurface(sphere, o, test::quietProgress());
  const Change c = expectLocalResult(sphere, o.region, m, 30.0, 0.01);
  // Two levels: about 16 times the faces at the middle, fewer towards the border; edges a
  // quarter as long.
  EXPECT_GT(c.newFaces.size(), 6 * countOf(o.region));
  double before = 0;
  for (auto e : sphere.edges()) before += sphere.calc_edge_length(e) / double(sphere.n_edges());
  EXPECT_NEAR(meanEdgeOfFaces(m, c.newFaces, [](const Vec3& p) { return p.z() > 0.9; }), before / 4, 0.2 * before / 4);
}

TEST(Coarsen, DecimateHalfATorus) {
  // 200 x 64: 25,600 faces, angles of 32.7° at least; the half with x > 0 down to a tenth.
  const SurfaceMesh torus = buildSurfaceMesh(test::torus(3, 1, 200, 64));
  CoarsenOptions o;
  o.region = regionOf(torus, [](const Vec3& c) { return c.x() > 0; });
  const std::size_t selected = countOf(o.region), outside = torus.n_faces() - selected;
  o.targetFaces = outside + selected / 10;
  o.maxError = 0.005 * torus.bounds().diagonal();
  o.minAngle = 20;
  ResampleReport rep;
  const SurfaceMesh m = coarsenSurface(torus, o, test::quietProgress(), &rep);
  const Change c = expectLocalResult(torus, o.region, m, 20.0, 0.005);
  const SurfaceQuality q = analyzeSurface(m);
  ASSERT_TRUE(q.genus);
  EXPECT_EQ(*q.genus, 1);
  EXPECT_LT(c.newFaces.size(), selected / 4) << rep.log.back();
  // The triangles grow from the border's size gradually: beside it they are about as large as
  // its edges, though the middle of the region gets edges several times longer.
  const double beside = besideBorderRatio(torus, o.region, m, c.newFaces);
  EXPECT_GT(beside, 0.8);
  EXPECT_LT(beside, 1.6);
  double border = 0;
  for (auto e : torus.edges()) border += torus.calc_edge_length(e) / double(torus.n_edges());
  EXPECT_GT(meanEdgeOfFaces(m, c.newFaces, [](const Vec3& p) { return p.x() > 2.0; }), 3 * border);
}

TEST(Coarsen, IsotropicOnACap) {
  const SurfaceMesh sphere = buildSurfaceMesh(test::icosphere(4));  // 5120 faces, edges about 0.05
  CoarsenOptions o;
  o.method = CoarsenOptions::Method::Isotropic;
  o.region = regionOf(sphere, [](const Vec3& c) { return c.z() > 0.2; });
  const std::size_t selected = countOf(o.region), outside = sphere.n_faces() - selected;
  o.targetFaces = outside + selected / 8;
  const SurfaceMesh m = coarsenSurface(sphere, o, test::quietProgress());
  const Change c = expectLocalResult(sphere, o.region, m, 20.0, 0.005);
  EXPECT_LT(c.newFaces.size(), selected / 3);
  EXPECT_GT(meanEdgeOfFaces(m, c.newFaces, [](const Vec3& p) { return p.z() > 0.9; }), 0.1);
  // The target counts the whole surface: not above the faces outside.
  o.targetFaces = outside;
  EXPECT_THROW(coarsenSurface(sphere, o, test::quietProgress()), ParamError);
}

TEST(Resample, SelectionEdgeCases) {
  const SurfaceMesh sphere = buildSurfaceMesh(test::icosphere(2));
  RefineOptions o;
  o.targetEdge = 0.1;
  o.region.assign(sphere.n_faces(), 0);  // nothing selected
  EXPECT_THROW(refineSurface(sphere, o, test::quietProgress()), InputError);
  o.region.assign(sphere.n_faces(), 1);  // all of it is the whole surface
  const SurfaceMesh all = refineSurface(sphere, o, test::quietProgress());
  test::expectValid(all, true);
  EXPECT_GE(analyzeSurface(all).minAngle, 30.0);
  o.region.push_back(1);  // a face the surface does not have
  EXPECT_THROW(refineSurface(sphere, o, test::quietProgress()), InputError);
}


TEST(Resample, RefineAndDecimatePartsOfTheBunny) {
  // The adaptively remeshed bunny (11,764 faces, 26.7° at least): its top refined to 0.4% of
  // the diagonal, its upper half decimated to a third.
  BIMESH_SHARED_SURFACE(bunny, "surface-geom/pmp_bunny_adaptive.off");
  const SurfaceMesh input = withoutInputRecords(*bunny);
  const BoundingBox box = input.bounds();
  const double top = box.min.y() + 0.7 * (box.max.y() - box.min.y()), half = box.center().y();
  RefineOptions r;
  r.targetEdge = 0.004 * box.diagonal();
  r.region = regionOf(input, [&](const Vec3& c) { return c.y() > top; });
  const Change fine = expectLocalResult(input, r.region, refineSurface(input, r, test::quietProgress()), 30.0, 0.005);
  EXPECT_GT(fine.newFaces.size(), 5 * countOf(r.region));

  CoarsenOptions d;
  d.region = regionOf(input, [&](const Vec3& c) { return c.y() > half; });
  d.targetFaces = input.n_faces() - countOf(d.region) * 2 / 3;
  d.maxError = 0.005 * box.diagonal();
  const SurfaceMesh coarse = coarsenSurface(input, d, test::quietProgress());
  const Change c = expectLocalResult(input, d.region, coarse, 20.0, 0.005);
  EXPECT_LT(c.newFaces.size(), countOf(d.region) * 4 / 10);
}
