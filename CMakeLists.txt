cmake_minimum_required(VERSION 3.25)

# C is enabled because some VTK modules (HDF5, NetCDF) need it in their imported targets.
project(bimesh VERSION 0.1.0
        DESCRIPTION "Quality surface and tetrahedral meshes from biomedical data"
        HOMEPAGE_URL "https://github.com/bimesh/bimesh"
        LANGUAGES C CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(BIMESH_BUILD_TESTS "Build the test suite" ON)
option(BIMESH_BUILD_STUDIO "Build the bimesh-studio GUI" ON)
option(BIMESH_BUILD_BENCH "Build the benchmarks in bench/" ON)
set(BIMESH_SHARED_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of real test inputs (shared/data); tests that need it are skipped when it is missing")
set(BIMESH_MESHCHECK "${CMAKE_CURRENT_SOURCE_DIR}/../shared/tools/meshcheck.py" CACHE FILEPATH
    "The independent mesh quality judge used by the agreement tests")

include(BimeshOptions)
# The hosts look for plugins in <bin>/../lib/bimesh/plugins (core/pluginhost), so the private
# library folder is lib/bimesh whatever GNUInstallDirs picks (lib64, lib/<multiarch> under /usr).
set(BIMESH_INSTALL_LIBDIR "lib/bimesh")
set(BIMESH_INSTALL_PLUGINDIR "lib/bimesh/plugins")
include(BimeshDependencies)
include(BimeshPlugin)

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(app)
add_subdirectory(resources)

if(BIMESH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BIMESH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TARGET bimesh_studio)
  find_package(Qt6 6.4 QUIET COMPONENTS LinguistTools)
  if(Qt6LinguistTools_FOUND)
    add_subdirectory(translations)
  else()
    message(STATUS "Qt6 LinguistTools (qt6-tools-dev, qt6-l10n-tools) not found: the GUI is built untranslated")
  endif()
endif()
add_subdirectory(packaging)
if(BIMESH_BUILD_TESTS)
  # The packages, installed into a throwaway root, and the SDK used from outside the tree.
  add_subdirectory(tests/packaging)
endif()
