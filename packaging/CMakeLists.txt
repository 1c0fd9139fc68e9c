# Installed files beyond the binaries, the SDK's CMake package, and the installers through CPack:
#   cpack -G DEB   bimesh_<version>_<arch>.deb (GUI, CLI, plugins) and bimesh-dev_... (the SDK)
#   cpack -G TGZ   bimesh-<version>-Linux.tar.gz, the same files as both packages in one tree
# Run in the build folder after building everything; see docs/packaging.md.

# Desktop integration: menu entry, icon, MIME types of the mesh formats (Debian's triggers update
# the MIME, desktop and icon caches, so no maintainer scripts are needed).
if(TARGET bimesh_studio)
  install(FILES bimesh-studio.desktop DESTINATION "${CMAKE_INSTALL_DATADIR}/applications" COMPONENT runtime)
  install(FILES icons/bimesh-studio.svg DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps"
          COMPONENT runtime)
  install(FILES bimesh-mime.xml RENAME bimesh.xml DESTINATION "${CMAKE_INSTALL_DATADIR}/mime/packages"
          COMPONENT runtime)
endif()

# Man pages, gzipped as Debian wants them (-n: no name or time stamp, so the output is reproducible).
set(BIMESH_VERSION "${PROJECT_VERSION}")
foreach(page bimesh bimesh-studio)
  configure_file(${page}.1 "${CMAKE_CURRENT_BINARY_DIR}/${page}.1" @ONLY)
  execute_process(COMMAND gzip -9nf "${CMAKE_CURRENT_BINARY_DIR}/${page}.1" -c
                  OUTPUT_FILE "${CMAKE_CURRENT_BINARY_DIR}/${page}.1.gz" RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "gzip failed on the man page ${page}.1")
  endif()
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/${page}.1.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1"
          COMPONENT runtime)
endforeach()

# The SDK: find_package(bimesh) -> bimesh::core, bimesh::pluginapi, bimesh_add_stage_plugin().
include(CMakePackageConfigHelpers)
set(BIMESH_INSTALL_CMAKEDIR "lib/cmake/bimesh")
install(EXPORT bimeshTargets NAMESPACE bimesh:: DESTINATION "${BIMESH_INSTALL_CMAKEDIR}" COMPONENT sdk)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/bimeshConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/bimeshConfig.cmake"
  INSTALL_DESTINATION "${BIMESH_INSTALL_CMAKEDIR}"
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR BIMESH_INSTALL_PLUGINDIR)
# 0.x: a new minor version may change the stage API.
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/bimeshConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/bimeshConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/bimeshConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/bimeshStagePlugin.cmake"
        DESTINATION "${BIMESH_INSTALL_CMAKEDIR}" COMPONENT sdk)

# CPack
set(CPACK_PACKAGE_NAME "bimesh")
set(CPACK_PACKAGE_VENDOR "bimesh developers")
set(CPACK_PACKAGE_CONTACT "bimesh developers <bimesh@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_INSTALL_DIRECTORY "bimesh")
set(CPACK_PACKAGE_EXECUTABLES "bimesh-studio;bimesh studio")
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL runtime sdk)
set(CPACK_COMPONENT_RUNTIME_DISPLAY_NAME "bimesh studio and the bimesh tool")
set(CPACK_COMPONENT_SDK_DISPLAY_NAME "Plugin SDK (headers, CMake package)")
set(CPACK_COMPONENT_SDK_DEPENDS runtime)
# Archives hold every component in one tree; DEB makes one package per component.
set(CPACK_ARCHIVE_COMPONENT_INSTALL OFF)
set(CPACK_DEB_COMPONENT_INSTALL ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME "bimesh")
# First line: the synopsis; CPack indents the rest.
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION "${PROJECT_DESCRIPTION}
Quality surface and tetrahedral meshes, ready for finite element solvers, from noisy
contour-tiled surfaces of cell structures (electron microscopy), 3D images and molecules.
This package holds the GUI (bimesh-studio), the command line tool (bimesh) and the stage
plugins.")
# dpkg-shlibdeps sees only linked libraries, not what Qt loads at run time: the xcb and offscreen
# platform plugins (libqt6gui6), Qt3D's OpenGL renderer (libqt63drender6) and Mesa's GL drivers.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libqt6gui6, libqt63drender6, libgl1-mesa-dri")
set(CPACK_DEBIAN_SDK_PACKAGE_NAME "bimesh-dev")
set(CPACK_DEBIAN_SDK_PACKAGE_SECTION "libdevel")
set(CPACK_DEBIAN_SDK_PACKAGE_SHLIBDEPS OFF)
set(CPACK_DEBIAN_SDK_DESCRIPTION "SDK for bimesh stage plugins
Headers of the bimesh core and the stage plugin interface, and a CMake package:
find_package(bimesh) gives bimesh::core, bimesh::pluginapi and bimesh_add_stage_plugin().")
set(CPACK_DEBIAN_SDK_PACKAGE_DEPENDS
    "bimesh (= ${PROJECT_VERSION}), cmake (>= 3.25), qt6-base-dev, libeigen3-dev, libopenmesh-dev, nlohmann-json3-dev")

# Windows (NSIS) and macOS (DragNDrop bundle): not built here, see docs/packaging.md.
set(CPACK_NSIS_DISPLAY_NAME "bimesh ${PROJECT_VERSION}")
set(CPACK_NSIS_PACKAGE_NAME "bimesh")
set(CPACK_NSIS_URL_INFO_ABOUT "${PROJECT_HOMEPAGE_URL}")
set(CPACK_NSIS_MODIFY_PATH ON)
set(CPACK_NSIS_ENABLE_UNINSTALL_BEFORE_INSTALL ON)
set(CPACK_DMG_VOLUME_NAME "bimesh ${PROJECT_VERSION}")
include(CPack)
