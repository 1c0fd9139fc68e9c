#pragma once
// Greedy colouring of a tet mesh's vertices: no two vertices of one class share a tet, so the
// vertices of a class can move in parallel, and as none reads a position of its own class, the
// result is the same on any number of threads.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace bimesh::tet {

// `include(v)`: whether v gets a class. `forEachNeighbour(v, visit)`: calls visit(u) for every
// vertex u of every tet at v (v itself included).
template <class Include, class ForEachNeighbour>
std::vector<std::vector<std::int32_t>> vertexClasses(std::size_t vertexCount, Include include,
                                                     ForEachNeighbour forEachNeighbour) {
  std::vector<int> colour(vertexCount, -1);
  std::vector<std::vector<std::int32_t>> classes;
  std::vector<char> taken;
  for (std::size_t v = 0; v < vertexCount; ++v) {
    if (!include(v)) continue;
    taken.assign(classes.size() + 1, 0);
    forEachNeighbour(v, [&](std::int32_t u) {
      if (colour[u] >= 0) taken[colour[u]] = 1;
    });
    int c = 0;
    while (taken[c]) ++c;
    colour[v] = c;
    if (c == int(classes.size())) classes.emplace_back();
    classes[c].push_back(std::int32_t(v));
  }
  return classes;
}

}  // namespace bimesh::tet
