# bimesh_add_stage_plugin(<target> METADATA <file.json> SOURCES <files...> [LIBRARIES <libs...>])
#
# Part of the installed SDK (find_package(bimesh) includes it) and used in the bimesh tree too.
# Builds a stage plugin: a Qt plugin MODULE, lib<target>.so, linking bimesh::core and
# bimesh::pluginapi. The metadata's "api" is checked here, so a plugin written for another stage
# API fails at configure time with a message instead of being refused by the host at run time.
function(bimesh_add_stage_plugin target)
  cmake_parse_arguments(ARG "" "METADATA" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_METADATA OR NOT ARG_SOURCES)
    message(FATAL_ERROR "bimesh_add_stage_plugin(${target}): give METADATA <file.json> and SOURCES")
  endif()
  get_filename_component(_meta "${ARG_METADATA}" ABSOLUTE)
  file(READ "${_meta}" _json)
  string(JSON _api ERROR_VARIABLE _err GET "${_json}" api)
  if(_err)
    message(FATAL_ERROR "bimesh_add_stage_plugin(${target}): ${_meta} has no \"api\" field (${_err})")
  endif()
  if(NOT _api EQUAL bimesh_STAGE_API)
    message(FATAL_ERROR "bimesh_add_stage_plugin(${target}): ${_meta} declares stage API ${_api}, but this "
                        "bimesh SDK (${bimesh_VERSION}) provides stage API ${bimesh_STAGE_API}; port the "
                        "plugin to API ${bimesh_STAGE_API} and update \"api\" (see docs/stage-contract.md)")
  endif()
  add_library(${target} MODULE ${ARG_SOURCES} ${ARG_METADATA})
  set_target_properties(${target} PROPERTIES
    AUTOMOC ON
    PREFIX "lib"
    CXX_STANDARD 20
    CXX_STANDARD_REQUIRED ON
    CXX_VISIBILITY_PRESET default)
  target_link_libraries(${target} PRIVATE bimesh::core bimesh::pluginapi ${ARG_LIBRARIES})
endfunction()
