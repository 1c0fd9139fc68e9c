#pragma once
// The plugins found at start-up, loaded or refused, as a table: status, id, name, version,
// stage API, stages, file and the reason a plugin was not loaded.

#include <bimesh/plugin/PluginManager.h>

#include <QAbstractTableModel>

#include <vector>

namespace bimesh::studio {

class PluginListModel : public QAbstractTableModel {
  Q_OBJECT
public:
  // The problem comes early: it is what a user opens this dialog for.
  enum Column { Status, File, Id, Version, Api, Error, Stages, Name, ColumnCount };
  explicit PluginListModel(std::vector<PluginRecord> records, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  const PluginRecord& record(int row) const { return records_[std::size_t(row)]; }
  int failureCount() const;

private:
  std::vector<PluginRecord> records_;
};

}  // namespace bimesh::studio
