#include "EditStages.h"

#include <bimesh/edit/Orient.h>

namespace bimesh::edit {
namespace {

class OrientStage : public Stage {
public:
  OrientStage() {
    info_.id = "surface.orient";
    info_.version = "1.0.0";
    info_.translationContext = kTranslationContext;
    info_.title = QT_TRANSLATE_NOOP("bimesh.edit", "Orient normals");
    info_.category = QT_TRANSLATE_NOOP("bimesh.edit", "Surface");
    info_.help = QT_TRANSLATE_NOOP(
        "bimesh.edit",
        "Orients every part of the surface consistently (faces that run against their neighbours are "
        "turned) and turns each part so that its normals point out of it: by its signed volume when it "
        "is closed, by its generalized winding number just in front of and behind its faces when it has "
        "holes. Copies the reader made at non-manifold spots stay separate vertices.");
    info_.inputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"),
                     QT_TRANSLATE_NOOP("bimesh.edit", "The surface to orient"), false}};
    info_.outputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"), "", false}};
    info_.params = {
        ParamSpec::choice(
            "test", QT_TRANSLATE_NOOP("bimesh.edit", "Inside test"), "auto",
            {{"auto", QT_TRANSLATE_NOOP("bimesh.edit", "Automatic"),
              QT_TRANSLATE_NOOP("bimesh.edit", "Signed volume for closed parts, winding number for open ones")},
             {"volume", QT_TRANSLATE_NOOP("bimesh.edit", "Signed volume"),
              QT_TRANSLATE_NOOP("bimesh.edit", "Exact for closed parts")},
             {"winding", QT_TRANSLATE_NOOP("bimesh.edit", "Winding number"),
              QT_TRANSLATE_NOOP("bimesh.edit", "Robust to holes")}}),
        ParamSpec::boolean("cavities", QT_TRANSLATE_NOOP("bimesh.edit", "Cavities face inward"), true)
            .withHelp(QT_TRANSLATE_NOOP(
                "bimesh.edit",
                "A closed part inside another closed part is a cavity of the solid around it: its normals point "
                "into the cavity, so that the surface bounds a volume (as the inner surfaces of a molecule's "
                "solvent-excluded surface). Off: every part faces out of itself, as separate structures do")),
        ParamSpec::choice("normals", QT_TRANSLATE_NOOP("bimesh.edit", "Normals"), "outward",
                          {{"outward", QT_TRANSLATE_NOOP("bimesh.edit", "Outward"), ""},
                           {"inward", QT_TRANSLATE_NOOP("bimesh.edit", "Inward"), ""}})};
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    auto mesh = inputs.require<SurfaceMesh>("surface");
    OrientOptions o;
    const std::string& test = params.getString("test");
    o.test = test == "volume" ? OrientTest::Volume : test == "winding" ? OrientTest::Winding : OrientTest::Auto;
    o.inward = params.getString("normals") == "inward";
    o.cavities = params.getBool("cavities");
    OrientReport rep;
    SurfaceMesh result = orientSurface(*mesh, o, &progress, &rep);
    StageOutput out;
    out.metrics.set("orient.parts", rep.parts);
    out.metrics.set("orient.open_parts", rep.openParts);
    out.metrics.set("orient.parts_turned", rep.partsTurned);
    out.metrics.set("orient.cavities", rep.cavities);
    out.metrics.set("orient.undecided", rep.undecided);
    out.metrics.set("orient.faces_reversed", rep.facesReversed);
    out.info(std::to_string(rep.facesReversed) + " of " + std::to_string(result.n_faces()) +
             " faces reversed against the input; " + std::to_string(rep.partsTurned) + " of " + std::to_string(rep.parts) +
             " parts turned around");
    if (rep.undecided)
      out.warn(std::to_string(rep.undecided) + " parts enclose nothing (flat or zero volume): left as they were");
    finishSurface(out, std::move(result), *mesh, false);
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

StagePtr orientStage() { return std::make_shared<OrientStage>(); }

}  // namespace bimesh::edit
