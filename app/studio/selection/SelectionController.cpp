#include "selection/SelectionController.h"

#include "document/Document.h"

namespace bimesh::studio {

SelectionController::SelectionController(Document& doc, QObject* parent) : QObject(parent), doc_(doc) {}

ModelId SelectionController::selectionModelOf(ModelId surface) const {
  for (ModelId c : doc_.children(surface))
    if (doc_.model(c)->data.kind() == DataKind::Selection) return c;
  return 0;
}

std::shared_ptr<const FaceSelection> SelectionController::selectionOf(ModelId surface) const {
  const Model* m = doc_.model(selectionModelOf(surface));
  return m ? m->data.get<FaceSelection>() : nullptr;
}

void SelectionController::set(ModelId surface, FaceSelection selection, const QString& text) {
  const Model* s = doc_.model(surface);
  if (!s || !s->data.get<SurfaceMesh>()) return;
  const auto current = selectionOf(surface);
  if (current && current->faces == selection.faces) return;
  if (!current && selection.faces.empty()) return;
  const Data data(std::shared_ptr<const FaceSelection>(std::make_shared<FaceSelection>(std::move(selection))));
  const QString base = s->name + QStringLiteral("_selection");
  const std::string node = doc_.provenance().addEdit(tr("Face selection"), data, base);
  if (const ModelId id = selectionModelOf(surface)) {
    doc_.replaceData(id, data, node, text);
    return;
  }
  Model m;
  m.name = tr("Selection");
  m.data = data;
  m.node = node;
  m.source = surface;
  m.color = QColor(0xe5, 0x39, 0x35);
  doc_.addModel(std::move(m), text);
}

void SelectionController::apply(ModelId surface, const std::vector<std::int32_t>& picked, SelectMode mode) {
  const Model* s = doc_.model(surface);
  if (!s) return;
  auto mesh = s->data.get<SurfaceMesh>();
  if (!mesh) return;
  const auto current = selectionOf(surface);
  FaceSelection next = combineSelection(*mesh, current ? *current : FaceSelection{}, picked, mode);
  const QString text = mode == SelectMode::Remove ? tr("Deselect %n faces", nullptr, int(picked.size()))
                                                  : tr("Select %n faces", nullptr, int(picked.size()));
  set(surface, std::move(next), text);
}

void SelectionController::grow(ModelId surface) {
  const Model* s = doc_.model(surface);
  const auto current = selectionOf(surface);
  if (!s || !current || !s->data.get<SurfaceMesh>()) return;
  set(surface, growSelection(*s->data.get<SurfaceMesh>(), *current), tr("Grow selection"));
}

void SelectionController::shrink(ModelId surface) {
  const Model* s = doc_.model(surface);
  const auto current = selectionOf(surface);
  if (!s || !current || !s->data.get<SurfaceMesh>()) return;
  set(surface, shrinkSelection(*s->data.get<SurfaceMesh>(), *current), tr("Shrink selection"));
}

void SelectionController::invert(ModelId surface) {
  const Model* s = doc_.model(surface);
  if (!s || !s->data.get<SurfaceMesh>()) return;
  const auto current = selectionOf(surface);
  set(surface, invertSelection(*s->data.get<SurfaceMesh>(), current ? *current : FaceSelection{}), tr("Invert selection"));
}

void SelectionController::clear(ModelId surface) {
  if (selectionOf(surface)) set(surface, FaceSelection{}, tr("Clear selection"));
}

}  // namespace bimesh::studio
