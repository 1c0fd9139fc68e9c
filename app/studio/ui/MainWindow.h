#pragma once
// The main window of bimesh-studio: the 3D view in the middle, docks for models, the stage
// panel, quality, cross-section, information/log and history; menus and toolbars for files,
// editing, selection, views and every loaded stage by category.

#include "document/Model.h"

#include <QMainWindow>
#include <QStringList>

class QAction;
class QActionGroup;
class QDockWidget;
class QMenu;
class QUndoView;

namespace bimesh::studio {

class ColorLegend;
class CrossSectionDock;
class InfoDock;
class JobsBar;
class ModelsDock;
class QualityCache;
class QualityDock;
class SelectionController;
class StagePanel;
class Studio;
class Viewport;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(Studio& studio, QWidget* parent = nullptr);
  ~MainWindow() override;

  Studio& studio() { return studio_; }
  Viewport* viewport() const { return viewport_; }
  StagePanel* stagePanel() const { return panel_; }
  ModelsDock* modelsDock() const { return models_; }
  QualityDock* qualityDock() const { return quality_; }
  CrossSectionDock* crossSectionDock() const { return crossSection_; }
  SelectionController* selection() const { return selection_; }
  // Shows the dock of a stage's panel with that stage.
  void showStage(const QString& id);
  // Opens model files and sessions (by their name or first bytes).
  void openPaths(const QStringList& paths);

public slots:
  void openFiles();
  void saveCurrentAs();
  void saveCurrent();
  void openSession();
  void saveSession();
  void exportPipeline();
  void transformCurrent();
  void showPlugins();

protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void buildActions();
  void buildMenus();
  void buildDocks();
  void buildStageMenus();
  void setCurrentModel(ModelId id);
  void addRecent(const QString& path);
  void refreshRecent();
  void refreshTitle();
  void readSettings();
  void writeSettings();
  void startSession(const QString& file);
  QDockWidget* dock(const QString& title, const QString& name, QWidget* content, Qt::DockWidgetArea area);

  Studio& studio_;
  QualityCache* qualityCache_;
  SelectionController* selection_;
  Viewport* viewport_;
  ColorLegend* legend_;
  ModelsDock* models_;
  StagePanel* panel_;
  QualityDock* quality_;
  CrossSectionDock* crossSection_;
  InfoDock* info_;
  QUndoView* history_;
  JobsBar* jobs_;
  QDockWidget* panelDock_ = nullptr;
  QDockWidget* qualityDock_ = nullptr;
  QDockWidget* crossDock_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QMenu* stagesMenu_ = nullptr;
  QString sessionFile_;
  ModelId current_ = 0;

  struct Actions;
  Actions* a_;
};

}  // namespace bimesh::studio
