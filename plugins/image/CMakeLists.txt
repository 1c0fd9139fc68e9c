bimesh_add_plugin(image SOURCES ImagePlugin.h ImagePlugin.cpp image.json)
