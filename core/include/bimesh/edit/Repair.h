#pragma once
// Cleanup of broken surfaces: near-duplicate vertices, repeated and degenerate faces,
// non-manifold edges and vertices, unused vertices, orientation; self-intersections are found
// and reported (or the faces involved removed).

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <cstddef>
#include <string>
#include <vector>

namespace bimesh {

struct RepairOptions {
  double mergeDistance = 0;  // vertices this close become one (0: only equal coordinates)
  // Faces around an edge of three or more: paired into sheets that continue each other (and the
  // sheets kept apart), or the smallest removed until two are left.
  enum class NonManifold { Split, Remove } nonManifold = NonManifold::Split;
  enum class SelfIntersections { Ignore, Report, Remove } selfIntersections = SelfIntersections::Report;
  bool orientOutward = true;
};

struct RepairReport {
  std::size_t inputVertices = 0, inputTriangles = 0;
  std::size_t unusedVertices = 0;        // referenced by no face (dropped)
  std::size_t mergedVertices = 0;        // merged into a near-duplicate
  std::size_t collapsedByMerge = 0;      // faces whose corners merged (dropped)
  std::size_t duplicateFaces = 0;        // the same three vertices as an earlier face (dropped)
  std::size_t nonManifoldEdges = 0;      // held by three or more faces
  std::size_t nonManifoldFacesRemoved = 0;
  std::size_t vertexCopies = 0;          // vertices split to separate fans (non-manifold vertices)
  // Flat faces (smallest height within the merge distance, or zero to rounding):
  std::size_t degenerateCollapsed = 0;   // needles (two corners together) collapsed
  std::size_t degenerateFlipped = 0;     // caps (a corner on the opposite edge) removed by an edge flip
  std::size_t degenerateRemoved = 0;     // flat faces neither could fix (dropped)
  std::size_t selfIntersections = 0;     // intersecting face pairs found (after the repair)
  std::size_t selfIntersectingRemoved = 0;
  std::size_t facesReversed = 0;         // against the input file's orientation
  std::size_t parts = 0, borderLoops = 0, borderEdges = 0;
  bool closed = false;
  std::vector<std::string> log;  // one line per change, and what is left to do
};

struct RepairResult {
  SurfaceMesh mesh;
  RepairReport report;
};

// Works on the surface as the file held it (toArrays with asInput) and returns a manifold,
// consistently oriented surface without input records.
RepairResult repairSurface(const SurfaceMesh& mesh, const RepairOptions& options, const Progress& progress);

}  // namespace bimesh
