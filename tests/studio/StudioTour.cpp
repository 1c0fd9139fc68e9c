// Not a test: drives bimesh-studio through typical states and takes a screenshot of each (import
// -window root). Run it under Xvfb:
//   xvfb-run -a -s '-screen 0 1280x800x24' bimesh_studio_tour OUTDIR EXAMPLE.off [TETS.ele]
//   ... bimesh_studio_tour --chain OUTDIR EXAMPLE.off   (remesh, tets, smoothing from the menus)
//   ... bimesh_studio_tour --guide OUTDIR WORKDIR EXAMPLE.off MAP.mrc MOLECULE.pdb
//       (the user guide's pictures, docs/images: scripts/docs-screenshots runs it)
#include "Studio.h"
#include "panel/ParamEditors.h"
#include "panel/StagePanel.h"
#include "session/PipelineExport.h"
#include "quality/QualityDock.h"
#include "selection/SelectionController.h"
#include "ui/CrossSectionDock.h"
#include "ui/MainWindow.h"
#include "ui/ModelsDock.h"
#include "ui/PluginsDialog.h"
#include "viewport/Viewport.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QTimer>
#include <QProcess>
#include <QProgressBar>
#include <QScrollArea>
#include <QScrollBar>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

#include <cstdio>
#include <functional>
#include <map>

using namespace bimesh;
using namespace bimesh::studio;

namespace {

QString outDir;

// Waits ignore timeouts: a picture of a state that never settled still shows what went wrong.
void settle(MainWindow& w, int ms = 600) {
  (void)QTest::qWaitFor([&] { return !w.viewport()->isBusy(); }, 120000);
  QTest::qWait(ms);
  w.viewport()->grabFrame(5000);  // render at least one frame with everything in place
  QTest::qWait(200);
}

void shot(const char* name) {
  const QString file = outDir + QLatin1Char('/') + QLatin1String(name);
  QProcess::execute(QStringLiteral("import"), {QStringLiteral("-window"), QStringLiteral("root"), file});
  std::printf("wrote %s\n", qPrintable(file));
}

void raise(MainWindow& w, const char* dock) {
  if (auto* d = w.findChild<QDockWidget*>(QLatin1String(dock))) {
    d->show();
    d->raise();
  }
}

ModelId open(Studio& studio, MainWindow& w, const QString& path) {
  ModelId id = 0;
  auto c = QObject::connect(&studio, &Studio::fileOpened, [&](ModelId m) { id = m; });
  w.openPaths({path});
  (void)QTest::qWaitFor([&] { return id != 0; }, 120000);
  QObject::disconnect(c);
  return id;
}

// The longest the GUI thread was blocked while `work` runs and the viewport settles.
struct Stall {
  QElapsedTimer clock;
  qint64 last = 0, worst = 0;
  QTimer timer;
  Stall() {
    clock.start();
    timer.setInterval(10);
    QObject::connect(&timer, &QTimer::timeout, [this] {
      const qint64 now = clock.elapsed();
      worst = std::max(worst, now - last);
      last = now;
    });
    timer.start();
  }
};

// --probe FILE...: opens each (large) file and reports load/display times and GUI stalls, then
// cuts tet meshes at several depths and turns quality colours on.
int probe(MainWindow& w, Studio& studio, const QStringList& files) {
  for (const QString& f : files) {
    Stall stall;
    QElapsedTimer t;
    t.start();
    const ModelId id = open(studio, w, f);
    const qint64 loaded = t.elapsed();
    (void)QTest::qWaitFor([&] { return !w.viewport()->isBusy(); }, 600000);
    std::printf("%s: read in %lld ms, drawn after %lld ms, longest GUI stall %lld ms\n", qPrintable(f), loaded,
                t.elapsed(), stall.worst);
    if (studio.document().model(id)->data.kind() == DataKind::TetMesh) {
      stall.worst = 0;
      t.restart();
      w.crossSectionDock()->setEnabledCut(true);
      for (double depth : {0.2, 0.4, 0.5, 0.6, 0.8}) {
        w.crossSectionDock()->setDepth(depth);
        QTest::qWait(30);
      }
      (void)QTest::qWaitFor([&] { return !w.viewport()->isBusy(); }, 600000);
      std::printf("  5 cross-section depths: settled after %lld ms, longest GUI stall %lld ms\n", t.elapsed(), stall.worst);
      w.crossSectionDock()->setEnabledCut(false);
    }
    stall.worst = 0;
    t.restart();
    w.viewport()->setQualityColors(true);
    (void)QTest::qWaitFor([&] { return !w.viewport()->isBusy(); }, 600000);
    std::printf("  quality colours: after %lld ms, longest GUI stall %lld ms\n", t.elapsed(), stall.worst);
    w.viewport()->setQualityColors(false);
    studio.document().removeModels({id});
    studio.document().undoStack()->clear();
  }
  return 0;
}

// --chain OUTDIR EXAMPLE.off: what a user does first — open the example, then remesh, generate
// tets and smooth them from the Stages menu and the panel's Run button (default parameters), then
// cut the tets, colour them by quality, undo and redo. Screenshots and timings along the way.
int chain(MainWindow& w, Studio& studio, const QString& example) {
  Document& doc = studio.document();
  const ModelId surface = open(studio, w, example);
  settle(w);
  shot("c01-opened.png");
  ModelId last = surface;
  int n = 2;
  for (const char* id : {"surface.remesh", "tet.generate", "tet.smooth"}) {
    QAction* a = w.findChild<QAction*>(QStringLiteral("stage:") + QLatin1String(id));
    if (!a) {
      std::printf("no stage %s\n", id);
      return 1;
    }
    w.modelsDock()->setCurrentModel(last);
    a->trigger();
    settle(w, 200);
    // First a run cancelled after two seconds: it must stop soon and leave the document as it was.
    {
      const std::size_t models = doc.models().size();
      const int undoCount = doc.undoStack()->count();
      bool done = false, ok = true;
      auto c = QObject::connect(&studio.runner(), &StageRunner::jobFinished, [&](StageJob*, bool k) {
        done = true;
        ok = k;
      });
      w.stagePanel()->runButton()->click();
      (void)QTest::qWaitFor([&] { return done; }, 2000);
      QElapsedTimer t;
      t.start();
      if (!done) w.stagePanel()->cancelButton()->click();
      (void)QTest::qWaitFor([&] { return done; }, 600000);
      QObject::disconnect(c);
      std::printf("%s cancelled: stopped %lld ms after Cancel, committed=%d, models %zu -> %zu, undo steps %d -> %d\n", id,
                  t.elapsed(), int(ok), models, doc.models().size(), undoCount, doc.undoStack()->count());
    }
    bool finished = false, committed = false;
    auto c = QObject::connect(&studio.runner(), &StageRunner::jobFinished, [&](StageJob*, bool ok) {
      finished = true;
      committed = ok;
    });
    QElapsedTimer t;
    t.start();
    Stall stall;
    w.stagePanel()->runButton()->click();
    (void)QTest::qWaitFor([&] { return finished || t.elapsed() > 3000; }, 10000);
    const QString running = QStringLiteral("c%1a-%2-running.png").arg(n, 2, 10, QLatin1Char('0')).arg(QLatin1String(id));
    const qint64 stallBeforeShot = stall.worst;
    if (!finished) shot(qPrintable(running));
    stall.worst = stallBeforeShot;  // the screenshot itself blocks the GUI thread
    stall.last = stall.clock.elapsed();
    (void)QTest::qWaitFor([&] { return finished; }, 1800000);
    QObject::disconnect(c);
    std::printf("%s: %s after %lld ms, longest GUI stall %lld ms\n", id, committed ? "committed" : "NOT committed", t.elapsed(),
                stall.worst);
    if (!committed) return 1;
    last = doc.models().back().id;
    settle(w);
    shot(qPrintable(QStringLiteral("c%1b-%2-done.png").arg(n, 2, 10, QLatin1Char('0')).arg(QLatin1String(id))));
    ++n;
  }
  // Only the smoothed tets on screen, cut in half, coloured by quality, with the histogram.
  for (const Model& m : doc.models()) doc.setVisible(m.id, m.id == last);
  w.modelsDock()->setCurrentModel(last);
  w.viewport()->fitToView();
  raise(w, "crossSectionDock");
  w.crossSectionDock()->setOrientation(0);
  w.crossSectionDock()->setDepth(0.5);
  w.crossSectionDock()->setEnabledCut(true);
  settle(w);
  shot("c05-tets-cut.png");
  w.viewport()->setQualityColors(true);
  w.findChild<QWidget*>(QStringLiteral("qualityLegend"))->show();
  raise(w, "qualityDock");
  (void)QTest::qWaitFor([&] { return !w.qualityDock()->bars().empty(); }, 120000);
  settle(w);
  shot("c06-tets-cut-quality.png");
  {
    const auto bars = w.qualityDock()->bars();
    int worst = 0;
    while (worst + 1 < int(bars.size()) && bars[std::size_t(worst)] == 0) ++worst;
    w.qualityDock()->clickBar(worst);
  }
  settle(w);
  shot("c07-worst-bar-highlighted.png");
  w.viewport()->clearHighlight();
  // Undo the three stages, then redo them.
  const std::size_t models = doc.models().size();
  for (int i = 0; i < 3; ++i) doc.undoStack()->undo();
  settle(w);
  std::printf("undo x3: %zu -> %zu models\n", models, doc.models().size());
  shot("c08-after-undo.png");
  for (int i = 0; i < 3; ++i) doc.undoStack()->redo();
  settle(w);
  std::printf("redo x3: %zu models\n", doc.models().size());
  shot("c09-after-redo.png");
  return 0;
}


// --guide: the pictures of docs/user-guide.md. Everything is done as a user would: stages chosen
// from the Stages menu, parameters set in the panel, Run clicked; views from the toolbar actions
// and the cross-section dock. Prints what it saw for the captions.

bool waitUntil(const std::function<bool()>& done, int ms, const char* what) {
  if (QTest::qWaitFor(done, ms)) return true;
  std::printf("timed out after %d ms waiting for %s\n", ms, what);
  return false;
}

QAction* actionNamed(MainWindow& w, const char* text) {
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text() == QString::fromUtf8(text)) return a;
  std::printf("no action %s\n", text);
  return nullptr;
}

void setChecked(MainWindow& w, const char* action, bool on) {
  if (QAction* a = actionNamed(w, action); a && a->isChecked() != on) a->trigger();
}

// Only these models are shown.
void showOnly(Document& doc, std::initializer_list<ModelId> ids) {
  for (const Model& m : doc.models()) {
    const bool on = std::find(ids.begin(), ids.end(), m.id) != ids.end();
    if (m.visible != on && m.data.kind() != DataKind::Selection) doc.setVisible(m.id, on);
  }
}

struct Run {
  ModelId result = 0;
  double seconds = 0;
};

// Picks a stage from the Stages menu for `input`, sets `params` in its panel and clicks Run.
// `whileRunning` is called once the progress bar moves, if the run is still going.
Run runFromPanel(MainWindow& w, Studio& studio, const char* stage, ModelId input, const std::map<QString, ParamValue>& params,
                 const std::function<void()>& whileRunning = {}) {
  Run out;
  w.modelsDock()->setCurrentModel(input);
  QAction* a = w.findChild<QAction*>(QStringLiteral("stage:") + QLatin1String(stage));
  if (!a) {
    std::printf("no stage %s\n", stage);
    return out;
  }
  a->trigger();
  StagePanel* panel = w.stagePanel();
  for (const auto& [key, value] : params) {
    if (ParamEditor* e = panel->editor(key)) e->setValue(value);
    else std::printf("%s has no parameter %s\n", stage, qPrintable(key));
  }
  bool finished = false, committed = false;
  auto c = QObject::connect(&studio.runner(), &StageRunner::jobFinished, [&](StageJob* job, bool ok) {
    finished = true;
    committed = ok;
    out.seconds = job->result().seconds;
    if (!ok) std::printf("%s failed: %s\n", stage, job->result().error.c_str());
    const Metrics& m = job->result().output.metrics;
    std::printf("%s: %.2f s", stage, out.seconds);
    for (const char* key : {"surface.triangles", "surface.min_angle", "surface.max_angle", "surface.components", "tets.count",
                            "tets.min_dihedral", "tets.max_dihedral", "hausdorff", "hausdorff_relative", "boundary_hausdorff_relative",
                            "after.tets.min_dihedral", "after.tets.max_dihedral", "level", "octree.depth"})
      if (m.find(key)) std::printf(", %s %g", key, m.number(key));
    std::printf("\n");
  });
  panel->runButton()->click();
  auto* progress = panel->findChild<QProgressBar*>();
  (void)QTest::qWaitFor([&] { return finished || (progress && progress->value() > 250); }, 60000);
  if (!finished && whileRunning) whileRunning();
  waitUntil([&] { return finished; }, 1800000, stage);
  QObject::disconnect(c);
  if (committed) out.result = studio.document().models().back().id;
  settle(w);
  return out;
}

void describe(Studio& studio, ModelId id) {
  const Model* m = studio.document().model(id);
  if (m) std::printf("  %s: %s\n", qPrintable(m->name), m->data.summary().c_str());
}

void cutAndLookAtIt(MainWindow& w, int orientation, double depth) {
  raise(w, "crossSectionDock");
  w.crossSectionDock()->setOrientation(orientation);
  w.crossSectionDock()->setDepth(depth);
  if (auto* b = w.crossSectionDock()->findChild<QPushButton*>(QStringLiteral("lookAtCut"))) b->click();
  else std::printf("no \"Look at the cut face\" button\n");
}

void uncut(MainWindow& w) { w.crossSectionDock()->setEnabledCut(false); }

int guide(MainWindow& w, Studio& studio, const QString& work, const QString& example, const QString& map, const QString& pdb) {
  Document& doc = studio.document();
  const char* quality = "Colour by &Quality";
  const char* edges = "Faces &and Edges";
  const char* faces = "&Faces";

  // (a) The t-tubule from EM contours: remesh, tets, smoothing, quality, cut, export.
  const ModelId tt = open(studio, w, example);
  setChecked(w, quality, true);
  raise(w, "qualityDock");
  waitUntil([&] { return !w.qualityDock()->bars().empty(); }, 60000, "the angle histogram");
  settle(w);
  describe(studio, tt);
  shot("tt-1-contour-surface.png");
  setChecked(w, quality, false);

  Run remeshed = runFromPanel(w, studio, "surface.remesh", tt, {}, [&] {
    if (auto* t = w.stagePanel()->findChild<QToolButton*>(QStringLiteral("advancedToggle"))) t->setChecked(true);
    QTest::qWait(100);
    shot("tt-2-remesh-running.png");
  });
  if (!remeshed.result) return 1;
  describe(studio, remeshed.result);
  setChecked(w, quality, true);
  raise(w, "qualityDock");
  waitUntil([&] { return !w.qualityDock()->bars().empty(); }, 60000, "the angle histogram");
  settle(w);
  shot("tt-3-remeshed.png");
  setChecked(w, quality, false);

  Run tets = runFromPanel(w, studio, "tet.generate", remeshed.result, {});
  if (!tets.result) return 1;
  describe(studio, tets.result);
  Run smoothed = runFromPanel(w, studio, "tet.smooth", tets.result, {{QStringLiteral("improve"), true}});
  if (!smoothed.result) return 1;
  describe(studio, smoothed.result);
  showOnly(doc, {smoothed.result});
  setChecked(w, edges, true);
  setChecked(w, quality, true);
  cutAndLookAtIt(w, 0, 0.5);
  w.viewport()->zoomView(0.45);  // the body of the t-tubule: large cells inside, small ones along the membrane
  settle(w);
  shot("tt-4-tets-cut-quality.png");
  raise(w, "qualityDock");
  waitUntil([&] { return !w.qualityDock()->bars().empty(); }, 120000, "the dihedral histogram");
  {
    const auto bars = w.qualityDock()->bars();
    int worst = 0;
    while (worst + 1 < int(bars.size()) && bars[std::size_t(worst)] == 0) ++worst;
    std::printf("worst dihedral bar: %d (%.0f° to %.0f°), %lld angles\n", worst, worst * w.qualityDock()->binWidth(),
                (worst + 1) * w.qualityDock()->binWidth(), bars.empty() ? 0LL : (long long)bars[std::size_t(worst)]);
    w.qualityDock()->clickBar(worst);
  }
  w.viewport()->setStandardView(Viewport::StandardView::PlusX);
  w.viewport()->rotateView(30, 20);
  settle(w);
  shot("tt-5-dihedral-histogram.png");
  w.viewport()->clearHighlight();

  // The other domains: both sides of the membrane, out to a sphere.
  Run both = runFromPanel(w, studio, "tet.generate", remeshed.result,
                          {{QStringLiteral("domain"), std::string("both")}, {QStringLiteral("outer"), std::string("sphere")}});
  if (!both.result) return 1;
  describe(studio, both.result);
  showOnly(doc, {both.result});
  setChecked(w, quality, false);
  cutAndLookAtIt(w, 0, 0.5);
  w.viewport()->zoomView(0.6);
  settle(w);
  shot("tt-6-domain-both-sphere.png");
  uncut(w);

  // Save the smoothed tets and export the pipeline that makes them; the script replays it.
  {
    bool saved = false;
    auto c = QObject::connect(&studio, &Studio::saved, [&] { saved = true; });
    studio.saveModel(smoothed.result, work + QStringLiteral("/tt-gui.vtu"));
    waitUntil([&] { return saved; }, 60000, "saving the tets");
    QObject::disconnect(c);
    PipelineOptions options;
    options.registry = &studio.registry();
    const QString steps = work + QStringLiteral("/tt-steps.json");
    writePipeline(planPipeline(doc, {{smoothed.result, QStringLiteral("tt-replayed.vtu")}}, steps, options), steps);
    std::printf("wrote %s and %s/tt-gui.vtu\n", qPrintable(steps), qPrintable(work));
  }
  setChecked(w, faces, true);

  // (b) A cryo-EM map: iso-surface, remesh, tets. The panel keeps values per model, so the map
  // starts from the defaults; the domain is given anyway.
  showOnly(doc, {});
  const ModelId mapId = open(studio, w, map);
  describe(studio, mapId);
  Run iso = runFromPanel(w, studio, "image.isosurface", mapId, {{QStringLiteral("components"), std::string("largest")}});
  if (!iso.result) return 1;
  describe(studio, iso.result);
  showOnly(doc, {mapId, iso.result});
  w.viewport()->setStandardView(Viewport::StandardView::Isometric);
  settle(w);
  shot("map-1-isosurface.png");
  Run mapRemeshed = runFromPanel(w, studio, "surface.remesh", iso.result, {{QStringLiteral("resolution"), std::int64_t(64)}});
  if (!mapRemeshed.result) return 1;
  describe(studio, mapRemeshed.result);
  // Depth 7: at the automatic 6 the thin membrane's boundary gets a pinched edge (see the guide).
  Run mapTets = runFromPanel(w, studio, "tet.generate", mapRemeshed.result,
                             {{QStringLiteral("domain"), std::string("inside")}, {QStringLiteral("max_depth"), std::int64_t(7)}});
  if (!mapTets.result) return 1;
  describe(studio, mapTets.result);
  showOnly(doc, {mapTets.result});
  setChecked(w, edges, true);
  setChecked(w, quality, true);
  cutAndLookAtIt(w, 1, 0.5);  // the map's membrane is a sheet across Y: cut it along its middle
  raise(w, "qualityDock");
  waitUntil([&] { return !w.qualityDock()->bars().empty(); }, 120000, "the dihedral histogram");
  for (QScrollArea* facts : w.qualityDock()->findChildren<QScrollArea*>())  // down to "Boundary"
    facts->verticalScrollBar()->setValue(facts->verticalScrollBar()->maximum());
  settle(w);
  shot("map-2-tets-cut.png");
  uncut(w);
  setChecked(w, quality, false);
  setChecked(w, faces, true);

  // (c) A protein: its solvent excluded surface, remeshed, and the solvent around it in tets.
  showOnly(doc, {});
  const ModelId mol = open(studio, w, pdb);
  describe(studio, mol);
  w.modelsDock()->setCurrentModel(mol);
  if (QAction* a = w.findChild<QAction*>(QStringLiteral("stage:molecule.surface"))) a->trigger();
  w.viewport()->zoomView(0.7);
  settle(w);
  shot("pdb-1-atoms.png");
  Run ses = runFromPanel(w, studio, "molecule.surface", mol, {});
  if (!ses.result) return 1;
  describe(studio, ses.result);
  Run sesRemeshed = runFromPanel(w, studio, "surface.remesh", ses.result, {});
  if (!sesRemeshed.result) return 1;
  describe(studio, sesRemeshed.result);
  Run sesTets = runFromPanel(w, studio, "tet.generate", sesRemeshed.result,
                             {{QStringLiteral("domain"), std::string("outside")}, {QStringLiteral("outer"), std::string("sphere")},
                              {QStringLiteral("max_depth"), std::int64_t(0)}});  // automatic (the map's 7 stays with the map)
  if (!sesTets.result) return 1;
  describe(studio, sesTets.result);
  showOnly(doc, {ses.result, sesTets.result});
  setChecked(w, edges, true);
  cutAndLookAtIt(w, 2, 0.5);
  w.viewport()->zoomView(0.6);
  settle(w);
  shot("pdb-2-ses-and-tets.png");
  uncut(w);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (!qEnvironmentVariableIsSet("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("bimesh-tour"));
  QStandardPaths::setTestModeEnabled(true);
  QSettings().clear();
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s OUTDIR EXAMPLE.off [TETS]\n", argv[0]);
    return 2;
  }
  outDir = QString::fromLocal8Bit(argv[1]);
  Studio studio;
  MainWindow w(studio);
  w.setGeometry(0, 0, 1280, 800);
  w.show();
  (void)QTest::qWaitForWindowExposed(&w);
  if (outDir == QLatin1String("--probe")) {
    QStringList files;
    for (int i = 2; i < argc; ++i) files << QString::fromLocal8Bit(argv[i]);
    const int rc = probe(w, studio, files);
    studio.document().undoStack()->setClean();
    w.close();
    return rc;
  }
  if (outDir == QLatin1String("--guide")) {
    if (argc < 7) return 2;
    outDir = QString::fromLocal8Bit(argv[2]);
    const int rc = guide(w, studio, QString::fromLocal8Bit(argv[3]), QString::fromLocal8Bit(argv[4]), QString::fromLocal8Bit(argv[5]),
                         QString::fromLocal8Bit(argv[6]));
    studio.document().undoStack()->setClean();
    w.close();
    return rc;
  }
  if (outDir == QLatin1String("--chain")) {
    if (argc < 4) return 2;
    outDir = QString::fromLocal8Bit(argv[2]);
    const int rc = chain(w, studio, QString::fromLocal8Bit(argv[3]));
    studio.document().undoStack()->setClean();
    w.close();
    return rc;
  }
  Document& doc = studio.document();

  // 1. The example surface with its angle histogram.
  const ModelId surface = open(studio, w, QString::fromLocal8Bit(argv[2]));
  raise(w, "qualityDock");
  (void)QTest::qWaitFor([&] { return !w.qualityDock()->bars().empty(); }, 60000);
  settle(w);
  shot("01-surface-and-angle-histogram.png");

  // 2. Quality colours and the triangles under 5 degrees highlighted.
  w.viewport()->setQualityColors(true);
  w.findChild<QWidget*>(QStringLiteral("qualityLegend"))->show();
  w.qualityDock()->clickBar(0);
  settle(w);
  shot("02-quality-colours-and-highlight.png");
  w.viewport()->clearHighlight();
  w.viewport()->setQualityColors(false);
  w.findChild<QWidget*>(QStringLiteral("qualityLegend"))->hide();

  // 3. The generated panel of a stage with many parameters, advanced ones shown.
  const QString stage = studio.registry().find("surface.remesh") ? QStringLiteral("surface.remesh") : QStringLiteral("mesh.convert");
  w.showStage(stage);
  if (auto* t = w.stagePanel()->findChild<QToolButton*>(QStringLiteral("advancedToggle"))) t->setChecked(true);
  settle(w, 300);
  shot("03-generated-stage-panel.png");

  // 3b. Run it from the panel: progress in the panel and in the status bar, with Cancel.
  if (stage == QLatin1String("surface.remesh")) {
    bool finished = false;
    auto c = QObject::connect(&studio.runner(), &StageRunner::jobFinished, [&] { finished = true; });
    w.stagePanel()->runButton()->click();
    (void)QTest::qWaitFor([&] { return finished || w.stagePanel()->findChild<QProgressBar*>()->value() > 150; }, 60000);
    shot("03b-stage-running.png");
    (void)QTest::qWaitFor([&] { return finished; }, 600000);
    QObject::disconnect(c);
    raise(w, "qualityDock");
    (void)QTest::qWaitFor([&] { return !w.qualityDock()->bars().empty(); }, 60000);
    settle(w);
    shot("03c-remeshed-result.png");
    // Back to the input for the next pictures.
    const ModelId result = doc.models().back().id;
    doc.setVisible(result, false);
    doc.setVisible(surface, true);
    w.modelsDock()->setCurrentModel(surface);
  }

  // 4. A face selection made with the rectangle tool's code path, shown in red.
  {
    auto mesh = doc.model(surface)->data.get<SurfaceMesh>();
    std::vector<std::int32_t> faces;
    for (auto f : mesh->faces()) {
      Vec3 c = Vec3::Zero();
      for (auto v : mesh->fv_range(f)) c += mesh->position(v);
      if (c.z() / 3 > 40) faces.push_back(f.idx());
    }
    w.selection()->apply(surface, faces, SelectMode::Replace);
    w.selection()->grow(surface);
    w.viewport()->setDisplayMode(DisplayMode::FacesAndEdges);
    settle(w);
    shot("04-face-selection.png");
    w.viewport()->setDisplayMode(DisplayMode::Faces);
    // An editing stage takes the selection as its input.
    if (studio.registry().find("surface.delete_faces")) {
      w.modelsDock()->setCurrentModel(surface);
      w.showStage(QStringLiteral("surface.delete_faces"));
      bool finished = false;
      auto c = QObject::connect(&studio.runner(), &StageRunner::jobFinished, [&] { finished = true; });
      w.stagePanel()->runButton()->click();
      (void)QTest::qWaitFor([&] { return finished; }, 120000);
      QObject::disconnect(c);
      settle(w);
      shot("04b-selected-faces-deleted.png");
      doc.setVisible(doc.models().back().id, false);
    }
  }

  // 5. A tet mesh cut into solid cells, coloured by minimum dihedral angle, with its histogram.
  if (argc > 3) {
    doc.setVisible(surface, false);
    const ModelId tets = open(studio, w, QString::fromLocal8Bit(argv[3]));
    w.modelsDock()->setCurrentModel(tets);
    raise(w, "crossSectionDock");
    w.viewport()->setStandardView(Viewport::StandardView::PlusX);
    w.viewport()->rotateView(30, 20);
    w.viewport()->zoomView(0.6);
    w.crossSectionDock()->setOrientation(0);
    w.crossSectionDock()->setDepth(0.5);
    w.crossSectionDock()->setEnabledCut(true);
    w.viewport()->setDisplayMode(DisplayMode::FacesAndEdges);
    settle(w);
    shot("05-tet-mesh-cut-into-cells.png");
    w.viewport()->setQualityColors(true);
    w.findChild<QWidget*>(QStringLiteral("qualityLegend"))->show();
    raise(w, "qualityDock");
    (void)QTest::qWaitFor([&] { return !w.qualityDock()->bars().empty(); }, 120000);
    settle(w);
    shot("06-tet-quality-and-dihedral-histogram.png");
  }

  // 7. The plugins dialog.
  PluginsDialog dialog(studio.plugins().plugins(), PluginManager::defaultSearchPath(), &w);
  dialog.show();
  QTest::qWait(500);
  shot("07-plugins.png");
  dialog.close();

  doc.undoStack()->setClean();
  w.close();
  return 0;
}
