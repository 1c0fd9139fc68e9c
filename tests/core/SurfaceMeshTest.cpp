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
