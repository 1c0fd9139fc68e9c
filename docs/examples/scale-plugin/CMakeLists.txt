# An example stage plugin, small enough to copy. It builds inside the bimesh tree (the tests
# load it) and on its own against an installed bimesh SDK:
#   cmake -S . -B build -G Ninja && cmake --build build
#   BIMESH_PLUGIN_PATH=$PWD/build bimesh run surface.scale -i in.off -o out.off -p factor=2
cmake_minimum_required(VERSION 3.25)
project(bimesh_example_scale_plugin LANGUAGES CXX)

if(NOT TARGET bimesh::core)
  find_package(bimesh 0.1 REQUIRED)
endif()
find_package(Qt6 REQUIRED COMPONENTS Core)

add_library(bimesh_example_scale MODULE ScalePlugin.h ScalePlugin.cpp scale.json)
set_target_properties(bimesh_example_scale PROPERTIES AUTOMOC ON CXX_STANDARD 20 PREFIX "lib")
target_link_libraries(bimesh_example_scale PRIVATE bimesh::core bimesh::pluginapi)
