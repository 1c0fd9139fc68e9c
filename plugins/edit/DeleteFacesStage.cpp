#include "EditStages.h"

#include <bimesh/core/Error.h>
#include <bimesh/edit/DeleteFaces.h>

#include <algorithm>
#include <sstream>

namespace bimesh::edit {
namespace {

// "x,y,z" (commas or spaces) as a point; ParamError naming the parameter otherwise.
Vec3 parseTriple(const std::string& text, const char* key) {
  std::string cleaned = text;
  std::replace(cleaned.begin(), cleaned.end(), ',', ' ');
  std::istringstream in(cleaned);
  Vec3 v;
  std::string rest;
  if (!(in >> v.x() >> v.y() >> v.z()) || (in >> rest) || !v.allFinite())
    throw ParamError(std::string("parameter ") + key + " expects three numbers \"x,y,z\", got '" + text + "'");
  return v;
}

class DeleteFacesStage : public Stage {
public:
  DeleteFacesStage() {
    info_.id = "surface.delete_faces";
    info_.version = "1.0.0";
    info_.translationContext = kTranslationContext;
    info_.title = QT_TRANSLATE_NOOP("bimesh.edit", "Delete faces");
    info_.category = QT_TRANSLATE_NOOP("bimesh.edit", "Surface");
    info_.help = QT_TRANSLATE_NOOP(
        "bimesh.edit",
        "Deletes a face selection, or faces chosen by rules: facing towards (or away from) a direction, "
        "outside a box, or in parts smaller than a number of faces or a share of the area (applied "
        "last, so debris left by the other rules goes too). Vertices left without faces are removed and "
        "a vertex where the remaining faces meet only at a point is split, so a manifold stays one.");
    info_.inputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"),
                     QT_TRANSLATE_NOOP("bimesh.edit", "The surface to delete faces from"), false},
                    selectionPort(QT_TRANSLATE_NOOP("bimesh.edit", "Faces to delete"))};
    info_.outputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"), "", false}};
    info_.params = {
        ParamSpec::choice("facing", QT_TRANSLATE_NOOP("bimesh.edit", "Delete by facing"), "off",
                          {{"off", QT_TRANSLATE_NOOP("bimesh.edit", "Off"), ""},
                           {"towards", QT_TRANSLATE_NOOP("bimesh.edit", "Facing the direction"),
                            QT_TRANSLATE_NOOP("bimesh.edit", "Faces whose normal is within the angle of it")},
                           {"away", QT_TRANSLATE_NOOP("bimesh.edit", "Not facing the direction"),
                            QT_TRANSLATE_NOOP("bimesh.edit", "Faces whose normal deviates by more")}}),
        ParamSpec::string("direction", QT_TRANSLATE_NOOP("bimesh.edit", "Direction"), "0,0,1")
            .withHelp(QT_TRANSLATE_NOOP("bimesh.edit", "x,y,z of the direction faces are compared with")),
        ParamSpec::real("angle", QT_TRANSLATE_NOOP("bimesh.edit", "Angle"), 30.0, 0.0, 180.0).withUnit("°"),
        ParamSpec::string("box_min", QT_TRANSLATE_NOOP("bimesh.edit", "Box minimum"), "")
            .withHelp(QT_TRANSLATE_NOOP(
                "bimesh.edit",
                "x,y,z of the lowest corner of the box to keep; faces whose centre is outside are deleted")),
        ParamSpec::string("box_max", QT_TRANSLATE_NOOP("bimesh.edit", "Box maximum"), "")
            .withHelp(QT_TRANSLATE_NOOP("bimesh.edit", "x,y,z of the highest corner of the box to keep")),
        ParamSpec::integer("min_part_faces", QT_TRANSLATE_NOOP("bimesh.edit", "Smallest part"), 0, 0, 1000000000)
            .withUnit(QT_TRANSLATE_NOOP("bimesh.edit", "faces"))
            .withHelp(QT_TRANSLATE_NOOP("bimesh.edit",
                                        "Parts (connected through vertices) with fewer faces are deleted; 0: off")),
        ParamSpec::real("min_part_area", QT_TRANSLATE_NOOP("bimesh.edit", "Smallest part area"), 0.0, 0.0, 100.0)
            .withUnit("%")
            .withHelp(QT_TRANSLATE_NOOP("bimesh.edit",
                                        "Parts with less than this share of the total area are deleted; 0: off"))};
    for (ParamSpec& p : selectionParams()) info_.params.push_back(std::move(p));
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    auto mesh = inputs.require<SurfaceMesh>("surface");
    FaceDeletionRules rules;
    rules.selected = selectedFaces(inputs, params, *mesh);
    const std::string& facing = params.getString("facing");
    rules.facing = facing == "towards" ? FaceDeletionRules::Facing::Towards
                   : facing == "away"  ? FaceDeletionRules::Facing::AwayFrom
                                       : FaceDeletionRules::Facing::Off;
    if (rules.facing != FaceDeletionRules::Facing::Off) {
      rules.direction = parseTriple(params.getString("direction"), "direction");
      if (rules.direction.norm() == 0) throw ParamError("parameter direction must not be 0,0,0");
      rules.angle = params.getReal("angle");
    }
    const std::string &lo = params.getString("box_min"), &hi = params.getString("box_max");
    if (lo.empty() != hi.empty()) throw ParamError("give both box_min and box_max, or neither");
    if (!lo.empty()) {
      BoundingBox box;
      box.min = parseTriple(lo, "box_min");
      box.max = parseTriple(hi, "box_max");
      if (box.empty()) throw ParamError("box_min must not exceed box_max on any axis");
      rules.keepBox = box;
    }
    rules.minPartFaces = std::size_t(params.getInt("min_part_faces"));
    rules.minPartArea = params.getReal("min_part_area") / 100.0;
    if (rules.selected.empty() && rules.facing == FaceDeletionRules::Facing::Off && !rules.keepBox &&
        rules.minPartFaces == 0 && rules.minPartArea == 0)
      throw ParamError("nothing to delete: give a face selection (input, faces or faces_file) or a rule (facing, "
                       "box_min/box_max, min_part_faces, min_part_area)");
    progress.report(0.1, "deleting faces");
    FaceDeletionReport rep;
    SurfaceMesh result = deleteFaces(*mesh, rules, &rep);
    if (result.n_faces() == 0) throw StageFailure("every face would be deleted; nothing would be left");
    StageOutput out;
    out.metrics.set("deleted.faces", rep.deletedFaces);
    out.metrics.set("deleted.selected", rep.selected);
    out.metrics.set("deleted.facing", rep.facing);
    out.metrics.set("deleted.outside_box", rep.outsideBox);
    out.metrics.set("deleted.small_parts", rep.smallParts);
    out.metrics.set("deleted.small_part_faces", rep.smallPartFaces);
    out.metrics.set("deleted.vertices", rep.removedVertices);
    out.metrics.set("split_vertices", rep.splitVertices);
    out.info("deleted " + std::to_string(rep.deletedFaces) + " faces (" + std::to_string(rep.selected) + " selected, " +
             std::to_string(rep.facing) + " by facing, " + std::to_string(rep.outsideBox) + " outside the box, " +
             std::to_string(rep.smallPartFaces) + " in " + std::to_string(rep.smallParts) + " small parts) and " +
             std::to_string(rep.removedVertices) + " vertices left without faces");
    if (rep.splitVertices)
      out.info("split " + std::to_string(rep.splitVertices) + " vertices where the remaining faces met only at a point");
    finishSurface(out, std::move(result), *mesh, false);
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

StagePtr deleteFacesStage() { return std::make_shared<DeleteFacesStage>(); }

}  // namespace bimesh::edit
