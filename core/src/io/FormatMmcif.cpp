// mmCIF (PDBx): a CIF tokenizer (quoted strings, ;-text fields, comments, loops) that reads the
// _atom_site loop and the title. The auth_* names (the ones PDB files use) are preferred.

#include "io/MoleculeFormats.h"

#include "util/Text.h"

#include <cmath>
#include <map>

namespace bimesh::io {
namespace {

class CifTokens {
public:
  CifTokens(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

  // The next token (quotes removed), or false at the end. `quoted` tells values from keywords.
  bool next(std::string_view& token, bool& quoted) {
    skipSpace();
    if (pos_ >= text_.size()) return false;
    quoted = false;
    const char c = text_[pos_];
    const bool lineStart = pos_ == 0 || text_[pos_ - 1] == '\n';
    if (c == ';' && lineStart) {  // text field up to a line starting with ';'
      const std::size_t start = pos_ + 1;
      std::size_t end = text_.find("\n;", start);
      if (end == std::string_view::npos) fail("a text field (;) is never closed");
      token = text_.substr(start, end - start);
      for (std::size_t i = pos_; i < end + 1; ++i) line_ += text_[i] == '\n';
      pos_ = end + 2;
      quoted = true;
      return true;
    }
    if (c == '\'' || c == '"') {  // closed by the same quote followed by white space
      std::size_t end = pos_ + 1;
      while (true) {
        end = text_.find(c, end);
        if (end == std::string_view::npos || text_.substr(pos_, end - pos_).find('\n') != std::string_view::npos)
          fail("a quoted string is never closed");
        if (end + 1 >= text_.size() || std::isspace(static_cast<unsigned char>(text_[end + 1]))) break;
        ++end;
      }
      token = text_.substr(pos_ + 1, end - pos_ - 1);
      pos_ = end + 1;
      quoted = true;
      return true;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    token = text_.substr(start, pos_ - start);
    return true;
  }

  [[noreturn]] void fail(const std::string& message) const {
    failInput(file_, "line " + std::to_string(line_) + ": " + message);
  }
  std::size_t line() const { return line_; }

private:
  void skipSpace() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        return;
      }
    }
  }

  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0, line_ = 1;
};

bool isKeyword(std::string_view t) {
  return util::startsWith(t, "_") || util::iequals(t, "loop_") || util::startsWith(util::lower(t.substr(0, 5)), "data_") ||
         util::startsWith(util::lower(t.substr(0, 5)), "save_") || util::iequals(t, "stop_") || util::iequals(t, "global_");
}

bool missing(std::string_view v) { return v == "?" || v == "."; }

}  // namespace

MoleculeRead readMmcif(std::string_view bytes, const std::string& file) {
  for (std::size_t i = 0; i < std::min<std::size_t>(bytes.size(), 4096); ++i)
    if (bytes[i] == '\0') failInput(file, "is a binary file, not an mmCIF text file");
  CifTokens tokens(bytes, file);
  MoleculeRead read;
  std::vector<std::string> columns;     // of the _atom_site loop
  std::vector<std::string_view> values;  // all its values, row after row
  std::size_t loopLine = 0;
  std::string_view tok;
  bool quoted = false;
  bool pending = tokens.next(tok, quoted);
  while (pending) {
    if (!quoted && util::iequals(tok, "loop_")) {
      std::vector<std::string> tags;
      while ((pending = tokens.next(tok, quoted)) && !quoted && util::startsWith(tok, "_")) tags.push_back(util::lower(tok));
      if (tags.empty()) tokens.fail("a loop_ without tags");
      const bool atomSite = util::startsWith(tags[0], "_atom_site.");
      if (atomSite) {
        loopLine = tokens.line();
        for (const std::string& t : tags) columns.push_back(t.substr(11));
      }
      while (pending && (quoted || !isKeyword(tok))) {
        if (atomSite) values.push_back(tok);
        pending = tokens.next(tok, quoted);
      }
      continue;
    }
    if (!quoted && util::startsWith(tok, "_")) {
      const std::string tag = util::lower(tok);
      if (!tokens.next(tok, quoted)) tokens.fail("the tag " + tag + " has no value");
      if (tag == "_struct.title" && !missing(tok)) read.molecule.title = std::string(util::trim(tok));
    }
    pending = tokens.next(tok, quoted);
  }
  if (columns.empty()) failInput(file, "holds no _atom_site loop (no atoms)");
  if (values.size() % columns.size() != 0)
    failInput(file, "line " + std::to_string(loopLine) + ": the _atom_site loop has " + std::to_string(values.size()) +
                        " values, not a whole number of rows of its " + std::to_string(columns.size()) + " columns");

  auto column = [&](std::initializer_list<const char*> names) -> int {
    for (const char* n : names)
      for (std::size_t c = 0; c < columns.size(); ++c)
        if (columns[c] == n) return int(c);
    return -1;
  };
  const int cGroup = column({"group_pdb"}), cElement = column({"type_symbol"});
  const int cName = column({"auth_atom_id", "label_atom_id"}), cAlt = column({"label_alt_id"});
  const int cResidue = column({"auth_comp_id", "label_comp_id"}), cChain = column({"auth_asym_id", "label_asym_id"});
  const int cNumber = column({"auth_seq_id", "label_seq_id"}), cModel = column({"pdbx_pdb_model_num"});
  const int cX = column({"cartn_x"}), cY = column({"cartn_y"}), cZ = column({"cartn_z"});
  const int cOccupancy = column({"occupancy"}), cB = column({"b_iso_or_equiv"}), cCharge = column({"pdbx_formal_charge"});
  if (cX < 0 || cY < 0 || cZ < 0) failInput(file, "the _atom_site loop has no Cartn_x/y/z columns");

  const std::size_t rows = values.size() / columns.size();
  std::string firstModel;
  std::size_t otherModels = 0;
  std::map<std::string, int> modelsSeen;
  for (std::size_t r = 0; r < rows; ++r) {
    auto v = [&](int c) -> std::string_view { return c < 0 ? std::string_view("?") : values[r * columns.size() + std::size_t(c)]; };
    auto real = [&](int c, const char* what, double fallback) {
      const std::string_view t = v(c);
      if (missing(t)) return fallback;
      double d;
      if (!util::parseDouble(t, d) || !std::isfinite(d))
        failInput(file, "atom " + std::to_string(r + 1) + " of _atom_site: the " + what + " '" + std::string(t.substr(0, 20)) +
                            "' is not a number");
      return d;
    };
    if (cModel >= 0) {
      const std::string model(v(cModel));
      if (firstModel.empty()) firstModel = model;
      if (model != firstModel) {
        if (modelsSeen.emplace(model, 0).second) ++otherModels;
        continue;
      }
    }
    Atom a;
    a.position = Vec3(real(cX, "x coordinate", NAN), real(cY, "y coordinate", NAN), real(cZ, "z coordinate", NAN));
    if (!a.position.allFinite()) failInput(file, "atom " + std::to_string(r + 1) + " of _atom_site has no coordinates");
    a.name = missing(v(cName)) ? "" : std::string(v(cName));
    a.residue = missing(v(cResidue)) ? "" : std::string(v(cResidue));
    a.chain = missing(v(cChain)) ? "" : std::string(v(cChain));
    a.residueNumber = int(real(cNumber, "residue number", 0));
    a.altLoc = missing(v(cAlt)) ? ' ' : v(cAlt)[0];
    a.occupancy = real(cOccupancy, "occupancy", 1.0);
    a.bfactor = real(cB, "B-factor", 0.0);
    if (!missing(v(cCharge))) a.charge = real(cCharge, "formal charge", 0.0);
    a.hetero = util::iequals(v(cGroup), "HETATM");
    a.water = isWaterResidue(a.residue);
    a.element = normalizeElement(v(cElement));
    if (a.element.empty()) a.element = elementFromName(a.name, a.hetero);
    read.molecule.atoms.push_back(std::move(a));
  }
  if (read.molecule.atoms.empty()) failInput(file, "the _atom_site loop holds no atoms");
  if (otherModels) read.warnings.push_back("the file holds " + std::to_string(otherModels + 1) + " models; only the first was read");
  resolveAlternateLocations(read);
  return read;
}

}  // namespace bimesh::io
