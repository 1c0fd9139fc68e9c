#include "ui/PluginListModel.h"

#include <bimesh/stage/Stage.h>

#include <QBrush>
#include <QFileInfo>
#include <QStringList>

#include <algorithm>

namespace bimesh::studio {

PluginListModel::PluginListModel(std::vector<PluginRecord> records, QObject* parent)
    : QAbstractTableModel(parent), records_(std::move(records)) {}

int PluginListModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : int(records_.size()); }
int PluginListModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

int PluginListModel::failureCount() const {
  return int(std::count_if(records_.begin(), records_.end(), [](const PluginRecord& r) { return !r.loaded; }));
}

QVariant PluginListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= int(records_.size())) return {};
  const PluginRecord& r = records_[std::size_t(index.row())];
  if (role == Qt::DisplayRole || role == Qt::ToolTipRole) {
    switch (index.column()) {
      case Status: return r.loaded ? (r.error.empty() ? tr("loaded") : tr("loaded, with problems")) : tr("not loaded");
      case Id: return QString::fromStdString(r.id);
      case Name: return QString::fromStdString(r.name);
      case Version: return QString::fromStdString(r.version);
      case Api:
        if (role == Qt::ToolTipRole) return tr("Built for stage API %1; this bimesh provides API %2").arg(r.api).arg(kStageApiVersion);
        return r.api;
      case Stages: {
        QStringList s;
        for (const std::string& id : r.stages) s << QString::fromStdString(id);
        return s.join(QStringLiteral(", "));
      }
      case File: return role == Qt::ToolTipRole ? QString::fromStdString(r.file) : QFileInfo(QString::fromStdString(r.file)).fileName();
      case Error: return QString::fromStdString(r.error);
    }
  }
  if (role == Qt::ForegroundRole && !r.loaded && (index.column() == Status || index.column() == Error))
    return QBrush(QColor(0xb0, 0x00, 0x20));
  if (role == Qt::ForegroundRole && index.column() == Api && r.api != kStageApiVersion) return QBrush(QColor(0xb0, 0x00, 0x20));
  return {};
}

QVariant PluginListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Status: return tr("Status");
    case Id: return tr("Id");
    case Name: return tr("Name");
    case Version: return tr("Version");
    case Api: return tr("API");
    case Stages: return tr("Stages");
    case File: return tr("File");
    case Error: return tr("Problem");
  }
  return {};
}

}  // namespace bimesh::studio
