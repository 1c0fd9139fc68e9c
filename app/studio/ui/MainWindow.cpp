#include "ui/MainWindow.h"

#include "PipelineOrder.h"
#include "StageText.h"
#include "Studio.h"
#include "document/Transform.h"
#include "jobs/LoadJob.h"
#include "panel/StagePanel.h"
#include "quality/ColorLegend.h"
#include "quality/ColorMap.h"
#include "quality/QualityCache.h"
#include "quality/QualityDock.h"
#include "selection/SelectionController.h"
#include "session/PipelineExport.h"
#include "session/Session.h"
#include "ui/CrossSectionDock.h"
#include "ui/Icons.h"
#include "ui/ImageSlicesBox.h"
#include "ui/InfoDock.h"
#include "ui/JobsBar.h"
#include "ui/LanguageMenu.h"
#include "ui/ModelsDock.h"
#include "ui/PluginsDialog.h"
#include "ui/TransformDialog.h"
#include "viewport/Viewport.h"

#include <bimesh/io/MeshIO.h>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

#include <algorithm>
#include <map>

namespace bimesh::studio {

struct MainWindow::Actions {
  QAction *open, *openExample, *save, *saveAs, *openSession, *saveSession, *exportPipeline, *quit;
  QAction *undo, *redo, *rename, *color, *remove, *transform, *budget;
  QActionGroup* tools;
  QAction *navigate, *pick, *rectangle, *brush, *zoomBox;
  QAction *grow, *shrink, *invert, *clearSelection;
  QActionGroup* modes;
  QAction *points, *edges, *faces, *facesEdges;
  QActionGroup* shadings;
  QAction *flat, *smooth, *bbox, *quality, *clip, *fit;
  QAction *viewPX, *viewMX, *viewPY, *viewMY, *viewPZ, *viewMZ, *viewIso;
  QAction *plugins, *about;
};

namespace {

constexpr int kMaxRecent = 10;
// Raised when the toolbars or docks are rearranged, so an older saved layout is not restored
// over the new one (1: the toolbars in two rows).
constexpr int kWindowStateVersion = 1;

QString readFilter() {
  QStringList all, each;
  for (const FormatInfo& f : fileFormats()) {
    if (!f.reads) continue;
    QStringList patterns;
    for (const std::string& e : f.extensions) patterns << QStringLiteral("*") + QString::fromStdString(e);
    all << patterns;
    each << QStringLiteral("%1 (%2)").arg(QString::fromStdString(f.name), patterns.join(QLatin1Char(' ')));
  }
  all << QStringLiteral("*.") + QLatin1String(kSessionSuffix);
  return QObject::tr("Meshes, images, molecules and sessions (%1)").arg(all.join(QLatin1Char(' '))) + QStringLiteral(";;") +
         each.join(QStringLiteral(";;")) + QStringLiteral(";;") +
         QObject::tr("bimesh sessions (*.%1)").arg(QLatin1String(kSessionSuffix)) + QStringLiteral(";;") +
         QObject::tr("All files (*)");
}

// Save filters for a kind of data, each with the write options it means.
std::vector<std::pair<QString, WriteOptions>> writeFilters(DataKind kind) {
  std::vector<std::pair<QString, WriteOptions>> out;
  for (const FormatInfo& f : fileFormats()) {
    if (!accepts(f.writes, kind)) continue;
    QStringList patterns;
    for (const std::string& e : f.extensions) patterns << QStringLiteral("*") + QString::fromStdString(e);
    const QString name = QString::fromStdString(f.name);
    const QString globs = patterns.join(QLatin1Char(' '));
    WriteOptions text, binary;
    text.encoding = WriteOptions::Encoding::Text;
    binary.encoding = WriteOptions::Encoding::Binary;
    if (name.startsWith(QLatin1String("PLY")) || name.startsWith(QLatin1String("STL")) || name == QLatin1String("VTK legacy")) {
      out.push_back({QObject::tr("%1 binary (%2)").arg(name, globs), binary});
      out.push_back({QObject::tr("%1 text (%2)").arg(name, globs), text});
    } else if (name.startsWith(QLatin1String("Gmsh"))) {
      WriteOptions v22;
      v22.mshVersion = "2.2";
      out.push_back({QObject::tr("%1 4.1 (%2)").arg(name, globs), {}});
      out.push_back({QObject::tr("%1 2.2 (%2)").arg(name, globs), v22});
    } else {
      out.push_back({QStringLiteral("%1 (%2)").arg(name, globs), {}});
    }
  }
  return out;
}

QString defaultExtension(DataKind kind) { return kind == DataKind::TetMesh ? QStringLiteral(".vtu") : QStringLiteral(".off"); }

}  // namespace

MainWindow::MainWindow(Studio& studio, QWidget* parent) : QMainWindow(parent), studio_(studio), a_(new Actions) {
  setObjectName(QStringLiteral("mainWindow"));
  setAcceptDrops(true);
  qualityCache_ = new QualityCache(this);
  selection_ = new SelectionController(studio_.document(), this);

  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  viewport_ = new Viewport(studio_.document(), *qualityCache_, central);
  viewport_->setObjectName(QStringLiteral("viewport"));
  legend_ = new ColorLegend(central);
  legend_->hide();
  layout->addWidget(viewport_, 1);
  layout->addWidget(legend_);
  setCentralWidget(central);

  jobs_ = new JobsBar(this);
  statusBar()->addPermanentWidget(jobs_);
  connect(&studio_, &Studio::jobStarted, jobs_, &JobsBar::add);

  buildActions();
  buildDocks();
  buildMenus();
  buildStageMenus();

  Document& doc = studio_.document();
  connect(doc.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::refreshTitle);
  connect(&doc, &Document::modelAdded, this, [this](ModelId id) {
    const Model* m = studio_.document().model(id);
    if (m && m->data.kind() != DataKind::Selection) QTimer::singleShot(0, this, [this, id] { models_->setCurrentModel(id); });
    crossSection_->setBounds(studio_.document().bounds(false));
  });
  connect(&doc, &Document::modelRemoved, this, [this] { crossSection_->setBounds(studio_.document().bounds(false)); });
  connect(&doc, &Document::modelChanged, this, [this](ModelId id, int what) {
    if (what & ChangedData) crossSection_->setBounds(studio_.document().bounds(false));
    if ((what & ChangedData) && id == info_->slicesBox()->model()) {
      const Model* m = studio_.document().model(id);
      info_->slicesBox()->setImage(id, m ? m->data.get<ImageVolume>() : nullptr, viewport_->imageSlices(id));
    }
  });
  connect(info_->slicesBox(), &ImageSlicesBox::slicesChanged, viewport_, &Viewport::setImageSlices);
  connect(&doc, &Document::historyTrimmed, this, [this](int n, qint64 bytes) {
    studio_.log().info(tr("History: %n oldest step(s) dropped to stay within the memory budget (%1 MB freed)", nullptr, n)
                           .arg(double(bytes) / 1e6, 0, 'f', 1));
  });
  connect(&studio_, &Studio::fileOpened, this, [this](ModelId, const QString& path) {
    addRecent(path);
    // Bring what was opened into view: a molecule opened after a map or mesh would otherwise be
    // a speck, or out of sight, where the camera still looks at the first model.
    viewport_->fitToView();
  });
  connect(&studio_, &Studio::openFailed, this, [this](const QString& path, const QString& error) {
    QMessageBox::warning(this, tr("Cannot open %1").arg(QFileInfo(path).fileName()), error);
  });
  connect(&studio_.runner(), &StageRunner::jobFinished, this, [this](StageJob* job, bool) {
    const StageResult& r = job->result();
    if (!r.ok() && r.status != RunStatus::Cancelled) statusBar()->showMessage(tr("%1 failed: %2").arg(job->title(), QString::fromStdString(r.error)), 10000);
    else if (r.ok()) statusBar()->showMessage(tr("%1 done in %2 s").arg(job->title()).arg(r.seconds, 0, 'f', 2), 5000);
  });
  connect(viewport_, &Viewport::selectionRequested, this,
          [this](ModelId surface, const std::vector<std::int32_t>& faces, SelectMode mode) { selection_->apply(surface, faces, mode); });
  connect(viewport_, &Viewport::message, this, [this](const QString& m) { statusBar()->showMessage(m, 5000); });
  connect(viewport_, &Viewport::filesDropped, this, &MainWindow::openPaths);
  connect(quality_, &QualityDock::highlightRequested, viewport_, &Viewport::setHighlight);
  connect(quality_, &QualityDock::highlightCleared, viewport_, &Viewport::clearHighlight);
  connect(crossSection_, &CrossSectionDock::planeChanged, this, [this](const ClipPlane& p) {
    viewport_->setClipPlane(p);
    QSignalBlocker block(a_->clip);
    a_->clip->setChecked(p.enabled);
  });
  crossSection_->setViewDirectionSource([this] { return viewport_->viewDirection(); });
  connect(crossSection_, &CrossSectionDock::viewAlongRequested, viewport_, &Viewport::lookAlong);

  const auto failures = studio_.plugins().failures();
  for (const PluginRecord& r : failures)
    studio_.log().warning(tr("Plugin %1 was not loaded: %2").arg(QString::fromStdString(r.file), QString::fromStdString(r.error)));
  if (!failures.empty()) statusBar()->showMessage(tr("%n plugin(s) could not be loaded; see Help › Plugins", nullptr, int(failures.size())), 15000);
  if (studio_.registry().empty()) studio_.log().warning(tr("No stage plugins were found; set BIMESH_PLUGIN_PATH or see Help › Plugins"));

  readSettings();
  refreshTitle();
  refreshRecent();
}

MainWindow::~MainWindow() { delete a_; }

QDockWidget* MainWindow::dock(const QString& title, const QString& name, QWidget* content, Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, this);
  d->setObjectName(name);
  d->setWidget(content);
  addDockWidget(area, d);
  return d;
}

void MainWindow::buildActions() {
  auto make = [this](const QString& text, const QIcon& icon, const QKeySequence& key, auto slot) {
    auto* a = new QAction(icon, text, this);
    if (!key.isEmpty()) a->setShortcut(key);
    connect(a, &QAction::triggered, this, slot);
    return a;
  };
  QStyle* st = style();
  a_->open = make(tr("&Open…"), st->standardIcon(QStyle::SP_DialogOpenButton), QKeySequence::Open, &MainWindow::openFiles);
  a_->open->setToolTip(tr("Open surfaces, tet meshes, images, molecules or a session"));
  a_->openExample = make(tr("Open the &example"), icons::kind(DataKind::Surface), {}, [this] {
    for (const QString& dir : {QApplication::applicationDirPath() + QStringLiteral("/../share/bimesh/examples"), QStringLiteral(BIMESH_SOURCE_EXAMPLES_DIR)})
      if (QFileInfo::exists(dir + QStringLiteral("/single-TT.off"))) return openPaths({dir + QStringLiteral("/single-TT.off")});
    QMessageBox::information(this, tr("Example"), tr("The bundled example single-TT.off was not found."));
  });
  a_->save = make(tr("&Save"), st->standardIcon(QStyle::SP_DialogSaveButton), QKeySequence::Save, &MainWindow::saveCurrent);
  a_->saveAs = make(tr("Save &As / Export…"), QIcon(), QKeySequence::SaveAs, &MainWindow::saveCurrentAs);
  a_->openSession = make(tr("Open Se&ssion…"), icons::named(QStringLiteral("session")), {}, &MainWindow::openSession);
  a_->saveSession = make(tr("Save Sess&ion…"), QIcon(), QKeySequence(tr("Ctrl+Alt+S")), &MainWindow::saveSession);
  a_->exportPipeline = make(tr("Export &Pipeline…"), icons::named(QStringLiteral("pipeline")), {}, &MainWindow::exportPipeline);
  a_->exportPipeline->setToolTip(tr("Write the STEPS.json that `bimesh pipeline` replays to make the current model again"));
  a_->quit = make(tr("&Quit"), QIcon(), QKeySequence::Quit, &QWidget::close);

  QUndoStack* undo = studio_.document().undoStack();
  a_->undo = undo->createUndoAction(this, tr("&Undo"));
  a_->undo->setShortcut(QKeySequence::Undo);
  a_->undo->setIcon(st->standardIcon(QStyle::SP_ArrowBack));
  a_->redo = undo->createRedoAction(this, tr("&Redo"));
  a_->redo->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
  a_->redo->setIcon(st->standardIcon(QStyle::SP_ArrowForward));
  a_->rename = make(tr("Re&name"), QIcon(), QKeySequence(Qt::Key_F2), [this] { models_->renameCurrent(); });
  a_->color = make(tr("&Colour…"), icons::named(QStringLiteral("colour")), {}, [this] { models_->chooseColor(); });
  a_->remove = make(tr("&Delete"), icons::named(QStringLiteral("delete")), {}, [this] { models_->deleteSelected(); });
  a_->transform = make(tr("&Transform…"), icons::named(QStringLiteral("transform")), QKeySequence(tr("Ctrl+T")), &MainWindow::transformCurrent);
  a_->budget = make(tr("History &Memory…"), QIcon(), {}, [this] {
    Document& doc = studio_.document();
    bool ok = false;
    const int mb = QInputDialog::getInt(this, tr("History memory"),
                                        tr("Data kept only for undo may use up to (MB); it now uses %1 MB:")
                                            .arg(double(doc.historyBytes()) / 1e6, 0, 'f', 1),
                                        int(doc.historyBudget() >> 20), 16, 1 << 20, 64, &ok);
    if (ok) doc.setHistoryBudget(qint64(mb) << 20);
  });

  a_->tools = new QActionGroup(this);
  auto tool = [this](const QString& text, const QString& icon, Viewport::Tool t, const QString& tip) {
    auto* a = new QAction(icons::named(icon), text, a_->tools);
    a->setCheckable(true);
    a->setToolTip(tip);
    connect(a, &QAction::triggered, this, [this, t] { viewport_->setTool(t); });
    return a;
  };
  a_->navigate = tool(tr("&Navigate"), QStringLiteral("navigate"), Viewport::Tool::Navigate,
                      tr("Left: rotate · Shift+left or middle: pan · right or wheel: zoom · Ctrl+left: zoom to a box · double-click: centre"));
  a_->pick = tool(tr("&Pick Faces"), QStringLiteral("pick"), Viewport::Tool::PickFaces, tr("Click a face of the current surface (Shift adds, Ctrl removes)"));
  a_->rectangle = tool(tr("&Rectangle Select"), QStringLiteral("rectangle"), Viewport::Tool::RectangleSelect,
                       tr("Drag a rectangle over the faces that face you (Shift adds, Ctrl removes); right-drag rotates"));
  a_->brush = tool(tr("&Brush Select"), QStringLiteral("brush"), Viewport::Tool::BrushSelect, tr("Paint faces (Ctrl removes); right-drag rotates"));
  a_->zoomBox = tool(tr("&Zoom to Region"), QStringLiteral("zoom-box"), Viewport::Tool::ZoomToRegion, tr("Drag a rectangle to zoom onto it"));
  a_->navigate->setChecked(true);
  a_->grow = make(tr("&Grow Selection"), icons::named(QStringLiteral("grow")), QKeySequence(tr("Ctrl++")), [this] { selection_->grow(current_); });
  a_->shrink = make(tr("&Shrink Selection"), icons::named(QStringLiteral("shrink")), QKeySequence(tr("Ctrl+-")), [this] { selection_->shrink(current_); });
  a_->invert = make(tr("&Invert Selection"), icons::named(QStringLiteral("invert")), QKeySequence(tr("Ctrl+I")), [this] { selection_->invert(current_); });
  a_->clearSelection = make(tr("&Clear Selection"), QIcon(), QKeySequence(tr("Ctrl+Shift+A")), [this] { selection_->clear(current_); });

  a_->modes = new QActionGroup(this);
  auto mode = [this](const QString& text, const QString& icon, DisplayMode m, const QKeySequence& key) {
    auto* a = new QAction(icons::named(icon), text, a_->modes);
    a->setCheckable(true);
    a->setShortcut(key);
    a->setData(int(m));
    connect(a, &QAction::triggered, this, [this, m] { viewport_->setDisplayMode(m); });
    return a;
  };
  a_->points = mode(tr("&Points"), QStringLiteral("points"), DisplayMode::Points, QKeySequence(tr("1")));
  a_->edges = mode(tr("&Edges"), QStringLiteral("edges"), DisplayMode::Edges, QKeySequence(tr("2")));
  a_->faces = mode(tr("&Faces"), QStringLiteral("faces"), DisplayMode::Faces, QKeySequence(tr("3")));
  a_->facesEdges = mode(tr("Faces &and Edges"), QStringLiteral("faces-edges"), DisplayMode::FacesAndEdges, QKeySequence(tr("4")));
  a_->faces->setChecked(true);
  a_->shadings = new QActionGroup(this);
  a_->flat = new QAction(icons::named(QStringLiteral("flat")), tr("F&lat Shading"), a_->shadings);
  a_->smooth = new QAction(icons::named(QStringLiteral("smooth")), tr("S&mooth Shading"), a_->shadings);
  a_->flat->setCheckable(true);
  a_->smooth->setCheckable(true);
  a_->flat->setChecked(true);
  connect(a_->flat, &QAction::triggered, this, [this] { viewport_->setShading(Shading::Flat); });
  connect(a_->smooth, &QAction::triggered, this, [this] { viewport_->setShading(Shading::Smooth); });
  a_->bbox = make(tr("&Bounding Box"), icons::named(QStringLiteral("bbox")), QKeySequence(tr("B")), [this](bool on) { viewport_->setBoundingBoxVisible(on); });
  a_->bbox->setCheckable(true);
  a_->quality = make(tr("Colour by &Quality"), icons::named(QStringLiteral("quality")), QKeySequence(tr("Q")), [this](bool on) {
    viewport_->setQualityColors(on);
    legend_->setVisible(on);
  });
  a_->quality->setCheckable(true);
  a_->quality->setToolTip(tr("Colour triangles by their smallest angle and tets by their smallest dihedral angle"));
  a_->clip = make(tr("&Cross-Section"), icons::named(QStringLiteral("clip")), QKeySequence(tr("C")), [this](bool on) {
    crossSection_->setEnabledCut(on);
    if (on) crossDock_->show(), crossDock_->raise();
  });
  a_->clip->setCheckable(true);
  a_->fit = make(tr("&Fit to View"), icons::named(QStringLiteral("fit")), QKeySequence(tr("F")), [this] { viewport_->fitToView(); });
  auto view = [&](const QString& text, const QString& icon, Viewport::StandardView v, const QKeySequence& key) {
    return make(text, icons::named(icon), key, [this, v] { viewport_->setStandardView(v); });
  };
  a_->viewPX = view(tr("View from +X"), QStringLiteral("view-x"), Viewport::StandardView::PlusX, QKeySequence(tr("X")));
  a_->viewMX = view(tr("View from −X"), QStringLiteral("view-x"), Viewport::StandardView::MinusX, QKeySequence(tr("Shift+X")));
  a_->viewPY = view(tr("View from +Y"), QStringLiteral("view-y"), Viewport::StandardView::PlusY, QKeySequence(tr("Y")));
  a_->viewMY = view(tr("View from −Y"), QStringLiteral("view-y"), Viewport::StandardView::MinusY, QKeySequence(tr("Shift+Y")));
  a_->viewPZ = view(tr("View from +Z"), QStringLiteral("view-z"), Viewport::StandardView::PlusZ, QKeySequence(tr("Z")));
  a_->viewMZ = view(tr("View from −Z"), QStringLiteral("view-z"), Viewport::StandardView::MinusZ, QKeySequence(tr("Shift+Z")));
  a_->viewIso = view(tr("&Isometric View"), QStringLiteral("view-iso"), Viewport::StandardView::Isometric, QKeySequence(tr("I")));
  a_->plugins = make(tr("&Plugins…"), icons::named(QStringLiteral("plugins")), {}, &MainWindow::showPlugins);
  a_->about = make(tr("&About bimesh studio"), QIcon(), {}, [this] {
    QMessageBox::about(this, tr("About bimesh studio"),
                       tr("<b>bimesh studio %1</b> (stage API %2)<p>Quality surface and tetrahedral meshes from biomedical "
                          "data, after the BIMoS toolkit (Yu et al.).</p><p>Every step can be undone, and File › Export "
                          "Pipeline writes what <tt>bimesh pipeline</tt> replays.</p>")
                           .arg(QStringLiteral(BIMESH_VERSION))
                           .arg(kStageApiVersion));
  });
}

void MainWindow::buildDocks() {
  Document& doc = studio_.document();
  models_ = new ModelsDock(doc, this);
  models_->setContextActions({a_->saveAs, a_->transform, a_->exportPipeline});
  dock(tr("Models"), QStringLiteral("modelsDock"), models_, Qt::LeftDockWidgetArea);
  history_ = new QUndoView(doc.undoStack(), this);
  history_->setObjectName(QStringLiteral("history"));
  history_->setEmptyLabel(tr("<opened>"));
  dock(tr("History"), QStringLiteral("historyDock"), history_, Qt::LeftDockWidgetArea);
  panel_ = new StagePanel(studio_, this);
  panel_->setObjectName(QStringLiteral("stagePanel"));
  panelDock_ = dock(tr("Stage"), QStringLiteral("stageDock"), panel_, Qt::RightDockWidgetArea);
  quality_ = new QualityDock(doc, *qualityCache_, this);
  qualityDock_ = dock(tr("Quality"), QStringLiteral("qualityDock"), quality_, Qt::RightDockWidgetArea);
  crossSection_ = new CrossSectionDock(this);
  crossDock_ = dock(tr("Cross-Section"), QStringLiteral("crossSectionDock"), crossSection_, Qt::RightDockWidgetArea);
  tabifyDockWidget(panelDock_, qualityDock_);
  tabifyDockWidget(qualityDock_, crossDock_);
  panelDock_->raise();
  info_ = new InfoDock(doc, studio_.log(), this);
  QDockWidget* infoDock = dock(tr("Information and Log"), QStringLiteral("infoDock"), info_, Qt::BottomDockWidgetArea);
  // Side panels run the full height; the log stays a strip under the 3D view.
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  resizeDocks({infoDock}, {150}, Qt::Vertical);
  resizeDocks({panelDock_, findChild<QDockWidget*>(QStringLiteral("modelsDock"))}, {390, 340}, Qt::Horizontal);
  connect(models_, &ModelsDock::currentModelChanged, this, &MainWindow::setCurrentModel);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(a_->open);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  file->addAction(a_->openExample);
  file->addSeparator();
  file->addAction(a_->save);
  file->addAction(a_->saveAs);
  file->addSeparator();
  file->addAction(a_->openSession);
  file->addAction(a_->saveSession);
  file->addAction(a_->exportPipeline);
  file->addSeparator();
  file->addAction(a_->quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(a_->undo);
  edit->addAction(a_->redo);
  edit->addSeparator();
  edit->addAction(a_->rename);
  edit->addAction(a_->color);
  edit->addAction(a_->transform);
  edit->addAction(a_->remove);
  edit->addSeparator();
  QMenu* sel = edit->addMenu(tr("&Selection"));
  sel->addActions(a_->tools->actions());
  sel->addSeparator();
  sel->addActions({a_->grow, a_->shrink, a_->invert, a_->clearSelection});
  edit->addSeparator();
  edit->addAction(a_->budget);

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  viewMenu_->addActions(a_->modes->actions());
  viewMenu_->addSeparator();
  viewMenu_->addActions(a_->shadings->actions());
  viewMenu_->addSeparator();
  viewMenu_->addActions({a_->bbox, a_->quality, a_->clip});
  viewMenu_->addSeparator();
  viewMenu_->addActions({a_->fit, a_->viewIso, a_->viewPX, a_->viewMX, a_->viewPY, a_->viewMY, a_->viewPZ, a_->viewMZ});
  viewMenu_->addSeparator();
  QMenu* docks = viewMenu_->addMenu(tr("&Panels"));
  for (QDockWidget* d : findChildren<QDockWidget*>()) docks->addAction(d->toggleViewAction());
  viewMenu_->addMenu(new LanguageMenu(this));

  stagesMenu_ = menuBar()->addMenu(tr("&Stages"));
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(a_->plugins);
  help->addAction(a_->about);

  auto bar = [this](const QString& title, const QString& name) {
    QToolBar* t = addToolBar(title);
    t->setObjectName(name);
    t->setIconSize(QSize(22, 22));
    return t;
  };
  QToolBar* fileBar = bar(tr("File"), QStringLiteral("fileToolBar"));
  fileBar->addActions({a_->open, a_->save, a_->undo, a_->redo});
  QToolBar* viewBar = bar(tr("View"), QStringLiteral("viewToolBar"));
  viewBar->addActions(a_->modes->actions());
  viewBar->addSeparator();
  viewBar->addActions(a_->shadings->actions());
  viewBar->addSeparator();
  viewBar->addActions({a_->bbox, a_->quality, a_->clip, a_->fit, a_->viewIso, a_->viewPX, a_->viewPY, a_->viewPZ});
  QToolBar* selBar = bar(tr("Selection"), QStringLiteral("selectionToolBar"));
  selBar->addActions(a_->tools->actions());
  selBar->addActions({a_->grow, a_->shrink, a_->invert});
  auto* brushSize = new QSpinBox(selBar);
  brushSize->setRange(2, 200);
  brushSize->setValue(24);
  brushSize->setSuffix(tr(" px"));
  brushSize->setToolTip(tr("Brush radius"));
  connect(brushSize, &QSpinBox::valueChanged, viewport_, &Viewport::setBrushRadius);
  selBar->addWidget(brushSize);
}

void MainWindow::buildStageMenus() {
  // Every stage the plugins provide, grouped by category; nothing here knows a stage by name.
  std::map<QString, std::vector<StagePtr>> byCategory;
  for (const StagePtr& s : studio_.registry().stages()) byCategory[stageCategory(s->info())].push_back(s);
  // Left to right and top to bottom in pipeline order (molecule, image, surface: remesh first,
  // volume mesh), then the other categories by name and stages by id.
  const auto rank = [](const StagePtr& s) { return pipelineRank(s->info().id); };
  std::vector<std::pair<int, QString>> categories;
  for (auto& [category, stages] : byCategory) {
    std::stable_sort(stages.begin(), stages.end(), [&](const StagePtr& a, const StagePtr& b) { return rank(a) < rank(b); });
    categories.emplace_back(rank(stages.front()), category);
  }
  std::sort(categories.begin(), categories.end());
  // The stages share the first row with the file buttons, and the view and selection tools get
  // a row of their own: in one row they overflow a 1280 px window and hide the last stages.
  auto* stageBar = new QToolBar(tr("Stages"), this);
  QToolBar* viewBar = findChild<QToolBar*>(QStringLiteral("viewToolBar"));
  insertToolBar(viewBar, stageBar);
  insertToolBarBreak(viewBar);
  stageBar->setObjectName(QStringLiteral("stageToolBar"));
  stageBar->setIconSize(QSize(22, 22));
  stageBar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  if (byCategory.empty()) stagesMenu_->addAction(tr("(no stage plugins loaded)"))->setEnabled(false);
  for (const auto& [categoryRank, category] : categories) {
    const std::vector<StagePtr>& stages = byCategory[category];
    QMenu* menu = stagesMenu_->addMenu(icons::category(category), category);
    for (const StagePtr& s : stages) {
      const StageInfo& info = s->info();
      QAction* a = menu->addAction(icons::category(category), stageTitle(info) + QStringLiteral("…"));
      a->setToolTip(stageText(info, info.help));
      a->setStatusTip(stageText(info, info.help));
      a->setObjectName(QStringLiteral("stage:") + QString::fromStdString(info.id));
      const QString id = QString::fromStdString(info.id);
      connect(a, &QAction::triggered, this, [this, id] { showStage(id); });
      addAction(a);  // keeps it reachable for tests and shortcuts
    }
    auto* button = new QToolButton(stageBar);
    button->setText(category);
    button->setIcon(icons::category(category));
    button->setMenu(menu);
    button->setPopupMode(QToolButton::InstantPopup);
    button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    stageBar->addWidget(button);
  }
}

void MainWindow::showStage(const QString& id) {
  panel_->setStage(id);
  panelDock_->show();
  panelDock_->raise();
}

void MainWindow::setCurrentModel(ModelId id) {
  current_ = id;
  const Model* m = studio_.document().model(id);
  ModelId surface = id;
  if (m && m->data.kind() == DataKind::Selection) surface = m->source;
  panel_->setCurrentModel(id);
  quality_->setModel(m && m->data.kind() == DataKind::Selection ? surface : id);
  info_->setModel(id);
  info_->slicesBox()->setImage(id, m ? m->data.get<ImageVolume>() : nullptr, viewport_->imageSlices(id));
  viewport_->setSelectionTarget(surface);
  current_ = surface;
  if (const Model* s = studio_.document().model(surface)) {
    const QualityScale scale = qualityScaleFor(s->data.kind());
    legend_->setScale(scale.measure, scale.lo, scale.hi);
  }
}

void MainWindow::openFiles() {
  QSettings settings;
  const QString dir = settings.value(QStringLiteral("lastDirectory"), QDir::homePath()).toString();
  const QStringList files = QFileDialog::getOpenFileNames(this, tr("Open"), dir, readFilter());
  if (files.isEmpty()) return;
  settings.setValue(QStringLiteral("lastDirectory"), QFileInfo(files.front()).absolutePath());
  openPaths(files);
}

void MainWindow::openPaths(const QStringList& paths) {
  QStringList meshes;
  for (const QString& p : paths) {
    if (isSessionFile(p)) startSession(p);
    else meshes << p;
  }
  if (!meshes.isEmpty()) studio_.openFiles(meshes);
}

void MainWindow::saveCurrent() {
  const Model* m = studio_.document().model(current_);
  if (!m) return;
  if (m->filePath.isEmpty() || !canWrite(m->filePath.toStdString(), m->data.kind())) return saveCurrentAs();
  studio_.saveModel(m->id, m->filePath);
}

void MainWindow::saveCurrentAs() {
  const Model* m = studio_.document().model(current_);
  if (!m) {
    statusBar()->showMessage(tr("Choose a model to save"), 4000);
    return;
  }
  const auto filters = writeFilters(m->data.kind());
  if (filters.empty()) {
    QMessageBox::information(this, tr("Save"), tr("No file format can hold a %1 yet.").arg(QString::fromLatin1(toString(m->data.kind()))));
    return;
  }
  QStringList names;
  for (const auto& [name, options] : filters) names << name;
  QSettings settings;
  const QString dir = m->filePath.isEmpty() ? settings.value(QStringLiteral("lastDirectory"), QDir::homePath()).toString() : QFileInfo(m->filePath).absolutePath();
  QString chosen;
  QString path = QFileDialog::getSaveFileName(this, tr("Save %1").arg(m->name), QDir(dir).filePath(m->name + defaultExtension(m->data.kind())),
                                              names.join(QStringLiteral(";;")), &chosen);
  if (path.isEmpty()) return;
  WriteOptions options;
  for (const auto& [name, o] : filters)
    if (name == chosen) options = o;
  if (!formatForPath(path.toStdString())) path += defaultExtension(m->data.kind());
  if (!canWrite(path.toStdString(), m->data.kind())) {
    QMessageBox::warning(this, tr("Save"), tr("%1: this format cannot hold a %2").arg(QFileInfo(path).fileName(), QString::fromLatin1(toString(m->data.kind()))));
    return;
  }
  settings.setValue(QStringLiteral("lastDirectory"), QFileInfo(path).absolutePath());
  studio_.saveModel(m->id, path, options);
}

void MainWindow::startSession(const QString& file) {
  if (studio_.document().isModified() &&
      QMessageBox::question(this, tr("Open session"), tr("Opening a session replaces the models and history. Continue?")) != QMessageBox::Yes)
    return;
  SessionPlan plan;
  try {
    plan = readSession(file);
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot open session"), QString::fromUtf8(e.what()));
    studio_.log().error(QString::fromUtf8(e.what()));
    return;
  }
  auto* job = new SessionJob(std::move(plan), studio_.registry(), file, this);
  jobs_->add(job);
  connect(job, &Job::finished, this, [this, job, file] {
    const QStringList problems = job->apply(studio_.document());
    for (const QString& p : problems) studio_.log().warning(p);
    if (!job->cancelRequested()) {
      sessionFile_ = file;
      addRecent(file);
      studio_.log().info(tr("Opened session %1").arg(QDir::toNativeSeparators(file)));
      viewport_->setStandardView(Viewport::StandardView::Isometric);
    }
    if (!problems.isEmpty()) QMessageBox::warning(this, tr("Session"), problems.join(QLatin1Char('\n')));
    refreshTitle();
    job->deleteLater();
  });
  job->start(studio_.ioPool());
}

void MainWindow::openSession() {
  QSettings settings;
  const QString file = QFileDialog::getOpenFileName(this, tr("Open session"), settings.value(QStringLiteral("lastDirectory")).toString(),
                                                    tr("bimesh sessions (*.%1);;All files (*)").arg(QLatin1String(kSessionSuffix)));
  if (!file.isEmpty()) startSession(file);
}

void MainWindow::saveSession() {
  QString file = QFileDialog::getSaveFileName(this, tr("Save session"), sessionFile_.isEmpty() ? QDir::homePath() + QStringLiteral("/untitled.") + QLatin1String(kSessionSuffix) : sessionFile_,
                                              tr("bimesh sessions (*.%1)").arg(QLatin1String(kSessionSuffix)));
  if (file.isEmpty()) return;
  if (!file.endsWith(QLatin1Char('.') + QLatin1String(kSessionSuffix))) file += QLatin1Char('.') + QLatin1String(kSessionSuffix);
  try {
    bimesh::studio::saveSession(studio_.document(), file);
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot save the session"), QString::fromUtf8(e.what()));
    studio_.log().error(QString::fromUtf8(e.what()));
    return;
  }
  sessionFile_ = file;
  studio_.document().undoStack()->setClean();
  addRecent(file);
  studio_.log().info(tr("Saved session %1").arg(QDir::toNativeSeparators(file)));
  refreshTitle();
}

void MainWindow::exportPipeline() {
  const Model* m = studio_.document().model(current_);
  if (!m) {
    statusBar()->showMessage(tr("Choose the model the pipeline should make"), 4000);
    return;
  }
  QSettings settings;
  const QString dir = settings.value(QStringLiteral("lastDirectory"), QDir::homePath()).toString();
  const QString file = QFileDialog::getSaveFileName(this, tr("Export pipeline for %1").arg(m->name), QDir(dir).filePath(QStringLiteral("steps.json")),
                                                    tr("Pipelines (*.json)"));
  if (file.isEmpty()) return;
  const QString ext = m->filePath.isEmpty() || !canWrite(m->filePath.toStdString(), m->data.kind()) ? defaultExtension(m->data.kind())
                                                                                                    : QLatin1Char('.') + QFileInfo(m->filePath).suffix();
  QString base = m->name;
  base.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9._-]+")), QStringLiteral("_"));
  PipelinePlan plan;
  try {
    PipelineOptions options;
    options.registry = &studio_.registry();
    plan = planPipeline(studio_.document(), {{m->id, base + QStringLiteral("_replayed") + ext}}, file, options);
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot export the pipeline"), QString::fromUtf8(e.what()));
    studio_.log().error(tr("Export pipeline: %1").arg(QString::fromUtf8(e.what())));
    return;
  }
  for (const QString& n : plan.notes) studio_.log().info(n);
  auto* job = new TaskJob(tr("Export pipeline"), [plan, file](ProgressSink&) {
    writePipeline(plan, file);
    return QString();
  }, this);
  jobs_->add(job);
  connect(job, &Job::finished, this, [this, job, file] {
    if (job->error().isEmpty())
      studio_.log().info(tr("Wrote %1; replay it with: bimesh pipeline %2").arg(QDir::toNativeSeparators(file), QFileInfo(file).fileName()));
    else
      QMessageBox::warning(this, tr("Cannot export the pipeline"), job->error());
    job->deleteLater();
  });
  job->start(studio_.ioPool());
}

void MainWindow::transformCurrent() {
  const Model* m = studio_.document().model(current_);
  if (!m || (m->data.kind() != DataKind::Surface && m->data.kind() != DataKind::TetMesh)) {
    statusBar()->showMessage(tr("Choose a surface or tet mesh to transform"), 4000);
    return;
  }
  TransformDialog dialog(m->data.bounds(), this);
  if (dialog.exec() != QDialog::Accepted) return;
  const ModelId id = m->id;
  const Data input = m->data;
  const Eigen::Matrix4d t = dialog.transform();
  const QString text = dialog.description();
  // Large meshes take a moment: transform in the background, commit as one step.
  auto result = std::make_shared<Data>();
  auto* job = new TaskJob(text, [input, t, result](ProgressSink&) {
    *result = transformData(input, t);
    return QString();
  }, this);
  jobs_->add(job);
  connect(job, &Job::finished, this, [this, job, id, result, text] {
    Document& doc = studio_.document();
    if (job->error().isEmpty() && doc.model(id)) {
      const std::string node = doc.provenance().addEdit(text, *result, doc.model(id)->name);
      doc.replaceData(id, *result, node, text);
    } else if (!job->error().isEmpty()) {
      studio_.log().error(job->error());
    }
    job->deleteLater();
  });
  job->start(studio_.ioPool());
}

void MainWindow::showPlugins() {
  PluginsDialog dialog(studio_.plugins().plugins(), PluginManager::defaultSearchPath(), this);
  dialog.exec();
}

void MainWindow::addRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(QStringLiteral("recentFiles"), recent);
  refreshRecent();
}

void MainWindow::refreshRecent() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
  for (const QString& path : recent) {
    QAction* a = recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] { openPaths({path}); });
    a->setToolTip(path);
    a->setEnabled(QFileInfo::exists(path));
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::refreshTitle() {
  const QString name = sessionFile_.isEmpty() ? tr("untitled") : QFileInfo(sessionFile_).fileName();
  setWindowTitle(tr("%1[*] — bimesh studio").arg(name));
  setWindowModified(studio_.document().isModified());
}

void MainWindow::readSettings() {
  QSettings s;
  if (!restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray())) resize(1280, 800);
  restoreState(s.value(QStringLiteral("window/state")).toByteArray(), kWindowStateVersion);
  const int mode = s.value(QStringLiteral("view/mode"), int(DisplayMode::Faces)).toInt();
  for (QAction* a : a_->modes->actions())
    if (a->data().toInt() == mode) a->trigger();
  if (s.value(QStringLiteral("view/smooth"), false).toBool()) a_->smooth->trigger();
  if (s.value(QStringLiteral("view/boundingBox"), false).toBool()) a_->bbox->trigger();
  studio_.document().setHistoryBudget(s.value(QStringLiteral("history/budgetMB"), 2048).toLongLong() << 20);
}

void MainWindow::writeSettings() {
  QSettings s;
  s.setValue(QStringLiteral("window/geometry"), saveGeometry());
  s.setValue(QStringLiteral("window/state"), saveState(kWindowStateVersion));
  s.setValue(QStringLiteral("view/mode"), int(viewport_->displayMode()));
  s.setValue(QStringLiteral("view/smooth"), viewport_->shading() == Shading::Smooth);
  s.setValue(QStringLiteral("view/boundingBox"), viewport_->boundingBoxVisible());
  s.setValue(QStringLiteral("history/budgetMB"), studio_.document().historyBudget() >> 20);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (studio_.document().isModified() && !studio_.document().models().empty()) {
    const auto answer = QMessageBox::question(this, tr("Quit"), tr("Save the session before quitting?"),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel) {
      event->ignore();
      return;
    }
    if (answer == QMessageBox::Save) {
      saveSession();
      if (studio_.document().isModified()) {
        event->ignore();
        return;
      }
    }
  }
  writeSettings();
  studio_.cancelAndWaitForJobs();
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) paths << url.toLocalFile();
  openPaths(paths);
  event->acceptProposedAction();
}

}  // namespace bimesh::studio
