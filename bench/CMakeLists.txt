# Benchmarks

# The geometry kernel on a million-triangle surface: bvh, closest points, winding numbers,
# self-intersections, surface distance. Run it from a Release build.
add_executable(bimesh_bench_geometry GeometryBench.cpp)
target_link_libraries(bimesh_bench_geometry PRIVATE bimesh::core TBB::tbb bimesh_warnings)

# surface.remesh of a million-triangle tiled surface at 256 cells, tet.generate throughput and
# memory per tet, tet.smooth relocations per second.
if(TARGET bimesh_test_support)
  add_executable(bimesh_bench_meshing MeshingBench.cpp)
  target_link_libraries(bimesh_bench_meshing PRIVATE bimesh_test_support TBB::tbb bimesh_warnings)
endif()
