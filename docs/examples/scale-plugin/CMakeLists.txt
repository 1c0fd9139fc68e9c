# An example stage plugin, small enough to copy. It builds inside the bimesh tree (the tests
# load it) and on its own against an installed bimesh SDK (the bimesh-dev package, or
# `cmake --install build --component sdk` and `--component runtime`):
#   cmake -S . -B build -G Ninja [-DCMAKE_PREFIX_PATH=<bimesh prefix>] && cmake --build build
#   BIMESH_PLUGIN_PATH=$PWD/build bimesh run surface.scale -i in.off -o out.off -p factor=2
# To install it for every user: install(TARGETS bimesh_example_scale DESTINATION ${bimesh_PLUGIN_DIR}).
cmake_minimum_required(VERSION 3.25)
project(bimesh_example_scale_plugin LANGUAGES CXX)

if(NOT TARGET bimesh::core)
  find_package(bimesh 0.1 REQUIRED)
endif()

bimesh_add_stage_plugin(bimesh_example_scale
  METADATA scale.json
  SOURCES ScalePlugin.h ScalePlugin.cpp)
