#include "MoleculePlugin.h"

#include <bimesh/core/Error.h>
#include <bimesh/io/IntegerRanges.h>
#include <bimesh/molecule/MolecularSurface.h>

#include <QtGlobal>

namespace {

using namespace bimesh;

std::vector<std::string> splitChains(const std::string& text) {
  std::vector<std::string> chains;
  std::string current;
  for (char c : text + ",") {
    if (c == ',' || c == ' ') {
      if (!current.empty()) chains.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  return chains;
}

class MolecularSurfaceStage : public Stage {
public:
  MolecularSurfaceStage() {
    info_.id = "molecule.surface";
    info_.version = "1.0.0";
    info_.title = QT_TRANSLATE_NOOP("molecule.surface", "Molecular surface");
    info_.category = QT_TRANSLATE_NOOP("molecule.surface", "Molecule");
    info_.help = QT_TRANSLATE_NOOP(
        "molecule.surface",
        "Makes a closed quality surface mesh of a molecule, in Å: the solvent excluded surface (where a "
        "rolling probe cannot reach: the usual molecular surface), the solvent accessible surface (traced "
        "by the probe's centre) or a smooth Gaussian (blobby) surface. The surface is extracted from a "
        "field on a grid, remeshed for good angles, and its vertices placed on the exact surface. Radii: "
        "the file's (PQR) when present, else Bondi's van der Waals radii.");
    info_.inputs = {{"molecule", kinds(DataKind::Molecule), QT_TRANSLATE_NOOP("molecule.surface", "Molecule"),
                     QT_TRANSLATE_NOOP("molecule.surface", "A structure read from PDB, PQR or mmCIF"), false}};
    info_.outputs = {
        {"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("molecule.surface", "Molecular surface"), "", false}};
    info_.params = {
        ParamSpec::choice("kind", QT_TRANSLATE_NOOP("molecule.surface", "Surface"), "ses",
                          {{"ses", QT_TRANSLATE_NOOP("molecule.surface", "Solvent excluded (SES)"),
                            QT_TRANSLATE_NOOP("molecule.surface", "The molecular surface of Connolly and Richards")},
                           {"sas", QT_TRANSLATE_NOOP("molecule.surface", "Solvent accessible (SAS)"),
                            QT_TRANSLATE_NOOP("molecule.surface", "The atoms grown by the probe radius")},
                           {"gaussian", QT_TRANSLATE_NOOP("molecule.surface", "Gaussian"),
                            QT_TRANSLATE_NOOP("molecule.surface", "A smooth blobby surface through the atoms")}}),
        ParamSpec::real("probe", QT_TRANSLATE_NOOP("molecule.surface", "Probe radius"), 1.4, 0.0, 10.0)
            .withUnit("Å")
            .withHelp(QT_TRANSLATE_NOOP(
                "molecule.surface", "Radius of the solvent probe (1.4 Å: water); not used by the Gaussian surface")),
        ParamSpec::real("resolution", QT_TRANSLATE_NOOP("molecule.surface", "Grid spacing"), 0.5, 0.05, 5.0)
            .withUnit("Å")
            .withHelp(QT_TRANSLATE_NOOP(
                "molecule.surface",
                "Spacing of the grid the surface is extracted on, and the edge length of the mesh: smaller "
                "follows finer detail and gives more triangles")),
        ParamSpec::real("blobbiness", QT_TRANSLATE_NOOP("molecule.surface", "Blobbiness"), 2.0, 0.1, 20.0)
            .withHelp(QT_TRANSLATE_NOOP(
                "molecule.surface",
                "Decay of the Gaussian surface's atom terms: larger stays closer to the atoms, smaller is "
                "smoother"))
            .asAdvanced(),
        ParamSpec::choice(
            "radii", QT_TRANSLATE_NOOP("molecule.surface", "Radii"), "file",
            {{"file", QT_TRANSLATE_NOOP("molecule.surface", "From the file, else Bondi"),
              QT_TRANSLATE_NOOP("molecule.surface", "PQR files give a radius per atom")},
             {"bondi", QT_TRANSLATE_NOOP("molecule.surface", "Bondi"),
              QT_TRANSLATE_NOOP("molecule.surface", "Bondi's van der Waals radii by element for every atom")}}),
        ParamSpec::boolean("hetero", QT_TRANSLATE_NOOP("molecule.surface", "Hetero groups"), false)
            .withHelp(QT_TRANSLATE_NOOP("molecule.surface",
                                        "Include ligands, ions and other HETATM groups (water excepted)")),
        ParamSpec::boolean("waters", QT_TRANSLATE_NOOP("molecule.surface", "Waters"), false)
            .withHelp(QT_TRANSLATE_NOOP("molecule.surface", "Include water molecules")),
        ParamSpec::boolean("hydrogens", QT_TRANSLATE_NOOP("molecule.surface", "Hydrogens"), true)
            .withHelp(QT_TRANSLATE_NOOP("molecule.surface", "Include hydrogen atoms when the file has them")),
        ParamSpec::string("chains", QT_TRANSLATE_NOOP("molecule.surface", "Chains"), "")
            .withHelp(QT_TRANSLATE_NOOP("molecule.surface", "Only these chains, e.g. A,B; empty for all")),
        ParamSpec::string("residues", QT_TRANSLATE_NOOP("molecule.surface", "Residues"), "")
            .withHelp(
                QT_TRANSLATE_NOOP("molecule.surface", "Only these residue numbers, e.g. 1-120,130; empty for all")),
        ParamSpec::boolean("cavities", QT_TRANSLATE_NOOP("molecule.surface", "Inner cavities"), true)
            .withHelp(QT_TRANSLATE_NOOP(
                "molecule.surface", "Keep the surfaces of voids inside the molecule (off: only the outer surface)")),
        ParamSpec::boolean("improve", QT_TRANSLATE_NOOP("molecule.surface", "Improve angles"), true)
            .withHelp(QT_TRANSLATE_NOOP("molecule.surface",
                                        "Smooth, remesh isotropically and repair angles after extraction")),
        ParamSpec::real("min_angle", QT_TRANSLATE_NOOP("molecule.surface", "Smallest angle wanted"), 25.0, 0.0, 35.0)
            .withUnit("°")
            .asAdvanced(),
        ParamSpec::real("max_angle", QT_TRANSLATE_NOOP("molecule.surface", "Largest angle wanted"), 120.0, 90.0, 180.0)
            .withUnit("°")
            .asAdvanced()};
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    auto molecule = inputs.require<Molecule>("molecule");
    AtomSelection selection;
    selection.hetero = params.getBool("hetero");
    selection.waters = params.getBool("waters");
    selection.hydrogens = params.getBool("hydrogens");
    selection.chains = splitChains(params.getString("chains"));
    if (!params.getString("residues").empty()) selection.residues = parseIntegerRanges(params.getString("residues"), "residues");
    selection.fileRadii = params.getString("radii") == "file";
    const SelectedAtoms atoms = selectAtoms(*molecule, selection);
    if (atoms.spheres.empty())
      throw InputError("no atoms are selected (of " + std::to_string(molecule->atoms.size()) +
                       "; check the chains, residues, hetero and water options)");

    MolecularSurfaceOptions o;
    const std::string& kind = params.getString("kind");
    o.kind = kind == "sas" ? MolecularSurfaceKind::SolventAccessible
             : kind == "gaussian" ? MolecularSurfaceKind::Gaussian
                                  : MolecularSurfaceKind::SolventExcluded;
    o.probe = params.getReal("probe");
    o.gridSpacing = params.getReal("resolution");
    o.blobbiness = params.getReal("blobbiness");
    o.keepCavities = params.getBool("cavities");
    o.improve = params.getBool("improve");
    o.minAngle = params.getReal("min_angle");
    o.maxAngle = params.getReal("max_angle");
    MolecularSurfaceResult r = molecularSurface(atoms.spheres, o, progress);

    StageOutput out;
    out.metrics = std::move(r.metrics);
    out.metrics.set("atoms_in_file", molecule->atoms.size());
    out.metrics.set("radii.from_file", atoms.fileRadii);
    out.metrics.set("radii.default", atoms.defaultRadii);
    out.metrics.set("radii.zero", atoms.zeroRadii);
    out.info(std::to_string(atoms.spheres.size()) + " of " + std::to_string(molecule->atoms.size()) + " atoms selected; " +
             std::to_string(atoms.fileRadii) + " radii from the file" +
             (atoms.zeroRadii ? "; " + std::to_string(atoms.zeroRadii) + " atoms of radius 0 left out" : ""));
    if (atoms.defaultRadii)
      out.warn(std::to_string(atoms.defaultRadii) + " atoms have an element without a Bondi radius and got " +
               std::to_string(kDefaultAtomRadius).substr(0, 4) + " Å");
    for (std::string& line : r.log) out.info(std::move(line));
    for (std::string& line : r.warnings) out.warn(std::move(line));
    out.add("surface", Data(std::make_shared<const SurfaceMesh>(std::move(r.mesh))));
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

std::vector<bimesh::StagePtr> MoleculePlugin::stages() const { return {std::make_shared<MolecularSurfaceStage>()}; }
