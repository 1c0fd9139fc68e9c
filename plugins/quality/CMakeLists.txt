bimesh_add_plugin(quality SOURCES QualityPlugin.h QualityPlugin.cpp quality.json)
