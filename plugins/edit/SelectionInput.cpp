#include "EditStages.h"

#include <bimesh/core/Error.h>
#include <bimesh/edit/FaceList.h>
#include <bimesh/edit/SurfaceEditing.h>
#include <bimesh/quality/Quality.h>

#include <algorithm>

namespace bimesh::edit {

PortSpec selectionPort(const char* help) {
  return {"selection", kinds(DataKind::Selection), QT_TRANSLATE_NOOP("bimesh.edit", "Face selection"), help, true};
}

std::vector<ParamSpec> selectionParams() {
  return {
      ParamSpec::string("faces", QT_TRANSLATE_NOOP("bimesh.edit", "Face ids"), "")
          .withHelp(QT_TRANSLATE_NOOP(
              "bimesh.edit",
              "Faces to work on by id, e.g. \"3 4 17 20-40\" or a JSON array; added to the selection input"))
          .asAdvanced(),
      ParamSpec::string("faces_file", QT_TRANSLATE_NOOP("bimesh.edit", "Face list file"), "")
          .withHelp(QT_TRANSLATE_NOOP("bimesh.edit",
                                      "A text file of face ids (numbers and ranges, '#' comments) or a JSON array or "
                                      "{\"faces\": [...]}; added to the selection input"))
          .asAdvanced()};
}

std::vector<char> selectedFaces(const StageInputs& inputs, const ParamSet& params, const SurfaceMesh& mesh) {
  std::vector<std::int32_t> ids;
  bool given = false;
  if (auto selection = inputs.optional<FaceSelection>("selection")) {
    ids = selection->faces;
    given = true;
  }
  if (const std::string& text = params.getString("faces"); !text.empty()) {
    const auto more = parseFaceList(text, "parameter faces");
    ids.insert(ids.end(), more.begin(), more.end());
    given = true;
  }
  if (const std::string& file = params.getString("faces_file"); !file.empty()) {
    const auto more = readFaceList(file);
    ids.insert(ids.end(), more.begin(), more.end());
    given = true;
  }
  if (!given) return {};
  std::vector<char> mask = faceMask(mesh, ids, "the face selection");
  if (std::none_of(mask.begin(), mask.end(), [](char c) { return c != 0; })) throw InputError("the face selection is empty");
  return mask;
}

void finishSurface(StageOutput& out, SurfaceMesh mesh, const SurfaceMesh& input, bool noteRecords) {
  if (noteRecords)
    if (const std::string note = inputRecordsNote(input); !note.empty()) out.info(note);
  const TriangleArrays arrays = toArrays(mesh, true);
  addSurfaceMetrics(out.metrics, analyzeSurface(arrays.points, arrays.triangles), false);
  out.add("surface", Data(std::make_shared<const SurfaceMesh>(std::move(mesh))));
}

}  // namespace bimesh::edit
