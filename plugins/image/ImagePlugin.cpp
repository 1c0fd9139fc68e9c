#include "ImagePlugin.h"

#include <bimesh/core/Error.h>
#include <bimesh/image/Isosurface.h>
#include <bimesh/io/IntegerRanges.h>

#include <QtGlobal>

#include <charconv>
#include <cmath>

namespace {

using namespace bimesh;

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool parseNumber(std::string_view text, double& v) {
  text = trimmed(text);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(v);
}

// "xmin,ymin,zmin,xmax,ymax,zmax"
std::array<double, 6> parseBox(const std::string& text) {
  std::array<double, 6> v{};
  std::string_view rest = text;
  for (int n = 0; n < 6; ++n) {
    const auto comma = rest.find(',');
    if ((n < 5) == (comma == std::string_view::npos) || !parseNumber(rest.substr(0, comma), v[n]))
      throw ParamError("crop: '" + text + "' is not a box; write xmin,ymin,zmin,xmax,ymax,zmax");
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  }
  return v;
}

class IsosurfaceStage : public Stage {
public:
  IsosurfaceStage() {
    info_.id = "image.isosurface";
    info_.version = "1.0.0";
    info_.title = QT_TRANSLATE_NOOP("image.isosurface", "Iso-surface of an image");
    info_.category = QT_TRANSLATE_NOOP("image.isosurface", "Image");
    info_.help = QT_TRANSLATE_NOOP(
        "image.isosurface",
        "Extracts a closed, manifold, outward-oriented surface from a 3D image, in the image's physical "
        "coordinates (Å for maps, mm for medical images): the level set of a density map or scan, or the "
        "boundary of one or more labels of a segmentation. The image is padded, so surfaces that reach its "
        "border are closed there. Optional crop, downsampling, Gaussian smoothing, and region clean-up.");
    info_.inputs = {{"image", kinds(DataKind::Image), QT_TRANSLATE_NOOP("image.isosurface", "Image"),
                     QT_TRANSLATE_NOOP("image.isosurface", "A density map, scan or label image"), false}};
    info_.outputs = {
        {"surface", kinds(DataKind::Surface), QT_TRANSLATE_NOOP("image.isosurface", "Iso-surface"), "", false}};
    info_.params = {
        ParamSpec::string("level", QT_TRANSLATE_NOOP("image.isosurface", "Level"), "auto")
            .withHelp(QT_TRANSLATE_NOOP(
                "image.isosurface",
                "The iso-value: a number, 'auto' (the map header's recommended contour, 1.5 RMS above the mean "
                "for MRC maps, else Otsu's threshold; after smoothing or downsampling always Otsu's threshold of "
                "the changed map) or 'otsu'. Inside is at or above the level. Ignored for label images unless "
                "given")),
        ParamSpec::string("label", QT_TRANSLATE_NOOP("image.isosurface", "Labels"), "")
            .withHelp(QT_TRANSLATE_NOOP(
                "image.isosurface",
                "Labels whose union is the inside, e.g. 3 or 3,5-7. Empty: every non-zero label of a label "
                "image")),
        ParamSpec::real("sigma", QT_TRANSLATE_NOOP("image.isosurface", "Smoothing"), 0.0, 0.0, 100.0)
            .withHelp(QT_TRANSLATE_NOOP(
                "image.isosurface",
                "Standard deviation of a Gaussian smoothing before extraction; 0 for none. For labels, the "
                "0/1 indicator is smoothed, which rounds off the voxel steps")),
        ParamSpec::choice("sigma_unit", QT_TRANSLATE_NOOP("image.isosurface", "Smoothing unit"), "voxels",
                          {{"voxels", QT_TRANSLATE_NOOP("image.isosurface", "Voxels"), ""},
                           {"physical", QT_TRANSLATE_NOOP("image.isosurface", "Physical units"),
                            QT_TRANSLATE_NOOP("image.isosurface", "Å, mm: the image's unit")}}),
        ParamSpec::string("crop", QT_TRANSLATE_NOOP("image.isosurface", "Crop box"), "")
            .withHelp(QT_TRANSLATE_NOOP(
                "image.isosurface",
                "Only this box of the image: xmin,ymin,zmin,xmax,ymax,zmax (inclusive); empty for all of it"))
            .asAdvanced(),
        ParamSpec::choice("crop_unit", QT_TRANSLATE_NOOP("image.isosurface", "Crop unit"), "voxels",
                          {{"voxels", QT_TRANSLATE_NOOP("image.isosurface", "Voxel indices"), ""},
                           {"physical", QT_TRANSLATE_NOOP("image.isosurface", "Physical coordinates"), ""}})
            .asAdvanced(),
        ParamSpec::integer("downsample", QT_TRANSLATE_NOOP("image.isosurface", "Downsample"), 1, 1, 16)
            .withUnit(QT_TRANSLATE_NOOP("image.isosurface", "voxels per voxel"))
            .withHelp(QT_TRANSLATE_NOOP(
                "image.isosurface",
                "Averages blocks of this many voxels along each axis first: fewer, larger triangles")),
        ParamSpec::choice("components", QT_TRANSLATE_NOOP("image.isosurface", "Components"), "all",
                          {{"all", QT_TRANSLATE_NOOP("image.isosurface", "Keep all"), ""},
                           {"largest", QT_TRANSLATE_NOOP("image.isosurface", "Keep only the largest"),
                            QT_TRANSLATE_NOOP("image.isosurface", "The largest face-connected region inside")}}),
        ParamSpec::boolean("fill_cavities", QT_TRANSLATE_NOOP("image.isosurface", "Fill cavities"), false)
            .withHelp(QT_TRANSLATE_NOOP(
                "image.isosurface",
                "Closed pockets of outside within the structure become inside, so no inner surfaces remain"))};
  }
  const StageInfo& info() const override { return info_; }

  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override {
    auto image = inputs.require<ImageVolume>("image");
    IsosurfaceOptions o;
    const std::string levelText(trimmed(params.getString("level")));
    const std::string labelText(trimmed(params.getString("label")));
    if (levelText == "otsu") {
      o.otsu = true;
    } else if (levelText != "auto" && !levelText.empty()) {
      double level;
      if (!parseNumber(levelText, level)) throw ParamError("level: '" + levelText + "' is not a number, 'auto' or 'otsu'");
      o.level = level;
    }
    if (!labelText.empty()) {
      if (o.level) throw ParamError("give either a level or labels, not both");
      o.labels = parseIntegerRanges(labelText, "label");
    }
    if (o.otsu && !labelText.empty()) throw ParamError("level=otsu applies to intensities, not to labels");
    o.downsample = int(params.getInt("downsample"));
    const double sigma = params.getReal("sigma");
    if (params.getString("sigma_unit") == "physical") {
      for (int a = 0; a < 3; ++a) o.sigma[a] = sigma / (image->spacing[a] * o.downsample);
    } else {
      o.sigma = Vec3::Constant(sigma);
    }
    if (const std::string& crop = params.getString("crop"); !trimmed(crop).empty()) {
      const std::array<double, 6> b = parseBox(crop);
      if (params.getString("crop_unit") == "physical") {
        BoundingBox world;
        world.extend(Vec3(b[0], b[1], b[2]));
        world.extend(Vec3(b[3], b[4], b[5]));
        o.crop = indexBoxOf(*image, world);
        if (!o.crop) throw ParamError("crop: the box " + crop + " does not overlap the image");
      } else {
        IndexBox box;
        for (int a = 0; a < 3; ++a) {
          box.lo[a] = int(std::lround(std::min(b[a], b[a + 3])));
          box.hi[a] = int(std::lround(std::max(b[a], b[a + 3])));
        }
        o.crop = box;
      }
    }
    o.largestComponent = params.getString("components") == "largest";
    o.fillCavities = params.getBool("fill_cavities");

    IsosurfaceResult r = extractIsosurface(*image, o, progress);
    StageOutput out;
    out.metrics = std::move(r.metrics);
    for (std::string& line : r.log) out.info(std::move(line));
    out.add("surface", Data(std::shared_ptr<const SurfaceMesh>(std::move(r.mesh))));
    return out;
  }

private:
  StageInfo info_;
};

}  // namespace

std::vector<bimesh::StagePtr> ImagePlugin::stages() const { return {std::make_shared<IsosurfaceStage>()}; }
