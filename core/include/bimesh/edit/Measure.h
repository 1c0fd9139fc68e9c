#pragma once
// The surface-centric summary of mesh.measure: the quality module's numbers (angles with their
// histograms, area, volume, topology, genus) plus border loops, bounding box and the parts.

#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/stage/Metrics.h>

#include <cstddef>

namespace bimesh {

// Measures the surface as the file holds it (toArrays with asInput). Keys: "surface.*" as
// `bimesh quality --json --hist` gives them, "bounds.{min,max,size,diagonal}",
// "border.{loops,edges,length,largest_loop_edges}" and "parts.{count,listed}" with
// "parts.<i>.{faces,area,volume,closed[,genus]}" for the `listParts` largest parts.
void measureSurface(const SurfaceMesh& mesh, Metrics& metrics, std::size_t listParts = 10);

}  // namespace bimesh
