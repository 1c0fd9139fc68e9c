#include "EditStages.h"

#include <bimesh/edit/FillHoles.h>

namespace bimesh::edit {
namespace {

class FillHolesStage : public Stage {
public:
  FillHolesStage() {
    info_.id = "surface.fill_holes";
    info_.version = "1.0.0";
    info_.translationContext = kTranslationContext;
    info_.title = QT_TRANSLATE_NOOP("bimesh.edit", "Fill holes");
    info_.category = QT_TRANSLATE_NOOP("bimesh.edit", "Surface");
    info_.help = QT_TRANSLATE_NOOP(
        "bimesh.edit",
        "Closes border loops up to a size: a minimum-weight triangulation of each loop (smallest largest "
        "dihedral angle, then area, after Liepa), refined to the edge length around the hole, faired so "
        "that the patch continues the surface's curvature (minimum variation; a flat membrane where the "
        "surface meets the hole at a crease), remeshed and angle-repaired. A patch never repeats an edge of the "
        "surface, and one that would cross the surface is tried flatter and otherwise left out. Each hole "
        "is reported with what was done.");
    info_.inputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"),
                     QT_TRANSLATE_NOOP("bimesh.edit", "The surface with holes"), false}};
    info_.outputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"), "", false}};
    info_.params = {
        ParamSpec::integer("max_edges", QT_TRANSLATE_NOOP("bimesh.edit", "Largest hole"), 1000, 3, 20000)
            .withUnit(QT_TRANSLATE_NOOP("bimesh.edit", "edges"))
            .withHelp(QT_TRANSLATE_NOOP(
                "bimesh.edit",
                "Loops with more border edges stay open (the triangulation takes the cube of this in time)")),
        ParamSpec::length("max_diameter", QT_TRANSLATE_NOOP("bimesh.edit", "Widest hole"), Length{0.0, false})
            .withHelp(QT_TRANSLATE_NOOP(
                "bimesh.edit",
                "Loops whose bounding box diagonal is longer stay open; 0: any (write 10% for a tenth of the "
                "surface's diagonal)")),
        ParamSpec::choice(
            "fairing", QT_TRANSLATE_NOOP("bimesh.edit", "Fairing"), "auto",
            {{"auto", QT_TRANSLATE_NOOP("bimesh.edit", "Automatic"),
              QT_TRANSLATE_NOOP("bimesh.edit",
                                "Minimum variation, or membrane where the surface meets the hole at a crease")},
             {"minimum_variation", QT_TRANSLATE_NOOP("bimesh.edit", "Minimum variation"),
              QT_TRANSLATE_NOOP("bimesh.edit", "Continues the surface's curvature (tri-Laplacian)")},
             {"thin_plate", QT_TRANSLATE_NOOP("bimesh.edit", "Thin plate"),
              QT_TRANSLATE_NOOP("bimesh.edit", "Continues the surface's tangents (bi-Laplacian)")},
             {"membrane", QT_TRANSLATE_NOOP("bimesh.edit", "Membrane"),
              QT_TRANSLATE_NOOP("bimesh.edit", "The least-area patch on the border (Laplacian)")},
             {"none", QT_TRANSLATE_NOOP("bimesh.edit", "None"),
              QT_TRANSLATE_NOOP("bimesh.edit", "The refined triangulation, flat")}}),
        ParamSpec::boolean("refine", QT_TRANSLATE_NOOP("bimesh.edit", "Refine"), true)
            .withHelp(QT_TRANSLATE_NOOP(
                "bimesh.edit",
                "Refine the patch to the edge length around the hole; off: the triangulation of the loop only")),
        ParamSpec::real("min_angle", QT_TRANSLATE_NOOP("bimesh.edit", "Smallest angle wanted"), 25.0, 0.0, 35.0)
            .withUnit("°")
            .asAdvanced(),
        ParamSpec::real("max_angle", QT_TRANSLATE_NOOP("bimesh.edit", "Largest angle wanted"), 120.0, 90.0, 180.0)
            .withUnit("°")
            .asAdvanced(),
        ParamSpec::real("crease_angle", QT_TRANSLATE_NOOP("bimesh.edit", "Crease angle"), 60.0, 0.0, 180.0)
            .withUnit("°")
            .withHelp(QT_TRANSLATE_NOOP(
                "bimesh.edit",
                "Automatic fairing: where the surface's faces along the hole stand steeper than this against "
                "the patch, the patch stays flat"))
            .asAdvanced(),
        ParamSpec::boolean("avoid_intersections", QT_TRANSLATE_NOOP("bimesh.edit", "Avoid intersections"), true)
            .withHelp(QT_TRANSLATE_NOOP("bimesh.edit",
                                        "Leave a hole open rather than fill it with a patch that crosses the surface"))
            .asAdvanced()};
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    auto mesh = inputs.require<SurfaceMesh>("surface");
    HoleFillOptions o;
    o.maxEdges = std::size_t(params.getInt("max_edges"));
    o.maxDiameter = params.getLength("max_diameter");
    const std::string& fairing = params.getString("fairing");
    o.fairing = fairing == "minimum_variation" ? Fairing::MinimumVariation
                : fairing == "thin_plate" ? Fairing::ThinPlate
                : fairing == "membrane" ? Fairing::Membrane
                : fairing == "none"     ? Fairing::None
                                        : Fairing::Auto;
    o.refine = params.getBool("refine");
    o.minAngle = params.getReal("min_angle");
    o.maxAngle = params.getReal("max_angle");
    o.creaseAngle = params.getReal("crease_angle");
    o.avoidIntersections = params.getBool("avoid_intersections");
    HoleFillResult r = fillHoles(*mesh, o, progress);

    StageOutput out;
    std::size_t filled = 0, faces = 0, vertices = 0;
    double minAngle = 180;
    for (std::size_t i = 0; i < r.holes.size(); ++i) {
      const HoleReport& h = r.holes[i];
      out.log.push_back({h.status == HoleReport::Status::Filled ? LogEntry::Level::Info : LogEntry::Level::Warning,
                         describe(h, i)});
      if (h.status == HoleReport::Status::Filled) {
        ++filled;
        faces += h.facesAdded;
        vertices += h.verticesAdded;
        minAngle = std::min(minAngle, h.minAngle);
      }
      if (i < 100) {
        const std::string key = "holes.list." + std::to_string(i) + ".";
        out.metrics.set(key + "status", toString(h.status));
        out.metrics.set(key + "edges", h.edges);
        out.metrics.set(key + "diameter", h.diameter);
        out.metrics.set(key + "faces_added", h.facesAdded);
        if (h.status == HoleReport::Status::Filled) {
          out.metrics.set(key + "fairing", toString(h.fairing));
          out.metrics.set(key + "min_angle", h.minAngle);
        }
      }
    }
    out.metrics.set("holes.found", r.holes.size());
    out.metrics.set("holes.filled", filled);
    out.metrics.set("holes.open", r.holes.size() - filled);
    out.metrics.set("holes.faces_added", faces);
    out.metrics.set("holes.vertices_added", vertices);
    if (filled) out.metrics.set("holes.min_angle", minAngle);
    if (r.holes.empty()) out.info("the surface has no holes");
    finishSurface(out, std::move(r.mesh), *mesh);
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

StagePtr fillHolesStage() { return std::make_shared<FillHolesStage>(); }

}  // namespace bimesh::edit
