#include "TetSmoothPlugin.h"

#include <bimesh/tet/TetSmooth.h>

#include <QtGlobal>

namespace {

using namespace bimesh;

class TetSmoothStage : public Stage {
public:
  TetSmoothStage() {
    info_.id = "tet.smooth";
    info_.version = "1.0.0";
    info_.title = QT_TRANSLATE_NOOP("tet.smooth", "Smooth tetrahedra");
    info_.category = QT_TRANSLATE_NOOP("tet.smooth", "Volume mesh");
    info_.help = QT_TRANSLATE_NOOP(
        "tet.smooth",
        "Improves a valid tetrahedral mesh: inner vertices move by the optimal Delaunay triangulation "
        "(ODT) formula, boundary vertices by ODT on their tangent plane (which keeps the volume) and "
        "back onto the boundary; vertices on creases slide along them. A move is taken only if no tet "
        "turns over and the worst angles around the vertex do not get worse. With improvement on, the "
        "worst tets are then worked on with flips, edge removal and a max-min optimisation.");
    info_.inputs = {{"tets", kinds(DataKind::TetMesh), QT_TRANSLATE_NOOP("tet.smooth", "Tetrahedral mesh"),
                     QT_TRANSLATE_NOOP("tet.smooth", "Any valid tet mesh"), false}};
    info_.outputs = {{"tets", kinds(DataKind::TetMesh), QT_TRANSLATE_NOOP("tet.smooth", "Smoothed mesh"), "", false}};
    info_.params = {
        ParamSpec::integer("iterations", QT_TRANSLATE_NOOP("tet.smooth", "Iterations"), 10, 0, 1000)
            .withHelp(QT_TRANSLATE_NOOP("tet.smooth", "ODT sweeps over all vertices")),
        ParamSpec::choice("vertices", QT_TRANSLATE_NOOP("tet.smooth", "Vertices to move"), "both",
                          {{"both", QT_TRANSLATE_NOOP("tet.smooth", "Inner and boundary"), ""},
                           {"inner", QT_TRANSLATE_NOOP("tet.smooth", "Inner only"), ""},
                           {"boundary", QT_TRANSLATE_NOOP("tet.smooth", "Boundary only"), ""}}),
        ParamSpec::boolean("boundary", QT_TRANSLATE_NOOP("tet.smooth", "Move boundary vertices"), true)
            .withHelp(
                QT_TRANSLATE_NOOP("tet.smooth", "Shorthand: false keeps the boundary fixed (same as vertices=inner)")),
        ParamSpec::boolean("improve", QT_TRANSLATE_NOOP("tet.smooth", "Improve the worst tets"), false)
            .withHelp(QT_TRANSLATE_NOOP("tet.smooth",
                                        "After the sweeps: 2-3 and 3-2 flips, edge removal, removal of boundary edges "
                                        "between nearly flat boundary faces, and max-min vertex optimisation")),
        ParamSpec::real("target_min_angle", QT_TRANSLATE_NOOP("tet.smooth", "Smallest dihedral wanted"), 25.0, 1.0,
                        60.0)
            .withUnit("°")
            .asAdvanced(),
        ParamSpec::real("target_max_angle", QT_TRANSLATE_NOOP("tet.smooth", "Largest dihedral wanted"), 130.0, 100.0,
                        179.0)
            .withUnit("°")
            .asAdvanced(),
        ParamSpec::real("bulk_min_angle", QT_TRANSLATE_NOOP("tet.smooth", "Smallest dihedral for the bulk"), 31.0, 0.0,
                        60.0)
            .withUnit("°")
            .withHelp(QT_TRANSLATE_NOOP("tet.smooth",
                                        "With improvement, once the targets are met, tets are still raised towards "
                                        "this smallest dihedral (the 1st percentile reaches 30°), never at the "
                                        "targets' cost; 0: only the targets (about half the time)"))
            .asAdvanced(),
        ParamSpec::boolean("insert_vertices", QT_TRANSLATE_NOOP("tet.smooth", "Insert inner vertices"), true)
            .withHelp(QT_TRANSLATE_NOOP("tet.smooth",
                                        "With improvement, a bad tet with three or four vertices on the boundary (such "
                                        "as a flat cap) may get a new vertex inside; off: the vertices stay those of the "
                                        "input"))
            .asAdvanced(),
        ParamSpec::real("feature_angle", QT_TRANSLATE_NOOP("tet.smooth", "Crease angle"), 40.0, 1.0, 180.0)
            .withUnit("°")
            .withHelp(QT_TRANSLATE_NOOP(
                "tet.smooth", "Boundary edges sharper than this are creases: their vertices slide along them"))
            .asAdvanced(),
        ParamSpec::boolean("keep_worst", QT_TRANSLATE_NOOP("tet.smooth", "Never worsen the worst angles"), true)
            .withHelp(QT_TRANSLATE_NOOP(
                "tet.smooth",
                "Refuse a move that lowers the smallest dihedral around the vertex or raises the largest"))
            .asAdvanced()};
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    auto mesh = inputs.require<TetMesh>("tets");
    TetSmoothOptions o;
    o.iterations = int(params.getInt("iterations"));
    const std::string& which = params.getString("vertices");
    o.moveInner = which != "boundary";
    o.moveBoundary = which != "inner" && params.getBool("boundary");
    o.improve = params.getBool("improve");
    o.targetMinAngle = params.getReal("target_min_angle");
    o.targetMaxAngle = params.getReal("target_max_angle");
    o.bulkMinAngle = params.getReal("bulk_min_angle");
    o.featureAngle = params.getReal("feature_angle");
    o.keepWorstAngles = params.getBool("keep_worst");
    o.insertVertices = params.getBool("insert_vertices");
    TetSmoothResult r = smoothTets(*mesh, o, progress);
    StageOutput out;
    out.metrics = std::move(r.metrics);
    out.add("tets", Data(std::make_shared<const TetMesh>(std::move(r.mesh))));
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

std::vector<bimesh::StagePtr> TetSmoothPlugin::stages() const { return {std::make_shared<TetSmoothStage>()}; }
