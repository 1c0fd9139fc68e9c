// PDB (fixed columns) and PQR (whitespace-separated ATOM/HETATM records ending in x y z charge
// radius, as PDB2PQR writes them; the chain is optional).

#include "io/MoleculeFormats.h"

#include "util/Text.h"

#include <cmath>

namespace bimesh::io {
namespace {

std::string_view columns(std::string_view line, std::size_t first, std::size_t last) {  // 1-based, inclusive
  if (line.size() < first) return {};
  return line.substr(first - 1, std::min(last, line.size()) - first + 1);
}

double number(std::string_view text, const char* what, const std::string& file, std::size_t line, bool required) {
  const std::string_view t = util::trim(text);
  double v = 0;
  if (t.empty() && !required) return NAN;
  if (!util::parseDouble(t, v) || !std::isfinite(v))
    failInput(file, "line " + std::to_string(line) + ": the " + what + " '" + std::string(t.substr(0, 20)) + "' is not a number");
  return v;
}

int integer(std::string_view text, const char* what, const std::string& file, std::size_t line) {
  std::string_view t = util::trim(text);
  // Insertion codes ("52A") and hybrid-36 numbers are kept to their leading integer.
  std::size_t n = (!t.empty() && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
  while (n < t.size() && std::isdigit(static_cast<unsigned char>(t[n]))) ++n;
  std::int64_t v = 0;
  if (!util::parseInt(t.substr(0, n), v) || v < INT32_MIN || v > INT32_MAX)
    failInput(file, "line " + std::to_string(line) + ": the " + what + " '" + std::string(t.substr(0, 20)) + "' is not a number");
  return int(v);
}

struct LineReader {
  std::string_view bytes;
  std::size_t pos = 0, number = 0;
  bool next(std::string_view& line) {
    if (pos >= bytes.size()) return false;
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) end = bytes.size();
    line = bytes.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++number;
    return true;
  }
};

bool isAtomRecord(std::string_view line, bool& hetero) {
  hetero = util::startsWith(line, "HETATM");
  return hetero || util::startsWith(line, "ATOM  ") || line == "ATOM" || util::startsWith(line, "ATOM\t");
}

void checkBinary(std::string_view bytes, const std::string& file) {
  for (std::size_t i = 0; i < std::min<std::size_t>(bytes.size(), 4096); ++i)
    if (bytes[i] == '\0') failInput(file, "is a binary file, not a PDB/PQR text file");
}

void finish(MoleculeRead& read, const std::string& file, std::size_t models) {
  if (read.molecule.atoms.empty()) failInput(file, "holds no ATOM or HETATM records");
  if (models > 1) read.warnings.push_back("the file holds " + std::to_string(models) + " models; only the first was read");
  resolveAlternateLocations(read);
  std::size_t unknown = 0;
  for (const Atom& a : read.molecule.atoms) unknown += a.element.empty();
  if (unknown) read.warnings.push_back(std::to_string(unknown) + " atoms have no recognisable element");
}

}  // namespace

MoleculeRead readPdb(std::string_view bytes, const std::string& file) {
  checkBinary(bytes, file);
  MoleculeRead read;
  LineReader lines{bytes};
  std::string_view line;
  std::size_t models = 0;
  bool inLaterModel = false;
  while (lines.next(line)) {
    if (util::startsWith(line, "MODEL")) {
      ++models;
      inLaterModel = models > 1;
      continue;
    }
    if (util::startsWith(line, "TITLE ")) {
      const std::string_view t = util::trim(columns(line, 11, 80));
      if (!read.molecule.title.empty()) read.molecule.title += ' ';
      read.molecule.title += t;
      continue;
    }
    bool hetero;
    if (inLaterModel || !isAtomRecord(line, hetero)) continue;
    if (line.size() < 54)
      failInput(file, "line " + std::to_string(lines.number) + ": the atom record is too short to hold coordinates (" +
                          std::to_string(line.size()) + " characters, 54 needed)");
    Atom a;
    const std::string_view rawName = columns(line, 13, 16);
    a.name = std::string(util::trim(rawName));
    a.altLoc = line[16];
    a.residue = std::string(util::trim(columns(line, 18, 20)));
    a.chain = std::string(util::trim(columns(line, 22, 22)));
    a.residueNumber = integer(columns(line, 23, 27), "residue number", file, lines.number);
    a.position = Vec3(number(columns(line, 31, 38), "x coordinate", file, lines.number, true),
                      number(columns(line, 39, 46), "y coordinate", file, lines.number, true),
                      number(columns(line, 47, 54), "z coordinate", file, lines.number, true));
    const double occupancy = number(columns(line, 55, 60), "occupancy", file, lines.number, false);
    const double bfactor = number(columns(line, 61, 66), "B-factor", file, lines.number, false);
    a.occupancy = std::isnan(occupancy) ? 1.0 : occupancy;
    a.bfactor = std::isnan(bfactor) ? 0.0 : bfactor;
    a.hetero = hetero;
    a.water = isWaterResidue(a.residue);
    a.element = normalizeElement(columns(line, 77, 78));
    if (a.element.empty()) {
      // The element is right-justified in columns 13-14: " CA " is a C-alpha, "CA  " calcium.
      const bool alignedTwo = rawName.size() >= 2 && std::isalpha(static_cast<unsigned char>(rawName[0]));
      a.element = elementFromName(rawName, alignedTwo && (hetero || util::iequals(a.residue, a.name)));
    }
    read.molecule.atoms.push_back(std::move(a));
  }
  finish(read, file, models);
  return read;
}

MoleculeRead readPqr(std::string_view bytes, const std::string& file) {
  checkBinary(bytes, file);
  MoleculeRead read;
  LineReader lines{bytes};
  std::string_view line;
  std::size_t models = 0;
  bool inLaterModel = false;
  while (lines.next(line)) {
    if (util::startsWith(line, "MODEL")) {
      ++models;
      inLaterModel = models > 1;
      continue;
    }
    bool hetero;
    if (inLaterModel || !isAtomRecord(line, hetero)) continue;
    std::vector<std::string_view> t = util::splitWhitespace(line);
    // A 5-digit serial runs into the record name: "HETATM10570".
    const std::size_t keyword = hetero ? 6 : 4;
    if (!t.empty() && t[0].size() > keyword) t.insert(t.begin() + 1, t[0].substr(keyword));
    // ATOM serial name residue [chain] number x y z charge radius
    if (t.size() < 10 || t.size() > 12)
      failInput(file, "line " + std::to_string(lines.number) + ": a PQR atom record needs 10 or 11 fields "
                      "(ATOM serial name residue [chain] number x y z charge radius), it has " + std::to_string(t.size()));
    const std::size_t n = t.size();
    Atom a;
    a.name = std::string(t[2]);
    a.residue = std::string(t[3]);
    if (n >= 11) a.chain = std::string(t[4]);
    a.residueNumber = integer(t[n - 6], "residue number", file, lines.number);
    a.position = Vec3(number(t[n - 5], "x coordinate", file, lines.number, true), number(t[n - 4], "y coordinate", file, lines.number, true),
                      number(t[n - 3], "z coordinate", file, lines.number, true));
    a.charge = number(t[n - 2], "charge", file, lines.number, true);
    const double radius = number(t[n - 1], "radius", file, lines.number, true);
    if (radius < 0) failInput(file, "line " + std::to_string(lines.number) + ": the radius " + std::string(t[n - 1]) + " is negative");
    a.radius = radius;
    a.hetero = hetero;
    a.water = isWaterResidue(a.residue);
    a.element = elementFromName(a.name, hetero && util::iequals(a.residue, a.name));
    read.molecule.atoms.push_back(std::move(a));
  }
  finish(read, file, models);
  return read;
}

}  // namespace bimesh::io
