#include "EditStages.h"

#include <bimesh/core/Error.h>
#include <bimesh/edit/Repair.h>

namespace bimesh::edit {
namespace {

class RepairStage : public Stage {
public:
  RepairStage() {
    info_.id = "surface.repair";
    info_.version = "1.0.0";
    info_.translationContext = kTranslationContext;
    info_.title = QT_TRANSLATE_NOOP("bimesh.edit", "Repair surface");
    info_.category = QT_TRANSLATE_NOOP("bimesh.edit", "Surface");
    info_.help = QT_TRANSLATE_NOOP(
        "bimesh.edit",
        "Cleans up a broken surface as the file holds it: merges near-duplicate vertices, drops faces "
        "that repeat another's vertices, pairs the faces around edges held by three or more into separate "
        "sheets (or removes the smallest), splits non-manifold vertices, collapses or flips zero-area "
        "faces away, removes vertices no face uses, orients every part outward (a closed part inside "
        "another, a cavity, inward) and finds "
        "self-intersections. Faces a reader dropped because they referred to missing vertices are in "
        "the reader's warnings; the holes they left are reported here as border loops, for "
        "surface.fill_holes. Self-intersecting surfaces are best rebuilt with surface.remesh.");
    info_.inputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"),
                     QT_TRANSLATE_NOOP("bimesh.edit", "The surface to repair"), false}};
    info_.outputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"), "", false}};
    info_.params = {
        ParamSpec::length("merge_distance", QT_TRANSLATE_NOOP("bimesh.edit", "Merge distance"), Length{1e-6, true})
            .withHelp(
                QT_TRANSLATE_NOOP("bimesh.edit",
                                  "Vertices closer than this become one (0: only equal coordinates); the default is a "
                                  "millionth of the diagonal, 1e-4%")),
        ParamSpec::choice(
            "non_manifold", QT_TRANSLATE_NOOP("bimesh.edit", "Non-manifold edges"), "split",
            {{"split", QT_TRANSLATE_NOOP("bimesh.edit", "Split into sheets"),
              QT_TRANSLATE_NOOP("bimesh.edit", "Faces around the edge are paired; the sheets are kept apart")},
             {"remove", QT_TRANSLATE_NOOP("bimesh.edit", "Remove faces"),
              QT_TRANSLATE_NOOP("bimesh.edit", "The smallest faces go until two are left")}}),
        ParamSpec::choice(
            "self_intersections", QT_TRANSLATE_NOOP("bimesh.edit", "Self-intersections"), "report",
            {{"report", QT_TRANSLATE_NOOP("bimesh.edit", "Report"),
              QT_TRANSLATE_NOOP("bimesh.edit", "Count them; surface.remesh rebuilds such surfaces robustly")},
             {"remove", QT_TRANSLATE_NOOP("bimesh.edit", "Remove"),
              QT_TRANSLATE_NOOP("bimesh.edit", "Delete the faces involved; surface.fill_holes closes the holes")},
             {"ignore", QT_TRANSLATE_NOOP("bimesh.edit", "Ignore"),
              QT_TRANSLATE_NOOP("bimesh.edit", "Do not look for them (faster)")}}),
        ParamSpec::boolean("orient", QT_TRANSLATE_NOOP("bimesh.edit", "Orient outward"), true)
            .withHelp(
                QT_TRANSLATE_NOOP("bimesh.edit", "Turn every part to face outward (otherwise only consistently)"))};
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    auto mesh = inputs.require<SurfaceMesh>("surface");
    RepairOptions o;
    o.mergeDistance = params.getLength("merge_distance");
    o.nonManifold = params.getString("non_manifold") == "remove" ? RepairOptions::NonManifold::Remove
                                                                 : RepairOptions::NonManifold::Split;
    const std::string& crossing = params.getString("self_intersections");
    o.selfIntersections = crossing == "remove"   ? RepairOptions::SelfIntersections::Remove
                          : crossing == "ignore" ? RepairOptions::SelfIntersections::Ignore
                                                 : RepairOptions::SelfIntersections::Report;
    o.orientOutward = params.getBool("orient");
    RepairResult r = repairSurface(*mesh, o, progress);
    if (r.mesh.n_faces() == 0) throw StageFailure("no face survived the repair: every face was degenerate or repeated");
    const RepairReport& rep = r.report;
    StageOutput out;
    Metrics& m = out.metrics;
    m.set("repair.unused_vertices", rep.unusedVertices);
    m.set("repair.merged_vertices", rep.mergedVertices);
    m.set("repair.faces_collapsed_by_merge", rep.collapsedByMerge);
    m.set("repair.duplicate_faces", rep.duplicateFaces);
    m.set("repair.nonmanifold_edges", rep.nonManifoldEdges);
    m.set("repair.nonmanifold_faces_removed", rep.nonManifoldFacesRemoved);
    m.set("repair.vertex_copies", rep.vertexCopies);
    m.set("repair.degenerate_collapsed", rep.degenerateCollapsed);
    m.set("repair.degenerate_flipped", rep.degenerateFlipped);
    m.set("repair.degenerate_removed", rep.degenerateRemoved);
    m.set("repair.faces_reversed", rep.facesReversed);
    if (o.selfIntersections != RepairOptions::SelfIntersections::Ignore) {
      m.set("repair.self_intersections", rep.selfIntersections);
      m.set("repair.self_intersecting_faces_removed", rep.selfIntersectingRemoved);
    }
    m.set("repair.parts", rep.parts);
    m.set("repair.border_loops", rep.borderLoops);
    m.set("repair.border_edges", rep.borderEdges);
    for (const std::string& line : rep.log) out.info(line);
    if (rep.log.empty()) out.info("nothing to repair");
    finishSurface(out, std::move(r.mesh), *mesh, false);
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

StagePtr repairStage() { return std::make_shared<RepairStage>(); }

}  // namespace bimesh::edit
