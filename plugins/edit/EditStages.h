#pragma once
// The stages of the editing plugin (thin adapters over core/edit) and what they share.

#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/stage/Stage.h>

#include <QtGlobal>

#include <vector>

namespace bimesh::edit {

// All editing stages translate in one context: their texts are marked
// QT_TRANSLATE_NOOP("bimesh.edit", ...) (lupdate needs the literal, so no constant there).
inline constexpr const char* kTranslationContext = "bimesh.edit";

StagePtr deleteFacesStage();
StagePtr fillHolesStage();
StagePtr orientStage();
StagePtr repairStage();
StagePtr refineStage();
StagePtr coarsenStage();
StagePtr smoothStage();
StagePtr measureStage();

// The optional face selection: the "selection" input (what the GUI picked), the "faces"
// parameter (ids typed in) and the "faces_file" parameter (a list the GUI or a user saved).
PortSpec selectionPort(const char* help);
std::vector<ParamSpec> selectionParams();
// A mask of the faces chosen by all three together; empty when none was given. Throws
// InputError for ids that are not faces of the surface and for an empty selection.
std::vector<char> selectedFaces(const StageInputs& inputs, const ParamSet& params, const SurfaceMesh& mesh);

// Log lines and the result's quality under "surface.", shared by stages that make a new surface.
void finishSurface(StageOutput& out, SurfaceMesh mesh, const SurfaceMesh& input, bool noteRecords = true);

}  // namespace bimesh::edit
