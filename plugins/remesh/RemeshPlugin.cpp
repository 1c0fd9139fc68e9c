#include "RemeshPlugin.h"

#include <bimesh/core/Error.h>
#include <bimesh/remesh/Remesh.h>

#include <QtGlobal>

namespace {

using namespace bimesh;

class RemeshStage : public Stage {
public:
  RemeshStage() {
    info_.id = "surface.remesh";
    info_.version = "1.0.0";
    info_.title = QT_TRANSLATE_NOOP("surface.remesh", "Remesh surface");
    info_.category = QT_TRANSLATE_NOOP("surface.remesh", "Surface");
    info_.help = QT_TRANSLATE_NOOP(
        "surface.remesh",
        "Regenerates a surface as a closed, manifold, outward-oriented quality mesh: signed distance on "
        "a cubic grid (inside from the generalized winding number, so self-intersections, small holes "
        "and flipped triangles do no harm), marching cubes with snapping of cut points near grid nodes, "
        "angle-safe normal-based smoothing, then isotropic remeshing and an angle repair pass on the "
        "smoothed surface.");
    info_.inputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("surface.remesh", "Surface"),
                     QT_TRANSLATE_NOOP("surface.remesh", "The surface to regenerate, however noisy"), false}};
    info_.outputs = {
        {"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("surface.remesh", "Remeshed surface"), "", false}};
    info_.params = {
        ParamSpec::integer("resolution", QT_TRANSLATE_NOOP("surface.remesh", "Resolution"), 128, 0, 1024)
            .withUnit(QT_TRANSLATE_NOOP("surface.remesh", "cells"))
            .withHelp(QT_TRANSLATE_NOOP(
                "surface.remesh",
                "Grid cells along the longest side of the bounding box: finer captures thinner features "
                "and gives more triangles. 0 chooses it from the input's thinnest walls and gaps between "
                "facing sheets, so that the grid neither perforates nor joins them (128 to 512)")),
        ParamSpec::length("cell_size", QT_TRANSLATE_NOOP("surface.remesh", "Cell size"), Length{0.0, false})
            .withHelp(QT_TRANSLATE_NOOP(
                "surface.remesh",
                "Grid cell size; overrides the resolution when above 0 (write 0.5% for half a percent of "
                "the diagonal)"))
            .asAdvanced(),
        ParamSpec::real("delta", QT_TRANSLATE_NOOP("surface.remesh", "Snapping distance"), 0.2, 0.0, 0.45)
            .withUnit(QT_TRANSLATE_NOOP("surface.remesh", "of a cell"))
            .withHelp(QT_TRANSLATE_NOOP(
                "surface.remesh",
                "Cut points closer than this share of a cell edge to a grid node move onto the node: larger "
                "removes more skinny triangles but makes the surface bumpier before smoothing")),
        ParamSpec::integer("smoothing_iterations", QT_TRANSLATE_NOOP("surface.remesh", "Smoothing iterations"), 10, 0,
                           200)
            .withHelp(QT_TRANSLATE_NOOP(
                "surface.remesh",
                "Normal-based smoothing steps; a move is taken only if it keeps the fan valid and does not "
                "lower its smallest angle")),
        ParamSpec::boolean("improve", QT_TRANSLATE_NOOP("surface.remesh", "Improve angles"), true)
            .withHelp(QT_TRANSLATE_NOOP(
                "surface.remesh",
                "After the paper's pipeline: isotropic remeshing and an angle repair pass that keep the "
                "surface on the smoothed shape")),
        ParamSpec::real("min_angle", QT_TRANSLATE_NOOP("surface.remesh", "Smallest angle wanted"), 25.0, 0.0, 35.0)
            .withUnit("°")
            .asAdvanced(),
        ParamSpec::real("max_angle", QT_TRANSLATE_NOOP("surface.remesh", "Largest angle wanted"), 120.0, 90.0, 180.0)
            .withUnit("°")
            .asAdvanced(),
        ParamSpec::length("target_edge", QT_TRANSLATE_NOOP("surface.remesh", "Target edge length"), Length{0.0, false})
            .withHelp(
                QT_TRANSLATE_NOOP("surface.remesh", "Edge length of the isotropic remeshing; 0 uses the cell size"))
            .asAdvanced(),
        ParamSpec::choice("components", QT_TRANSLATE_NOOP("surface.remesh", "Components"), "all",
                          {{"all", QT_TRANSLATE_NOOP("surface.remesh", "Keep all"), ""},
                           {"largest", QT_TRANSLATE_NOOP("surface.remesh", "Keep only the largest"), ""}})
            .withHelp(
                QT_TRANSLATE_NOOP("surface.remesh", "Keep every closed part of the result, or only the largest one")),
        ParamSpec::boolean("measure", QT_TRANSLATE_NOOP("surface.remesh", "Measure accuracy"), true)
            .withHelp(
                QT_TRANSLATE_NOOP("surface.remesh", "Report the Hausdorff distance to the input and the volume ratio"))
            .asAdvanced()};
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    auto input = inputs.require<SurfaceMesh>("surface");
    RemeshOptions o;
    o.resolution = int(params.getInt("resolution"));
    if (o.resolution > 0 && o.resolution < 8) throw ParamError("resolution: 0 (automatic) or 8 to 1024 cells");
    o.cellSize = params.getLength("cell_size");
    o.delta = params.getReal("delta");
    o.smoothingIterations = int(params.getInt("smoothing_iterations"));
    o.improve = params.getBool("improve");
    o.minAngle = params.getReal("min_angle");
    o.maxAngle = params.getReal("max_angle");
    o.targetEdge = params.getLength("target_edge");
    o.keepLargestOnly = params.getString("components") == "largest";
    o.measure = params.getBool("measure");
    RemeshResult r = remeshSurface(*input, o, progress);
    StageOutput out;
    out.metrics = std::move(r.metrics);
    for (std::string& line : r.log) out.info(std::move(line));
    out.add("surface", Data(std::make_shared<const SurfaceMesh>(std::move(r.mesh))));
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

std::vector<bimesh::StagePtr> RemeshPlugin::stages() const { return {std::make_shared<RemeshStage>()}; }
