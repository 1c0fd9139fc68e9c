bimesh_add_plugin(convert SOURCES ConvertPlugin.h ConvertPlugin.cpp convert.json)
