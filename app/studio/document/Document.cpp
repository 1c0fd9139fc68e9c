#include "document/Document.h"

#include "commands/ModelCommands.h"
#include "document/DataSize.h"

#include <QUndoStack>

#include <algorithm>
#include <set>

namespace bimesh::studio {

Document::Document(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)) {
  connect(undo_, &QUndoStack::indexChanged, this, [this] { enforceHistoryBudget(); });
}

Document::~Document() {
  // Commands refer to the document; delete them while it is still whole.
  undo_->clear();
}

const Model* Document::model(ModelId id) const {
  auto it = std::find_if(models_.begin(), models_.end(), [id](const Model& m) { return m.id == id; });
  return it == models_.end() ? nullptr : &*it;
}

Model* Document::find(ModelId id) { return const_cast<Model*>(std::as_const(*this).model(id)); }

int Document::indexOf(ModelId id) const {
  for (std::size_t i = 0; i < models_.size(); ++i)
    if (models_[i].id == id) return int(i);
  return -1;
}

std::vector<ModelId> Document::children(ModelId id) const {
  std::vector<ModelId> out;
  for (const Model& m : models_)
    if (m.source == id) out.push_back(m.id);
  return out;
}

BoundingBox Document::bounds(bool visibleOnly) const {
  BoundingBox b;
  for (const Model& m : models_)
    if (!visibleOnly || m.visible) b.extend(m.data.bounds());
  return b;
}

bool Document::isModified() const { return !undo_->isClean(); }

ModelId Document::addModel(Model model, const QString& commandText) {
  if (!model.id) model.id = newId();
  if (!model.color.isValid()) model.color = nextColor();
  const ModelId id = model.id;
  undo_->push(new AddModelCommand(*this, std::move(model), commandText));
  return id;
}

void Document::removeModels(const std::vector<ModelId>& idsIn) {
  // A face selection means nothing without its surface: it goes with it. Other derived models
  // stay, moved up to the removed model's own source.
  std::vector<ModelId> ids;
  for (ModelId id : idsIn)
    if (model(id) && std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  for (std::size_t i = 0; i < ids.size(); ++i)
    for (ModelId c : children(ids[i]))
      if (model(c)->data.kind() == DataKind::Selection && std::find(ids.begin(), ids.end(), c) == ids.end())
        ids.push_back(c);
  if (ids.empty()) return;
  const QString text = ids.size() == 1 ? tr("Delete %1").arg(model(ids[0])->name) : tr("Delete %n models", nullptr, int(ids.size()));
  auto* macro = new MacroCommand(*this, text);
  auto removed = [&](ModelId id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); };
  for (ModelId id : ids) {
    ModelId up = model(id)->source;
    while (up && removed(up)) up = model(up) ? model(up)->source : 0;
    for (ModelId c : children(id))
      if (!removed(c)) new SetSourceCommand(*this, c, up, macro);
  }
  for (ModelId id : ids) new RemoveModelCommand(*this, id, macro);
  undo_->push(macro);
}

void Document::rename(ModelId id, const QString& name) {
  const Model* m = model(id);
  if (!m || m->name == name || name.trimmed().isEmpty()) return;
  undo_->push(new SetNameCommand(*this, id, name.trimmed()));
}

void Document::setColor(ModelId id, const QColor& color) {
  const Model* m = model(id);
  if (!m || m->color == color || !color.isValid()) return;
  undo_->push(new SetColorCommand(*this, id, color));
}

void Document::setVisible(ModelId id, bool visible) {
  const Model* m = model(id);
  if (!m || m->visible == visible) return;
  undo_->push(new SetVisibleCommand(*this, id, visible));
}

void Document::replaceData(ModelId id, Data data, const std::string& node, const QString& commandText) {
  if (!model(id) || data.empty()) return;
  undo_->push(new ReplaceDataCommand(*this, id, std::move(data), node, commandText));
}

void Document::push(QUndoCommand* command) { undo_->push(command); }

void Document::setHistoryBudget(qint64 bytes) {
  budget_ = std::max<qint64>(0, bytes);
  enforceHistoryBudget();
}

qint64 Document::historyBytes() const {
  std::set<const void*> live, counted;
  for (const Model& m : models_) live.insert(m.data.identity());
  qint64 total = 0;
  std::vector<Data> held;
  for (int i = 0; i < undo_->count(); ++i) {
    auto c = dynamic_cast<const DocumentCommand*>(undo_->command(i));
    if (!c) continue;
    held.clear();
    c->collectHeld(held);
    for (const Data& d : held) {
      const void* id = d.identity();
      if (!id || live.count(id) || !counted.insert(id).second) continue;
      total += approximateBytes(d);
    }
  }
  return total;
}

void Document::enforceHistoryBudget() {
  if (trimming_) return;
  trimming_ = true;
  qint64 bytes = historyBytes();
  const qint64 before = bytes;
  int dropped = 0;
  // Oldest first and without gaps, so the steps left can still be undone in order; the most
  // recent step is always kept.
  for (int i = 0; bytes > budget_ && i < undo_->index() - 1; ++i) {
    auto* c = dynamic_cast<DocumentCommand*>(const_cast<QUndoCommand*>(undo_->command(i)));
    if (!c || c->released()) continue;
    c->release();
    c->setObsolete(true);
    c->setText(tr("%1 (dropped: history memory budget)").arg(c->text()));
    ++dropped;
    bytes = historyBytes();
  }
  trimming_ = false;
  if (dropped) emit historyTrimmed(dropped, before - bytes);
}

QColor Document::nextColor() {
  static const char* const kPalette[] = {"#d8b36a", "#6f9fd8", "#7fbf7f", "#e07b6a", "#b39ddb",
                                         "#4db6ac", "#f0c05a", "#a1887f", "#90a4ae", "#f48fb1"};
  const int n = int(sizeof kPalette / sizeof *kPalette);
  return QColor(kPalette[colorIndex_++ % n]);
}

void Document::clear() {
  undo_->clear();
  for (const Model& m : std::vector<Model>(models_)) {
    emit modelAboutToBeRemoved(m.id);
    models_.erase(models_.begin() + indexOf(m.id));
    emit modelRemoved(m.id);
  }
  provenance_.clear();
  colorIndex_ = 0;
  emit cleared();
}

void Document::insertModelRaw(int index, Model model) {
  if (!model.id || this->model(model.id)) return;
  if (index < 0 || index > int(models_.size())) index = int(models_.size());
  const ModelId id = model.id;
  models_.insert(models_.begin() + index, std::move(model));
  emit modelAdded(id);
}

Model Document::takeModelRaw(ModelId id, int* index) {
  const int i = indexOf(id);
  if (i < 0) return {};
  if (index) *index = i;
  emit modelAboutToBeRemoved(id);
  Model m = std::move(models_[i]);
  models_.erase(models_.begin() + i);
  emit modelRemoved(id);
  return m;
}

void Document::setNameRaw(ModelId id, const QString& name) {
  if (Model* m = find(id); m && m->name != name) {
    m->name = name;
    emit modelChanged(id, ChangedName);
  }
}

void Document::setColorRaw(ModelId id, const QColor& color) {
  if (Model* m = find(id); m && m->color != color) {
    m->color = color;
    emit modelChanged(id, ChangedColor);
  }
}

void Document::setVisibleRaw(ModelId id, bool visible) {
  if (Model* m = find(id); m && m->visible != visible) {
    m->visible = visible;
    emit modelChanged(id, ChangedVisibility);
  }
}

void Document::setDataRaw(ModelId id, Data data, const std::string& node) {
  if (Model* m = find(id)) {
    m->data = std::move(data);
    m->node = node;
    emit modelChanged(id, ChangedData);
  }
}

void Document::setSourceRaw(ModelId id, ModelId source) {
  if (Model* m = find(id); m && m->source != source) {
    m->source = source;
    emit modelChanged(id, ChangedSource);
  }
}

void Document::setFilePath(ModelId id, const QString& path) {
  if (Model* m = find(id); m && m->filePath != path) {
    m->filePath = path;
    emit modelChanged(id, ChangedPath);
  }
}

}  // namespace bimesh::studio
