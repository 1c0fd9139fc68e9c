#pragma once
// Consistent, outward orientation of every part of a surface.

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <cstddef>

namespace bimesh {

enum class OrientTest {
  Auto,     // signed volume for closed parts, the winding number for open ones
  Volume,   // signed volume (meaningful for closed parts only)
  Winding,  // the part's generalized winding number just in front of and behind its faces
};

struct OrientOptions {
  OrientTest test = OrientTest::Auto;
  // A closed part inside an odd number of other closed parts is a cavity: it faces into the
  // cavity, so that the whole surface bounds a volume (as CGAL's orient_to_bound_a_volume).
  // Off, every part faces out of itself, as separate structures would.
  bool cavities = true;
  bool inward = false;  // every normal reversed
};

struct OrientReport {
  std::size_t parts = 0;        // connected across edges
  std::size_t openParts = 0;    // with border edges
  std::size_t partsTurned = 0;  // turned around to face outward
  std::size_t cavities = 0;     // closed parts facing into the part around them
  std::size_t undecided = 0;    // no inside to be found (flat or zero volume): left as they were
  std::size_t facesReversed = 0;  // faces whose orientation differs from the input file's
};

// The surface with every part connected across edges oriented consistently (the halfedge mesh
// already is: faces the input had against their neighbours were stored reversed) and turned to
// face outward (cavities inward, see OrientOptions). The result has no input records;
// non-manifold spots stay apart.
SurfaceMesh orientSurface(const SurfaceMesh& mesh, const OrientOptions& options, const Progress* progress = nullptr,
                          OrientReport* report = nullptr);

}  // namespace bimesh
