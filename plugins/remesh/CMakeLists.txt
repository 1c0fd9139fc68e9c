bimesh_add_plugin(remesh SOURCES RemeshPlugin.h RemeshPlugin.cpp remesh.json)
