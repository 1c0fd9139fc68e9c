#include "ScalePlugin.h"

#include <bimesh/core/Error.h>
#include <bimesh/mesh/SurfaceMesh.h>

#include <QtGlobal>

namespace {

using namespace bimesh;

class ScaleStage : public Stage {
public:
  ScaleStage() {
    info_.id = "surface.scale";  // stable: recorded in pipelines, never translated
    info_.version = "1.0.0";
    info_.title = QT_TRANSLATE_NOOP("surface.scale", "Scale surface");
    info_.category = QT_TRANSLATE_NOOP("surface.scale", "Surface");
    info_.help = QT_TRANSLATE_NOOP("surface.scale", "Scales a surface by a factor about its centroid or the origin.");
    info_.inputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("surface.scale", "Surface"), "", false}};
    info_.outputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("surface.scale", "Scaled surface"), "", false}};
    info_.params = {
        ParamSpec::real("factor", QT_TRANSLATE_NOOP("surface.scale", "Factor"), 2.0, 1e-6, 1e6)
            .withHelp(QT_TRANSLATE_NOOP("surface.scale", "How much larger the result is")),
        ParamSpec::choice("about", QT_TRANSLATE_NOOP("surface.scale", "About"), "centroid",
                          {{"centroid", QT_TRANSLATE_NOOP("surface.scale", "The vertex centroid"), ""},
                           {"origin", QT_TRANSLATE_NOOP("surface.scale", "The origin"), ""}})};
  }

  const StageInfo& info() const override { return info_; }

  // Pure: reads the input, returns a new mesh, polls for cancellation, touches nothing else.
  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    auto input = inputs.require<SurfaceMesh>("surface");
    if (input->n_vertices() == 0) throw InputError("the surface has no vertices");
    const double factor = params.getReal("factor");

    SurfaceMesh::Point center(0, 0, 0);
    if (params.getString("about") == "centroid") {
      for (auto v : input->vertices()) center += input->point(v);
      center /= double(input->n_vertices());
    }
    auto result = std::make_shared<SurfaceMesh>(*input);  // never modify the input
    std::size_t done = 0;
    for (auto v : result->vertices()) {
      result->set_point(v, center + (result->point(v) - center) * factor);
      if (++done % 65536 == 0) {
        progress.throwIfCancelled();
        progress.report(done, result->n_vertices(), "scaling");
      }
    }
    StageOutput out;
    out.add("surface", Data(std::shared_ptr<const SurfaceMesh>(std::move(result))));
    out.metrics.set("factor", factor);
    out.metrics.set("vertices", input->n_vertices());
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

std::vector<bimesh::StagePtr> ScalePlugin::stages() const { return {std::make_shared<ScaleStage>()}; }
