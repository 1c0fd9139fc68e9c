// "Export pipeline" writes the STEPS.json that the core's runPipeline (what `bimesh pipeline`
// runs) replays to exactly the data the GUI made: the same bytes in the saved files.
#include "StudioTestSupport.h"

#include <QUndoStack>

#include "document/Transform.h"
#include "selection/SelectionController.h"
#include "session/PipelineExport.h"
#include "support/TestMeshes.h"
#include "support/ToyStages.h"

using namespace bimesh;
using namespace bimesh::studio;

namespace {

PipelineResult replay(const Studio& studio, const QString& file) {
  const Pipeline p = parsePipeline(bimesh::test::readText(file.toStdString()), file.toStdString());
  ProgressSink sink;
  return runPipeline(p, const_cast<Studio&>(studio).registry(), std::filesystem::path(file.toStdString()).parent_path(), sink);
}

void expectSameFiles(const std::filesystem::path& a, const std::filesystem::path& b) {
  const std::string x = bimesh::test::readText(a), y = bimesh::test::readText(b);
  QVERIFY(!x.empty());
  QVERIFY2(x == y, qPrintable(QStringLiteral("%1 and %2 differ").arg(QString::fromStdString(a.string()), QString::fromStdString(b.string()))));
}

}  // namespace

class PipelineTest : public QObject {
  Q_OBJECT
private slots:
  void replayGivesIdenticalSurfaces() {
    const auto dir = support::scratch("pipeline_surface");
    Studio studio(Studio::Plugins::None);
    studio.plugins().loadFolder(BIMESH_PLUGIN_DIR);
    studio.registry().add(std::make_shared<bimesh::test::ScaleStage>());
    Document& doc = studio.document();
    const ModelId src = support::openAndWait(studio, support::writeSphere(dir / "in"));
    // A relative length and a factor that is not a short decimal: both must replay exactly.
    auto r1 = support::runAndWait(studio, {"toy.scale", {{"surface", src}}, {{"factor", 1.0 / 3.0}, {"offset", std::string("2.5%")}}, false});
    QVERIFY2(r1.committed, qPrintable(QString::fromStdString(r1.result.error)));
    const ModelId scaled = doc.children(src).at(0);
    auto r2 = support::runAndWait(studio, {"mesh.convert", {{"mesh", scaled}}, {}, false});
    QVERIFY(r2.committed);
    const ModelId converted = doc.children(scaled).at(0);
    // Something undone must not be part of the pipeline.
    auto r3 = support::runAndWait(studio, {"toy.scale", {{"surface", converted}}, {{"factor", 5.0}}, false});
    QVERIFY(r3.committed);
    doc.undoStack()->undo();

    const QString steps = QString::fromStdString((dir / "out" / "steps.json").string());
    std::filesystem::create_directories(dir / "out");
    const PipelinePlan plan = planPipeline(doc, {{converted, QStringLiteral("replayed.off")}}, steps);
    writePipeline(plan, steps);
    const std::string json = bimesh::test::readText(steps.toStdString());
    QVERIFY(json.find("\"2.5%\"") != std::string::npos);
    QVERIFY(json.find("5.0") == std::string::npos);
    QCOMPARE(plan.pipeline.steps.size(), std::size_t(4));  // load, scale, convert, save

    writeFile(dir / "out" / "gui.off", doc.model(converted)->data);
    const PipelineResult result = replay(studio, steps);
    QVERIFY2(result.ok(), result.error.c_str());
    expectSameFiles(dir / "out" / "gui.off", dir / "out" / "replayed.off");
  }

  void replayGivesIdenticalTetSurfaces() {
    const auto dir = support::scratch("pipeline_tets");
    Studio studio(Studio::Plugins::None);
    studio.plugins().loadFolder(BIMESH_PLUGIN_DIR);
    Document& doc = studio.document();
    const ModelId src = support::openAndWait(studio, support::writeCubeTets(dir, "cube.vtu", 4));
    auto r = support::runAndWait(studio, {"mesh.convert", {{"mesh", src}}, {{"extract", std::string("surface")}, {"marker", std::int64_t(1)}}, false});
    QVERIFY2(r.committed, qPrintable(QString::fromStdString(r.result.error)));
    const ModelId surface = doc.children(src).at(0);
    const QString steps = QString::fromStdString((dir / "steps.json").string());
    writePipeline(planPipeline(doc, {{surface, QStringLiteral("replayed.vtp")}, {src, QStringLiteral("tets.vtu")}}, steps), steps);
    writeFile(dir / "gui.vtp", doc.model(surface)->data);
    writeFile(dir / "gui.vtu", doc.model(src)->data);
    const PipelineResult result = replay(studio, steps);
    QVERIFY2(result.ok(), result.error.c_str());
    expectSameFiles(dir / "gui.vtp", dir / "replayed.vtp");
    expectSameFiles(dir / "gui.vtu", dir / "tets.vtu");
  }

  void editsAreWrittenAndLoaded() {
    const auto dir = support::scratch("pipeline_edit");
    Studio studio(Studio::Plugins::None);
    studio.registry().add(std::make_shared<bimesh::test::ScaleStage>());
    Document& doc = studio.document();
    const ModelId src = support::openAndWait(studio, support::writeSphere(dir));
    const Data moved = transformData(doc.model(src)->data, makeTransform({0.1, 0.2, 0.3}, {10, 20, 30}, {1, 2, 1}, {0, 0, 0}));
    doc.replaceData(src, moved, doc.provenance().addEdit(QStringLiteral("Transform"), moved, QStringLiteral("sphere_moved")), QStringLiteral("Transform"));
    auto r = support::runAndWait(studio, {"toy.scale", {{"surface", src}}, {{"factor", 0.7}}, false});
    QVERIFY(r.committed);
    const ModelId out = doc.children(src).at(0);
    const QString steps = QString::fromStdString((dir / "steps.json").string());
    const PipelinePlan plan = planPipeline(doc, {{out, QStringLiteral("replayed.off")}}, steps);
    QCOMPARE(plan.dataFiles.size(), std::size_t(1));
    QVERIFY(!plan.notes.isEmpty());
    writePipeline(plan, steps);
    QVERIFY(std::filesystem::exists(dir / "steps.data" / "sphere_moved.off"));
    writeFile(dir / "gui.off", doc.model(out)->data);
    const PipelineResult result = replay(studio, steps);
    QVERIFY2(result.ok(), result.error.c_str());
    expectSameFiles(dir / "gui.off", dir / "replayed.off");
  }

  void selectionsBecomeTheFacesParameter() {
    const auto dir = support::scratch("pipeline_selection");
    Studio studio(Studio::Plugins::None);
    studio.registry().add(std::make_shared<support::KeepFacesStage>());
    Document& doc = studio.document();
    const ModelId src = support::openAndWait(studio, support::writeSphere(dir));
    SelectionController selection(doc);
    selection.apply(src, {0, 1, 2, 3, 10, 11, 12, 40}, SelectMode::Replace);
    const ModelId sel = selection.selectionModelOf(src);
    QVERIFY(sel);
    auto r = support::runAndWait(studio, {"test.keep_faces", {{"surface", src}, {"selection", sel}}, {{"faces", std::string("100-102")}}, false});
    QVERIFY2(r.committed, qPrintable(QString::fromStdString(r.result.error)));
    ModelId out = 0;
    for (ModelId c : doc.children(src))
      if (doc.model(c)->data.kind() == DataKind::Surface) out = c;
    QCOMPARE(doc.model(out)->data.get<SurfaceMesh>()->n_faces(), std::size_t(11));

    const QString steps = QString::fromStdString((dir / "steps.json").string());
    PipelineOptions options;
    options.registry = &studio.registry();
    const PipelinePlan plan = planPipeline(doc, {{out, QStringLiteral("replayed.off")}}, steps, options);
    writePipeline(plan, steps);
    const std::string json = bimesh::test::readText(steps.toStdString());
    QVERIFY2(json.find("\"100-102 0-3 10-12 40\"") != std::string::npos, json.c_str());
    writeFile(dir / "gui.off", doc.model(out)->data);
    const PipelineResult result = replay(studio, steps);
    QVERIFY2(result.ok(), result.error.c_str());
    expectSameFiles(dir / "gui.off", dir / "replayed.off");
    // Sorted, duplicates dropped, runs as ranges.
    QCOMPARE(faceListText({5, 3, 4, 9, 9, 1}), std::string("1 3-5 9"));
  }

  void selectionsWithoutAFacesParameterAreRefused() {
    const auto dir = support::scratch("pipeline_selection_refused");
    Studio studio(Studio::Plugins::None);
    auto stage = std::make_shared<support::KeepFacesStage>();
    studio.registry().add(stage);
    Document& doc = studio.document();
    const ModelId src = support::openAndWait(studio, support::writeSphere(dir));
    SelectionController selection(doc);
    selection.apply(src, {0, 1}, SelectMode::Replace);
    auto r = support::runAndWait(studio, {"test.keep_faces", {{"surface", src}, {"selection", selection.selectionModelOf(src)}}, {}, false});
    QVERIFY(r.committed);
    ModelId out = 0;
    for (ModelId c : doc.children(src))
      if (doc.model(c)->data.kind() == DataKind::Surface) out = c;
    try {
      planPipeline(doc, {{out, QStringLiteral("x.off")}}, QString::fromStdString((dir / "s.json").string()));  // no registry
      QFAIL("a selection was exported without a faces parameter");
    } catch (const Error& e) {
      QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("faces")), e.what());
    }
  }
};

BIMESH_STUDIO_TEST(PipelineTest, "pipeline");
#include "PipelineTest.moc"
