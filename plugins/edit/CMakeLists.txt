bimesh_add_plugin(edit SOURCES EditPlugin.h EditPlugin.cpp EditStages.h SelectionInput.cpp
  FillHolesStage.cpp OrientStage.cpp RepairStage.cpp edit.json)
