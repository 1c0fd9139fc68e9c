#pragma once
// Topology of triangle soups (internal to the editing tools): edges with the faces that use
// them, orientation across shared edges, and fans of corners around vertices. Works on plain
// arrays, where non-manifold edges and vertices can be seen (a halfedge mesh cannot hold them).

#include <bimesh/mesh/SurfaceMesh.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace bimesh::soup {

// One side of an edge: face f's edge k runs from corner k to corner k + 1.
struct EdgeSide {
  std::uint32_t face;
  std::uint8_t k;
};

// The sides of every edge, grouped: sides[begin[e] .. begin[e + 1]) use edge e.
struct EdgeTable {
  std::vector<EdgeSide> sides;
  std::vector<std::uint32_t> begin;
  std::size_t edgeCount() const { return begin.empty() ? 0 : begin.size() - 1; }
  std::size_t uses(std::size_t e) const { return begin[e + 1] - begin[e]; }
};
EdgeTable edgeTable(const std::vector<Triangle>& triangles);

inline std::int32_t from(const std::vector<Triangle>& T, EdgeSide s) { return T[s.face][s.k]; }
inline std::int32_t to(const std::vector<Triangle>& T, EdgeSide s) { return T[s.face][(s.k + 1) % 3]; }

// Pairs of sides whose faces continue each other across the edge (a manifold surface there).
using Joins = std::vector<std::pair<EdgeSide, EdgeSide>>;
// Every edge used by exactly two faces joins them.
Joins manifoldJoins(const std::vector<Triangle>& triangles, const EdgeTable& edges);

// The parts connected through `joins`: a label per face, and the count.
std::vector<std::int32_t> partsThrough(std::size_t faces, const Joins& joins, std::int32_t& count);

// Orients every part connected through `joins` consistently (breadth first; a join met again
// with the other orientation means the part is not orientable and is left as it comes), then
// turns each part so that its signed volume is positive (byVolume) or so that most of its faces
// keep their orientation. Returns per face whether it was reversed.
std::vector<char> orientParts(TriangleArrays& arrays, const Joins& joins, bool byVolume);

// Gives every fan of corners around a vertex (corners linked through `joins`) its own vertex:
// the first fan keeps the vertex, the others get copies appended to the points. `origin` gets
// the source vertex of each appended copy. Returns the number of copies.
std::size_t splitFans(TriangleArrays& arrays, const Joins& joins, std::vector<std::int32_t>* origin = nullptr);

// Drops points no triangle uses, keeping the order of the others; returns how many.
std::size_t dropUnusedPoints(TriangleArrays& arrays);

}  // namespace bimesh::soup
