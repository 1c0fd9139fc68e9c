bimesh_add_plugin(edit SOURCES EditPlugin.h EditPlugin.cpp EditStages.h SelectionInput.cpp
  DeleteFacesStage.cpp FillHolesStage.cpp OrientStage.cpp RepairStage.cpp ResampleStages.cpp SmoothStage.cpp
  MeasureStage.cpp edit.json)
