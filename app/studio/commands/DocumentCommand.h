#pragma once
// Base of every undoable change of the Document. A command reports the data it holds (for the
// history's memory budget) and can be released: then it forgets that data and does nothing
// when undone or redone, which is how the oldest history is dropped.

#include <bimesh/core/Data.h>

#include <QUndoCommand>

#include <vector>

namespace bimesh::studio {

class Document;

class DocumentCommand : public QUndoCommand {
public:
  DocumentCommand(Document& doc, const QString& text, QUndoCommand* parent = nullptr);

  void undo() final;
  void redo() final;

  // The data this command and its children keep alive.
  void collectHeld(std::vector<Data>& out) const;
  void release();
  bool released() const { return released_; }

protected:
  virtual void doUndo() = 0;
  virtual void doRedo() = 0;
  virtual void held(std::vector<Data>& out) const {}
  virtual void forget() {}
  Document& doc_;

private:
  bool released_ = false;
};

// A group of commands that undo and redo together (one stage result, one deletion).
class MacroCommand : public DocumentCommand {
public:
  MacroCommand(Document& doc, const QString& text) : DocumentCommand(doc, text) {}

protected:
  void doUndo() override { QUndoCommand::undo(); }
  void doRedo() override { QUndoCommand::redo(); }
};

}  // namespace bimesh::studio
