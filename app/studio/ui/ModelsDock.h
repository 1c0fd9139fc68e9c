#pragma once
// The models dock: the tree of models and derived results, with rename (F2 or double-click),
// show/hide (check box), colour, delete and a context menu.

#include "document/Model.h"

#include <QWidget>

class QTreeView;
class QMenu;

namespace bimesh::studio {

class Document;
class ModelTreeModel;

class ModelsDock : public QWidget {
  Q_OBJECT
public:
  explicit ModelsDock(Document& doc, QWidget* parent = nullptr);

  ModelId currentModel() const;
  std::vector<ModelId> selectedModels() const;
  void setCurrentModel(ModelId id);
  QTreeView* view() const { return view_; }
  // Actions shown in the context menu besides the dock's own (save, transform, stages...).
  void setContextActions(QList<QAction*> actions) { contextActions_ = std::move(actions); }

public slots:
  void chooseColor();
  void deleteSelected();
  void renameCurrent();

signals:
  void currentModelChanged(bimesh::studio::ModelId id);

private:
  Document& doc_;
  ModelTreeModel* model_;
  QTreeView* view_;
  QList<QAction*> contextActions_;
  ModelId current_ = 0;
};

}  // namespace bimesh::studio
