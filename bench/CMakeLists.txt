# Benchmarks

# The geometry kernel on a million-triangle surface: bvh, closest points, winding numbers,
# self-intersections, surface distance. Run it from a Release build.
add_executable(bimesh_bench_geometry GeometryBench.cpp)
target_link_libraries(bimesh_bench_geometry PRIVATE bimesh::core TBB::tbb bimesh_warnings)
