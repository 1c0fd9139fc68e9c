#include "QualityPlugin.h"

#include <bimesh/mesh/MeshConvert.h>
#include <bimesh/quality/Quality.h>

#include <QtGlobal>

namespace {

using namespace bimesh;

class QualityStage : public Stage {
public:
  QualityStage() {
    info_.id = "mesh.quality";
    info_.version = "1.0.0";
    info_.title = QT_TRANSLATE_NOOP("mesh.quality", "Mesh quality");
    info_.category = QT_TRANSLATE_NOOP("mesh.quality", "Quality");
    info_.help = QT_TRANSLATE_NOOP("mesh.quality",
        "Measures a surface or tetrahedral mesh: triangle angles and dihedral angles (minimum, maximum, "
        "percentiles, histograms), radius ratios, inverted and degenerate elements, area, enclosed "
        "volume, closedness, manifoldness, components, Euler characteristic and genus. For a tet mesh "
        "the surface numbers describe its boundary.");
    info_.inputs = {{"mesh", DataKind::Surface | DataKind::TetMesh, QT_TRANSLATE_NOOP("mesh.quality", "Mesh"),
                     QT_TRANSLATE_NOOP("mesh.quality", "The mesh to measure"), false}};
    info_.params = {ParamSpec::boolean("histograms", QT_TRANSLATE_NOOP("mesh.quality", "Histograms"), false)
                        .withHelp(QT_TRANSLATE_NOOP("mesh.quality",
                            "Also report angle histograms (10° and 1° bins) in the metrics"))};
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    StageOutput out;
    const bool hist = params.getBool("histograms");
    const Data& data = inputs.get("mesh");
    if (auto surface = data.get<SurfaceMesh>()) {
      progress.report(0.1, "measuring the surface");
      const TriangleArrays arrays = toArrays(*surface, true);
      out.metrics.set("vertices", arrays.points.size());
      addSurfaceMetrics(out.metrics, analyzeSurface(arrays.points, arrays.triangles), hist);
    } else {
      auto tets = inputs.require<TetMesh>("mesh");
      out.metrics.set("vertices", tets->points.size());
      progress.report(0.05, "measuring the tetrahedra");
      addTetMetrics(out.metrics, analyzeTets(*tets), hist);
      progress.throwIfCancelled();
      progress.report(0.7, "measuring the boundary");
      const TriangleArrays boundary = tetBoundaryArrays(*tets);
      addSurfaceMetrics(out.metrics, analyzeSurface(boundary.points, boundary.triangles), hist);
    }
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

std::vector<bimesh::StagePtr> QualityPlugin::stages() const { return {std::make_shared<QualityStage>()}; }
