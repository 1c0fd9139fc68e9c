#pragma once
// The commands that change models: add, remove, rename, recolour, show/hide, reparent and
// replace data. Each holds only handles and small values.

#include "commands/DocumentCommand.h"
#include "document/Model.h"

namespace bimesh::studio {

class AddModelCommand : public DocumentCommand {
public:
  AddModelCommand(Document& doc, Model model, const QString& text, QUndoCommand* parent = nullptr);

protected:
  void doRedo() override;
  void doUndo() override;
  void held(std::vector<Data>& out) const override { out.push_back(model_.data); }
  void forget() override { model_.data = {}; }

private:
  Model model_;
  int index_ = -1;
};

class RemoveModelCommand : public DocumentCommand {
public:
  RemoveModelCommand(Document& doc, ModelId id, QUndoCommand* parent = nullptr);

protected:
  void doRedo() override;
  void doUndo() override;
  void held(std::vector<Data>& out) const override { out.push_back(model_.data); }
  void forget() override { model_.data = {}; }

private:
  ModelId id_;
  Model model_;
  int index_ = -1;
};

class SetNameCommand : public DocumentCommand {
public:
  SetNameCommand(Document& doc, ModelId id, QString name, QUndoCommand* parent = nullptr);

protected:
  void doRedo() override;
  void doUndo() override;

private:
  ModelId id_;
  QString old_, new_;
};

class SetColorCommand : public DocumentCommand {
public:
  SetColorCommand(Document& doc, ModelId id, QColor color, QUndoCommand* parent = nullptr);
  int id() const override { return 1001; }
  bool mergeWith(const QUndoCommand* other) override;

protected:
  void doRedo() override;
  void doUndo() override;

private:
  ModelId id_;
  QColor old_, new_;
};

class SetVisibleCommand : public DocumentCommand {
public:
  SetVisibleCommand(Document& doc, ModelId id, bool visible, QUndoCommand* parent = nullptr);

protected:
  void doRedo() override;
  void doUndo() override;

private:
  ModelId id_;
  bool old_, new_;
};

class SetSourceCommand : public DocumentCommand {
public:
  SetSourceCommand(Document& doc, ModelId id, ModelId source, QUndoCommand* parent = nullptr);

protected:
  void doRedo() override;
  void doUndo() override;

private:
  ModelId id_;
  ModelId old_, new_;
};

class ReplaceDataCommand : public DocumentCommand {
public:
  ReplaceDataCommand(Document& doc, ModelId id, Data data, std::string node, const QString& text,
                     QUndoCommand* parent = nullptr);

protected:
  void doRedo() override;
  void doUndo() override;
  void held(std::vector<Data>& out) const override {
    out.push_back(oldData_);
    out.push_back(newData_);
  }
  void forget() override { oldData_ = newData_ = {}; }

private:
  ModelId id_;
  Data oldData_, newData_;
  std::string oldNode_, newNode_;
};

}  // namespace bimesh::studio
