#include "EditStages.h"

#include <bimesh/edit/Smooth.h>

namespace bimesh::edit {
namespace {

class SmoothStage : public Stage {
public:
  SmoothStage() {
    info_.id = "surface.smooth";
    info_.version = "1.0.0";
    info_.translationContext = kTranslationContext;
    info_.title = QT_TRANSLATE_NOOP("bimesh.edit", "Smooth surface");
    info_.category = QT_TRANSLATE_NOOP("bimesh.edit", "Surface");
    info_.help = QT_TRANSLATE_NOOP(
        "bimesh.edit",
        "Feature-preserving smoothing: bilateral normal filtering (normals are averaged with neighbours "
        "that face alike, so sharp edges stay) with vertices moved to fit the filtered normals, or the "
        "angle-safe normal-based smoothing of the BIMoS paper. No move turns a triangle over; border "
        "vertices stay. Optionally restores the enclosed volume. With a face selection only its inner "
        "vertices move.");
    info_.inputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"),
                     QT_TRANSLATE_NOOP("bimesh.edit", "The surface to smooth"), false},
                    selectionPort(QT_TRANSLATE_NOOP("bimesh.edit", "The region to smooth; none: the whole surface"))};
    info_.outputs = {{"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("bimesh.edit", "Surface"), "", false}};
    info_.params = {
        ParamSpec::choice("method", QT_TRANSLATE_NOOP("bimesh.edit", "Method"), "bilateral",
                          {{"bilateral", QT_TRANSLATE_NOOP("bimesh.edit", "Bilateral normal filtering"),
                            QT_TRANSLATE_NOOP("bimesh.edit", "Keeps sharp features")},
                           {"normal", QT_TRANSLATE_NOOP("bimesh.edit", "Normal-based (BIMoS)"),
                            QT_TRANSLATE_NOOP("bimesh.edit", "Never lowers the smallest angle of a fan")}}),
        ParamSpec::integer("iterations", QT_TRANSLATE_NOOP("bimesh.edit", "Iterations"), 5, 1, 200),
        ParamSpec::real("sharpness", QT_TRANSLATE_NOOP("bimesh.edit", "Normal range"), 0.35, 0.01, 2.0)
            .withHelp(QT_TRANSLATE_NOOP(
                "bimesh.edit",
                "Bilateral: how different two normals may be and still be averaged (|n1 - n2|); smaller keeps "
                "more features"))
            .asAdvanced(),
        ParamSpec::real("feature_angle", QT_TRANSLATE_NOOP("bimesh.edit", "Feature angle"), 60.0, 0.0, 180.0)
            .withUnit("°")
            .withHelp(QT_TRANSLATE_NOOP("bimesh.edit",
                                        "Normal-based: normals of neighbouring faces further apart are not averaged"))
            .asAdvanced(),
        ParamSpec::boolean("keep_angles", QT_TRANSLATE_NOOP("bimesh.edit", "Keep angles"), true)
            .withHelp(
                QT_TRANSLATE_NOOP("bimesh.edit", "Normal-based: refuse moves that lower the smallest angle of a fan"))
            .asAdvanced(),
        ParamSpec::boolean("preserve_volume", QT_TRANSLATE_NOOP("bimesh.edit", "Preserve volume"), true)
            .withHelp(QT_TRANSLATE_NOOP(
                "bimesh.edit",
                "Move the smoothed vertices along their normals afterwards until the enclosed volume is what it was"))};
    for (ParamSpec& p : selectionParams()) info_.params.push_back(std::move(p));
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    auto mesh = inputs.require<SurfaceMesh>("surface");
    SmoothOptions o;
    o.method = params.getString("method") == "normal" ? SmoothOptions::Method::NormalBased : SmoothOptions::Method::Bilateral;
    o.iterations = int(params.getInt("iterations"));
    o.sharpness = params.getReal("sharpness");
    o.featureAngle = params.getReal("feature_angle");
    o.keepAngles = params.getBool("keep_angles");
    o.preserveVolume = params.getBool("preserve_volume");
    o.region = selectedFaces(inputs, params, *mesh);
    SmoothReport rep;
    SurfaceMesh result = smoothSurface(*mesh, o, progress, &rep);
    StageOutput out;
    out.metrics.set("smooth.moves", rep.moves);
    out.metrics.set("smooth.refused", rep.refused);
    out.metrics.set("smooth.volume_before", rep.volumeBefore);
    out.metrics.set("smooth.volume_after", rep.volumeAfter);
    finishSurface(out, std::move(result), *mesh);
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

StagePtr smoothStage() { return std::make_shared<SmoothStage>(); }

}  // namespace bimesh::edit
