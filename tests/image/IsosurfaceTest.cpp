// Iso-surfaces of images: closed outward manifolds in physical coordinates, levels and labels,
// surfaces at the image border, slabs, pre-processing, and every volume of shared/data.

#include "support/TestMeshes.h"

#include <bimesh/core/Error.h>
#include <bimesh/image/Isosurface.h>
#include <bimesh/io/IntegerRanges.h>
#include <bimesh/io/MeshIO.h>
#include <bimesh/quality/Quality.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace bimesh;

namespace {

ImageVolume makeImage(std::array<int, 3> dims, const std::function<float(const Vec3& index)>& value) {
  ImageVolume im;
  im.dims = dims;
  im.voxels.resize(im.voxelCount());
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) im.voxels[im.index(i, j, k)] = value(Vec3(i, j, k));
  return im;
}

// A ball of radius r (in voxels) around c: values fall off linearly, 0 on the sphere.
ImageVolume ballImage(std::array<int, 3> dims, const Vec3& c, double r) {
  return makeImage(dims, [&](const Vec3& p) { return float(r - (p - c).norm()); });
}

IsosurfaceResult extract(const ImageVolume& im, IsosurfaceOptions o) {
  ProgressSink sink;
  return extractIsosurface(im, o, Progress(sink));
}

SurfaceQuality check(const SurfaceMesh& mesh) {
  const SurfaceQuality q = analyzeSurface(mesh);
  EXPECT_TRUE(q.closed);
  EXPECT_TRUE(q.manifold);
  EXPECT_TRUE(q.consistentlyOriented);
  EXPECT_GT(q.volume, 0) << "the surface must face outward";
  return q;
}

IsosurfaceOptions atLevel(double level) {
  IsosurfaceOptions o;
  o.level = level;
  return o;
}

}  // namespace

TEST(Isosurface, BallIsClosedOutwardAndOfTheRightSize) {
  const ImageVolume im = ballImage({32, 30, 28}, Vec3(15.5, 14.2, 13.7), 10);
  const IsosurfaceResult r = extract(im, atLevel(0));
  const SurfaceQuality q = check(*r.mesh);
  EXPECT_EQ(q.components, 1u);
  EXPECT_EQ(q.genus.value_or(-1), 0);
  EXPECT_NEAR(q.volume, 4.0 / 3.0 * M_PI * 1000, 0.02 * 4.0 / 3.0 * M_PI * 1000);
  EXPECT_NEAR(q.area, 4 * M_PI * 100, 0.02 * 4 * M_PI * 100);
}

TEST(Isosurface, PhysicalCoordinatesFollowSpacingOriginAndDirection) {
  ImageVolume im = ballImage({24, 20, 16}, Vec3(11, 9, 7), 5);
  im.spacing = Vec3(0.5, 1.5, 2.0);
  im.origin = Vec3(100, -50, 25);
  // A rotation combined with a mirror: triangles must still face outward.
  im.direction = Eigen::AngleAxisd(0.7, Vec3(1, 1, 0).normalized()).toRotationMatrix() *
                 Eigen::Vector3d(1, 1, -1).asDiagonal().toDenseMatrix();
  const IsosurfaceResult r = extract(im, atLevel(0));
  const SurfaceQuality q = check(*r.mesh);
  // The ball's centre voxel lands at its world point, and the surface's centroid there.
  Vec3 centroid = Vec3::Zero();
  for (auto v : r.mesh->vertices()) centroid += r.mesh->position(v);
  centroid /= double(r.mesh->n_vertices());
  EXPECT_LT((centroid - im.worldPoint(11, 9, 7)).norm(), 0.05);
  // Volume scales with the voxel volume: a ball of radius 5 voxels becomes an ellipsoid.
  const double expected = 4.0 / 3.0 * M_PI * 125 * 0.5 * 1.5 * 2.0;
  EXPECT_NEAR(q.volume, expected, 0.03 * expected);
}

TEST(Isosurface, SurfacesAtTheBorderAreClosed) {
  // Everything above the level reaches the image border: the padding closes it there.
  const ImageVolume im = makeImage({6, 7, 8}, [](const Vec3& p) { return float(p.x() + p.y()); });
  const IsosurfaceResult r = extract(im, atLevel(5.5));
  check(*r.mesh);
  const ImageVolume all = makeImage({4, 4, 4}, [](const Vec3&) { return 1.0f; });
  const SurfaceQuality box = check(*extract(all, atLevel(0.5)).mesh);
  // Closed half a voxel beyond the outer voxels: a 4^3 box with bevelled edges.
  EXPECT_GT(box.volume, 50.0);
  EXPECT_LT(box.volume, 64.0);
}

TEST(Isosurface, LevelOnExactIntegerValuesStaysManifold) {
  // Integer data with the level equal to many voxel values.
  const ImageVolume im = makeImage({20, 20, 20}, [](const Vec3& p) { return float(std::round(8 - (p - Vec3(9.5, 9.5, 9.5)).norm())); });
  for (double level : {0.0, 1.0, 3.0}) check(*extract(im, atLevel(level)).mesh);
}

TEST(Isosurface, SlabsGiveTheSameSurfaceAsOneBlock) {
  const ImageVolume im = ballImage({30, 30, 40}, Vec3(14.3, 15.1, 19.6), 12.4);
  IsosurfaceOptions whole = atLevel(0.3);
  IsosurfaceOptions slabs = whole;
  slabs.slabVoxels = 32 * 32 * 3;  // three planes per slab
  const IsosurfaceResult a = extract(im, whole), b = extract(im, slabs);
  EXPECT_EQ(a.metrics.number("slabs"), 1);
  EXPECT_GT(b.metrics.number("slabs"), 10);
  const SurfaceQuality qa = check(*a.mesh), qb = check(*b.mesh);
  EXPECT_EQ(qa.triangles, qb.triangles);
  EXPECT_EQ(qa.vertices, qb.vertices);
  EXPECT_NEAR(qa.area, qb.area, 1e-6 * qa.area);
}

TEST(Isosurface, LabelsAndLabelSets) {
  // Three boxes with labels 2, 4 and 5 in a label image.
  ImageVolume im = makeImage({30, 12, 12}, [](const Vec3& p) {
    if (p.y() < 2 || p.y() > 9 || p.z() < 2 || p.z() > 9) return 0.0f;
    if (p.x() >= 2 && p.x() <= 8) return 2.0f;
    if (p.x() >= 11 && p.x() <= 17) return 4.0f;
    if (p.x() >= 18 && p.x() <= 26) return 5.0f;
    return 0.0f;
  });
  im.isLabelImage = true;
  const SurfaceQuality all = check(*extract(im, {}).mesh);
  EXPECT_EQ(all.components, 2u);  // 4 and 5 touch
  IsosurfaceOptions one;
  one.labels = {2};
  const SurfaceQuality two = check(*extract(im, one).mesh);
  EXPECT_EQ(two.components, 1u);
  EXPECT_NEAR(two.volume, 7 * 8 * 8, 0.2 * 7 * 8 * 8);
  IsosurfaceOptions set;
  set.labels = parseIntegerRanges("4-5", "label");
  const SurfaceQuality joined = check(*extract(im, set).mesh);
  EXPECT_EQ(joined.components, 1u);
  IsosurfaceOptions missing;
  missing.labels = {7};
  EXPECT_THROW(extract(im, missing), StageFailure);
  EXPECT_EQ(parseIntegerRanges("3,5-7", "label"), (std::vector<int>{3, 5, 6, 7}));
  EXPECT_THROW(parseIntegerRanges("3,x", "label"), ParamError);
  EXPECT_THROW(parseIntegerRanges("7-3", "label"), ParamError);
}

TEST(Isosurface, DefaultLevelIsTheHeaderContourElseOtsu) {
  // Two populations: background near 1, a ball near 9.
  ImageVolume im = makeImage({24, 24, 24}, [](const Vec3& p) { return (p - Vec3(12, 12, 12)).norm() < 7 ? 9.0f : 1.0f; });
  const double otsu = otsuLevel(im);
  EXPECT_GT(otsu, 1.0);
  EXPECT_LT(otsu, 9.0);
  const IsosurfaceResult automatic = extract(im, {});
  EXPECT_DOUBLE_EQ(automatic.level, otsu);
  im.recommendedLevel = 4.0;
  EXPECT_DOUBLE_EQ(extract(im, {}).level, 4.0);
  IsosurfaceOptions forced;
  forced.otsu = true;
  EXPECT_DOUBLE_EQ(extract(im, forced).level, otsu);
  EXPECT_THROW(extract(im, atLevel(20)), StageFailure);
  // Smoothing lowers the ball's peak below a header contour meant for the original values: the
  // automatic level is then Otsu's of the smoothed map, and a surface results.
  ImageVolume dot = makeImage({24, 24, 24}, [](const Vec3& p) { return (p - Vec3(12, 12, 12)).norm() < 2.5 ? 9.0f : 1.0f; });
  dot.recommendedLevel = 8.5;
  IsosurfaceOptions smoothed;
  smoothed.sigma = Vec3::Constant(2.0);
  const IsosurfaceResult r = extract(dot, smoothed);
  EXPECT_LT(r.level, 8.5);
  EXPECT_GT(check(*r.mesh).volume, 0.0);
}

TEST(Isosurface, LargestComponentAndCavities) {
  // A hollow ball (a shell with a cavity inside) and a small separate blob.
  const ImageVolume im = makeImage({40, 30, 30}, [](const Vec3& p) {
    const double shell = (p - Vec3(14, 15, 15)).norm();
    if (shell > 5 && shell < 11) return 1.0f;
    if ((p - Vec3(33, 15, 15)).norm() < 3) return 1.0f;
    return 0.0f;
  });
  const SurfaceQuality all = check(*extract(im, atLevel(0.5)).mesh);
  EXPECT_EQ(all.components, 3u);  // shell outside, cavity wall, blob
  IsosurfaceOptions largest = atLevel(0.5);
  largest.largestComponent = true;
  EXPECT_EQ(check(*extract(im, largest).mesh).components, 2u);
  IsosurfaceOptions filled = largest;
  filled.fillCavities = true;
  const SurfaceQuality solid = check(*extract(im, filled).mesh);
  EXPECT_EQ(solid.components, 1u);
  EXPECT_GT(solid.volume, all.volume);
}

TEST(Isosurface, CropDownsampleAndSmoothing) {
  ImageVolume im = ballImage({40, 40, 40}, Vec3(19.5, 19.5, 19.5), 14);
  im.spacing = Vec3(0.5, 0.5, 0.5);
  const double exact = 4.0 / 3.0 * M_PI * std::pow(7.0, 3);
  IsosurfaceOptions down = atLevel(0);
  down.downsample = 2;
  const SurfaceQuality coarse = check(*extract(im, down).mesh);
  EXPECT_NEAR(coarse.volume, exact, 0.05 * exact);
  EXPECT_LT(coarse.triangles, check(*extract(im, atLevel(0)).mesh).triangles / 2);
  IsosurfaceOptions smooth = atLevel(0);
  smooth.sigma = Vec3::Constant(1.0);
  EXPECT_NEAR(check(*extract(im, smooth).mesh).volume, exact, 0.05 * exact);
  // The half x >= 20 only: a closed half ball.
  IsosurfaceOptions half = atLevel(0);
  half.crop = IndexBox{{20, 0, 0}, {39, 39, 39}};
  const SurfaceQuality h = check(*extract(im, half).mesh);
  EXPECT_NEAR(h.volume, exact / 2, 0.08 * exact / 2);
  BoundingBox world;
  world.extend(im.worldPoint(20, 0, 0));
  world.extend(im.worldPoint(39, 39, 39));
  const auto box = indexBoxOf(im, world);
  ASSERT_TRUE(box);
  EXPECT_EQ(box->lo, (std::array<int, 3>{20, 0, 0}));
  EXPECT_EQ(box->hi, (std::array<int, 3>{39, 39, 39}));
  IndexBox outside{{50, 0, 0}, {60, 5, 5}};
  IsosurfaceOptions bad = atLevel(0);
  bad.crop = outside;
  EXPECT_THROW(extract(im, bad), ParamError);
}

TEST(Isosurface, EveryVolumeOfSharedDataGivesAClosedSurface) {
  const auto data = test::sharedData();
  if (data.empty()) GTEST_SKIP() << "shared/data is not present";
  for (const char* name : {"EMD-3197.map", "EMD-3001.map", "niivue_torsoLabel.nii.gz", "niivue_mha.mha",
                           "matimage_densityMap1/densityMap1.mhd", "matimage_ratBrainMri_BRNOR39e5p1stack.tif",
                           "niivue_enh_multiframe.dcm", "niivue_dicom_series_VS-SEG-001"}) {
    SCOPED_TRACE(name);
    auto im = readFile(data / "volume" / name).data.get<ImageVolume>();
    ASSERT_TRUE(im);
    const IsosurfaceResult r = extract(*im, {});
    const SurfaceQuality q = check(*r.mesh);
    EXPECT_GT(q.triangles, 100u);
    // The surface lies within the image's physical box (and its half-voxel padding).
    const BoundingBox image = im->bounds(), surface = r.mesh->bounds();
    const double slack = im->spacing.maxCoeff() * 1.01;
    EXPECT_TRUE((surface.min.array() >= image.min.array() - slack).all());
    EXPECT_TRUE((surface.max.array() <= image.max.array() + slack).all());
  }
  // One label of the torso segmentation.
  auto torso = readFile(data / "volume/niivue_torsoLabel.nii.gz").data.get<ImageVolume>();
  IsosurfaceOptions three;
  three.labels = {3};
  check(*extract(*torso, three).mesh);
}
