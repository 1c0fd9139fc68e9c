# Bundled resources: the example surfaces are installed for the README command and the GUI.
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/bimesh/examples COMPONENT runtime)
