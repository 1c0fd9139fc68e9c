#include "TetSmoothPlugin.h"

#include <bimesh/tet/TetSmooth.h>

#include <QtGlobal>

namespace {

using namespace bimesh;

#define TR(text) QT_TRANSLATE_NOOP("tet.smooth", text)

class TetSmoothStage : public Stage {
public:
  TetSmoothStage() {
    info_.id = "tet.smooth";
    info_.version = "1.0.0";
    info_.title = TR("Smooth tetrahedra");
    info_.category = TR("Volume mesh");
    info_.help = TR("Improves a valid tetrahedral mesh: inner vertices move by the optimal Delaunay triangulation "
                    "(ODT) formula, boundary vertices by ODT on their tangent plane (which keeps the volume) and "
                    "back onto the boundary; vertices on creases slide along them. A move is taken only if no tet "
                    "turns over and the worst angles around the vertex do not get worse. With improvement on, the "
                    "worst tets are then worked on with flips, edge removal and a max-min optimisation.");
    info_.inputs = {{"tets", kinds(DataKind::TetMesh), TR("Tetrahedral mesh"), TR("Any valid tet mesh"), false}};
    info_.outputs = {{"tets", kinds(DataKind::TetMesh), TR("Smoothed mesh"), "", false}};
    info_.params = {
        ParamSpec::integer("iterations", TR("Iterations"), 10, 0, 1000).withHelp(TR("ODT sweeps over all vertices")),
        ParamSpec::choice("vertices", TR("Vertices to move"), "both",
                          {{"both", TR("Inner and boundary"), ""}, {"inner", TR("Inner only"), ""},
                           {"boundary", TR("Boundary only"), ""}}),
        ParamSpec::boolean("boundary", TR("Move boundary vertices"), true)
            .withHelp(TR("Shorthand: false keeps the boundary fixed (same as vertices=inner)")),
        ParamSpec::boolean("improve", TR("Improve the worst tets"), false)
            .withHelp(TR("After the sweeps: 2-3 and 3-2 flips, edge removal, removal of boundary edges between nearly flat boundary faces, and max-min vertex optimisation")),
        ParamSpec::real("target_min_angle", TR("Smallest dihedral wanted"), 25.0, 1.0, 60.0).withUnit("°").asAdvanced(),
        ParamSpec::real("target_max_angle", TR("Largest dihedral wanted"), 130.0, 100.0, 179.0).withUnit("°").asAdvanced(),
        ParamSpec::real("feature_angle", TR("Crease angle"), 40.0, 1.0, 180.0)
            .withUnit("°")
            .withHelp(TR("Boundary edges sharper than this are creases: their vertices slide along them"))
            .asAdvanced(),
        ParamSpec::boolean("keep_worst", TR("Never worsen the worst angles"), true)
            .withHelp(TR("Refuse a move that lowers the smallest dihedral around the vertex or raises the largest"))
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
    o.featureAngle = params.getReal("feature_angle");
    o.keepWorstAngles = params.getBool("keep_worst");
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
