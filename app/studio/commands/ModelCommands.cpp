#include "commands/ModelCommands.h"

#include "document/Document.h"

#include <QCoreApplication>

namespace bimesh::studio {

AddModelCommand::AddModelCommand(Document& doc, Model model, const QString& text, QUndoCommand* parent)
    : DocumentCommand(doc, text, parent), model_(std::move(model)) {}

void AddModelCommand::doRedo() {
  doc_.insertModelRaw(index_, model_);
  index_ = doc_.indexOf(model_.id);
}

void AddModelCommand::doUndo() {
  // Keep what the model became meanwhile (renames are commands of their own, undone first).
  Model m = doc_.takeModelRaw(model_.id, &index_);
  if (m.id) model_ = std::move(m);
}

RemoveModelCommand::RemoveModelCommand(Document& doc, ModelId id, QUndoCommand* parent)
    : DocumentCommand(doc, QString(), parent), id_(id) {
  if (const Model* m = doc.model(id))
    setText(QCoreApplication::translate("bimesh::studio::Document", "Delete %1").arg(m->name));
}

void RemoveModelCommand::doRedo() {
  Model m = doc_.takeModelRaw(id_, &index_);
  if (m.id) model_ = std::move(m);
}

void RemoveModelCommand::doUndo() {
  if (model_.id) doc_.insertModelRaw(index_, model_);
  model_.data = {};  // the document holds it again
}

SetNameCommand::SetNameCommand(Document& doc, ModelId id, QString name, QUndoCommand* parent)
    : DocumentCommand(doc, QString(), parent), id_(id), new_(std::move(name)) {
  if (const Model* m = doc.model(id)) old_ = m->name;
  setText(QCoreApplication::translate("bimesh::studio::Document", "Rename %1 to %2").arg(old_, new_));
}
void SetNameCommand::doRedo() { doc_.setNameRaw(id_, new_); }
void SetNameCommand::doUndo() { doc_.setNameRaw(id_, old_); }

SetColorCommand::SetColorCommand(Document& doc, ModelId id, QColor color, QUndoCommand* parent)
    : DocumentCommand(doc, QString(), parent), id_(id), new_(color) {
  QString name;
  if (const Model* m = doc.model(id)) {
    old_ = m->color;
    name = m->name;
  }
  setText(QCoreApplication::translate("bimesh::studio::Document", "Colour of %1").arg(name));
}
void SetColorCommand::doRedo() { doc_.setColorRaw(id_, new_); }
void SetColorCommand::doUndo() { doc_.setColorRaw(id_, old_); }
bool SetColorCommand::mergeWith(const QUndoCommand* other) {
  // Dragging through a colour picker makes many changes; one undo step is what users expect.
  auto o = dynamic_cast<const SetColorCommand*>(other);
  if (!o || o->id_ != id_ || released() || o->released()) return false;
  new_ = o->new_;
  return true;
}

SetVisibleCommand::SetVisibleCommand(Document& doc, ModelId id, bool visible, QUndoCommand* parent)
    : DocumentCommand(doc, QString(), parent), id_(id), new_(visible) {
  QString name;
  old_ = visible;
  if (const Model* m = doc.model(id)) {
    old_ = m->visible;
    name = m->name;
  }
  setText(visible ? QCoreApplication::translate("bimesh::studio::Document", "Show %1").arg(name)
                  : QCoreApplication::translate("bimesh::studio::Document", "Hide %1").arg(name));
}
void SetVisibleCommand::doRedo() { doc_.setVisibleRaw(id_, new_); }
void SetVisibleCommand::doUndo() { doc_.setVisibleRaw(id_, old_); }

SetSourceCommand::SetSourceCommand(Document& doc, ModelId id, ModelId source, QUndoCommand* parent)
    : DocumentCommand(doc, QString(), parent), id_(id), new_(source) {
  old_ = doc.model(id) ? doc.model(id)->source : 0;
}
void SetSourceCommand::doRedo() { doc_.setSourceRaw(id_, new_); }
void SetSourceCommand::doUndo() { doc_.setSourceRaw(id_, old_); }

ReplaceDataCommand::ReplaceDataCommand(Document& doc, ModelId id, Data data, std::string node,
                                       const QString& text, QUndoCommand* parent)
    : DocumentCommand(doc, text, parent), id_(id), newData_(std::move(data)), newNode_(std::move(node)) {
  if (const Model* m = doc.model(id)) {
    oldData_ = m->data;
    oldNode_ = m->node;
  }
}
void ReplaceDataCommand::doRedo() { doc_.setDataRaw(id_, newData_, newNode_); }
void ReplaceDataCommand::doUndo() { doc_.setDataRaw(id_, oldData_, oldNode_); }

}  // namespace bimesh::studio
