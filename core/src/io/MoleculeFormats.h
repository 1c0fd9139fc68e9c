#pragma once
// Readers of molecular structures: PDB, PQR (PDB2PQR's whitespace-separated form, with charges
// and radii) and mmCIF. Only the first model is read; alternate locations are resolved per
// residue (the location with the highest occupancy, 'A' on a tie); waters and hetero atoms are
// kept and flagged (stages choose what to use).

#include "io/IoUtil.h"

#include <bimesh/molecule/Molecule.h>

#include <string>
#include <string_view>
#include <vector>

namespace bimesh::io {

struct MoleculeRead {
  Molecule molecule;
  std::vector<std::string> warnings;
};

MoleculeRead readPdb(std::string_view bytes, const std::string& file);
MoleculeRead readPqr(std::string_view bytes, const std::string& file);
MoleculeRead readMmcif(std::string_view bytes, const std::string& file);

// Shared by the readers.
bool isWaterResidue(std::string_view residue);
// "Fe" from "FE", "fe"; empty when not an element symbol.
std::string normalizeElement(std::string_view symbol);
// The element of an atom from its name, for files without an element column. `twoLetterHint`:
// the residue is an ion or hetero group, where "CA" is calcium rather than a C-alpha.
std::string elementFromName(std::string_view name, bool twoLetterHint);
// Keeps, for each residue with alternate locations, the location of highest mean occupancy;
// adds a warning with the count of atoms dropped.
void resolveAlternateLocations(MoleculeRead& read);

}  // namespace bimesh::io
