// Images and molecules through the main window, as a user meets them: open a small MRC map or PDB
// file, run the stage the panel offers with its Run button, then remesh the surface and fill it
// with tets the same way; look at every model in the quality and information docks; save the map,
// and export a pipeline that `bimesh pipeline` replays to the same tets. Offscreen (no drawing).
#include "StudioTestSupport.h"

#include "panel/ParamEditors.h"
#include "panel/StagePanel.h"
#include "quality/QualityDock.h"
#include "session/PipelineExport.h"
#include "support/TestMeshes.h"
#include "ui/MainWindow.h"
#include "ui/ModelsDock.h"

#include <bimesh/image/ImageVolume.h>
#include <bimesh/stage/Pipeline.h>

#include <QLabel>
#include <QLoggingCategory>
#include <QPushButton>
#include <QUndoStack>

using namespace bimesh;
using namespace bimesh::studio;

namespace {

ModelId openInWindow(Studio& studio, MainWindow& w, const QString& path) {
  ModelId id = 0;
  auto c = QObject::connect(&studio, &Studio::fileOpened, [&](ModelId m, const QString&) { id = m; });
  w.openPaths({path});
  (void)QTest::qWaitFor([&] { return id != 0; }, 30000);  // 0 on timeout, which the caller checks
  QObject::disconnect(c);
  return id;
}

// Clicks Run in the panel and waits; the result, 0 when nothing was committed.
ModelId clickRun(Studio& studio, MainWindow& w, QString* error) {
  bool done = false, committed = false;
  auto c = QObject::connect(&studio.runner(), &StageRunner::jobFinished, [&](StageJob* job, bool ok) {
    done = true;
    committed = ok;
    *error = QString::fromStdString(job->result().error);
  });
  QTest::mouseClick(w.stagePanel()->runButton(), Qt::LeftButton);
  (void)QTest::qWaitFor([&] { return done; }, 120000);
  QObject::disconnect(c);
  if (!done) *error = QStringLiteral("no result within 120 s");
  if (!committed) return 0;
  QTest::qWait(20);  // the models dock makes the result current on the next turn of the event loop
  return studio.document().models().back().id;
}

PipelineResult replay(Studio& studio, const QString& file) {
  const Pipeline p = parsePipeline(bimesh::test::readText(file.toStdString()), file.toStdString());
  ProgressSink sink;
  return runPipeline(p, studio.registry(), std::filesystem::path(file.toStdString()).parent_path(), sink);
}

}  // namespace

class InputsTest : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    // Qt3D's RHI renderer crashes without a display; the OpenGL one only warns (on every frame).
    if (!qEnvironmentVariableIsSet("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");
    QLoggingCategory::setFilterRules(QStringLiteral("Qt3D.Renderer.OpenGL.Backend.warning=false"));
  }

  void mapAndMoleculeToTets_data() {
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("firstStage");
    QTest::newRow("MRC map") << QStringLiteral("map") << QStringLiteral("image.isosurface");
    QTest::newRow("PDB file") << QStringLiteral("pdb") << QStringLiteral("molecule.surface");
  }

  void mapAndMoleculeToTets() {
    QFETCH(QString, kind);
    QFETCH(QString, firstStage);
    const auto dir = support::scratch("inputs_" + kind.toStdString());
    const QString file = kind == QLatin1String("map") ? support::writeBlobMap(dir) : support::writeTinyPdb(dir);
    Studio studio(Studio::Plugins::None);
    studio.plugins().loadFolder(BIMESH_PLUGIN_DIR);
    Document& doc = studio.document();
    MainWindow w(studio);
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));

    const ModelId input = openInWindow(studio, w, file);
    QVERIFY2(input, qPrintable(file));
    QCOMPARE(w.modelsDock()->currentModel(), input);
    QVERIFY(w.qualityDock()->bars().empty());  // no angles in an image or a molecule

    // The panel offers the stage that makes a surface of it; Run it as it stands.
    QCOMPARE(w.stagePanel()->stageId(), firstStage);
    if (kind == QLatin1String("pdb")) w.stagePanel()->editor(QStringLiteral("resolution"))->setValue(0.7);  // Å: quick
    QString error;
    const ModelId surface = clickRun(studio, w, &error);
    QVERIFY2(surface, qPrintable(error));
    QCOMPARE(doc.model(surface)->data.kind(), DataKind::Surface);
    QCOMPARE(doc.model(surface)->source, input);
    QVERIFY(!doc.model(input)->visible || kind == QLatin1String("map"));  // the atoms give way to their surface
    QCOMPARE(w.modelsDock()->currentModel(), surface);
    QVERIFY(QTest::qWaitFor([&] { return !w.qualityDock()->bars().empty(); }, 30000));  // measured in the background
    const auto surfaceMesh = doc.model(surface)->data.get<SurfaceMesh>();
    QVERIFY(surfaceMesh->n_faces() > 100);

    // Then remesh and fill with tets, each offered in turn.
    QCOMPARE(w.stagePanel()->stageId(), QStringLiteral("surface.remesh"));
    w.stagePanel()->editor(QStringLiteral("resolution"))->setValue(std::int64_t(24));
    const ModelId remeshed = clickRun(studio, w, &error);
    QVERIFY2(remeshed, qPrintable(error));
    QCOMPARE(w.stagePanel()->stageId(), QStringLiteral("tet.generate"));
    w.stagePanel()->editor(QStringLiteral("max_depth"))->setValue(std::int64_t(4));
    const ModelId tets = clickRun(studio, w, &error);
    QVERIFY2(tets, qPrintable(error));
    QCOMPARE(doc.model(tets)->data.kind(), DataKind::TetMesh);
    QVERIFY(doc.model(tets)->data.get<TetMesh>()->tets.size() > 100);
    QVERIFY(QTest::qWaitFor([&] { return !w.qualityDock()->bars().empty(); }, 30000));  // measured in the background

    // Back on the input: its docks show it without angles, and nothing breaks.
    w.modelsDock()->setCurrentModel(input);
    QVERIFY(w.qualityDock()->bars().empty());
    QCOMPARE(w.stagePanel()->stageId(), firstStage);  // no stage was picked: the panel follows the model

    // A map saves as a map again.
    if (kind == QLatin1String("map")) {
      const QString saved = QString::fromStdString((dir / "saved.mrc").string());
      bool done = false;
      auto c = connect(&studio, &Studio::saved, this, [&] { done = true; });
      studio.saveModel(input, saved);
      QVERIFY(QTest::qWaitFor([&] { return done; }, 10000));
      disconnect(c);
      const ReadResult back = readFile(saved.toStdString());
      const auto image = back.data.get<ImageVolume>();
      QVERIFY(image);
      QCOMPARE(image->dims, doc.model(input)->data.get<ImageVolume>()->dims);
    }

    // The exported pipeline starts from the map or PDB file and replays to the same tets.
    const QString steps = QString::fromStdString((dir / "steps.json").string());
    PipelineOptions options;
    options.registry = &studio.registry();
    writePipeline(planPipeline(doc, {{tets, QStringLiteral("replayed.vtu")}}, steps, options), steps);
    const std::string json = bimesh::test::readText(steps.toStdString());
    QVERIFY2(json.find(firstStage.toStdString()) != std::string::npos, json.c_str());
    writeFile(dir / "gui.vtu", doc.model(tets)->data);
    const PipelineResult result = replay(studio, steps);
    QVERIFY2(result.ok(), result.error.c_str());
    QVERIFY(bimesh::test::readText(dir / "gui.vtu") == bimesh::test::readText(dir / "replayed.vtu"));
    doc.undoStack()->setClean();
  }
};

BIMESH_STUDIO_TEST(InputsTest, "inputs");
#include "InputsTest.moc"
