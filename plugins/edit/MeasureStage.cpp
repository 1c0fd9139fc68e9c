#include "EditStages.h"

#include <bimesh/edit/Measure.h>
#include <bimesh/mesh/MeshConvert.h>

namespace bimesh::edit {
namespace {

class MeasureStage : public Stage {
public:
  MeasureStage() {
    info_.id = "mesh.measure";
    info_.version = "1.0.0";
    info_.translationContext = kTranslationContext;
    info_.title = QT_TRANSLATE_NOOP("bimesh.edit", "Measure surface");
    info_.category = QT_TRANSLATE_NOOP("bimesh.edit", "Quality");
    info_.help = QT_TRANSLATE_NOOP(
        "bimesh.edit",
        "The surface at a glance: area, enclosed volume, parts, genus, border loops, bounding box and the "
        "angle histograms, with the largest parts listed. For a tetrahedral mesh, its boundary surface. "
        "mesh.quality gives the element quality of tet meshes.");
    info_.inputs = {{"mesh", DataKind::Surface | DataKind::TetMesh, QT_TRANSLATE_NOOP("bimesh.edit", "Mesh"),
                     QT_TRANSLATE_NOOP("bimesh.edit", "The surface (or tet mesh) to measure"), false}};
    info_.params = {
        ParamSpec::integer("list_parts", QT_TRANSLATE_NOOP("bimesh.edit", "Parts listed"), 10, 0, 10000)
            .withHelp(QT_TRANSLATE_NOOP("bimesh.edit", "How many of the largest parts to describe one by one"))};
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    StageOutput out;
    progress.report(0.1, "measuring");
    const std::size_t listed = std::size_t(params.getInt("list_parts"));
    if (auto surface = inputs.get("mesh").get<SurfaceMesh>()) {
      measureSurface(*surface, out.metrics, listed);
    } else {
      measureSurface(tetFacesAsSurface(*inputs.require<TetMesh>("mesh")), out.metrics, listed);
    }
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

StagePtr measureStage() { return std::make_shared<MeasureStage>(); }

}  // namespace bimesh::edit
