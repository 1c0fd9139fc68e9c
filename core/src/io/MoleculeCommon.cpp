// Element symbols, waters and alternate locations, shared by the PDB, PQR and mmCIF readers.

#include "io/MoleculeFormats.h"

#include "util/Text.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <utility>

namespace bimesh::io {
namespace {

// Every element symbol (IUPAC), for telling "FE" (iron) from a typo.
const char* const kElements[] = {
    "H",  "He", "Li", "Be", "B",  "C",  "N",  "O",  "F",  "Ne", "Na", "Mg", "Al", "Si", "P",  "S",  "Cl", "Ar", "K",
    "Ca", "Sc", "Ti", "V",  "Cr", "Mn", "Fe", "Co", "Ni", "Cu", "Zn", "Ga", "Ge", "As", "Se", "Br", "Kr", "Rb", "Sr",
    "Y",  "Zr", "Nb", "Mo", "Tc", "Ru", "Rh", "Pd", "Ag", "Cd", "In", "Sn", "Sb", "Te", "I",  "Xe", "Cs", "Ba", "La",
    "Ce", "Pr", "Nd", "Pm", "Sm", "Eu", "Gd", "Tb", "Dy", "Ho", "Er", "Tm", "Yb", "Lu", "Hf", "Ta", "W",  "Re", "Os",
    "Ir", "Pt", "Au", "Hg", "Tl", "Pb", "Bi", "Po", "At", "Rn", "Fr", "Ra", "Ac", "Th", "Pa", "U",  "Np", "Pu", "Am",
    "Cm", "Bk", "Cf", "Es", "Fm", "Md", "No", "Lr", "D"};

}  // namespace

bool isWaterResidue(std::string_view residue) {
  static const char* const kWaters[] = {"HOH", "WAT", "H2O", "DOD", "D2O", "TIP", "TIP3", "TIP4", "TIP5", "SOL", "SPC", "T3P", "T4P"};
  const std::string_view r = util::trim(residue);
  return std::any_of(std::begin(kWaters), std::end(kWaters), [&](const char* w) { return util::iequals(r, w); });
}

std::string normalizeElement(std::string_view symbol) {
  const std::string_view s = util::trim(symbol);
  if (s.empty() || s.size() > 2) return {};
  std::string e;
  e += char(std::toupper(static_cast<unsigned char>(s[0])));
  if (s.size() == 2) e += char(std::tolower(static_cast<unsigned char>(s[1])));
  for (const char* known : kElements)
    if (e == known) return e == "D" ? "H" : e;  // deuterium counts as hydrogen
  return {};
}

std::string elementFromName(std::string_view name, bool twoLetterHint) {
  std::string letters;
  for (char c : util::trim(name))
    if (std::isalpha(static_cast<unsigned char>(c))) letters += c;
    else if (!letters.empty()) break;
  if (letters.empty()) return {};
  if (twoLetterHint && letters.size() >= 2)
    if (std::string two = normalizeElement(letters.substr(0, 2)); !two.empty()) return two;
  return normalizeElement(letters.substr(0, 1));
}

void resolveAlternateLocations(MoleculeRead& read) {
  std::vector<Atom>& atoms = read.molecule.atoms;
  // By chain and number, not name: a location may hold another residue (microheterogeneity).
  using ResidueKey = std::pair<std::string, int>;
  struct Occupancy {
    double sum = 0;
    int count = 0;
  };
  std::map<ResidueKey, std::map<char, Occupancy>> locations;
  for (const Atom& a : atoms)
    if (a.altLoc != ' ') {
      Occupancy& o = locations[{a.chain, a.residueNumber}][a.altLoc];
      o.sum += a.occupancy;
      ++o.count;
    }
  if (locations.empty()) return;
  std::map<ResidueKey, char> chosen;
  for (const auto& [key, byLocation] : locations) {
    char best = 0;
    double bestMean = -1;
    for (const auto& [loc, o] : byLocation) {  // in label order: 'A' wins a tie
      const double mean = o.sum / o.count;
      if (mean > bestMean + 1e-9) {
        best = loc;
        bestMean = mean;
      }
    }
    chosen[key] = best;
  }
  const std::size_t before = atoms.size();
  std::erase_if(atoms, [&](const Atom& a) {
    return a.altLoc != ' ' && chosen.at({a.chain, a.residueNumber}) != a.altLoc;
  });
  read.warnings.push_back(std::to_string(locations.size()) + " residues have alternate locations; the one of highest occupancy was kept (" +
                          std::to_string(before - atoms.size()) + " atoms of the others dropped)");
}

}  // namespace bimesh::io
