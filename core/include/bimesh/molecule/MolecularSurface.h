#pragma once
// Molecular surfaces (the BIMoS molecule module) as closed, manifold, outward-oriented quality
// meshes in Å:
//  - solvent accessible (SAS): the boundary of the union of atoms grown by the probe radius;
//  - solvent excluded (SES, Connolly / Richards): where the probe cannot reach, the boundary of
//    the atoms' union with the re-entrant patches the rolling probe leaves (contact spheres,
//    tori between pairs, probe spheres at triples);
//  - Gaussian (blobby): the level set sum_i exp(-B (d_i^2 / r_i^2 - 1)) = 1, which passes
//    through the van der Waals sphere of a lone atom.
// A field sampled on a cubic grid (exact distances to the accessible surface's patches near the
// SES) is extracted with snapped marching cubes, improved (angle-safe smoothing, isotropic
// remeshing, angle repair), and every vertex is finally projected onto the exact surface.

#include <bimesh/core/Progress.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/molecule/AtomRadii.h>
#include <bimesh/stage/Metrics.h>

#include <string>
#include <vector>

namespace bimesh {

enum class MolecularSurfaceKind { SolventAccessible, SolventExcluded, Gaussian };

struct MolecularSurfaceOptions {
  MolecularSurfaceKind kind = MolecularSurfaceKind::SolventExcluded;
  double probe = 1.4;        // Å, for SAS and SES
  double gridSpacing = 0.5;  // Å: the resolution; also the target edge length of the mesh
  double blobbiness = 2.0;   // B of the Gaussian surface: larger is closer to the atoms' union
  bool keepCavities = true;  // inner surfaces of voids inside the molecule
  bool improve = true;       // smoothing, isotropic remeshing and angle repair after extraction
  double minAngle = 25.0, maxAngle = 120.0;  // degrees, what the angle repair aims at
};

struct MolecularSurfaceResult {
  SurfaceMesh mesh;
  Metrics metrics;
  std::vector<std::string> log;
  std::vector<std::string> warnings;  // what the user should know about the surface
};

// Throws InputError when there are no atoms or a radius is not a positive number, ParamError
// when the grid would be too fine for the molecule, StageFailure when no surface results.
MolecularSurfaceResult molecularSurface(const std::vector<Sphere>& atoms, const MolecularSurfaceOptions& options,
                                        const Progress& progress);

}  // namespace bimesh
