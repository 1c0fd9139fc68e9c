bimesh_add_plugin(tetsmooth SOURCES TetSmoothPlugin.h TetSmoothPlugin.cpp tetsmooth.json)
