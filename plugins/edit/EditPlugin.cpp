#include "EditPlugin.h"

#include "EditStages.h"

std::vector<bimesh::StagePtr> EditPlugin::stages() const {
  using namespace bimesh::edit;
  return {deleteFacesStage(), fillHolesStage(), orientStage(), repairStage(),
          refineStage(),      coarsenStage(),   smoothStage(), measureStage()};
}
