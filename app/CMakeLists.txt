# The two hosts of the stage plugins: the `bimesh` command line tool and the bimesh-studio GUI.
add_subdirectory(cli)
if(BIMESH_BUILD_STUDIO AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studio/CMakeLists.txt)
  add_subdirectory(studio)
endif()
