# Benchmarks

# The geometry kernel on a million-triangle surface: bvh, closest points, winding numbers,
# self-intersections, surface distance. Run it from a Release build.
add_executable(bimesh_bench_geometry GeometryBench.cpp)
target_link_libraries(bimesh_bench_geometry PRIVATE bimesh::core TBB::tbb bimesh_warnings)

# Iso-surface of a 512^3 float map: time and peak memory against the map's size.
add_executable(bimesh_bench_image ImageBench.cpp)
target_link_libraries(bimesh_bench_image PRIVATE bimesh::core TBB::tbb bimesh_warnings)

# Molecular surfaces (SES, SAS, Gaussian) of a protein of about 10,000 atoms.
add_executable(bimesh_bench_molecule MoleculeBench.cpp)
target_link_libraries(bimesh_bench_molecule PRIVATE bimesh::core TBB::tbb bimesh_warnings)
target_compile_definitions(bimesh_bench_molecule PRIVATE
  BIMESH_BENCH_MOLECULE="${BIMESH_SHARED_DATA}/molecule/1afs_amber.pqr")

# surface.remesh of a million-triangle tiled surface at 256 cells, tet.generate throughput and
# memory per tet, tet.smooth relocations per second.
if(TARGET bimesh_test_support)
  add_executable(bimesh_bench_meshing MeshingBench.cpp)
  target_link_libraries(bimesh_bench_meshing PRIVATE bimesh_test_support TBB::tbb bimesh_warnings)
endif()
