# Stage plugins. Each folder is one Qt plugin, a thin adapter over functions in core/.
add_subdirectory(quality)
add_subdirectory(convert)
add_subdirectory(remesh)
add_subdirectory(tetgen)
add_subdirectory(edit)
add_subdirectory(tetsmooth)
add_subdirectory(image)
add_subdirectory(molecule)
