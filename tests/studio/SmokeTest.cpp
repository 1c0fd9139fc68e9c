// Smoke test of the whole application under Xvfb with Mesa's software OpenGL: open the example,
// run a stage through the generated panel, capture the Qt3D viewport and check that the image
// shows the background where it should (corners) and a shaded mesh in the middle; then colour
// by quality and cut the view, and check again; an image shows three grey slices.
#include "Studio.h"
#include "panel/StagePanel.h"
#include "ui/CrossSectionDock.h"
#include "selection/SelectionController.h"
#include "ui/MainWindow.h"
#include "ui/ModelsDock.h"
#include "viewport/Viewport.h"

#include <bimesh/image/ImageVolume.h>

#include <QApplication>
#include <QPushButton>
#include <QUndoStack>
#include <QSet>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace bimesh;
using namespace bimesh::studio;

namespace {

int failures = 0;
void check(bool ok, const QString& what) {
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", qPrintable(what));
  if (!ok) ++failures;
}

bool near(QRgb a, QColor b, int tolerance) {
  return std::abs(qRed(a) - b.red()) <= tolerance && std::abs(qGreen(a) - b.green()) <= tolerance &&
         std::abs(qBlue(a) - b.blue()) <= tolerance;
}

// The background is a vertical gradient from `top` to `bottom`.
QColor backgroundAt(int y, int height, const QColor& top, const QColor& bottom) {
  const double t = height > 1 ? double(y) / (height - 1) : 0;
  return QColor(int(top.red() + (bottom.red() - top.red()) * t), int(top.green() + (bottom.green() - top.green()) * t),
                int(top.blue() + (bottom.blue() - top.blue()) * t));
}

struct FrameStats {
  double meshFraction = 0;   // pixels that are not background
  int colours = 0;           // distinct colours among them (shading makes many)
  int reddish = 0;           // strongly red pixels (bad elements under quality colouring)
  int bluish = 0;            // bluer than red: the inside of the tan example seen through a cut
  bool cornersAreBackground = false;
};

FrameStats analyze(const QImage& img) {
  const QColor top(0x5b, 0x63, 0x78), bottom(0x1f, 0x23, 0x2d);
  FrameStats s;
  const int w = img.width(), h = img.height();
  int corners = 0;
  for (auto [x, y] : {std::pair{2, 2}, {w - 3, 2}, {2, h - 3}, {w - 3, h - 3}})
    if (near(img.pixel(x, y), backgroundAt(y, h, top, bottom), 14)) ++corners;
  s.cornersAreBackground = corners == 4;
  QSet<QRgb> colours;
  qint64 mesh = 0;
  for (int y = 0; y < h; y += 2)
    for (int x = 0; x < w; x += 2) {
      const QRgb p = img.pixel(x, y);
      if (near(p, backgroundAt(y, h, top, bottom), 14)) continue;
      ++mesh;
      colours.insert(p & 0xfff0f0f0);
      if (qRed(p) > 150 && qGreen(p) < 90 && qBlue(p) < 90) ++s.reddish;
      if (qBlue(p) > qRed(p) + 10) ++s.bluish;
    }
  s.meshFraction = double(mesh) / (double(w / 2) * double(h / 2));
  s.colours = colours.size();
  return s;
}

QImage settledFrame(MainWindow& window) {
  if (!QTest::qWaitFor([&] { return !window.viewport()->isBusy(); }, 60000)) qWarning("the viewport is still busy after 60 s");
  QTest::qWait(300);
  window.viewport()->grabFrame(10000);  // the first frame after new geometry may predate it
  return window.viewport()->grabFrame(10000);
}

void save(const QImage& img, const char* name) {
  if (const char* dir = std::getenv("BIMESH_SMOKE_OUTPUT")) img.save(QString::fromLocal8Bit(dir) + QLatin1Char('/') + QLatin1String(name));
}

}  // namespace

int main(int argc, char** argv) {
  if (!qEnvironmentVariableIsSet("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("bimesh-tests"));
  QStandardPaths::setTestModeEnabled(true);
  QSettings().clear();  // test settings persist between runs; every run starts fresh
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s EXAMPLE.off\n", argv[0]);
    return 2;
  }
  Studio studio;
  MainWindow window(studio);
  window.resize(1200, 760);
  window.show();
  check(QTest::qWaitForWindowExposed(&window, 10000), QStringLiteral("the main window is shown"));

  bool opened = false;
  QObject::connect(&studio, &Studio::fileOpened, [&] { opened = true; });
  window.openPaths({QString::fromLocal8Bit(argv[1])});
  check(QTest::qWaitFor([&] { return opened; }, 30000), QStringLiteral("the example opens"));
  if (!opened) return 1;

  const QImage first = settledFrame(window);
  check(!first.isNull(), QStringLiteral("the viewport renders a frame (%1x%2)").arg(first.width()).arg(first.height()));
  if (first.isNull()) return 1;
  save(first, "opened.png");
  FrameStats s = analyze(first);
  check(s.cornersAreBackground, QStringLiteral("the corners show the background gradient"));
  check(s.meshFraction > 0.03 && s.meshFraction < 0.9, QStringLiteral("the mesh covers %1% of the view").arg(100 * s.meshFraction, 0, 'f', 1));
  check(s.colours > 30, QStringLiteral("the mesh is shaded (%1 distinct colours)").arg(s.colours));

  // Run a stage through the generated panel.
  window.showStage(QStringLiteral("mesh.convert"));
  StagePanel* panel = window.stagePanel();
  check(panel->stageId() == QStringLiteral("mesh.convert"), QStringLiteral("the panel shows mesh.convert"));
  bool finished = false, committed = false;
  QObject::connect(&studio.runner(), &StageRunner::jobFinished, [&](StageJob*, bool c) {
    finished = true;
    committed = c;
  });
  QTest::mouseClick(panel->runButton(), Qt::LeftButton);
  check(QTest::qWaitFor([&] { return finished; }, 30000) && committed, QStringLiteral("the stage ran and its result was committed"));
  check(studio.document().models().size() == 2, QStringLiteral("the result is a second model"));
  const QImage second = settledFrame(window);
  save(second, "after-stage.png");
  s = analyze(second);
  check(s.cornersAreBackground && s.meshFraction > 0.03, QStringLiteral("the result is drawn (%1%)").arg(100 * s.meshFraction, 0, 'f', 1));

  // Quality colours: most triangles of this contour-tiled surface have an angle under 10°.
  window.viewport()->setQualityColors(true);
  QTest::qWait(200);
  const QImage quality = settledFrame(window);
  save(quality, "quality.png");
  s = analyze(quality);
  check(s.reddish > 500, QStringLiteral("quality colouring shows bad triangles in red (%1 pixels)").arg(s.reddish));

  // A cross-section facing the viewer removes the near half; the inside of the far half must
  // show through it, tinted (Qt3D culls back faces by default: the cut would look hollow).
  // Only the result, in a warm colour, so that the cool inside tint can be counted.
  window.viewport()->setQualityColors(false);
  studio.document().setVisible(studio.document().models().front().id, false);
  studio.document().setColor(studio.document().models().back().id, QColor(0xd0, 0x90, 0x50));
  const int bluishBefore = analyze(settledFrame(window)).bluish;
  const double before = s.meshFraction;
  window.crossSectionDock()->setOrientation(3);  // facing the view: the near half goes
  window.crossSectionDock()->setDepth(0.5);
  window.crossSectionDock()->setEnabledCut(true);
  const QImage cut = settledFrame(window);
  save(cut, "cut.png");
  s = analyze(cut);
  check(s.cornersAreBackground && s.meshFraction > 0.5 * before,
        QStringLiteral("the cut surface shows its far half, not a hollow sliver (%1% of the view, %2% before)")
            .arg(100 * s.meshFraction, 0, 'f', 1)
            .arg(100 * before, 0, 'f', 1));
  check(bluishBefore < 50 && s.bluish > 2000,
        QStringLiteral("through the cut the inside shows, tinted (%1 sampled pixels, %2 before the cut)").arg(s.bluish).arg(bluishBefore));

  // Face selection with the mouse on the result surface: a rectangle, then a click that
  // replaces it with one face; each is one undo step.
  window.crossSectionDock()->setEnabledCut(false);
  studio.document().undoStack()->undo();  // the colour
  studio.document().undoStack()->undo();  // the visibility
  const ModelId result = studio.document().models().back().id;
  window.modelsDock()->setCurrentModel(result);
  window.viewport()->setTool(Viewport::Tool::RectangleSelect);
  QWindow* gl = window.viewport()->renderWindow();
  const QSize size = gl->size();
  settledFrame(window);
  QTest::mousePress(gl, Qt::LeftButton, {}, QPoint(size.width() / 5, size.height() / 10));
  for (int i = 1; i <= 10; ++i)
    QTest::mouseMove(gl, QPoint(size.width() / 5 + i * size.width() * 3 / 50, size.height() / 10 + i * size.height() * 8 / 100));
  QTest::mouseRelease(gl, Qt::LeftButton, {}, QPoint(size.width() * 4 / 5, size.height() * 9 / 10));
  auto selected = [&] {
    auto sel = window.selection()->selectionOf(result);
    return sel ? sel->faces.size() : std::size_t(0);
  };
  const std::size_t boxed = selected();
  check(boxed > 500, QStringLiteral("a rectangle drag selects the faces facing the camera (%1)").arg(boxed));
  window.viewport()->setTool(Viewport::Tool::PickFaces);
  QTest::mouseClick(gl, Qt::LeftButton, {}, QPoint(size.width() / 2, size.height() / 2));
  check(selected() == 1, QStringLiteral("a click picks one face (%1)").arg(selected()));
  studio.document().undoStack()->undo();
  check(selected() == boxed, QStringLiteral("undo brings the rectangle selection back"));
  const QImage picked = settledFrame(window);
  save(picked, "selection.png");
  window.viewport()->setTool(Viewport::Tool::Navigate);

  // An image shows three orthogonal grey slices through its middle, not only its box.
  {
    Document& doc = studio.document();
    for (const Model& m : doc.models())
      if (m.data.kind() != DataKind::Selection) doc.setVisible(m.id, false);
    auto image = std::make_shared<ImageVolume>();
    image->dims = {40, 32, 24};
    image->spacing = Vec3(1.0, 1.25, 1.5);
    image->voxels.resize(image->voxelCount());
    for (int k = 0; k < 24; ++k)
      for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 40; ++i)
          image->voxels[image->index(i, j, k)] = float(std::exp(-((i - 20) * (i - 20) + (j - 16) * (j - 16) + (k - 12) * (k - 12)) / 150.0));
    Model m;
    m.name = QStringLiteral("blob");
    m.data = Data(std::shared_ptr<const ImageVolume>(image));
    m.color = Qt::white;
    const ModelId id = doc.addModel(m, QStringLiteral("Add a blob"));
    window.modelsDock()->setCurrentModel(id);
    window.viewport()->setStandardView(Viewport::StandardView::Isometric);
    auto greys = [](const QImage& img, int* levels) {
      QSet<int> seen;
      qint64 n = 0;
      const QColor top(0x5b, 0x63, 0x78), bottom(0x1f, 0x23, 0x2d);
      for (int y = 0; y < img.height(); y += 2)
        for (int x = 0; x < img.width(); x += 2) {
          const QRgb p = img.pixel(x, y);
          if (near(p, backgroundAt(y, img.height(), top, bottom), 14)) continue;
          if (std::abs(qRed(p) - qGreen(p)) > 3 || std::abs(qGreen(p) - qBlue(p)) > 3) continue;
          ++n;
          seen.insert(qGreen(p));
        }
      *levels = seen.size();
      return double(n) / (double(img.width() / 2) * double(img.height() / 2));
    };
    const QImage sliced = settledFrame(window);
    save(sliced, "image-slices.png");
    int levels = 0;
    const double covered = greys(sliced, &levels);
    check(analyze(sliced).cornersAreBackground && covered > 0.1 && levels > 60,
          QStringLiteral("an image shows its slices in grey (%1% of the view, %2 grey levels)").arg(100 * covered, 0, 'f', 1).arg(levels));
    ImageSlices off = window.viewport()->imageSlices(id);
    off.visible = false;
    window.viewport()->setImageSlices(id, off);
    const double boxOnly = greys(settledFrame(window), &levels);
    check(boxOnly < 0.02, QStringLiteral("without its slices only its box is left (%1% of the view)").arg(100 * boxOnly, 0, 'f', 1));
  }

  std::printf("%d failure(s)\n", failures);
  studio.document().undoStack()->setClean();  // no "save the session?" question on close
  window.close();
  return failures == 0 ? 0 : 1;
}
