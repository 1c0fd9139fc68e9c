#pragma once
// The order in which the main stages run (the BIMoS pipeline): a molecule or an image becomes a
// surface, the surface is remeshed, filled with tetrahedra, and the tetrahedra are smoothed. The
// GUI follows it to offer a stage that fits the current model and to order the stage toolbar;
// every other stage comes after these, by id.

#include <bimesh/stage/Registry.h>

#include <string>

namespace bimesh::studio {

// Position in the pipeline; stages outside it all share the rank after the last one.
int pipelineRank(const std::string& stageId);
// The stage to offer for data of a kind: the pipeline's next step after the stage that made it
// (`madeBy`, empty for data read from a file), else the earliest in the pipeline whose first
// input takes exactly that kind, else the first by id that takes exactly it, or takes it at all.
StagePtr stageFor(const StageRegistry& registry, DataKind kind, const std::string& madeBy = {});

}  // namespace bimesh::studio
