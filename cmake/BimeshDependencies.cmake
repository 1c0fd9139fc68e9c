# Third-party packages, all from Debian 12 (see README for the apt line).

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core)

# VTK components are listed one by one: a bare find_package(VTK) pulls Debian's Qt5-based modules.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel IOXML IOImage IOLegacy FiltersCore ImagingCore)
if(TARGET Qt5::Core)
  message(FATAL_ERROR "Qt5 leaked into the build through VTK; list VTK components explicitly")
endif()

if(BIMESH_BUILD_STUDIO)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets Concurrent 3DCore 3DRender 3DExtras 3DInput Charts)
endif()
if(BIMESH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
endif()
