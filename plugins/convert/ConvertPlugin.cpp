#include "ConvertPlugin.h"

#include <bimesh/core/Error.h>
#include <bimesh/mesh/MeshConvert.h>

#include <QtGlobal>

namespace {

using namespace bimesh;

class ConvertStage : public Stage {
public:
  ConvertStage() {
    info_.id = "mesh.convert";
    info_.version = "1.0.0";
    info_.title = QT_TRANSLATE_NOOP("mesh.convert", "Convert mesh");
    info_.category = QT_TRANSLATE_NOOP("mesh.convert", "File");
    info_.help = QT_TRANSLATE_NOOP("mesh.convert",
        "Hands the mesh on unchanged, to be saved in the format of the output file, or extracts the "
        "surface of a tetrahedral mesh (all its marked faces, or those of one marker).");
    info_.inputs = {{"mesh", DataKind::Surface | DataKind::TetMesh, QT_TRANSLATE_NOOP("mesh.convert", "Mesh"),
                     QT_TRANSLATE_NOOP("mesh.convert", "The mesh to convert"), false}};
    info_.outputs = {{"mesh", DataKind::Surface | DataKind::TetMesh, QT_TRANSLATE_NOOP("mesh.convert", "Mesh"),
                      QT_TRANSLATE_NOOP("mesh.convert", "The converted mesh"), false}};
    info_.params = {
        ParamSpec::choice("extract", QT_TRANSLATE_NOOP("mesh.convert", "Extract"), "none",
                          {{"none", QT_TRANSLATE_NOOP("mesh.convert", "Nothing: keep the mesh"), ""},
                           {"surface", QT_TRANSLATE_NOOP("mesh.convert", "The surface of a tet mesh"), ""}})
            .withHelp(QT_TRANSLATE_NOOP("mesh.convert", "What to take from the input")),
        ParamSpec::integer("marker", QT_TRANSLATE_NOOP("mesh.convert", "Face marker"), 0, 0, 1000000)
            .withHelp(QT_TRANSLATE_NOOP("mesh.convert",
                "With extract=surface: only faces with this marker (1 = structure surface, 2 = outer "
                "boundary); 0 takes all marked faces"))
            .asAdvanced()};
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    StageOutput out;
    const Data& data = inputs.get("mesh");
    if (params.getString("extract") == "none") {
      out.add("mesh", data);  // shared, not copied: the data is immutable
      return out;
    }
    auto tets = data.get<TetMesh>();
    if (!tets) throw InputError("extract=surface needs a tetrahedral mesh, but the input is a surface already");
    progress.report(0.1, "extracting the surface");
    const std::int64_t marker = params.getInt("marker");
    auto surface = std::make_shared<SurfaceMesh>(
        tetFacesAsSurface(*tets, marker > 0 ? std::optional<std::int32_t>(std::int32_t(marker)) : std::nullopt));
    if (surface->n_faces() == 0) throw StageFailure("the tet mesh has no faces with marker " + std::to_string(marker));
    out.metrics.set("triangles", surface->n_faces());
    out.add("mesh", Data(std::shared_ptr<const SurfaceMesh>(std::move(surface))));
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

std::vector<bimesh::StagePtr> ConvertPlugin::stages() const { return {std::make_shared<ConvertStage>()}; }
