#pragma once
// The document's models as a tree: derived results under the model they came from. The name is
// editable, the check box shows or hides, the swatch is the model's colour; every edit goes
// through the document (one undo step each).

#include "document/Model.h"

#include <QAbstractItemModel>

namespace bimesh::studio {

class Document;

class ModelTreeModel : public QAbstractItemModel {
  Q_OBJECT
public:
  enum Column { Name, Summary, ColumnCount };
  static constexpr int IdRole = Qt::UserRole + 1;

  explicit ModelTreeModel(Document& doc, QObject* parent = nullptr);

  QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
  QModelIndex parent(const QModelIndex& child) const override;
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  ModelId idAt(const QModelIndex& index) const { return index.isValid() ? ModelId(index.internalId()) : 0; }
  QModelIndex indexOf(ModelId id, int column = 0) const;
  // What the row shows: a result's name without the start it repeats from the model it came
  // from ("cell · Remesh surface" under "cell" shows "Remesh surface"); the tree shows the rest.
  QString displayName(ModelId id) const;

private:
  // Children of a model (0: the top level), in document order.
  std::vector<ModelId> childrenOf(ModelId id) const;
  ModelId parentOf(ModelId id) const;
  Document& doc_;
};

}  // namespace bimesh::studio
