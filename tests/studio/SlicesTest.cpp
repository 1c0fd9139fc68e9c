// Images are shown as three orthogonal grey slices: the grey images and where they lie, and the
// sliders beside the information that move them. Offscreen: the pixels on screen are the smoke
// test's.
#include "StudioTestSupport.h"

#include "ui/ImageSlicesBox.h"
#include "ui/InfoDock.h"
#include "ui/MainWindow.h"
#include "ui/ModelsDock.h"
#include "viewport/SliceImages.h"
#include "viewport/Viewport.h"

#include <bimesh/image/ImageVolume.h>

#include <QLoggingCategory>
#include <QSlider>

using namespace bimesh;
using namespace bimesh::studio;

namespace {

// Two Gaussian blobs, as in support::writeBlobMap: centres (9, 11, 12) and (15, 12, 12).
std::shared_ptr<const ImageVolume> blobs(std::optional<double> level = {}) {
  auto image = std::make_shared<ImageVolume>();
  image->dims = {24, 20, 16};
  image->spacing = Vec3(2.0, 1.0, 0.5);
  image->origin = Vec3(10, 0, -4);
  image->voxels.resize(image->voxelCount());
  image->recommendedLevel = level;
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 24; ++i) {
        auto blob = [&](double x, double y, double z) { return std::exp(-((i - x) * (i - x) + (j - y) * (j - y) + (k - z) * (k - z)) / 8.0); };
        image->voxels[image->index(i, j, k)] = float(blob(9, 11, 12) + blob(15, 12, 8));
      }
  return image;
}

int grey(const QImage& image, int column, int row) { return qGray(image.pixel(column, row)); }

}  // namespace

class SlicesTest : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    if (!qEnvironmentVariableIsSet("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");
    QLoggingCategory::setFilterRules(QStringLiteral("Qt3D.Renderer.OpenGL.Backend.warning=false"));
  }

  void greyImagesOfTheSlices() {
    const auto image = blobs();
    const GreyWindow window = greyWindow(*image);
    QVERIFY(window.lo < window.hi);
    QVERIFY(window.hi < 1.0);  // the 99th percentile, below the blobs' peaks

    // Across Z at the first blob's centre: columns are x, rows y.
    const QImage z = sliceImage(*image, 2, 12, window);
    QCOMPARE(z.size(), QSize(24, 20));
    QCOMPARE(z.format(), QImage::Format_Grayscale8);
    QCOMPARE(grey(z, 9, 11), 255);
    QCOMPARE(grey(z, 0, 0), 0);
    QVERIFY(grey(z, 15, 12) < 128);  // the second blob's centre is at z = 8, off this slice
    // Across X at x = 15: columns y, rows z; the second blob, not the first.
    const QImage x = sliceImage(*image, 0, 15, window);
    QCOMPARE(x.size(), QSize(20, 16));
    QCOMPARE(grey(x, 12, 8), 255);
    QVERIFY(grey(x, 11, 12) < 128);  // the first blob is at x = 9
    // Across Y, through the middle by default (-1, or out of range): index 10.
    QCOMPARE(sliceIndex(*image, 1, -1), 10);
    QCOMPARE(sliceIndex(*image, 1, 99), 10);
    const QImage y = sliceImage(*image, 1, -1, window);
    QCOMPARE(y.size(), QSize(24, 16));
    QVERIFY(grey(y, 9, 12) > 200);
    QVERIFY(grey(y, 9, 12) > grey(y, 9, 4));

    // A map's contour level is white: its inside is what its iso-surface encloses.
    const GreyWindow level = greyWindow(*blobs(0.5));
    QCOMPARE(level.hi, 0.5);
    const QImage atLevel = sliceImage(*blobs(0.5), 2, 12, level);
    QCOMPARE(grey(atLevel, 9, 11), 255);
    QCOMPARE(grey(atLevel, 11, 11), 255);  // 0.62, above the level
    QVERIFY(grey(atLevel, 13, 11) > 60 && grey(atLevel, 13, 11) < 160);  // 0.21 of 0.5
  }

  void slicesLieWhereTheirVoxelsAre() {
    const auto image = blobs();
    // Across Z at k = 12: z = -4 + 12 * 0.5 = 2, corners at the corner voxels' centres.
    const auto z = sliceCorners(*image, 2, 12);
    QCOMPARE(z[0], Vec3(10, 0, 2));
    QCOMPARE(z[1], Vec3(10 + 23 * 2.0, 0, 2));
    QCOMPARE(z[2], Vec3(10 + 23 * 2.0, 19, 2));
    QCOMPARE(z[3], Vec3(10, 19, 2));
    const auto x = sliceCorners(*image, 0, -1);  // the middle: i = 12
    QCOMPARE(x[0], Vec3(34, 0, -4));
    QCOMPARE(x[2], Vec3(34, 19, -4 + 15 * 0.5));
    const BoundingBox b = Data(image).bounds();
    for (int axis = 0; axis < 3; ++axis)
      for (const Vec3& c : sliceCorners(*image, axis, 0))
        QVERIFY((c.array() >= b.min.array()).all() && (c.array() <= b.max.array()).all());
  }

  void slidersMoveTheSlicesOfTheCurrentImage() {
    const auto dir = support::scratch("slices");
    Studio studio(Studio::Plugins::None);
    MainWindow w(studio);
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* box = w.findChild<ImageSlicesBox*>(QStringLiteral("imageSlices"));
    QVERIFY(box);
    QVERIFY(!box->isVisible());

    const ModelId map = support::openAndWait(studio, support::writeBlobMap(dir));  // 24³ voxels
    QVERIFY(map);
    QVERIFY(QTest::qWaitFor([&] { return box->model() == map; }, 5000));
    QVERIFY(box->isVisible());
    for (int axis = 0; axis < 3; ++axis) {
      QCOMPARE(box->slider(axis)->minimum(), 0);
      QCOMPARE(box->slider(axis)->maximum(), 23);
      QCOMPARE(box->slider(axis)->value(), 12);  // through the middle
    }
    QCOMPARE(w.viewport()->imageSlices(map), ImageSlices{});

    box->slider(2)->setValue(5);
    QCOMPARE(w.viewport()->imageSlices(map).index, (std::array<int, 3>{12, 12, 5}));
    QVERIFY(w.viewport()->imageSlices(map).visible);
    box->setChecked(false);
    QVERIFY(!w.viewport()->imageSlices(map).visible);
    QVERIFY(!box->slider(0)->isEnabled());
    box->setChecked(true);

    // A surface: no slices to move. Back on the map: where they were.
    const ModelId sphere = support::openAndWait(studio, support::writeSphere(dir));
    QVERIFY(QTest::qWaitFor([&] { return box->model() == 0; }, 5000));
    QVERIFY(!box->isVisible());
    w.modelsDock()->setCurrentModel(map);
    QCOMPARE(box->model(), map);
    QVERIFY(box->isVisible());
    QCOMPARE(box->slider(2)->value(), 5);
    QCOMPARE(box->slider(0)->value(), 12);
    (void)sphere;
  }
};

BIMESH_STUDIO_TEST(SlicesTest, "slices");
#include "SlicesTest.moc"
