# Compiler settings, output folders and ccache for every bimesh target.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET default)

# Tools find their plugins next to themselves, so a plain build runs without installing.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
set(BIMESH_PLUGIN_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin/plugins")

include(GNUInstallDirs)
# Installed layout: executables in bin/, the private core library and plugins in lib/bimesh/.
set(BIMESH_INSTALL_LIBDIR "${CMAKE_INSTALL_LIBDIR}/bimesh")
set(BIMESH_INSTALL_PLUGINDIR "${CMAKE_INSTALL_LIBDIR}/bimesh/plugins")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(BIMESH_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

add_library(bimesh_warnings INTERFACE)
target_compile_options(bimesh_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wno-unused-parameter>
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(BIMESH_SANITIZE)
  target_compile_options(bimesh_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(bimesh_warnings INTERFACE -fsanitize=address,undefined)
endif()
