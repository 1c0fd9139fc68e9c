#include "../support/TestMeshes.h"

#include <bimesh/quality/Quality.h>

#include <OpenMesh/Tools/Utils/MeshCheckerT.hh>
#include <gtest/gtest.h>

#include <set>

using namespace bimesh;

TEST(SurfaceMesh, BuildsAClosedManifoldWithoutCopies) {
  SurfaceBuildReport rep;
  SurfaceMesh m = buildSurfaceMesh(test::icosphere(2), &rep);
  EXPECT_EQ(m.n_faces(), 320u);
  EXPECT_EQ(m.n_vertices(), 162u);
  EXPECT_EQ(rep.duplicatedVertices, 0u);
  EXPECT_EQ(rep.flippedFaces, 0u);
  for (auto h : m.halfedges()) EXPECT_FALSE(m.is_boundary(h));
}

TEST(SurfaceMesh, InconsistentOrientationIsFixedInsideAndKeptForTheFile) {
  TriangleArrays a = test::icosphere(1);
  for (std::size_t f = 0; f < a.triangles.size(); f += 4) std::swap(a.triangles[f][1], a.triangles[f][2]);
  SurfaceBuildReport rep;
  SurfaceMesh m = buildSurfaceMesh(a, &rep);
  EXPECT_EQ(rep.flippedFaces, 20u);  // the minority was turned
  EXPECT_EQ(rep.duplicatedVertices, 0u);
  const TriangleArrays stored = toArrays(m, false);
  SurfaceQuality inside = analyzeSurface(stored.points, stored.triangles);
  EXPECT_TRUE(inside.consistentlyOriented);
  EXPECT_TRUE(inside.closed);
  const TriangleArrays asRead = toArrays(m, true);
  EXPECT_EQ(asRead.triangles, a.triangles) << "the file's triangles come back unchanged";
}

TEST(SurfaceMesh, NonManifoldFacesAreKeptWithVertexCopiesAndWeldedBack) {
  TriangleArrays a = test::cubeSurface();
  a.points.push_back(Vec3(0.5, -1, 0));
  a.triangles.push_back({0, 1, 8});  // a fin: edge 0-1 gets three faces
  a.triangles.push_back({0, 2, 3});  // a repeated face
  SurfaceBuildReport rep;
  SurfaceMesh m = buildSurfaceMesh(a, &rep);
  EXPECT_EQ(m.n_faces(), 14u);
  EXPECT_GT(rep.duplicatedVertices, 0u);
  const TriangleArrays back = toArrays(m, true);
  EXPECT_EQ(back.points.size(), 9u);
  SurfaceQuality q = analyzeSurface(back.points, back.triangles);
  SurfaceQuality direct = analyzeSurface(a.points, a.triangles);
  EXPECT_EQ(q.nonManifoldEdges, direct.nonManifoldEdges);
  EXPECT_EQ(q.euler, direct.euler);
  EXPECT_EQ(q.triangles, 14u);
}

TEST(SurfaceMesh, DegenerateIndexTriplesAreDroppedAndCounted) {
  TriangleArrays a = test::cubeSurface();
  a.triangles.push_back({1, 1, 2});
  SurfaceBuildReport rep;
  SurfaceMesh m = buildSurfaceMesh(a, &rep);
  EXPECT_EQ(rep.droppedDegenerate, 1u);
  EXPECT_EQ(m.n_faces(), 12u);
}

TEST(SurfaceMesh, OutOfRangeIndicesThrow) {
  TriangleArrays a = test::cubeSurface();
  a.triangles.push_back({1, 2, 99});
  EXPECT_THROW(buildSurfaceMesh(a), InputError);
}

namespace {

// The same triangles added face by face through OpenMesh's add_face: the reference connectivity.
SurfaceMesh addedFaceByFace(const TriangleArrays& a) {
  SurfaceMesh m;
  for (const Vec3& p : a.points) m.add_vertex(SurfaceMesh::toPoint(p));
  for (const Triangle& t : a.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    EXPECT_TRUE(m.add_face(m.vertex_handle(t[0]), m.vertex_handle(t[1]), m.vertex_handle(t[2])).is_valid());
  }
  return m;
}

void expectSameConnectivity(const SurfaceMesh& built, const SurfaceMesh& reference) {
  EXPECT_TRUE(OpenMesh::Utils::MeshCheckerT<SurfaceMesh>(const_cast<SurfaceMesh&>(built)).check());
  ASSERT_EQ(built.n_vertices(), reference.n_vertices());
  ASSERT_EQ(built.n_faces(), reference.n_faces());
  ASSERT_EQ(built.n_edges(), reference.n_edges());
  for (auto f : reference.faces()) {
    std::vector<int> want, got;
    for (auto v : reference.fv_range(f)) want.push_back(v.idx());
    for (auto v : built.fv_range(built.face_handle(f.idx()))) got.push_back(v.idx());
    EXPECT_EQ(got, want) << "face " << f.idx();
  }
  for (auto v : reference.vertices()) {
    const auto w = built.vertex_handle(v.idx());
    EXPECT_EQ(built.is_boundary(w), reference.is_boundary(v)) << "vertex " << v.idx();
    EXPECT_EQ(built.is_isolated(w), reference.is_isolated(v)) << "vertex " << v.idx();
    std::set<int> want, got;
    for (auto u : reference.vv_range(v)) want.insert(u.idx());
    for (auto u : built.vv_range(w)) got.insert(u.idx());
    EXPECT_EQ(got, want) << "neighbours of vertex " << v.idx();
  }
  std::size_t borderWant = 0, borderGot = 0;
  for (auto h : reference.halfedges()) borderWant += reference.is_boundary(h);
  for (auto h : built.halfedges()) borderGot += built.is_boundary(h);
  EXPECT_EQ(borderGot, borderWant);
}

}  // namespace

TEST(SurfaceMesh, DirectBuildLinksLikeAddFaceOnClosedOpenAndPartedSurfaces) {
  // A torus; the torus with two holes punched (borders); and an icosphere beside it with an
  // unused vertex and a repeated-index triple (separate parts, isolated vertex, dropped face).
  const TriangleArrays torus = test::torus(3, 1, 24, 12);
  TriangleArrays holed = torus;
  holed.triangles.erase(holed.triangles.begin() + 100, holed.triangles.begin() + 104);
  holed.triangles.erase(holed.triangles.begin() + 7);
  TriangleArrays parts = holed;
  const TriangleArrays sphere = test::icosphere(1);
  const std::int32_t offset = std::int32_t(parts.points.size());
  parts.points.push_back(Vec3(9, 9, 9));
  for (const Vec3& p : sphere.points) parts.points.push_back(p + Vec3(10, 0, 0));
  for (Triangle t : sphere.triangles) parts.triangles.push_back({t[0] + offset + 1, t[1] + offset + 1, t[2] + offset + 1});
  parts.triangles.push_back({2, 2, 3});
  for (const TriangleArrays* a : std::array<const TriangleArrays*, 3>{&torus, &holed, &parts}) {
    SurfaceBuildReport rep;
    const SurfaceMesh built = buildSurfaceMesh(*a, &rep);
    EXPECT_EQ(rep.duplicatedVertices, 0u);
    expectSameConnectivity(built, addedFaceByFace(*a));
  }
  SurfaceBuildReport rep;
  buildSurfaceMesh(parts, &rep);
  EXPECT_EQ(rep.unreferencedVertices, 1u);
  EXPECT_EQ(rep.droppedDegenerate, 1u);
}

TEST(SurfaceMesh, VerticesWhereFansMeetAreCopied) {
  // Two tetrahedra surfaces touching at one vertex: a manifold at every edge, not at the vertex.
  TriangleArrays a;
  a.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, -1)};
  a.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 4, 5}, {0, 6, 4}, {0, 5, 6}, {4, 6, 5}};
  SurfaceBuildReport rep;
  const SurfaceMesh m = buildSurfaceMesh(a, &rep);
  EXPECT_GT(rep.duplicatedVertices, 0u);  // the face-by-face path: the direct one refuses
  EXPECT_EQ(m.n_faces(), 8u);
  EXPECT_TRUE(OpenMesh::Utils::MeshCheckerT<SurfaceMesh>(const_cast<SurfaceMesh&>(m)).check());
  EXPECT_EQ(toArrays(m, true).triangles, a.triangles);
}

TEST(SurfaceMesh, ClosedManifoldBuildIsTheGeneralBuildElementForElement) {
  // A torus and an icosphere beside it: two closed parts.
  TriangleArrays a = test::torus(3, 1, 24, 12);
  const TriangleArrays sphere = test::icosphere(2);
  const std::int32_t offset = std::int32_t(a.points.size());
  for (const Vec3& p : sphere.points) a.points.push_back(p + Vec3(10, 0, 0));
  for (Triangle t : sphere.triangles) a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const SurfaceMesh reference = buildSurfaceMesh(a);
  SurfaceMesh built;
  std::size_t parts = 0;
  ASSERT_TRUE(buildClosedManifold(a.triangles, a.points.size(), [&](std::size_t v) { return a.points[v]; }, built, &parts));
  EXPECT_EQ(parts, 2u);
  EXPECT_TRUE(OpenMesh::Utils::MeshCheckerT<SurfaceMesh>(built).check());
  ASSERT_EQ(built.n_vertices(), reference.n_vertices());
  ASSERT_EQ(built.n_edges(), reference.n_edges());
  ASSERT_EQ(built.n_faces(), reference.n_faces());
  for (auto v : reference.vertices()) {
    EXPECT_EQ(built.point(v), reference.point(v));
    EXPECT_EQ(built.halfedge_handle(v), reference.halfedge_handle(v));
  }
  for (auto h : reference.halfedges()) {
    EXPECT_EQ(built.to_vertex_handle(h), reference.to_vertex_handle(h));
    EXPECT_EQ(built.face_handle(h), reference.face_handle(h));
    EXPECT_EQ(built.next_halfedge_handle(h), reference.next_halfedge_handle(h));
    EXPECT_EQ(built.prev_halfedge_handle(h), reference.prev_halfedge_handle(h));
  }
  for (auto f : reference.faces()) EXPECT_EQ(built.halfedge_handle(f), reference.halfedge_handle(f));

  // Refused, with the mesh untouched: a border, a face twice, a face turned, an unused vertex,
  // and two spheres sharing one vertex (its faces are two fans).
  auto refused = [](const TriangleArrays& t) {
    SurfaceMesh m;
    const bool ok = buildClosedManifold(t.triangles, t.points.size(), [&](std::size_t v) { return t.points[v]; }, m);
    return !ok && m.n_vertices() == 0;
  };
  TriangleArrays holed = sphere, twice = sphere, turned = sphere, unused = sphere, pinched = sphere;
  holed.triangles.pop_back();
  twice.triangles.push_back(twice.triangles.front());
  std::swap(turned.triangles[5][1], turned.triangles[5][2]);
  unused.points.push_back(Vec3(5, 5, 5));
  // The copy's vertices after the shared one move down by one: no vertex is left unused.
  const std::int32_t shared = sphere.triangles[0][0], n = std::int32_t(sphere.points.size());
  for (std::int32_t v = 0; v < n; ++v)
    if (v != shared) pinched.points.push_back(sphere.points[v] + 2 * sphere.points[shared]);
  for (Triangle t : sphere.triangles) {
    for (auto& v : t) v = v == shared ? shared : v < shared ? v + n : v + n - 1;
    pinched.triangles.push_back(t);
  }
  for (const TriangleArrays* t : {&holed, &twice, &turned, &unused, &pinched}) EXPECT_TRUE(refused(*t));
}
