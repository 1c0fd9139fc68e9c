bimesh_add_plugin(tetgen SOURCES TetGenPlugin.h TetGenPlugin.cpp tetgen.json)
