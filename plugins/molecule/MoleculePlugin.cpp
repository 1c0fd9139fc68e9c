#include "MoleculePlugin.h"

#include <bimesh/core/Error.h>
#include <bimesh/io/IntegerRanges.h>
#include <bimesh/molecule/MolecularSurface.h>

#include <QtGlobal>

namespace {

using namespace bimesh;

#define TR(text) QT_TRANSLATE_NOOP("molecule.surface", text)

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
    info_.title = TR("Molecular surface");
    info_.category = TR("Molecule");
    info_.help = TR("Makes a closed quality surface mesh of a molecule, in Å: the solvent excluded surface (where a "
                    "rolling probe cannot reach: the usual molecular surface), the solvent accessible surface (traced "
                    "by the probe's centre) or a smooth Gaussian (blobby) surface. The surface is extracted from a "
                    "field on a grid, remeshed for good angles, and its vertices placed on the exact surface. Radii: "
                    "the file's (PQR) when present, else Bondi's van der Waals radii.");
    info_.inputs = {{"molecule", kinds(DataKind::Molecule), TR("Molecule"), TR("A structure read from PDB, PQR or mmCIF"), false}};
    info_.outputs = {{"surface", kinds(DataKind::Surface), TR("Molecular surface"), "", false}};
    info_.params = {
        ParamSpec::choice("kind", TR("Surface"), "ses",
                          {{"ses", TR("Solvent excluded (SES)"), TR("The molecular surface of Connolly and Richards")},
                           {"sas", TR("Solvent accessible (SAS)"), TR("The atoms grown by the probe radius")},
                           {"gaussian", TR("Gaussian"), TR("A smooth blobby surface through the atoms")}}),
        ParamSpec::real("probe", TR("Probe radius"), 1.4, 0.0, 10.0)
            .withUnit("Å")
            .withHelp(TR("Radius of the solvent probe (1.4 Å: water); not used by the Gaussian surface")),
        ParamSpec::real("resolution", TR("Grid spacing"), 0.5, 0.05, 5.0)
            .withUnit("Å")
            .withHelp(TR("Spacing of the grid the surface is extracted on, and the edge length of the mesh: smaller "
                         "follows finer detail and gives more triangles")),
        ParamSpec::real("blobbiness", TR("Blobbiness"), 2.0, 0.1, 20.0)
            .withHelp(TR("Decay of the Gaussian surface's atom terms: larger stays closer to the atoms, smaller is "
                         "smoother"))
            .asAdvanced(),
        ParamSpec::choice("radii", TR("Radii"), "file",
                          {{"file", TR("From the file, else Bondi"), TR("PQR files give a radius per atom")},
                           {"bondi", TR("Bondi"), TR("Bondi's van der Waals radii by element for every atom")}}),
        ParamSpec::boolean("hetero", TR("Hetero groups"), false)
            .withHelp(TR("Include ligands, ions and other HETATM groups (water excepted)")),
        ParamSpec::boolean("waters", TR("Waters"), false).withHelp(TR("Include water molecules")),
        ParamSpec::boolean("hydrogens", TR("Hydrogens"), true).withHelp(TR("Include hydrogen atoms when the file has them")),
        ParamSpec::string("chains", TR("Chains"), "").withHelp(TR("Only these chains, e.g. A,B; empty for all")),
        ParamSpec::string("residues", TR("Residues"), "")
            .withHelp(TR("Only these residue numbers, e.g. 1-120,130; empty for all")),
        ParamSpec::boolean("cavities", TR("Inner cavities"), true)
            .withHelp(TR("Keep the surfaces of voids inside the molecule (off: only the outer surface)")),
        ParamSpec::boolean("improve", TR("Improve angles"), true)
            .withHelp(TR("Smooth, remesh isotropically and repair angles after extraction")),
        ParamSpec::real("min_angle", TR("Smallest angle wanted"), 25.0, 0.0, 35.0).withUnit("°").asAdvanced(),
        ParamSpec::real("max_angle", TR("Largest angle wanted"), 120.0, 90.0, 180.0).withUnit("°").asAdvanced()};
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
    out.add("surface", Data(std::make_shared<const SurfaceMesh>(std::move(r.mesh))));
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

std::vector<bimesh::StagePtr> MoleculePlugin::stages() const { return {std::make_shared<MolecularSurfaceStage>()}; }
