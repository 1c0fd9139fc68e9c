// Face selections: combining picks, growing, shrinking, inverting, and the quality report's
// element lookup that the histogram uses to highlight elements, and its word on the boundary.
#include "StudioTestSupport.h"

#include "quality/QualityReport.h"
#include "selection/FaceSelectionOps.h"
#include "support/TestMeshes.h"

using namespace bimesh;
using namespace bimesh::studio;

class SelectionTest : public QObject {
  Q_OBJECT
private slots:
  void growShrinkInvert() {
    const SurfaceMesh mesh = buildSurfaceMesh(bimesh::test::icosphere(2));
    const std::size_t n = mesh.n_faces();
    FaceSelection one = combineSelection(mesh, {}, {0}, SelectMode::Replace);
    QCOMPARE(one.faces.size(), std::size_t(1));
    const FaceSelection grown = growSelection(mesh, one);
    QVERIFY(grown.faces.size() > 10 && grown.faces.size() < 20);  // the faces around its 3 vertices
    const FaceSelection back = shrinkSelection(mesh, grown);
    QCOMPARE(back.faces, one.faces);
    const FaceSelection inv = invertSelection(mesh, grown);
    QCOMPARE(inv.faces.size() + grown.faces.size(), n);
    FaceSelection added = combineSelection(mesh, one, {5, 5, 7, -1, 100000}, SelectMode::Add);
    QCOMPARE(added.faces, (std::vector<std::int32_t>{0, 5, 7}));
    FaceSelection removed = combineSelection(mesh, added, {5}, SelectMode::Remove);
    QCOMPARE(removed.faces, (std::vector<std::int32_t>{0, 7}));
  }

  void qualityReportFindsElementsOfABin() {
    ProgressSink sink;
    auto mesh = std::make_shared<SurfaceMesh>(buildSurfaceMesh(bimesh::test::cubeSurface()));
    auto report = computeQuality(Data(std::shared_ptr<const SurfaceMesh>(mesh)), Progress(sink));
    QVERIFY(report);
    QCOMPARE(report->elementCount(), std::size_t(12));
    QCOMPARE(report->min, 45.0);
    QCOMPARE(report->max, 90.0);
    QCOMPARE(report->histogram.total(), std::int64_t(36));
    QCOMPARE(elementsWithAngleIn(*report, 89, 90).size(), std::size_t(0));
    QCOMPARE(elementsWithAngleIn(*report, 90, 91).size(), std::size_t(12));
    QCOMPARE(elementsWithAngleIn(*report, 44.5, 45.5).size(), std::size_t(12));

    auto tets = std::make_shared<TetMesh>(bimesh::test::cubeTets(2));
    auto tq = computeQuality(Data(std::shared_ptr<const TetMesh>(tets)), Progress(sink));
    QCOMPARE(tq->elementCount(), tets->tets.size());
    QCOMPARE(tq->anglesPerElement, 6);
    QVERIFY(std::abs(tq->min - 45.0) < 1e-9);
    QVERIFY(std::abs(tq->max - 90.0) < 1e-9);
    QVERIFY(!tq->facts.empty());
  }

  void qualityReportSaysWhetherTheBoundaryIsWatertight() {
    auto boundaryOf = [](const TetMesh& mesh) {
      ProgressSink sink;
      auto report = computeQuality(Data(std::make_shared<const TetMesh>(mesh)), Progress(sink));
      for (const auto& [label, value] : report->facts)
        if (label == QLatin1String("Boundary")) return value;
      return QString();
    };
    const TetMesh cube = bimesh::test::cubeTets(2);
    QCOMPARE(boundaryOf(cube), QStringLiteral("closed, manifold, 1 part(s)"));
    // Two of its eight cells, diagonally across: they touch along one edge only.
    TetMesh pinched = cube;
    pinched.tets.clear();
    for (const Tet& t : cube.tets) {
      Vec3 c = Vec3::Zero();
      for (std::int32_t v : t) c += cube.points[std::size_t(v)] / 4;
      if (c.z() < 1 && ((c.x() < 1 && c.y() < 1) || (c.x() > 1 && c.y() > 1))) pinched.tets.push_back(t);
    }
    QCOMPARE(pinched.tets.size(), std::size_t(12));
    QCOMPARE(boundaryOf(pinched), QStringLiteral("NOT watertight: 1 non-manifold edge(s), 1 part(s)"));
  }
};

BIMESH_STUDIO_TEST(SelectionTest, "selection");
#include "SelectionTest.moc"
