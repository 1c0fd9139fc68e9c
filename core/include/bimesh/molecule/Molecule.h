#pragma once
// Atoms of a molecular structure as read from PDB, PQR or mmCIF.

#include <bimesh/core/Geometry.h>

#include <optional>
#include <string>
#include <vector>

namespace bimesh {

struct Atom {
  Vec3 position = Vec3::Zero();
  std::string name;        // atom name, e.g. "CA"
  std::string element;     // element symbol, e.g. "C"
  std::string residue;     // residue name, e.g. "GLY"
  int residueNumber = 0;
  std::string chain;
  char altLoc = ' ';
  double occupancy = 1.0;
  double bfactor = 0.0;
  std::optional<double> radius;  // given by the file (PQR)
  std::optional<double> charge;
  bool hetero = false;
  bool water = false;
};

struct Molecule {
  std::string title;
  std::vector<Atom> atoms;
  BoundingBox bounds() const;
};

}  // namespace bimesh
