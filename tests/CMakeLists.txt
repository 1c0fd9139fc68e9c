# The test suite: GoogleTest binaries run through ctest, plus interoperability scripts that use
# meshcheck.py, meshio and gmsh when they are installed.

find_package(Qt6 REQUIRED COMPONENTS Core)

add_library(bimesh_test_support STATIC support/TestMeshes.cpp support/TiledSurfaces.cpp)
target_link_libraries(bimesh_test_support PUBLIC bimesh::core)
target_include_directories(bimesh_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(EXISTS "${BIMESH_SHARED_DATA}/MANIFEST.md")
  target_compile_definitions(bimesh_test_support PUBLIC BIMESH_SHARED_DATA_DIR="${BIMESH_SHARED_DATA}")
else()
  message(STATUS "shared data not found at ${BIMESH_SHARED_DATA}: tests on real inputs will be skipped")
endif()

# Test-only plugins: never installed, kept out of bin/plugins.
set(BIMESH_TEST_PLUGIN_DIR "${PROJECT_BINARY_DIR}/tests/plugins")
foreach(name slow wrongapi)
  add_library(bimesh_test_${name} MODULE testplugins/${name}/${name}.json)
  file(GLOB _src testplugins/${name}/*.cpp testplugins/${name}/*.h)
  target_sources(bimesh_test_${name} PRIVATE ${_src})
  set_target_properties(bimesh_test_${name} PROPERTIES AUTOMOC ON PREFIX "lib" OUTPUT_NAME "bimesh_test_${name}"
    LIBRARY_OUTPUT_DIRECTORY "${BIMESH_TEST_PLUGIN_DIR}")
  target_link_libraries(bimesh_test_${name} PRIVATE bimesh::pluginapi)
endforeach()

set(_defs
  BIMESH_PLUGIN_DIR="${BIMESH_PLUGIN_OUTPUT_DIRECTORY}"
  BIMESH_TEST_PLUGIN_DIR="${BIMESH_TEST_PLUGIN_DIR}"
  BIMESH_CLI="$<TARGET_FILE:bimesh_cli>"
  BIMESH_VERSION="${PROJECT_VERSION}")

add_executable(bimesh_core_tests
  core/ParamTest.cpp core/ProgressTest.cpp core/RunnerTest.cpp core/QualityTest.cpp core/SurfaceMeshTest.cpp
  core/MeshOperationsTest.cpp core/IoRoundTripTest.cpp core/IoBadFileTest.cpp core/PipelineTest.cpp
  core/GeometryBvhTest.cpp core/WindingNumberTest.cpp core/SelfIntersectionTest.cpp core/SurfaceDistanceTest.cpp
  remesh/MarchingCubesTest.cpp remesh/SignedDistanceTest.cpp remesh/RemeshTest.cpp
  tet/TetGenerateTest.cpp tet/TetSmoothTest.cpp)
target_link_libraries(bimesh_core_tests PRIVATE bimesh_test_support GTest::gtest_main bimesh_warnings)
# MeshOperationsTest checks core's own copies of OpenMesh operations (an internal header).
target_include_directories(bimesh_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_compile_definitions(bimesh_core_tests PRIVATE
  BIMESH_EXAMPLE_SURFACE="${PROJECT_SOURCE_DIR}/resources/examples/single-TT.off")

add_executable(bimesh_host_tests plugins/PluginHostTest.cpp cli/CliTest.cpp)
target_link_libraries(bimesh_host_tests PRIVATE bimesh_test_support bimesh::pluginhost GTest::gtest bimesh_warnings)
target_compile_definitions(bimesh_host_tests PRIVATE ${_defs})
add_dependencies(bimesh_host_tests bimesh_cli bimesh_test_slow bimesh_test_wrongapi)

# Images and molecules: readers, iso-surfaces, molecular surfaces, and their stages on the command line.
add_executable(bimesh_image_molecule_tests
  image/MrcTest.cpp image/ImageFormatsTest.cpp image/IsosurfaceTest.cpp
  molecule/MoleculeIoTest.cpp molecule/MolecularSurfaceTest.cpp molecule/StagesCliTest.cpp)
target_link_libraries(bimesh_image_molecule_tests PRIVATE bimesh_test_support GTest::gtest_main ZLIB::ZLIB
  nlohmann_json::nlohmann_json bimesh_warnings)
target_compile_definitions(bimesh_image_molecule_tests PRIVATE ${_defs})
add_dependencies(bimesh_image_molecule_tests bimesh_cli bimesh_plugin_image bimesh_plugin_molecule)

# Surface editing and repair: the core tools on constructed and real defective meshes, and their
# stages on the command line.
add_executable(bimesh_edit_tests edit/FillHolesTest.cpp edit/RepairTest.cpp edit/OrientTest.cpp edit/DeleteMeasureTest.cpp
  edit/EditCliTest.cpp edit/SmoothResampleTest.cpp edit/LocalResampleTest.cpp)
target_link_libraries(bimesh_edit_tests PRIVATE bimesh_test_support GTest::gtest_main nlohmann_json::nlohmann_json
  bimesh_warnings)
target_compile_definitions(bimesh_edit_tests PRIVATE ${_defs})
add_dependencies(bimesh_edit_tests bimesh_cli bimesh_plugin_edit)

include(GoogleTest)
gtest_discover_tests(bimesh_edit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
gtest_discover_tests(bimesh_image_molecule_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
gtest_discover_tests(bimesh_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
gtest_discover_tests(bimesh_host_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# Agreement with the independent judge and readability of our files by meshio and gmsh.
find_program(BIMESH_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(BIMESH_SYSTEM_PYTHON)
  add_test(NAME meshcheck_agreement
    COMMAND ${BIMESH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/meshcheck_agreement.py
            --bimesh $<TARGET_FILE:bimesh_cli> --meshcheck ${BIMESH_MESHCHECK} --data ${BIMESH_SHARED_DATA})
  add_test(NAME format_interop
    COMMAND ${BIMESH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/format_interop.py
            --bimesh $<TARGET_FILE:bimesh_cli> --meshcheck ${BIMESH_MESHCHECK} --work ${CMAKE_CURRENT_BINARY_DIR}/interop)
  set_tests_properties(meshcheck_agreement format_interop PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
endif()

# The documented example plugin, built from docs/ exactly as a developer would copy it.
add_subdirectory(${PROJECT_SOURCE_DIR}/docs/examples/scale-plugin ${CMAKE_CURRENT_BINARY_DIR}/example-plugin)
set_target_properties(bimesh_example_scale PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/example-plugin/plugins")
add_dependencies(bimesh_host_tests bimesh_example_scale)
target_compile_definitions(bimesh_host_tests PRIVATE
  BIMESH_EXAMPLE_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/example-plugin/plugins")

# bimesh-studio (Qt Test): the document, undo, cancel, the generated panel, plugins, pipelines,
# sessions, selections and the German translation run offscreen; the smoke test renders the real
# window under Xvfb.
if(BIMESH_BUILD_STUDIO AND TARGET bimesh_studio_lib)
  add_executable(bimesh_studio_tests
    studio/StudioTestMain.cpp studio/StudioTestSupport.h studio/StudioTestSupport.cpp
    studio/DocumentTest.cpp studio/UndoTest.cpp studio/CancelTest.cpp studio/PanelTest.cpp
    studio/PluginsTest.cpp studio/PipelineTest.cpp studio/SessionTest.cpp studio/SelectionTest.cpp
    studio/WindowTest.cpp studio/TranslationsTest.cpp studio/InputsTest.cpp studio/SlicesTest.cpp)
  set_target_properties(bimesh_studio_tests PROPERTIES AUTOMOC ON)
  target_include_directories(bimesh_studio_tests PRIVATE studio)
  target_link_libraries(bimesh_studio_tests PRIVATE bimesh_studio_lib bimesh_test_support Qt6::Test bimesh_warnings)
  target_compile_definitions(bimesh_studio_tests PRIVATE ${_defs})
  get_property(_studio_plugins GLOBAL PROPERTY BIMESH_PLUGIN_TARGETS)
  add_dependencies(bimesh_studio_tests bimesh_test_slow bimesh_test_wrongapi ${_studio_plugins})
  # The translations test loads bin/translations/bimesh_de.qm.
  add_dependencies(bimesh_studio_tests bimesh_studio_lrelease)
  # Each test gets a home of its own: the tests' settings (language, window state, recent files)
  # would otherwise be one file that tests running in parallel write at the same time.
  foreach(name document undo cancel panel plugins pipeline session selection window translations inputs slices)
    add_test(NAME studio.${name} COMMAND bimesh_studio_tests ${name})
    set_tests_properties(studio.${name} PROPERTIES TIMEOUT 300
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;BIMESH_PLUGIN_PATH=${BIMESH_TEST_PLUGIN_DIR};HOME=${CMAKE_CURRENT_BINARY_DIR}/studio-home/${name}")
  endforeach()

  add_executable(bimesh_studio_smoke studio/SmokeTest.cpp)
  target_link_libraries(bimesh_studio_smoke PRIVATE bimesh_studio_lib Qt6::Test bimesh_warnings)
  add_dependencies(bimesh_studio_smoke ${_studio_plugins})
  add_test(NAME studio.smoke
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/studio/run-under-xvfb.sh $<TARGET_FILE:bimesh_studio_smoke>
            ${PROJECT_SOURCE_DIR}/resources/examples/single-TT.off)
  set_tests_properties(studio.smoke PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
    ENVIRONMENT "QT3D_RENDERER=opengl;LIBGL_ALWAYS_SOFTWARE=1")

  # Not a test: takes the screenshots in docs/images (scripts/docs-screenshots runs it; see StudioTour.cpp).
  add_executable(bimesh_studio_tour EXCLUDE_FROM_ALL studio/StudioTour.cpp)
  target_link_libraries(bimesh_studio_tour PRIVATE bimesh_studio_lib Qt6::Test bimesh_warnings)
endif()
