#pragma once
// Face selections in the document: each surface can have one selection model (a FaceSelection
// child of it) that editing stages take as input. Every change is one undo step.

#include "document/Model.h"
#include "selection/FaceSelectionOps.h"

#include <QObject>

namespace bimesh::studio {

class Document;

class SelectionController : public QObject {
  Q_OBJECT
public:
  explicit SelectionController(Document& doc, QObject* parent = nullptr);

  // The selection model of a surface, 0 when it has none.
  ModelId selectionModelOf(ModelId surface) const;
  std::shared_ptr<const FaceSelection> selectionOf(ModelId surface) const;

  void apply(ModelId surface, const std::vector<std::int32_t>& picked, SelectMode mode);
  void grow(ModelId surface);
  void shrink(ModelId surface);
  void invert(ModelId surface);
  void clear(ModelId surface);

private:
  void set(ModelId surface, FaceSelection selection, const QString& text);
  Document& doc_;
};

}  // namespace bimesh::studio
