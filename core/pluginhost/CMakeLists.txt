# The plugin interface (header only, QtCore) and the plugin manager that hosts link.

add_library(bimesh_pluginapi INTERFACE)
add_library(bimesh::pluginapi ALIAS bimesh_pluginapi)
target_include_directories(bimesh_pluginapi INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(bimesh_pluginapi INTERFACE bimesh::core Qt6::Core)

add_library(bimesh_pluginhost STATIC src/PluginManager.cpp)
add_library(bimesh::pluginhost ALIAS bimesh_pluginhost)
target_link_libraries(bimesh_pluginhost PUBLIC bimesh::pluginapi PRIVATE bimesh_warnings)

set_target_properties(bimesh_pluginapi PROPERTIES EXPORT_NAME pluginapi)
install(TARGETS bimesh_pluginapi EXPORT bimeshTargets COMPONENT sdk)
install(DIRECTORY include/bimesh DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" COMPONENT sdk)
