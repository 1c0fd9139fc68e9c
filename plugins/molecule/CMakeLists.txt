bimesh_add_plugin(molecule SOURCES MoleculePlugin.h MoleculePlugin.cpp molecule.json)
