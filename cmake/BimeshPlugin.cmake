# The stage API version, from the one place that defines it, for the SDK and its plugin helper.
file(STRINGS "${PROJECT_SOURCE_DIR}/core/include/bimesh/stage/Stage.h" _api_line
     REGEX "kStageApiVersion = [0-9]+;")
string(REGEX MATCH "[0-9]+" BIMESH_STAGE_API "${_api_line}")
if(NOT BIMESH_STAGE_API)
  message(FATAL_ERROR "cannot read kStageApiVersion from core/include/bimesh/stage/Stage.h")
endif()
set(bimesh_STAGE_API ${BIMESH_STAGE_API})
include(bimeshStagePlugin)

# bimesh_add_plugin(<name> SOURCES <files...> [LIBRARIES <libs...>])
#
# Builds a stage plugin: a Qt plugin MODULE with JSON metadata (<name>.json next to the sources)
# that links the bimesh core. It lands in bin/plugins in the build tree, so tools find it at once.
function(bimesh_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target "bimesh_plugin_${name}")
  add_library(${target} MODULE ${ARG_SOURCES})
  set_target_properties(${target} PROPERTIES
    AUTOMOC ON
    OUTPUT_NAME "bimesh_${name}"
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY "${BIMESH_PLUGIN_OUTPUT_DIRECTORY}"
    INSTALL_RPATH "$ORIGIN/..")
  target_link_libraries(${target} PRIVATE bimesh::core bimesh::pluginapi bimesh_warnings ${ARG_LIBRARIES})
  install(TARGETS ${target} LIBRARY DESTINATION "${BIMESH_INSTALL_PLUGINDIR}" COMPONENT runtime)
  set_property(GLOBAL APPEND PROPERTY BIMESH_PLUGIN_TARGETS ${target})
endfunction()
