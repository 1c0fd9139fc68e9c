#pragma once
// Which atoms of a molecule make its surface, and their radii: a radius from the file (PQR)
// when there is one, else Bondi's van der Waals radius of the element (A. Bondi, J. Phys. Chem.
// 68, 441, 1964: H 1.20, C 1.70, N 1.55, O 1.52, F 1.47, P 1.80, S 1.80, Cl 1.75, Se 1.90,
// Br 1.85, I 1.98, Na 2.27, K 2.75, Mg 1.73, Zn 1.39, Cu 1.40, Ni 1.63 and the other elements he
// lists); elements Bondi gives no radius for (Ca, Fe, Mn, Co...) and unknown elements get 1.80 Å.

#include <bimesh/core/Geometry.h>
#include <bimesh/molecule/Molecule.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bimesh {

struct Sphere {
  Vec3 center = Vec3::Zero();
  double radius = 0;
};

inline constexpr double kDefaultAtomRadius = 1.80;

// Bondi's radius of an element symbol ("C", "Fe"), or none when he gives none.
std::optional<double> bondiRadius(std::string_view element);

struct AtomSelection {
  bool hetero = false;     // hetero groups (ligands, ions) other than water
  bool waters = false;
  bool hydrogens = true;
  std::vector<std::string> chains;  // empty: every chain
  std::vector<int> residues;        // residue numbers (sorted); empty: every residue
  bool fileRadii = true;            // use radii the file gives (PQR)
};

struct SelectedAtoms {
  std::vector<Sphere> spheres;
  std::vector<std::size_t> atoms;  // index in the molecule of each sphere
  std::size_t fileRadii = 0;       // spheres whose radius came from the file
  std::size_t defaultRadii = 0;    // spheres that got kDefaultAtomRadius
  std::size_t zeroRadii = 0;       // atoms left out because the file gives them radius 0
};

SelectedAtoms selectAtoms(const Molecule& molecule, const AtomSelection& selection);

}  // namespace bimesh
