// PDB, PQR and mmCIF readers: columns, elements, hetero atoms and waters, alternate locations,
// models, gzip, the real structures of shared/data, and bad files.

#include "support/TestMeshes.h"

#include <bimesh/core/Error.h>
#include <bimesh/io/MeshIO.h>
#include <bimesh/molecule/AtomRadii.h>
#include <bimesh/molecule/Molecule.h>

#include <gtest/gtest.h>
#include <zlib.h>

using namespace bimesh;

namespace {

std::shared_ptr<const Molecule> readMolecule(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr) {
  ReadResult r = readFile(path);
  if (warnings) *warnings = r.warnings;
  auto m = r.data.get<Molecule>();
  EXPECT_TRUE(m) << path;
  return m;
}

using test::errorReading;

const Atom* find(const Molecule& m, const std::string& name, int residue) {
  for (const Atom& a : m.atoms)
    if (a.name == name && a.residueNumber == residue) return &a;
  return nullptr;
}

// Fixed-column PDB records (columns as in the PDB format's ATOM record).
const char* kPdb =
    "HEADER    TEST\n"
    "TITLE     A SMALL TEST\n"
    "TITLE    2 STRUCTURE\n"
    "MODEL        1\n"
    "ATOM      1  N   GLY A   1      11.104   6.134  -6.504  1.00  0.00           N\n"
    "ATOM      2  CA  GLY A   1      11.639   6.071  -5.147  1.00  0.00           C\n"
    "ATOM      3  CA ASER A   2      12.000   7.000  -4.000  0.40 10.00           C\n"
    "ATOM      4  OG ASER A   2      12.500   7.500  -4.500  0.40 10.00           O\n"
    "ATOM      5  CA BSER A   2      12.100   7.100  -4.100  0.60 10.00           C\n"
    "ATOM      6  OG BSER A   2      12.600   7.600  -4.600  0.60 10.00           O\n"
    "ATOM      7 HG21 THR B   3      13.000   8.000  -3.000  1.00  0.00\n"
    "HETATM    8 CA    CA B 101      14.000   9.000  -2.000  1.00  0.00\n"
    "HETATM    9 FE   HEM B 102      15.000  10.000  -1.000  1.00  0.00          FE\n"
    "HETATM   10  O   HOH W 201      16.000  11.000   0.000  1.00  0.00           O\n"
    "ENDMDL\n"
    "MODEL        2\n"
    "ATOM      1  N   GLY A   1      99.000  99.000  99.000  1.00  0.00           N\n"
    "ENDMDL\n"
    "END\n";

}  // namespace

TEST(Pdb, ColumnsElementsHeteroWatersAltLocsAndModels) {
  const auto dir = test::scratchDir("pdb");
  test::writeText(dir / "small.pdb", kPdb);
  std::vector<std::string> warnings;
  auto m = readMolecule(dir / "small.pdb", &warnings);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->title, "A SMALL TEST STRUCTURE");
  // Model 2 is left out; of the serine's two locations, B (occupancy 0.6) is kept.
  EXPECT_EQ(m->atoms.size(), 8u);
  const Atom* ca = find(*m, "CA", 2);
  ASSERT_TRUE(ca);
  EXPECT_EQ(ca->altLoc, 'B');
  EXPECT_TRUE(ca->position.isApprox(Vec3(12.1, 7.1, -4.1)));
  EXPECT_DOUBLE_EQ(ca->occupancy, 0.6);
  EXPECT_EQ(ca->chain, "A");
  EXPECT_EQ(ca->residue, "SER");
  EXPECT_EQ(find(*m, "CA", 1)->element, "C");
  EXPECT_EQ(find(*m, "HG21", 3)->element, "H");  // no element column: from the name
  EXPECT_EQ(find(*m, "CA", 101)->element, "Ca");  // "CA  " in columns 13-16 of an ion
  EXPECT_TRUE(find(*m, "CA", 101)->hetero);
  EXPECT_EQ(find(*m, "FE", 102)->element, "Fe");
  const Atom* water = find(*m, "O", 201);
  ASSERT_TRUE(water);
  EXPECT_TRUE(water->water);
  EXPECT_TRUE(water->hetero);
  bool models = false, altlocs = false;
  for (const auto& w : warnings) {
    models = models || w.find("2 models") != std::string::npos;
    altlocs = altlocs || w.find("alternate locations") != std::string::npos;
  }
  EXPECT_TRUE(models && altlocs);
  // Selection: no hetero and no water by default.
  const SelectedAtoms protein = selectAtoms(*m, {});
  EXPECT_EQ(protein.spheres.size(), 5u);
  AtomSelection all;
  all.hetero = all.waters = true;
  EXPECT_EQ(selectAtoms(*m, all).spheres.size(), 8u);
  AtomSelection chainB;
  chainB.chains = {"B"};
  chainB.hetero = true;
  const SelectedAtoms b = selectAtoms(*m, chainB);
  EXPECT_EQ(b.spheres.size(), 3u);
  EXPECT_EQ(b.defaultRadii, 2u);  // Bondi gives calcium and iron no radius
  AtomSelection residues;
  residues.residues = {1};
  EXPECT_EQ(selectAtoms(*m, residues).spheres.size(), 2u);
  EXPECT_DOUBLE_EQ(selectAtoms(*m, residues).spheres[1].radius, 1.70);
}

TEST(Pdb, BadFilesAreRefusedWithTheLine) {
  const auto dir = test::scratchDir("pdb-bad");
  test::writeText(dir / "short.pdb", "ATOM      1  N   GLY A   1      11.104   6.134\n");
  EXPECT_NE(errorReading(dir / "short.pdb").find("line 1"), std::string::npos);
  test::writeText(dir / "nan.pdb", "REMARK\nATOM      1  N   GLY A   1      11.104  abcdef  -6.504  1.00  0.00           N\n");
  const std::string nan = errorReading(dir / "nan.pdb");
  EXPECT_NE(nan.find("line 2"), std::string::npos) << nan;
  EXPECT_NE(nan.find("y coordinate"), std::string::npos) << nan;
  test::writeText(dir / "none.pdb", "HEADER    NOTHING\nEND\n");
  EXPECT_NE(errorReading(dir / "none.pdb").find("no ATOM"), std::string::npos);
  test::writeText(dir / "binary.pdb", std::string("\x00\x01\x02\x03 binary", 11));
  EXPECT_NE(errorReading(dir / "binary.pdb").find("binary"), std::string::npos);
  test::writeText(dir / "empty.pdb", "");
  EXPECT_FALSE(errorReading(dir / "empty.pdb").empty());
}

TEST(Pqr, WhitespaceFieldsChargesRadiiAndRunTogetherSerials) {
  const auto dir = test::scratchDir("pqr");
  test::writeText(dir / "small.pqr",
                  "REMARK   1 PQR\n"
                  "ATOM      1  N   MET     1     -10.000   5.000   2.500 -0.3000 1.8240\n"
                  "ATOM      2  HA  MET A   1      -9.000   5.500   2.000  0.1000 1.1000\n"
                  "HETATM10570  OW   WAT   326     -21.527   36.762  -17.369 -0.8340 1.6612\n"
                  "HETATM10571  HW   WAT   326     -21.612   35.867  -16.931  0.4170 0.0000\n");
  auto m = readMolecule(dir / "small.pqr");
  ASSERT_TRUE(m);
  ASSERT_EQ(m->atoms.size(), 4u);
  EXPECT_DOUBLE_EQ(*m->atoms[0].radius, 1.824);
  EXPECT_DOUBLE_EQ(*m->atoms[0].charge, -0.3);
  EXPECT_EQ(m->atoms[0].chain, "");
  EXPECT_EQ(m->atoms[1].chain, "A");
  EXPECT_EQ(m->atoms[1].element, "H");
  EXPECT_EQ(m->atoms[2].residueNumber, 326);
  EXPECT_TRUE(m->atoms[2].water);
  AtomSelection withWater;
  withWater.waters = true;
  const SelectedAtoms s = selectAtoms(*m, withWater);
  EXPECT_EQ(s.spheres.size(), 3u);  // the radius-0 hydrogen is left out
  EXPECT_EQ(s.zeroRadii, 1u);
  EXPECT_EQ(s.fileRadii, 3u);
  withWater.fileRadii = false;
  EXPECT_DOUBLE_EQ(selectAtoms(*m, withWater).spheres[0].radius, 1.55);  // Bondi N
  test::writeText(dir / "bad.pqr", "ATOM      1  N   MET     1     -10.000   5.000\n");
  EXPECT_NE(errorReading(dir / "bad.pqr").find("line 1"), std::string::npos);
  test::writeText(dir / "negative.pqr", "ATOM      1  N   MET     1     -10.000   5.000   2.500 -0.3000 -1.0\n");
  EXPECT_NE(errorReading(dir / "negative.pqr").find("negative"), std::string::npos);
}

TEST(Mmcif, AtomSiteLoopWithQuotesTextFieldsAltLocsAndModels) {
  const auto dir = test::scratchDir("cif");
  const std::string cif =
      "data_TEST\n"
      "#\n"
      "_struct.title 'Crambin's fold, \"test\" structure'\n"
      "_struct.pdbx_descriptor\n;\nA text field\n_atom_site.fake_tag inside it\n;\n"
      "loop_\n"
      "_atom_site.group_PDB\n_atom_site.id\n_atom_site.type_symbol\n_atom_site.label_atom_id\n"
      "_atom_site.label_alt_id\n_atom_site.label_comp_id\n_atom_site.label_asym_id\n_atom_site.label_seq_id\n"
      "_atom_site.Cartn_x\n_atom_site.Cartn_y\n_atom_site.Cartn_z\n_atom_site.occupancy\n_atom_site.B_iso_or_equiv\n"
      "_atom_site.auth_seq_id\n_atom_site.auth_asym_id\n_atom_site.auth_atom_id\n_atom_site.pdbx_PDB_model_num\n"
      "ATOM 1 O \"O5'\" . DG A 1 -12.480 20.885 19.444 1.00 28.27 1 A \"O5'\" 1\n"
      "ATOM 2 C \"C4'\" A DG A 1 -10.134 20.046 19.496 0.47 11.04 1 A \"C4'\" 1\n"
      "ATOM 3 C \"C4'\" B DG A 1 -10.200 20.100 19.500 0.53 11.04 1 A \"C4'\" 1\n"
      "HETATM 4 CL CL . CL C . 1.0 2.0 3.0 1.00 5.00 101 C CL 1\n"
      "HETATM 5 O O . HOH D . 4.0 5.0 6.0 1.00 5.00 201 D O 1\n"
      "ATOM 6 O \"O5'\" . DG A 1 99 99 99 1.00 28.27 1 A \"O5'\" 2\n"
      "#\n";
  test::writeText(dir / "small.cif", cif);
  auto m = readMolecule(dir / "small.cif");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->title, "Crambin's fold, \"test\" structure");  // a quote ends a string only before white space
  ASSERT_EQ(m->atoms.size(), 4u);  // model 2 and location A left out
  EXPECT_EQ(m->atoms[0].name, "O5'");
  EXPECT_EQ(m->atoms[1].altLoc, 'B');
  EXPECT_EQ(m->atoms[2].element, "Cl");
  EXPECT_TRUE(m->atoms[2].hetero);
  EXPECT_TRUE(m->atoms[3].water);
  EXPECT_EQ(m->atoms[3].residueNumber, 201);
  // gzip-compressed.
  gzFile f = gzopen((dir / "small.cif.gz").c_str(), "wb");
  ASSERT_TRUE(f);
  gzwrite(f, cif.data(), unsigned(cif.size()));
  gzclose(f);
  auto gz = readMolecule(dir / "small.cif.gz");
  ASSERT_TRUE(gz);
  EXPECT_EQ(gz->atoms.size(), 4u);

  test::writeText(dir / "ragged.cif", "data_X\nloop_\n_atom_site.id\n_atom_site.Cartn_x\n_atom_site.Cartn_y\n_atom_site.Cartn_z\n1 2 3\n");
  EXPECT_NE(errorReading(dir / "ragged.cif").find("whole number of rows"), std::string::npos);
  test::writeText(dir / "noatoms.cif", "data_X\n_struct.title foo\n");
  EXPECT_NE(errorReading(dir / "noatoms.cif").find("_atom_site"), std::string::npos);
  test::writeText(dir / "quote.cif", "data_X\n_struct.title 'never closed\n");
  EXPECT_NE(errorReading(dir / "quote.cif").find("never closed"), std::string::npos);
  test::writeText(dir / "coords.cif", "data_X\nloop_\n_atom_site.id\n_atom_site.Cartn_x\n_atom_site.Cartn_y\n_atom_site.Cartn_z\n1 2 x 3\n");
  EXPECT_NE(errorReading(dir / "coords.cif").find("y coordinate"), std::string::npos);
  test::writeText(dir / "cut.cif.gz", std::string("\x1f\x8b\x08\x00 broken", 11));
  EXPECT_NE(errorReading(dir / "cut.cif.gz").find("gzip"), std::string::npos);
}

TEST(Molecules, RealStructuresReadWithTheirKnownCounts) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  auto crambin = readMolecule(data / "molecule/1crn.pdb");
  ASSERT_TRUE(crambin);
  EXPECT_EQ(crambin->atoms.size(), 327u);
  auto ubiquitin = readMolecule(data / "molecule/1ubq.pdb");
  ASSERT_TRUE(ubiquitin);
  EXPECT_EQ(ubiquitin->atoms.size(), 660u);
  std::size_t waters = 0;
  for (const Atom& a : ubiquitin->atoms) waters += a.water;
  EXPECT_EQ(waters, 58u);
  EXPECT_EQ(selectAtoms(*ubiquitin, {}).spheres.size(), 602u);
  std::vector<std::string> warnings;
  auto myoglobin = readMolecule(data / "molecule/2jho.pdb", &warnings);
  ASSERT_TRUE(myoglobin);
  EXPECT_LT(myoglobin->atoms.size(), 1467u);  // alternate locations resolved
  bool iron = false;
  for (const Atom& a : myoglobin->atoms) iron = iron || (a.element == "Fe" && a.residue == "HEM");
  EXPECT_TRUE(iron);
  auto pqr = readMolecule(data / "molecule/1afs_amber.pqr");
  ASSERT_TRUE(pqr);
  EXPECT_EQ(pqr->atoms.size(), 10524u);
  for (const Atom& a : pqr->atoms) ASSERT_TRUE(a.radius && a.charge);
  auto cif = readMolecule(data / "molecule/1pfe.cif.gz");
  ASSERT_TRUE(cif);
  EXPECT_GT(cif->atoms.size(), 300u);
  EXPECT_LE(cif->atoms.size(), 342u);
  auto dehydrogenase = readMolecule(data / "molecule/1afs.pdb");
  ASSERT_TRUE(dehydrogenase);
  EXPECT_EQ(dehydrogenase->atoms.size(), 5358u);
}
