// The OpenMesh operations compiled in core (mesh/MeshOperations.h) must answer as the library's.
#include "../support/TestMeshes.h"

#include "mesh/MeshOperations.h"

#include <gtest/gtest.h>

#include <vector>

using namespace bimesh;

namespace {

// Connectivity and positions, element by element.
std::vector<double> snapshot(const SurfaceMesh& m) {
  std::vector<double> s{double(m.n_vertices()), double(m.n_edges()), double(m.n_faces())};
  for (auto f : m.faces())
    for (auto v : m.fv_range(f)) s.push_back(v.idx());
  for (auto h : m.halfedges()) s.push_back(m.next_halfedge_handle(h).idx());
  for (auto v : m.vertices()) {
    const auto p = m.point(v);
    s.insert(s.end(), {p[0], p[1], p[2]});
  }
  return s;
}

}  // namespace

TEST(MeshOperations, FlipAllowedAnswersAsOpenMeshOnEveryEdge) {
  // A tetrahedron (every flip would make an edge that is there), a sphere, and the sphere with a
  // hole (border edges) after flips that join far corners.
  SurfaceMesh tetrahedron = buildSurfaceMesh({{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)},
                                              {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}});
  SurfaceMesh sphere = buildSurfaceMesh(test::icosphere(2));
  SurfaceMesh holed = sphere;
  for (int f = 0; f < 8; ++f) holed.delete_face(SurfaceMesh::FaceHandle(f), false);
  holed.garbage_collection();
  std::size_t flipped = 0;
  for (auto e : holed.edges())
    if (e.idx() % 5 == 0 && holed.is_flip_ok(e)) {
      holed.flip(e);
      ++flipped;
    }
  ASSERT_GT(flipped, 50u);
  std::size_t refused = 0, border = 0;
  for (SurfaceMesh* m : {&tetrahedron, &sphere, &holed})
    for (auto e : m->edges()) {
      EXPECT_EQ(flipAllowed(*m, e), m->is_flip_ok(e)) << "edge " << e.idx();
      refused += !m->is_flip_ok(e);
      border += m->is_boundary(e);
    }
  EXPECT_GE(refused, 6u + border);  // the tetrahedron's six, the border edges and more
  EXPECT_GT(border, 0u);
}

TEST(MeshOperations, CollectGarbageLeavesTheMeshOpenMeshLeaves) {
  const SurfaceMesh sphere = buildSurfaceMesh(test::icosphere(3));
  SurfaceMesh ours = sphere, theirs = sphere;
  for (SurfaceMesh* m : {&ours, &theirs}) {
    int k = 0;
    for (auto v : m->vertices())
      if (++k % 7 == 0) m->delete_vertex(v, false);
  }
  collectGarbage(ours);
  theirs.garbage_collection();
  EXPECT_LT(ours.n_faces(), sphere.n_faces());
  EXPECT_EQ(snapshot(ours), snapshot(theirs));
  // Nothing deleted: nothing changes.
  SurfaceMesh untouched = sphere;
  collectGarbage(untouched);
  EXPECT_EQ(snapshot(untouched), snapshot(sphere));
}
