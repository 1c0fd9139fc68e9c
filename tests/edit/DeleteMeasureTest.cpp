// surface.delete_faces (selections and rules), face lists as files and parameters, and the
// numbers of mesh.measure.

#include "EditTestSupport.h"

#include <bimesh/core/Error.h>
#include <bimesh/edit/DeleteFaces.h>
#include <bimesh/edit/FaceList.h>
#include <bimesh/edit/Measure.h>
#include <bimesh/edit/SurfaceEditing.h>

using namespace bimesh;

namespace {

// The cube plus a small tetrahedron apart from it.
TriangleArrays cubeAndTet() {
  TriangleArrays a = test::cubeSurface();
  const std::int32_t o = std::int32_t(a.points.size());
  a.points.insert(a.points.end(), {{3, 0, 0}, {3.1, 0, 0}, {3, 0.1, 0}, {3, 0, 0.1}});
  a.triangles.insert(a.triangles.end(), {{o, o + 2, o + 1}, {o, o + 1, o + 3}, {o + 1, o + 2, o + 3}, {o, o + 3, o + 2}});
  return a;
}

}  // namespace

TEST(DeleteFaces, SelectionOpensAHole) {
  const SurfaceMesh cube = buildSurfaceMesh(test::cubeSurface());
  FaceDeletionRules rules;
  rules.selected = faceMask(cube, {0, 1}, "test");
  FaceDeletionReport rep;
  const SurfaceMesh m = deleteFaces(cube, rules, &rep);
  EXPECT_EQ(rep.selected, 2u);
  EXPECT_EQ(rep.deletedFaces, 2u);
  EXPECT_EQ(rep.removedVertices, 0u);
  const SurfaceQuality q = test::expectValid(m, false);
  EXPECT_EQ(q.triangles, 10u);
  const auto loops = boundaryLoops(m);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 4u);
}

TEST(DeleteFaces, RulesByFacingBoxAndPartSize) {
  const SurfaceMesh mesh = buildSurfaceMesh(cubeAndTet());
  {
    FaceDeletionRules rules;
    rules.facing = FaceDeletionRules::Facing::Towards;
    rules.direction = Vec3(0, 0, 1);
    rules.angle = 10;
    FaceDeletionReport rep;
    const SurfaceMesh m = deleteFaces(mesh, rules, &rep);
    EXPECT_EQ(rep.facing, 2u) << "the cube's top (the tetrahedron's slanted face is 55° off)";
    EXPECT_EQ(m.n_faces(), 14u);
  }
  {
    FaceDeletionRules rules;
    rules.keepBox = BoundingBox{Vec3(-1, -1, -1), Vec3(2, 2, 0.9)};
    FaceDeletionReport rep;
    deleteFaces(mesh, rules, &rep);
    EXPECT_EQ(rep.outsideBox, 2u + 4u) << "the cube's top and the whole tetrahedron (x = 3)";
  }
  {
    FaceDeletionRules rules;
    rules.minPartFaces = 5;
    FaceDeletionReport rep;
    const SurfaceMesh m = deleteFaces(mesh, rules, &rep);
    EXPECT_EQ(rep.smallParts, 1u);
    EXPECT_EQ(rep.smallPartFaces, 4u);
    EXPECT_EQ(rep.removedVertices, 4u);
    const SurfaceQuality q = test::expectValid(m, true);
    EXPECT_NEAR(q.volume, 1.0, 1e-12);
  }
  {
    FaceDeletionRules rules;
    rules.minPartArea = 0.01;  // of the total area: the tetrahedron has about 0.4 %
    FaceDeletionReport rep;
    deleteFaces(mesh, rules, &rep);
    EXPECT_EQ(rep.smallPartFaces, 4u);
  }
}

TEST(DeleteFaces, FacesMeetingOnlyAtAVertexGetTheirOwn) {
  // An octahedron around the origin: deleting the four faces on one side of a vertex's fan
  // except two opposite ones leaves those two touching at the vertex only.
  TriangleArrays a;
  a.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  a.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  const SurfaceMesh mesh = buildSurfaceMesh(a);
  FaceDeletionRules rules;
  rules.selected = faceMask(mesh, {1, 3, 4, 5, 6, 7}, "test");  // keeps {0,2,4} and {1,3,4}
  FaceDeletionReport rep;
  const SurfaceMesh m = deleteFaces(mesh, rules, &rep);
  EXPECT_EQ(rep.splitVertices, 1u);
  EXPECT_EQ(rep.removedVertices, 1u);  // vertex 5
  const SurfaceQuality q = test::expectValid(m, false);
  EXPECT_EQ(q.triangles, 2u);
  EXPECT_EQ(m.n_vertices(), 6u);
}

TEST(FaceList, NumbersRangesJsonAndErrors) {
  EXPECT_EQ(parseFaceList("3 4, 10-12 # a comment 99\n7", "t"), (std::vector<std::int32_t>{3, 4, 10, 11, 12, 7}));
  EXPECT_EQ(parseFaceList("[5, 1]", "t"), (std::vector<std::int32_t>{5, 1}));
  EXPECT_EQ(parseFaceList("{\"faces\": [2]}", "t"), (std::vector<std::int32_t>{2}));
  EXPECT_TRUE(parseFaceList("  ", "t").empty());
  EXPECT_THROW(parseFaceList("3 x", "t"), InputError);
  EXPECT_THROW(parseFaceList("9-3", "t"), InputError);
  EXPECT_THROW(parseFaceList("[1.5]", "t"), InputError);
  EXPECT_THROW(parseFaceList("{\"ids\": [1]}", "t"), InputError);
  try {
    faceMask(buildSurfaceMesh(test::cubeSurface()), {12}, "sel.txt");
    ADD_FAILURE() << "face 12 of 12 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sel.txt"), std::string::npos) << e.what();
  }
  const auto dir = test::scratchDir("face-list");
  test::writeText(dir / "sel.txt", "# picked\n0-2\n");
  EXPECT_EQ(readFaceList(dir / "sel.txt"), (std::vector<std::int32_t>{0, 1, 2}));
  EXPECT_THROW(readFaceList(dir / "missing.txt"), InputError);
}

TEST(Measure, CubeWithAMissingFaceAndATetrahedron) {
  TriangleArrays a = cubeAndTet();
  a.triangles.erase(a.triangles.begin(), a.triangles.begin() + 2);
  Metrics m;
  measureSurface(buildSurfaceMesh(a), m, 5);
  EXPECT_EQ(m.number("parts.count"), 2);
  EXPECT_EQ(m.number("parts.listed"), 2);
  EXPECT_EQ(m.number("parts.0.faces"), 10);
  EXPECT_NEAR(m.number("parts.0.area"), 5.0, 1e-12);
  EXPECT_EQ(m.number("parts.0.closed"), 0);
  EXPECT_EQ(m.number("parts.1.faces"), 4);
  EXPECT_EQ(m.number("parts.1.closed"), 1);
  EXPECT_EQ(m.number("parts.1.genus"), 0);
  EXPECT_NEAR(m.number("parts.1.volume"), 0.1 * 0.1 * 0.1 / 6, 1e-15);
  EXPECT_EQ(m.number("border.loops"), 1);
  EXPECT_EQ(m.number("border.edges"), 4);
  EXPECT_EQ(m.number("border.largest_loop_edges"), 4);
  EXPECT_NEAR(m.number("border.length"), 4.0, 1e-12);
  EXPECT_NEAR(m.number("bounds.diagonal"), std::sqrt(3.1 * 3.1 + 1 + 1), 1e-12);
  EXPECT_EQ(m.number("surface.triangles"), 14);
  ASSERT_NE(m.find("bounds.min"), nullptr);
  EXPECT_EQ(std::get<std::vector<double>>(*m.find("bounds.max")), (std::vector<double>{3.1, 1, 1}));
}

TEST(Measure, ALoopThroughAPinchVertexCountsItsEdges) {
  // Two triangles of a fan meeting only at its centre: one border loop of six edges that passes
  // the centre twice (five vertices).
  TriangleArrays a;
  a.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  a.triangles = {{0, 1, 2}, {0, 3, 4}};
  Metrics m;
  measureSurface(buildSurfaceMesh(a), m);
  EXPECT_EQ(m.number("border.loops"), 1);
  EXPECT_EQ(m.number("border.edges"), 6);
  EXPECT_EQ(m.number("border.largest_loop_edges"), 6);
  EXPECT_EQ(m.number("surface.vertices"), 5) << "the centre is one vertex of the file";
  // And beside it a square hole of four edges: the largest is still the pinched one.
  TriangleArrays b = test::cubeSurface();
  b.triangles.erase(b.triangles.begin(), b.triangles.begin() + 2);
  const std::int32_t o = std::int32_t(b.points.size());
  for (const Vec3& p : a.points) b.points.push_back(p + Vec3(5, 0, 0));
  for (const Triangle& t : a.triangles) b.triangles.push_back({t[0] + o, t[1] + o, t[2] + o});
  Metrics both;
  measureSurface(buildSurfaceMesh(b), both);
  EXPECT_EQ(both.number("border.loops"), 2);
  EXPECT_EQ(both.number("border.edges"), 10);
  EXPECT_EQ(both.number("border.largest_loop_edges"), 6);
}

TEST(Measure, TorusGenusAndVolume) {
  Metrics m;
  measureSurface(buildSurfaceMesh(test::torus(3, 1, 64, 32)), m);
  EXPECT_EQ(m.number("parts.count"), 1);
  EXPECT_EQ(m.number("parts.0.genus"), 1);
  EXPECT_EQ(m.number("border.loops"), 0);
  EXPECT_NEAR(m.number("parts.0.volume"), 2 * M_PI * M_PI * 3, 0.02 * 2 * M_PI * M_PI * 3);
}
