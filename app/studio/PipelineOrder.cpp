#include "PipelineOrder.h"

#include <algorithm>
#include <array>
#include <string_view>

namespace bimesh::studio {

namespace {
constexpr std::array<std::string_view, 5> kPipeline{"molecule.surface", "image.isosurface", "surface.remesh", "tet.generate",
                                                    "tet.smooth"};
}

int pipelineRank(const std::string& stageId) {
  return int(std::find(kPipeline.begin(), kPipeline.end(), stageId) - kPipeline.begin());
}

StagePtr stageFor(const StageRegistry& registry, DataKind kind, const std::string& madeBy) {
  const int after = madeBy.empty() ? -1 : pipelineRank(madeBy);
  StagePtr next, best, any;
  for (const StagePtr& s : registry.stages()) {  // by id, so ties go to the first id
    const StageInfo& info = s->info();
    if (info.inputs.empty() || !accepts(info.inputs.front().kinds, kind)) continue;
    if (!any) any = s;
    if (info.inputs.front().kinds != kinds(kind)) continue;
    const int rank = pipelineRank(info.id);
    if (!best || rank < pipelineRank(best->info().id)) best = s;
    if (rank > after && rank < int(kPipeline.size()) && (!next || rank < pipelineRank(next->info().id))) next = s;
  }
  return next ? next : best ? best : any;
}

}  // namespace bimesh::studio
