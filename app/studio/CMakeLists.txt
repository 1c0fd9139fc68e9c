# bimesh-studio: the desktop host of the stage plugins. Everything but main.cpp lives in a static
# library that the Qt tests link. Qt3D and Qt Charts are private to the viewport and quality
# sources, so most files compile against QtWidgets only.

add_library(bimesh_studio_lib STATIC
  Studio.h Studio.cpp
  Log.h Log.cpp
  StageText.h StageText.cpp
  Translations.h Translations.cpp
  PipelineOrder.h PipelineOrder.cpp
  document/Model.h
  document/DataSize.h document/DataSize.cpp
  document/Provenance.h document/Provenance.cpp
  document/Document.h document/Document.cpp
  document/Transform.h document/Transform.cpp
  commands/DocumentCommand.h commands/DocumentCommand.cpp
  commands/ModelCommands.h commands/ModelCommands.cpp
  jobs/Job.h jobs/Job.cpp
  jobs/StageJob.h jobs/StageJob.cpp
  jobs/StageRunner.h jobs/StageRunner.cpp
  jobs/LoadJob.h jobs/LoadJob.cpp
  panel/ParamEditors.h panel/ParamEditors.cpp
  panel/StagePanel.h panel/StagePanel.cpp
  session/PipelineExport.h session/PipelineExport.cpp
  session/Session.h session/Session.cpp
  selection/FaceSelectionOps.h selection/FaceSelectionOps.cpp
  selection/SelectionController.h selection/SelectionController.cpp
  quality/QualityReport.h quality/QualityReport.cpp
  quality/ColorMap.h quality/ColorMap.cpp
  quality/QualityCache.h quality/QualityCache.cpp
  quality/QualityDock.h quality/QualityDock.cpp
  quality/ColorLegend.h quality/ColorLegend.cpp
  viewport/DisplayMesh.h viewport/DisplayMesh.cpp
  viewport/RenderArrays.h viewport/RenderArrays.cpp
  viewport/ViewOptions.h
  viewport/CameraMath.h viewport/CameraMath.cpp
  viewport/Picking.h viewport/Picking.cpp
  viewport/SceneMaterials.h viewport/SceneMaterials.cpp
  viewport/SliceImages.h viewport/SliceImages.cpp
  viewport/SliceView.h viewport/SliceView.cpp
  viewport/ModelView.h viewport/ModelView.cpp
  viewport/Viewport.h viewport/Viewport.cpp
  ui/Icons.h ui/Icons.cpp
  ui/ModelTreeModel.h ui/ModelTreeModel.cpp
  ui/ModelsDock.h ui/ModelsDock.cpp
  ui/PluginListModel.h ui/PluginListModel.cpp
  ui/PluginsDialog.h ui/PluginsDialog.cpp
  ui/JobsBar.h ui/JobsBar.cpp
  ui/InfoDock.h ui/InfoDock.cpp
  ui/ImageSlicesBox.h ui/ImageSlicesBox.cpp
  ui/CrossSectionDock.h ui/CrossSectionDock.cpp
  ui/TransformDialog.h ui/TransformDialog.cpp
  ui/LanguageMenu.h ui/LanguageMenu.cpp
  ui/MainWindow.h ui/MainWindow.cpp
)
target_include_directories(bimesh_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(bimesh_studio_lib PROPERTIES AUTOMOC ON)
target_compile_definitions(bimesh_studio_lib PUBLIC
  BIMESH_VERSION="${PROJECT_VERSION}"
  BIMESH_SOURCE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
target_link_libraries(bimesh_studio_lib
  PUBLIC bimesh::core bimesh::pluginhost Qt6::Widgets Qt6::Concurrent
  PRIVATE Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput Qt6::Charts bimesh_warnings)

add_executable(bimesh_studio main.cpp)
set_target_properties(bimesh_studio PROPERTIES
  OUTPUT_NAME bimesh-studio
  INSTALL_RPATH "$ORIGIN/../${BIMESH_INSTALL_LIBDIR}")
target_link_libraries(bimesh_studio PRIVATE bimesh_studio_lib bimesh_warnings)
install(TARGETS bimesh_studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# Building the GUI builds the plugins it loads.
get_property(_bimesh_plugins GLOBAL PROPERTY BIMESH_PLUGIN_TARGETS)
if(_bimesh_plugins)
  add_dependencies(bimesh_studio ${_bimesh_plugins})
endif()
