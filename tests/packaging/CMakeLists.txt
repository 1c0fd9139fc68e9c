# Packaging tests (label "packaging"): build the .deb and .tar.gz with CPack, unpack them into a
# throwaway root and run the installed tools from there; then build the example plugin out of
# tree against the installed SDK and load it with the installed CLI.
find_program(BIMESH_DPKG_DEB dpkg-deb)
find_program(BIMESH_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(NOT BIMESH_DPKG_DEB OR NOT BIMESH_DPKG_SHLIBDEPS)
  message(STATUS "dpkg-deb or dpkg-shlibdeps (dpkg-dev) not found: the packaging tests are not added")
  return()
endif()

get_property(_plugins GLOBAL PROPERTY BIMESH_PLUGIN_TARGETS)
set(_plugin_files "")
foreach(t IN LISTS _plugins)
  list(APPEND _plugin_files "$<TARGET_FILE_NAME:${t}>")
endforeach()
list(JOIN _plugin_files "," _plugin_arg)
if(TARGET bimesh_studio)
  set(_studio 1)
else()
  set(_studio 0)
endif()

# Compiled translations the package must hold (none when Qt's LinguistTools are missing).
set(_qm "")
if(TARGET bimesh_studio_lrelease)
  set(_qm "bimesh_de.qm")
endif()

set(_work "${CMAKE_CURRENT_BINARY_DIR}/work")
add_test(NAME packaging.deb
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/deb-test.sh"
          "${CMAKE_CPACK_COMMAND}" "${PROJECT_BINARY_DIR}/CPackConfig.cmake" "${_work}"
          "${PROJECT_VERSION}" "${_plugin_arg}" "${_studio}" "$<TARGET_FILE:bimesh_cli>" "${_qm}")
set_tests_properties(packaging.deb PROPERTIES LABELS packaging TIMEOUT 300
  FIXTURES_SETUP bimesh_installed_root)

if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(_launcher "${CMAKE_CXX_COMPILER_LAUNCHER}")
else()
  set(_launcher "")
endif()
add_test(NAME packaging.sdk
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/sdk-test.sh"
          "${CMAKE_COMMAND}" "${CMAKE_GENERATOR}" "${CMAKE_CXX_COMPILER}" "${_launcher}" "${_work}"
          "${PROJECT_SOURCE_DIR}/docs/examples/scale-plugin" "$<TARGET_FILE_DIR:bimesh_test_wrongapi>"
          "${PROJECT_VERSION}" "${BIMESH_STAGE_API}")
set_tests_properties(packaging.sdk PROPERTIES LABELS packaging TIMEOUT 300
  FIXTURES_REQUIRED bimesh_installed_root)
