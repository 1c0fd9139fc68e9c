# bimesh core: mesh types, I/O, quality, algorithms and the stage contract. Plain C++ with no Qt.

add_library(bimesh_core SHARED
  src/core/Error.cpp
  src/core/Progress.cpp
  src/core/Data.cpp
  src/mesh/SurfaceMesh.cpp
  src/mesh/TetMesh.cpp
  src/mesh/MeshConvert.cpp
  src/geometry/Predicates.cpp
  src/geometry/TriangleBvh.cpp
  src/geometry/WindingNumber.cpp
  src/geometry/SelfIntersection.cpp
  src/geometry/SurfaceDistance.cpp
  src/geometry/SpatialOrder.cpp
  src/geometry/HugePages.cpp
  src/stage/Param.cpp
  src/stage/Metrics.cpp
  src/stage/Stage.cpp
  src/stage/Registry.cpp
  src/stage/Runner.cpp
  src/stage/Json.cpp
  src/stage/Pipeline.cpp
  src/quality/Quality.cpp
  src/remesh/MarchingCubes.cpp
  src/remesh/SignedDistance.cpp
  src/remesh/SurfaceImprove.cpp
  src/remesh/Remesh.cpp
  src/edit/SurfaceEditing.cpp
  src/edit/Soup.cpp
  src/edit/FaceList.cpp
  src/edit/DeleteFaces.cpp
  src/edit/FillHoles.cpp
  src/edit/Orient.cpp
  src/edit/Repair.cpp
  src/edit/Resample.cpp
  src/edit/Smooth.cpp
  src/edit/Measure.cpp
  src/tet/Octree.cpp
  src/tet/BccLattice.cpp
  src/tet/MarchingTets.cpp
  src/tet/TetGenerate.cpp
  src/tet/TetSurface.cpp
  src/tet/TetSmooth.cpp
  src/io/IoUtil.cpp
  src/io/MeshIO.cpp
  src/io/FormatOff.cpp
  src/io/FormatPly.cpp
  src/io/FormatStl.cpp
  src/io/FormatObj.cpp
  src/io/FormatMcell.cpp
  src/io/FormatMedit.cpp
  src/io/FormatVtkLegacy.cpp
  src/io/FormatVtkXml.cpp
  src/io/FormatGmsh.cpp
  src/io/FormatTetgen.cpp
  src/io/ImageCommon.cpp
  src/io/FormatMrc.cpp
  src/io/FormatNifti.cpp
  src/io/FormatMetaImage.cpp
  src/io/FormatVtkImage.cpp
  src/io/FormatTiff.cpp
  src/io/FormatDicom.cpp
  src/io/MoleculeCommon.cpp
  src/io/FormatPdb.cpp
  src/io/FormatMmcif.cpp
  src/io/IntegerRanges.cpp
  src/image/Isosurface.cpp
  src/molecule/AtomRadii.cpp
  src/molecule/SphereUnion.cpp
  src/molecule/Creases.cpp
  src/molecule/MolecularSurface.cpp
  src/util/Text.cpp
)
add_library(bimesh::core ALIAS bimesh_core)
# Exact predicates rely on every rounding step of their error-free transforms: no fused a*b+c.
set_source_files_properties(src/geometry/Predicates.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>")
set_target_properties(bimesh_core PROPERTIES
  OUTPUT_NAME bimesh
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(bimesh_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bimesh_core
  PUBLIC Eigen3::Eigen OpenMeshCore nlohmann_json::nlohmann_json
  PRIVATE bimesh_warnings OpenMeshTools TBB::tbb ${VTK_LIBRARIES} ZLIB::ZLIB)
target_compile_definitions(bimesh_core PUBLIC _USE_MATH_DEFINES)
vtk_module_autoinit(TARGETS bimesh_core MODULES ${VTK_LIBRARIES})
# Installed as bimesh::core of the SDK (packaging/ writes the package config).
set_target_properties(bimesh_core PROPERTIES EXPORT_NAME core)
install(TARGETS bimesh_core EXPORT bimeshTargets
  LIBRARY DESTINATION "${BIMESH_INSTALL_LIBDIR}" COMPONENT runtime NAMELINK_COMPONENT sdk)
install(DIRECTORY include/bimesh DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" COMPONENT sdk)

add_subdirectory(pluginhost)
