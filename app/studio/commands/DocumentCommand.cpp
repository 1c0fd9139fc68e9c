#include "commands/DocumentCommand.h"

namespace bimesh::studio {

DocumentCommand::DocumentCommand(Document& doc, const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent), doc_(doc) {}

void DocumentCommand::undo() {
  if (!released_) doUndo();
}

void DocumentCommand::redo() {
  if (!released_) doRedo();
}

void DocumentCommand::collectHeld(std::vector<Data>& out) const {
  if (released_) return;
  held(out);
  for (int i = 0; i < childCount(); ++i)
    if (auto c = dynamic_cast<const DocumentCommand*>(child(i))) c->collectHeld(out);
}

void DocumentCommand::release() {
  for (int i = 0; i < childCount(); ++i)
    if (auto c = dynamic_cast<const DocumentCommand*>(child(i))) const_cast<DocumentCommand*>(c)->release();
  forget();
  released_ = true;
}

}  // namespace bimesh::studio
