#include "TetGenPlugin.h"

#include <bimesh/tet/TetGenerate.h>

#include <QtGlobal>

namespace {

using namespace bimesh;

class TetGenerateStage : public Stage {
public:
  TetGenerateStage() {
    info_.id = "tet.generate";
    info_.version = "1.0.0";
    info_.title = QT_TRANSLATE_NOOP("tet.generate", "Generate tetrahedra");
    info_.category = QT_TRANSLATE_NOOP("tet.generate", "Volume mesh");
    info_.help = QT_TRANSLATE_NOOP(
        "tet.generate",
        "Builds a tetrahedral mesh with bounded dihedral angles: an adaptive octree (finer where the "
        "surface bends, coarser away from it, neighbouring cells at most one level apart), the "
        "body-centred cubic lattice on it, signed distances at the lattice nodes, marching tetrahedra "
        "with snapping, and a restricted smoothing of the surface vertices. Inside the surface, "
        "outside it up to a box or sphere, or both with a conforming interface.");
    info_.inputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("tet.generate", "Surface"),
                     QT_TRANSLATE_NOOP("tet.generate", "A closed (or nearly closed) surface"), false}};
    info_.outputs = {
        {"tets", kinds(DataKind::TetMesh), QT_TRANSLATE_NOOP("tet.generate", "Tetrahedral mesh"), "", false}};
    info_.params = {
        ParamSpec::choice("domain", QT_TRANSLATE_NOOP("tet.generate", "Domain"), "inside",
                          {{"inside", QT_TRANSLATE_NOOP("tet.generate", "Inside the surface"), ""},
                           {"outside", QT_TRANSLATE_NOOP("tet.generate", "Outside, up to the outer boundary"), ""},
                           {"both", QT_TRANSLATE_NOOP("tet.generate", "Both, conforming at the surface"), ""}})
            .withHelp(QT_TRANSLATE_NOOP("tet.generate", "Which side of the surface to fill with tetrahedra")),
        ParamSpec::integer("max_depth", QT_TRANSLATE_NOOP("tet.generate", "Octree depth"), 0, 0, 12)
            .withHelp(QT_TRANSLATE_NOOP(
                "tet.generate",
                "Levels of the octree: the finest cells are the bounding cube over 2^depth. More levels "
                "capture finer detail and give many more tets; 0 picks 5 to 8 from the surface's edge "
                "length")),
        ParamSpec::real("curvature_angle", QT_TRANSLATE_NOOP("tet.generate", "Curvature angle"), 20.0, 1.0, 180.0)
            .withUnit("°")
            .withHelp(QT_TRANSLATE_NOOP(
                "tet.generate",
                "A cell with surface is split while the normals of its triangles spread by more than this: "
                "smaller gives finer cells where the surface bends"))
            .asAdvanced(),
        ParamSpec::real("delta", QT_TRANSLATE_NOOP("tet.generate", "Snapping distance"), 0.2, 0.0, 0.45)
            .withUnit(QT_TRANSLATE_NOOP("tet.generate", "of an edge"))
            .withHelp(QT_TRANSLATE_NOOP(
                "tet.generate",
                "Cut points closer than this share of a lattice edge to a node move onto the node, which "
                "removes the flattest tets"))
            .asAdvanced(),
        ParamSpec::choice("outer", QT_TRANSLATE_NOOP("tet.generate", "Outer boundary"), "box",
                          {{"box", QT_TRANSLATE_NOOP("tet.generate", "A cube"), ""},
                           {"sphere", QT_TRANSLATE_NOOP("tet.generate", "A sphere"), ""}})
            .withHelp(QT_TRANSLATE_NOOP("tet.generate", "The outer boundary of an outside or two-sided domain")),
        ParamSpec::real("outer_scale", QT_TRANSLATE_NOOP("tet.generate", "Outer size"), 2.0, 1.05, 100.0)
            .withUnit(QT_TRANSLATE_NOOP("tet.generate", "times the structure"))
            .withHelp(QT_TRANSLATE_NOOP(
                "tet.generate",
                "Size of the outer cube (against the structure's largest side) or sphere (against its "
                "bounding sphere)")),
        ParamSpec::integer("smoothing_iterations", QT_TRANSLATE_NOOP("tet.generate", "Surface smoothing iterations"), 5,
                           0, 100)
            .withHelp(QT_TRANSLATE_NOOP(
                "tet.generate",
                "Steps of normal-based smoothing of the surface vertices; a move is taken only if no tet "
                "turns over and the smallest dihedral angle around the vertex does not drop")),
        ParamSpec::boolean("measure", QT_TRANSLATE_NOOP("tet.generate", "Measure accuracy"), true)
            .withHelp(QT_TRANSLATE_NOOP(
                "tet.generate", "Report the Hausdorff distance of the boundary to the input and the volume ratio"))
            .asAdvanced()};
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    auto surface = inputs.require<SurfaceMesh>("surface");
    TetGenerateOptions o;
    const std::string& domain = params.getString("domain");
    o.domain = domain == "outside" ? TetGenerateOptions::Domain::Outside
               : domain == "both"  ? TetGenerateOptions::Domain::Both
                                   : TetGenerateOptions::Domain::Inside;
    o.outer = params.getString("outer") == "sphere" ? TetGenerateOptions::Outer::Sphere : TetGenerateOptions::Outer::Box;
    o.outerScale = params.getReal("outer_scale");
    o.maxDepth = int(params.getInt("max_depth"));
    o.curvatureAngle = params.getReal("curvature_angle");
    o.delta = params.getReal("delta");
    o.smoothingIterations = int(params.getInt("smoothing_iterations"));
    o.measure = params.getBool("measure");
    TetGenerateResult r = generateTets(*surface, o, progress);
    StageOutput out;
    out.metrics = std::move(r.metrics);
    for (std::string& line : r.log) out.info(std::move(line));
    out.add("tets", Data(std::make_shared<const TetMesh>(std::move(r.mesh))));
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

std::vector<bimesh::StagePtr> TetGenPlugin::stages() const { return {std::make_shared<TetGenerateStage>()}; }
