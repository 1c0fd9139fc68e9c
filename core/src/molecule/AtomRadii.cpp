#include <bimesh/molecule/AtomRadii.h>

#include <algorithm>
#include <utility>

namespace bimesh {

std::optional<double> bondiRadius(std::string_view element) {
  // Bondi 1964, table I (van der Waals radii, Å).
  static const std::pair<const char*, double> kBondi[] = {
      {"H", 1.20},  {"He", 1.40}, {"Li", 1.82}, {"C", 1.70},  {"N", 1.55},  {"O", 1.52},  {"F", 1.47},  {"Ne", 1.54},
      {"Na", 2.27}, {"Mg", 1.73}, {"Si", 2.10}, {"P", 1.80},  {"S", 1.80},  {"Cl", 1.75}, {"Ar", 1.88}, {"K", 2.75},
      {"Ni", 1.63}, {"Cu", 1.40}, {"Zn", 1.39}, {"Ga", 1.87}, {"As", 1.85}, {"Se", 1.90}, {"Br", 1.85}, {"Kr", 2.02},
      {"Pd", 1.63}, {"Ag", 1.72}, {"Cd", 1.58}, {"In", 1.93}, {"Sn", 2.17}, {"Te", 2.06}, {"I", 1.98},  {"Xe", 2.16},
      {"Pt", 1.72}, {"Au", 1.66}, {"Hg", 1.55}, {"Tl", 1.96}, {"Pb", 2.02}, {"U", 1.86}};
  for (const auto& [symbol, radius] : kBondi)
    if (element == symbol) return radius;
  return std::nullopt;
}

SelectedAtoms selectAtoms(const Molecule& molecule, const AtomSelection& s) {
  SelectedAtoms out;
  for (std::size_t n = 0; n < molecule.atoms.size(); ++n) {
    const Atom& a = molecule.atoms[n];
    if (a.water ? !s.waters : (a.hetero && !s.hetero)) continue;
    if (!s.hydrogens && a.element == "H") continue;
    if (!s.chains.empty() && std::find(s.chains.begin(), s.chains.end(), a.chain) == s.chains.end()) continue;
    if (!s.residues.empty() && !std::binary_search(s.residues.begin(), s.residues.end(), a.residueNumber)) continue;
    Sphere sphere{a.position, kDefaultAtomRadius};
    if (s.fileRadii && a.radius) {
      // Force fields give buried hydrogens radius 0: they are inside their neighbour.
      if (!(*a.radius > 0)) {
        ++out.zeroRadii;
        continue;
      }
      sphere.radius = *a.radius;
      ++out.fileRadii;
    } else if (const auto r = bondiRadius(a.element)) {
      sphere.radius = *r;
    } else {
      ++out.defaultRadii;
    }
    out.spheres.push_back(sphere);
    out.atoms.push_back(n);
  }
  return out;
}

}  // namespace bimesh
