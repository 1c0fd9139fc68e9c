#include "ui/ModelsDock.h"

#include "document/Document.h"
#include "ui/Icons.h"
#include "ui/ModelTreeModel.h"

#include <QAction>
#include <QColorDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QMenu>
#include <QToolButton>
#include <QTreeView>
#include <QVBoxLayout>

namespace bimesh::studio {

ModelsDock::ModelsDock(Document& doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  model_ = new ModelTreeModel(doc, this);
  view_ = new QTreeView(this);
  view_->setObjectName(QStringLiteral("modelsTree"));
  view_->setModel(model_);
  view_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  view_->setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
  view_->setContextMenuPolicy(Qt::CustomContextMenu);
  // Names come first: their column fits the longest, the sizes take what is left (and the
  // view scrolls sideways only when a chain is very deep).
  view_->header()->setStretchLastSection(true);
  view_->header()->setSectionResizeMode(ModelTreeModel::Name, QHeaderView::ResizeToContents);
  view_->setUniformRowHeights(true);
  // Each stage nests its result one level deeper: a narrower step keeps a remesh → tets →
  // smoothing chain readable in the dock's default width.
  view_->setIndentation(12);

  auto* buttons = new QHBoxLayout;
  auto addButton = [&](const QIcon& icon, const QString& tip, auto slot) {
    auto* b = new QToolButton(this);
    b->setIcon(icon);
    b->setToolTip(tip);
    b->setAutoRaise(true);
    connect(b, &QToolButton::clicked, this, slot);
    buttons->addWidget(b);
  };
  addButton(icons::named(QStringLiteral("colour")), tr("Colour of the selected models…"), &ModelsDock::chooseColor);
  addButton(icons::named(QStringLiteral("delete")), tr("Delete the selected models (Del)"), &ModelsDock::deleteSelected);
  buttons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(view_);
  layout->addLayout(buttons);

  auto* del = new QAction(tr("Delete"), this);
  del->setShortcut(QKeySequence::Delete);
  del->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  connect(del, &QAction::triggered, this, &ModelsDock::deleteSelected);
  view_->addAction(del);

  connect(model_, &QAbstractItemModel::modelReset, this, [this] {
    view_->expandAll();
    if (doc_.model(current_)) setCurrentModel(current_);
    else if (!doc_.models().empty()) setCurrentModel(doc_.models().back().id);
    else emit currentModelChanged(current_ = 0);
  });
  connect(view_->selectionModel(), &QItemSelectionModel::currentChanged, this, [this](const QModelIndex& i) {
    const ModelId id = model_->idAt(i);
    if (id && id != current_) {
      current_ = id;
      emit currentModelChanged(id);
    }
  });
  connect(view_, &QTreeView::customContextMenuRequested, this, [this](const QPoint& pos) {
    if (!model_->idAt(view_->indexAt(pos))) return;
    QMenu menu(this);
    menu.addAction(tr("Rename"), this, &ModelsDock::renameCurrent);
    menu.addAction(icons::named(QStringLiteral("colour")), tr("Colour…"), this, &ModelsDock::chooseColor);
    const ModelId id = currentModel();
    if (const Model* m = doc_.model(id); m && m->data.kind() != DataKind::Selection)
      menu.addAction(m->visible ? tr("Hide") : tr("Show"), this, [this, id] { doc_.setVisible(id, !doc_.model(id)->visible); });
    if (!contextActions_.isEmpty()) {
      menu.addSeparator();
      menu.addActions(contextActions_);
    }
    menu.addSeparator();
    menu.addAction(icons::named(QStringLiteral("delete")), tr("Delete"), this, &ModelsDock::deleteSelected);
    menu.exec(view_->viewport()->mapToGlobal(pos));
  });
}

ModelId ModelsDock::currentModel() const { return doc_.model(current_) ? current_ : 0; }

std::vector<ModelId> ModelsDock::selectedModels() const {
  std::vector<ModelId> out;
  for (const QModelIndex& i : view_->selectionModel()->selectedRows()) out.push_back(model_->idAt(i));
  if (out.empty() && currentModel()) out.push_back(currentModel());
  return out;
}

void ModelsDock::setCurrentModel(ModelId id) {
  const QModelIndex i = model_->indexOf(id);
  if (!i.isValid()) return;
  current_ = id;
  view_->selectionModel()->setCurrentIndex(i, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  emit currentModelChanged(id);
}

void ModelsDock::chooseColor() {
  const auto ids = selectedModels();
  if (ids.empty()) return;
  const QColor start = doc_.model(ids.front())->color;
  const QColor c = QColorDialog::getColor(start, this, tr("Model colour"));
  if (!c.isValid()) return;
  for (ModelId id : ids) doc_.setColor(id, c);
}

void ModelsDock::deleteSelected() {
  const auto ids = selectedModels();
  if (!ids.empty()) doc_.removeModels(ids);
}

void ModelsDock::renameCurrent() {
  const QModelIndex i = model_->indexOf(currentModel());
  if (i.isValid()) view_->edit(i);
}

}  // namespace bimesh::studio
