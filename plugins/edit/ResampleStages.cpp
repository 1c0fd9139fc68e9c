#include "EditStages.h"

#include <bimesh/core/Error.h>
#include <bimesh/edit/Resample.h>
#include <bimesh/geometry/SurfaceDistance.h>

#include <cmath>

namespace bimesh::edit {
namespace {

void addResampleMetrics(StageOutput& out, const ResampleReport& rep) {
  out.metrics.set("faces_before", rep.facesBefore);
  out.metrics.set("faces_after", rep.facesAfter);
  out.metrics.set("min_angle_before", rep.minAngleBefore);
  out.metrics.set("min_angle_after", rep.minAngleAfter);
  for (const std::string& line : rep.log) out.info(line);
  for (const std::string& line : rep.warnings) out.warn(line);
}

class RefineStage : public Stage {
public:
  RefineStage() {
    info_.id = "surface.refine";
    info_.version = "1.0.0";
    info_.translationContext = kTranslationContext;
    info_.title = QT_TRANSLATE_NOOP("bimesh.edit", "Refine surface");
    info_.category = QT_TRANSLATE_NOOP("bimesh.edit", "Surface");
    info_.help = QT_TRANSLATE_NOOP(
        "bimesh.edit",
        "Makes the triangles smaller: isotropic remeshing to a target edge length (split, collapse, flip, "
        "tangential relaxation, projection onto the input; then angle repair), or Loop subdivision. On the "
        "whole surface or on a face selection: then only the selected faces change, their border stays so they "
        "fit the faces around, and the triangles grade from the border's size into the new one.");
    info_.inputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"),
                     QT_TRANSLATE_NOOP("bimesh.edit", "The surface to refine"), false},
                    selectionPort(QT_TRANSLATE_NOOP("bimesh.edit", "The region to refine; none: the whole surface"))};
    info_.outputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"), "", false}};
    info_.params = {
        ParamSpec::choice("method", QT_TRANSLATE_NOOP("bimesh.edit", "Method"), "isotropic",
                          {{"isotropic", QT_TRANSLATE_NOOP("bimesh.edit", "Isotropic remeshing"),
                            QT_TRANSLATE_NOOP("bimesh.edit", "To the target edge length, on the input's surface")},
                           {"loop", QT_TRANSLATE_NOOP("bimesh.edit", "Loop subdivision"),
                            QT_TRANSLATE_NOOP("bimesh.edit", "Each level splits every triangle in four and smooths")}}),
        ParamSpec::length("target_edge", QT_TRANSLATE_NOOP("bimesh.edit", "Target edge length"), Length{0.01, true},
                          1e-300)
            .withHelp(
                QT_TRANSLATE_NOOP("bimesh.edit", "Isotropic: the edge length wanted (1% of the diagonal by default)")),
        ParamSpec::integer("levels", QT_TRANSLATE_NOOP("bimesh.edit", "Subdivision levels"), 1, 1, 5)
            .withHelp(QT_TRANSLATE_NOOP("bimesh.edit", "Loop: how many times to subdivide")),
        ParamSpec::real("min_angle", QT_TRANSLATE_NOOP("bimesh.edit", "Smallest angle wanted"), 30.0, 0.0, 35.0)
            .withUnit("°")
            .withHelp(QT_TRANSLATE_NOOP("bimesh.edit",
                                        "Isotropic, and Loop on a selection: the angle repair after remeshing "
                                        "aims at this; 0: no repair")),
        ParamSpec::real("max_angle", QT_TRANSLATE_NOOP("bimesh.edit", "Largest angle wanted"), 120.0, 90.0, 180.0)
            .withUnit("°")
            .asAdvanced(),
        ParamSpec::real("feature_angle", QT_TRANSLATE_NOOP("bimesh.edit", "Feature angle"), 180.0, 0.0, 180.0)
            .withUnit("°")
            .withHelp(QT_TRANSLATE_NOOP("bimesh.edit",
                                        "Edges where the surface turns more than this are kept as creases; 180: none")),
        ParamSpec::integer("iterations", QT_TRANSLATE_NOOP("bimesh.edit", "Iterations"), 6, 1, 50).asAdvanced()};
    for (ParamSpec& p : selectionParams()) info_.params.push_back(std::move(p));
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    auto mesh = inputs.require<SurfaceMesh>("surface");
    RefineOptions o;
    o.method = params.getString("method") == "loop" ? RefineOptions::Method::Loop : RefineOptions::Method::Isotropic;
    o.targetEdge = params.getLength("target_edge");
    o.levels = int(params.getInt("levels"));
    o.minAngle = params.getReal("min_angle");
    o.maxAngle = params.getReal("max_angle");
    o.featureAngle = params.getReal("feature_angle");
    o.iterations = int(params.getInt("iterations"));
    o.region = selectedFaces(inputs, params, *mesh);
    if (o.method == RefineOptions::Method::Loop && double(mesh->n_faces()) * std::pow(4.0, o.levels) > 5e7)
      throw ParamError(std::to_string(o.levels) + " Loop levels would make more than 50 million faces");
    if (o.method == RefineOptions::Method::Isotropic) {
      // Area over the triangle of the target edge: the faces the result will have, roughly.
      double area = 0;
      for (auto f : mesh->faces())
        if (o.region.empty() || o.region[f.idx()]) area += mesh->calc_face_area(f);
      if (area / (0.433 * o.targetEdge * o.targetEdge) > 5e7)
        throw ParamError("target_edge " + std::to_string(o.targetEdge) + " would make more than 50 million faces");
    }
    ResampleReport rep;
    SurfaceMesh result = refineSurface(*mesh, o, progress, &rep);
    StageOutput out;
    addResampleMetrics(out, rep);
    finishSurface(out, std::move(result), *mesh);
    return out;
  }

private:
  StageInfo info_;
};

class CoarsenStage : public Stage {
public:
  CoarsenStage() {
    info_.id = "surface.coarsen";
    info_.version = "1.0.0";
    info_.translationContext = kTranslationContext;
    info_.title = QT_TRANSLATE_NOOP("bimesh.edit", "Coarsen surface");
    info_.category = QT_TRANSLATE_NOOP("bimesh.edit", "Surface");
    info_.help = QT_TRANSLATE_NOOP(
        "bimesh.edit",
        "Makes the triangles larger: quality-constrained decimation (OpenMesh's Decimater: quadric error "
        "order, bounds on the normal deviation, the aspect ratio, the distance to the input and the "
        "smallest angle, then angle repair on the input's surface), or isotropic remeshing to a longer "
        "edge. Down to a face count, or as far as the bounds allow. On the whole surface or on a face "
        "selection: then only the selected faces change, their border stays so they fit the faces around, and "
        "the triangles grow gradually from the border's size.");
    info_.inputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"),
                     QT_TRANSLATE_NOOP("bimesh.edit", "The surface to coarsen"), false},
                    selectionPort(QT_TRANSLATE_NOOP("bimesh.edit", "The region to coarsen; none: the whole surface"))};
    info_.outputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"), "", false}};
    info_.params = {
        ParamSpec::choice(
            "method", QT_TRANSLATE_NOOP("bimesh.edit", "Method"), "decimate",
            {{"decimate", QT_TRANSLATE_NOOP("bimesh.edit", "Decimation"),
              QT_TRANSLATE_NOOP("bimesh.edit", "Edge collapses in quadric error order, within the bounds")},
             {"isotropic", QT_TRANSLATE_NOOP("bimesh.edit", "Isotropic remeshing"),
              QT_TRANSLATE_NOOP("bimesh.edit", "To a longer edge, on the input's surface")}}),
        ParamSpec::integer("target_faces", QT_TRANSLATE_NOOP("bimesh.edit", "Target faces"), 0, 0, 1000000000)
            .withHelp(QT_TRANSLATE_NOOP(
                "bimesh.edit",
                "Faces wanted in the result (the whole surface, with a selection too); 0: decimate as far as the "
                "bounds allow, or remesh to the target edge length. Decimation stops above the count where "
                "going further would break the bounds: they win over the count")),
        ParamSpec::length("target_edge", QT_TRANSLATE_NOOP("bimesh.edit", "Target edge length"), Length{0.0, false})
            .withHelp(QT_TRANSLATE_NOOP("bimesh.edit", "Isotropic without a face count: the edge length wanted")),
        ParamSpec::length("max_error", QT_TRANSLATE_NOOP("bimesh.edit", "Largest error"), Length{0.005, true})
            .withHelp(QT_TRANSLATE_NOOP(
                "bimesh.edit",
                "No point of the input may end farther than this from the result, nor any point of the result "
                "from the input (0.5% of the diagonal by default; 0: no bound). Decimation measures it at the end, "
                "tries again tighter when it does not hold, and warns when it still does not")),
        ParamSpec::real("min_angle", QT_TRANSLATE_NOOP("bimesh.edit", "Smallest angle"), 20.0, 0.0, 35.0)
            .withUnit("°")
            .withHelp(QT_TRANSLATE_NOOP(
                "bimesh.edit",
                "No collapse makes an angle smaller than this (or than what is there), and angles still below "
                "are repaired afterwards; 0: off")),
        ParamSpec::real("max_normal_deviation", QT_TRANSLATE_NOOP("bimesh.edit", "Largest normal deviation"), 45.0, 1.0,
                        180.0)
            .withUnit("°")
            .asAdvanced(),
        ParamSpec::real("max_aspect_ratio", QT_TRANSLATE_NOOP("bimesh.edit", "Largest aspect ratio"), 5.0, 1.2, 1000.0)
            .withHelp(QT_TRANSLATE_NOOP(
                "bimesh.edit", "Longest edge over its height that no collapse may exceed (unless it improves a face)"))
            .asAdvanced(),
        ParamSpec::real("feature_angle", QT_TRANSLATE_NOOP("bimesh.edit", "Feature angle"), 180.0, 0.0, 180.0)
            .withUnit("°")
            .withHelp(QT_TRANSLATE_NOOP("bimesh.edit",
                                        "Edges where the surface turns more than this are kept as creases; 180: none"))
            .asAdvanced(),
        ParamSpec::boolean("measure", QT_TRANSLATE_NOOP("bimesh.edit", "Measure the error"), true)
            .withHelp(
                QT_TRANSLATE_NOOP("bimesh.edit", "Report the Hausdorff distance between the result and the input"))
            .asAdvanced()};
    for (ParamSpec& p : selectionParams()) info_.params.push_back(std::move(p));
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    auto mesh = inputs.require<SurfaceMesh>("surface");
    CoarsenOptions o;
    o.method = params.getString("method") == "isotropic" ? CoarsenOptions::Method::Isotropic : CoarsenOptions::Method::Decimate;
    o.targetFaces = std::size_t(params.getInt("target_faces"));
    o.targetEdge = params.getLength("target_edge");
    o.maxError = params.getLength("max_error");
    o.minAngle = params.getReal("min_angle");
    o.maxNormalDeviation = params.getReal("max_normal_deviation");
    o.maxAspectRatio = params.getReal("max_aspect_ratio");
    o.featureAngle = params.getReal("feature_angle");
    o.region = selectedFaces(inputs, params, *mesh);
    ResampleReport rep;
    const Progress coarsening = progress.subRange(0.0, 0.9);
    SurfaceMesh result = coarsenSurface(*mesh, o, coarsening, &rep);
    StageOutput out;
    addResampleMetrics(out, rep);
    if (o.method == CoarsenOptions::Method::Decimate) out.metrics.set("bounds_held", rep.boundsHeld);
    if (params.getBool("measure")) {
      progress.report(0.9, "measuring against the input");
      const TriangleArrays a = toArrays(result, false), b = toArrays(*mesh, false);
      const SurfaceDistanceResult d = surfaceDistance(a, b, 50000, 1);
      const double diagonal = mesh->bounds().diagonal();
      out.metrics.set("hausdorff", d.hausdorff);
      out.metrics.set("hausdorff_percent", diagonal > 0 ? 100.0 * d.hausdorff / diagonal : 0.0);
      out.metrics.set("mean_distance", d.mean);
    }
    finishSurface(out, std::move(result), *mesh);
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

StagePtr refineStage() { return std::make_shared<RefineStage>(); }
StagePtr coarsenStage() { return std::make_shared<CoarsenStage>(); }

}  // namespace bimesh::edit
