add_executable(bimesh_cli main.cpp CliHost.h CliHost.cpp ProgressBar.h ProgressBar.cpp)
set_target_properties(bimesh_cli PROPERTIES
  OUTPUT_NAME bimesh
  INSTALL_RPATH "$ORIGIN/../${BIMESH_INSTALL_LIBDIR}")
target_compile_definitions(bimesh_cli PRIVATE BIMESH_VERSION="${PROJECT_VERSION}")
target_link_libraries(bimesh_cli PRIVATE bimesh::core bimesh::pluginhost CLI11::CLI11 bimesh_warnings)
install(TARGETS bimesh_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# Building the tool builds the plugins it loads.
get_property(_bimesh_plugins GLOBAL PROPERTY BIMESH_PLUGIN_TARGETS)
if(_bimesh_plugins)
  add_dependencies(bimesh_cli ${_bimesh_plugins})
endif()
