#pragma once
// One model of the document: a named, coloured piece of data (surface, tet mesh, image, molecule
// or face selection), possibly derived from another model.

#include <bimesh/core/Data.h>

#include <QColor>
#include <QString>
#include <QtGlobal>

#include <string>

namespace bimesh::studio {

using ModelId = quint64;  // 0 means "no model"

struct Model {
  ModelId id = 0;
  QString name;
  Data data;
  QColor color;
  bool visible = true;
  ModelId source = 0;   // the model this one was derived from (its parent in the tree)
  QString filePath;     // the file it was read from or last saved to; empty for results
  std::string node;     // provenance node of the data: how it can be made again
};

// What changed in a model, for Document::modelChanged.
enum ModelChange : int {
  ChangedName = 1,
  ChangedColor = 2,
  ChangedVisibility = 4,
  ChangedData = 8,
  ChangedSource = 16,
  ChangedPath = 32,
};

}  // namespace bimesh::studio
