// The main window as a user first sees it at 1280 × 800: every toolbar button on screen, the
// stages in pipeline order, the names of a remesh → tets → smoothing chain readable in the
// models dock, a cross-section that can be looked at face on, and each opened file in view.
// Offscreen: Qt3D cannot draw here, but the widgets and the camera work as on screen.
#include "StudioTestSupport.h"

#include "panel/StagePanel.h"
#include "ui/CrossSectionDock.h"
#include "ui/MainWindow.h"
#include "ui/ModelsDock.h"
#include "viewport/Viewport.h"

#include <QAction>
#include <QHeaderView>
#include <QLoggingCategory>
#include <QMenu>
#include <QPushButton>
#include <QScrollBar>
#include <QToolBar>
#include <QToolButton>
#include <QTreeView>

using namespace bimesh;
using namespace bimesh::studio;

namespace {

// Runs a stage on a model and returns the result, 0 when it did not commit.
ModelId runOn(Studio& studio, const std::string& stage, ModelId input, const std::string& role,
              std::map<std::string, ParamValue> params = {}) {
  StageRequest request;
  request.stage = stage;
  request.inputs = {{role, input}};
  request.params = std::move(params);
  const auto r = support::runAndWait(studio, request, 120000);
  if (!r.committed) qWarning("%s: %s %s", stage.c_str(), qPrintable(r.error), r.result.error.c_str());
  return r.committed ? studio.document().models().back().id : 0;
}

}  // namespace

class WindowTest : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    // Qt3D's RHI renderer crashes without a display; the OpenGL one only warns (on every frame).
    if (!qEnvironmentVariableIsSet("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");
    QLoggingCategory::setFilterRules(QStringLiteral("Qt3D.Renderer.OpenGL.Backend.warning=false"));
  }

  void toolbarsFitAt1280() {
    Studio studio(Studio::Plugins::None);
    studio.plugins().loadFolder(BIMESH_PLUGIN_DIR);
    QVERIFY(studio.registry().find("tet.generate"));
    MainWindow w(studio);
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const auto bars = w.findChildren<QToolBar*>();
    QVERIFY(bars.size() >= 4);
    for (QToolBar* bar : bars) {
      // The » button appears when a toolbar has no room for all its buttons.
      auto* more = bar->findChild<QToolButton*>(QStringLiteral("qt_toolbar_ext_button"));
      QVERIFY2(!more || !more->isVisible(), qPrintable(bar->windowTitle() + QStringLiteral(" overflows")));
      for (QAction* a : bar->actions()) {
        if (a->isSeparator()) continue;
        QWidget* button = bar->widgetForAction(a);
        QVERIFY2(button && button->isVisible(), qPrintable(bar->windowTitle() + QStringLiteral(": ") + a->text() + QStringLiteral(" hidden")));
        QVERIFY2(w.rect().contains(button->mapTo(&w, button->rect().bottomRight())),
                 qPrintable(bar->windowTitle() + QStringLiteral(": ") + a->text() + QStringLiteral(" off the window")));
      }
    }
  }

  void stagesInPipelineOrder() {
    Studio studio(Studio::Plugins::None);
    studio.plugins().loadFolder(BIMESH_PLUGIN_DIR);
    MainWindow w(studio);
    auto* bar = w.findChild<QToolBar*>(QStringLiteral("stageToolBar"));
    QVERIFY(bar);
    QStringList order;
    std::vector<QString> firstStages;
    for (QAction* a : bar->actions())
      if (auto* button = qobject_cast<QToolButton*>(bar->widgetForAction(a))) {
        order << button->text();
        firstStages.push_back(button->menu()->actions().front()->objectName());
      }
    QCOMPARE(order.mid(0, 4), (QStringList{QStringLiteral("Molecule"), QStringLiteral("Image"), QStringLiteral("Surface"), QStringLiteral("Volume mesh")}));
    QCOMPARE(firstStages.at(2), QStringLiteral("stage:surface.remesh"));  // before coarsen, delete faces...
    QCOMPARE(firstStages.at(3), QStringLiteral("stage:tet.generate"));
  }

  void chainNamesAreReadable() {
    const auto dir = support::scratch("window_names");
    Studio studio(Studio::Plugins::None);
    studio.plugins().loadFolder(BIMESH_PLUGIN_DIR);
    MainWindow w(studio);
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const ModelId surface = support::openAndWait(studio, support::writeSphere(dir, "a-cell-surface.off"));
    QVERIFY(surface);
    const ModelId remeshed = runOn(studio, "surface.remesh", surface, "surface", {{"resolution", std::int64_t(16)}});
    QVERIFY(remeshed);
    const ModelId tets = runOn(studio, "tet.generate", remeshed, "surface", {{"max_depth", std::int64_t(3)}});
    QVERIFY(tets);
    const ModelId smoothed = runOn(studio, "tet.smooth", tets, "tets", {{"iterations", std::int64_t(1)}});
    QVERIFY(smoothed);
    QTest::qWait(50);

    QTreeView* tree = w.modelsDock()->view();
    QAbstractItemModel* model = tree->model();
    QCOMPARE(tree->horizontalScrollBar()->isVisible(), false);
    // The sizes get what the names leave; that must hold those of the user guide's inputs, which
    // are longer than this sphere's.
    const int sizeColumn = tree->columnWidth(1);
    int exampleSizes = 0;
    for (const char* size : {"60938 triangles", "1047345 tets", "20×20×20 voxels"})
      exampleSizes = std::max(exampleSizes, tree->fontMetrics().horizontalAdvance(QString::fromUtf8(size)));
    exampleSizes += 2 * tree->style()->pixelMetric(QStyle::PM_FocusFrameHMargin) + 8;
    const int exampleShortfall = std::max(0, exampleSizes - sizeColumn);
    for (ModelId id : {surface, remeshed, tets, smoothed}) {
      QModelIndex name;
      for (QModelIndex i = model->index(0, 0); i.isValid();) {  // walk down the chain
        if (model->data(i, Qt::UserRole + 1).toULongLong() == id) {
          name = i;
          break;
        }
        i = model->index(0, 0, i);
      }
      QVERIFY(name.isValid());
      const QString shown = name.data().toString();
      QVERIFY2(!shown.startsWith(QStringLiteral("a-cell-surface · ")) || id == surface, qPrintable(shown));
      const int wanted = tree->sizeHintForIndex(name).width();  // check box, swatch and text, as drawn
      const int width = tree->visualRect(name).width() - exampleShortfall;
      QVERIFY2(width >= wanted, qPrintable(QStringLiteral("%1: %2 px of %3").arg(shown).arg(width).arg(wanted)));
      const QModelIndex size = name.siblingAtColumn(1);
      const QRect sizeRect = tree->visualRect(size);
      QVERIFY2(sizeRect.right() <= tree->viewport()->width(), qPrintable(size.data().toString() + QStringLiteral(" is cut off")));
      QVERIFY2(sizeRect.width() >= tree->fontMetrics().horizontalAdvance(size.data().toString()),
               qPrintable(size.data().toString() + QStringLiteral(" does not fit")));
    }
    // The name itself is unchanged: the editor and the tooltip show all of it.
    const QModelIndex last = tree->currentIndex().siblingAtColumn(0);
    QCOMPARE(last.data(Qt::EditRole).toString(), studio.document().model(smoothed)->name);
    QVERIFY(studio.document().model(smoothed)->name.startsWith(QStringLiteral("a-cell-surface · ")));
  }

  void looksAtTheCutFace() {
    const auto dir = support::scratch("window_cut");
    Studio studio(Studio::Plugins::None);
    MainWindow w(studio);
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(support::openAndWait(studio, support::writeCubeTets(dir)));
    w.viewport()->setStandardView(Viewport::StandardView::Isometric);
    CrossSectionDock* cut = w.crossSectionDock();
    auto* button = cut->findChild<QPushButton*>(QStringLiteral("lookAtCut"));
    QVERIFY(button);
    for (int orientation : {0, 1, 2, 4}) {
      cut->setOrientation(orientation);
      w.viewport()->setStandardView(Viewport::StandardView::Isometric);
      button->click();
      QVERIFY(cut->plane().enabled);  // looking at the cut cuts
      const Vec3 n = cut->plane().normal, view = w.viewport()->viewDirection();
      QVERIFY2(view.dot(n) > 0.9999, qPrintable(QStringLiteral("orientation %1: view (%2, %3, %4), normal (%5, %6, %7)")
                                                     .arg(orientation).arg(view.x()).arg(view.y()).arg(view.z())
                                                     .arg(n.x()).arg(n.y()).arg(n.z())));
      QCOMPARE(w.viewport()->clipPlane(), cut->plane());
    }
  }

  void openedFilesComeIntoView() {
    const auto dir = support::scratch("window_fit");
    Studio studio(Studio::Plugins::None);
    MainWindow w(studio);
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const ModelId sphere = support::openAndWait(studio, support::writeSphere(dir));  // radius 2 about the origin
    QVERIFY(sphere);
    QVERIFY(w.viewport()->viewCenter().norm() < 0.1);
    studio.document().setVisible(sphere, false);
    const ModelId map = support::openAndWait(studio, support::writeBlobMap(dir));  // 0..46 Å on each axis
    QVERIFY(map);
    const Vec3 centre = studio.document().model(map)->data.bounds().center();
    QVERIFY2((w.viewport()->viewCenter() - centre).norm() < 1.0, "the camera still looks at the hidden sphere");
  }
};

BIMESH_STUDIO_TEST(WindowTest, "window");
#include "WindowTest.moc"
