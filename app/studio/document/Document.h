#pragma once
// The document: the models the user works on, the undo history that changes them, and the
// provenance of their data. A plain QObject without widgets, so tests drive it headless.
//
// Every change a user makes goes through a command on undoStack(); commands swap shared,
// immutable Data handles, so undo and redo never copy or recompute data. The history keeps
// what undo needs within a memory budget: when the data held only by old commands exceeds it,
// the oldest commands are dropped.

#include "document/Model.h"
#include "document/Provenance.h"

#include <bimesh/core/Geometry.h>

#include <QObject>

#include <vector>

class QUndoStack;
class QUndoCommand;

namespace bimesh::studio {

class Document : public QObject {
  Q_OBJECT
public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  const std::vector<Model>& models() const { return models_; }
  const Model* model(ModelId id) const;
  int indexOf(ModelId id) const;
  std::vector<ModelId> children(ModelId id) const;
  // Bounds of the (visible) models' data.
  BoundingBox bounds(bool visibleOnly = true) const;

  QUndoStack* undoStack() const { return undo_; }
  Provenance& provenance() { return provenance_; }
  const Provenance& provenance() const { return provenance_; }
  bool isModified() const;

  // Undoable changes: each pushes one command.
  ModelId addModel(Model model, const QString& commandText);
  void removeModels(const std::vector<ModelId>& ids);
  void rename(ModelId id, const QString& name);
  void setColor(ModelId id, const QColor& color);
  void setVisible(ModelId id, bool visible);
  void replaceData(ModelId id, Data data, const std::string& node, const QString& commandText);
  // Pushes a command built elsewhere (a stage result); the document owns it afterwards.
  void push(QUndoCommand* command);

  // Memory the history may hold in data that the document itself no longer uses.
  void setHistoryBudget(qint64 bytes);
  qint64 historyBudget() const { return budget_; }
  qint64 historyBytes() const;

  ModelId newId() { return nextId_++; }
  QColor nextColor();
  // Empties the document and its history (a new session).
  void clear();

  // Raw changes without undo, for the commands only.
  void insertModelRaw(int index, Model model);
  Model takeModelRaw(ModelId id, int* index = nullptr);
  void setNameRaw(ModelId id, const QString& name);
  void setColorRaw(ModelId id, const QColor& color);
  void setVisibleRaw(ModelId id, bool visible);
  void setDataRaw(ModelId id, Data data, const std::string& node);
  void setSourceRaw(ModelId id, ModelId source);
  void setFilePath(ModelId id, const QString& path);  // not undoable: where a model was saved

signals:
  void modelAdded(bimesh::studio::ModelId id);
  void modelAboutToBeRemoved(bimesh::studio::ModelId id);
  void modelRemoved(bimesh::studio::ModelId id);
  void modelChanged(bimesh::studio::ModelId id, int changes);
  void cleared();
  // Old commands were dropped to stay within the history budget.
  void historyTrimmed(int commands, qint64 bytesFreed);

private:
  Model* find(ModelId id);
  void enforceHistoryBudget();

  std::vector<Model> models_;
  QUndoStack* undo_;
  Provenance provenance_;
  ModelId nextId_ = 1;
  int colorIndex_ = 0;
  qint64 budget_ = qint64(2) << 30;
  bool trimming_ = false;
};

}  // namespace bimesh::studio
