#include "ui/ModelTreeModel.h"

#include "document/Document.h"
#include "ui/Icons.h"

#include <bimesh/image/ImageVolume.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/mesh/TetMesh.h>
#include <bimesh/molecule/Molecule.h>

namespace bimesh::studio {

ModelTreeModel::ModelTreeModel(Document& doc, QObject* parent) : QAbstractItemModel(parent), doc_(doc) {
  auto reset = [this] {
    beginResetModel();
    endResetModel();
  };
  connect(&doc_, &Document::modelAdded, this, reset);
  connect(&doc_, &Document::modelRemoved, this, reset);
  connect(&doc_, &Document::cleared, this, reset);
  connect(&doc_, &Document::modelChanged, this, [this, reset](ModelId id, int what) {
    if (what & ChangedSource) {
      reset();
      return;
    }
    const QModelIndex i = indexOf(id, Name);
    if (i.isValid()) emit dataChanged(i, indexOf(id, Summary));
  });
}

ModelId ModelTreeModel::parentOf(ModelId id) const {
  const Model* m = doc_.model(id);
  return m && m->source && doc_.model(m->source) ? m->source : 0;
}

std::vector<ModelId> ModelTreeModel::childrenOf(ModelId id) const {
  std::vector<ModelId> out;
  for (const Model& m : doc_.models())
    if (parentOf(m.id) == id) out.push_back(m.id);
  return out;
}

QModelIndex ModelTreeModel::index(int row, int column, const QModelIndex& parent) const {
  const auto kids = childrenOf(idAt(parent));
  if (row < 0 || row >= int(kids.size()) || column < 0 || column >= ColumnCount) return {};
  return createIndex(row, column, quintptr(kids[std::size_t(row)]));
}

QModelIndex ModelTreeModel::indexOf(ModelId id, int column) const {
  if (!doc_.model(id)) return {};
  const auto siblings = childrenOf(parentOf(id));
  const auto it = std::find(siblings.begin(), siblings.end(), id);
  return createIndex(int(it - siblings.begin()), column, quintptr(id));
}

QModelIndex ModelTreeModel::parent(const QModelIndex& child) const {
  const ModelId p = parentOf(idAt(child));
  return p ? indexOf(p) : QModelIndex();
}

int ModelTreeModel::rowCount(const QModelIndex& parent) const {
  if (parent.column() > 0) return 0;
  return int(childrenOf(idAt(parent)).size());
}

int ModelTreeModel::columnCount(const QModelIndex&) const { return ColumnCount; }

namespace {
QString summaryOf(const Data& d) {
  switch (d.kind()) {
    case DataKind::Surface: return ModelTreeModel::tr("%n triangles", nullptr, int(d.get<SurfaceMesh>()->n_faces()));
    case DataKind::TetMesh: return ModelTreeModel::tr("%n tets", nullptr, int(d.get<TetMesh>()->tets.size()));
    case DataKind::Image: {
      auto im = d.get<ImageVolume>();
      return ModelTreeModel::tr("%1×%2×%3 voxels").arg(im->dims[0]).arg(im->dims[1]).arg(im->dims[2]);
    }
    case DataKind::Molecule: return ModelTreeModel::tr("%n atoms", nullptr, int(d.get<Molecule>()->atoms.size()));
    case DataKind::Selection: return ModelTreeModel::tr("%n faces", nullptr, int(d.get<FaceSelection>()->faces.size()));
    case DataKind::None: break;
  }
  return {};
}
}  // namespace

QString ModelTreeModel::displayName(ModelId id) const {
  const Model* m = doc_.model(id);
  if (!m) return {};
  const Model* parent = doc_.model(parentOf(id));
  if (!parent) return m->name;
  // Results are named "<first model's name> · <stage>" (see StageRunner).
  const QString prefix = parent->name.section(QStringLiteral(" · "), 0, 0) + QStringLiteral(" · ");
  if (m->name.size() > prefix.size() && m->name.startsWith(prefix)) return m->name.mid(prefix.size());
  return m->name;
}

QVariant ModelTreeModel::data(const QModelIndex& index, int role) const {
  const Model* m = doc_.model(idAt(index));
  if (!m) return {};
  if (role == IdRole) return QVariant::fromValue<qulonglong>(m->id);
  if (index.column() == Name) {
    switch (role) {
      case Qt::DisplayRole: return displayName(m->id);
      case Qt::EditRole: return m->name;
      case Qt::DecorationRole: return m->data.kind() == DataKind::Selection ? icons::kind(DataKind::Selection) : icons::swatch(m->color, m->visible);
      case Qt::CheckStateRole: return m->data.kind() == DataKind::Selection ? QVariant() : QVariant(m->visible ? Qt::Checked : Qt::Unchecked);
      case Qt::ToolTipRole:
        return QStringLiteral("%1<br>%2%3")
            .arg(m->name.toHtmlEscaped(), QString::fromStdString(m->data.summary()).toHtmlEscaped(),
                 m->filePath.isEmpty() ? QString() : QStringLiteral("<br>") + m->filePath.toHtmlEscaped());
      default: return {};
    }
  }
  if (index.column() == Summary && role == Qt::DisplayRole) return summaryOf(m->data);
  return {};
}

bool ModelTreeModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  const ModelId id = idAt(index);
  if (!doc_.model(id) || index.column() != Name) return false;
  if (role == Qt::EditRole) {
    doc_.rename(id, value.toString());
    return true;
  }
  if (role == Qt::CheckStateRole) {
    doc_.setVisible(id, value.toInt() == Qt::Checked);
    return true;
  }
  return false;
}

Qt::ItemFlags ModelTreeModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
  if (index.column() == Name) {
    f |= Qt::ItemIsEditable;
    if (const Model* m = doc_.model(idAt(index)); m && m->data.kind() != DataKind::Selection) f |= Qt::ItemIsUserCheckable;
  }
  return f;
}

QVariant ModelTreeModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  return section == Name ? tr("Model") : tr("Size");
}

}  // namespace bimesh::studio
