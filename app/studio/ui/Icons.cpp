#include "ui/Icons.h"

#include <QApplication>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <QStyle>

#include <cmath>
#include <functional>

namespace bimesh::studio::icons {

namespace {

constexpr int kSize = 64;
const QColor kInk(0x37, 0x47, 0x4f);
const QColor kFill(0xd8, 0xb3, 0x6a);
const QColor kAccent(0x1e, 0x88, 0xe5);

QIcon paint(const std::function<void(QPainter&)>& draw) {
  QPixmap pm(kSize, kSize);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  draw(p);
  return QIcon(pm);
}

// A triangle pair (a quad split along its diagonal), the motif of the display modes.
QPolygonF quad() { return QPolygonF({QPointF(10, 50), QPointF(30, 12), QPointF(56, 18), QPointF(44, 54)}); }

void drawMesh(QPainter& p, bool faces, bool edges, bool points) {
  const QPolygonF q = quad();
  if (faces) {
    p.setPen(Qt::NoPen);
    p.setBrush(kFill);
    p.drawPolygon(q);
  }
  if (edges) {
    p.setPen(QPen(kInk, 3));
    p.setBrush(Qt::NoBrush);
    p.drawPolygon(q);
    p.drawLine(q[0], q[2]);
  }
  if (points) {
    p.setPen(Qt::NoPen);
    p.setBrush(kInk);
    for (const QPointF& c : q) p.drawEllipse(c, 5, 5);
  }
}

void drawCube(QPainter& p, int highlightFace) {
  const QPointF c(32, 34);
  const QPolygonF top({c + QPointF(0, -22), c + QPointF(20, -11), c, c + QPointF(-20, -11)});
  const QPolygonF left({c + QPointF(-20, -11), c, c + QPointF(0, 22), c + QPointF(-20, 11)});
  const QPolygonF right({c, c + QPointF(20, -11), c + QPointF(20, 11), c + QPointF(0, 22)});
  const QPolygonF faces[3] = {top, left, right};
  for (int i = 0; i < 3; ++i) {
    p.setBrush(i == highlightFace ? kAccent : QColor(0xcf, 0xd8, 0xdc));
    p.setPen(QPen(kInk, 2.5));
    p.drawPolygon(faces[i]);
  }
}

}  // namespace

QIcon named(const QString& name) {
  QStyle* style = QApplication::style();
  if (name == QLatin1String("points")) return paint([](QPainter& p) { drawMesh(p, false, false, true); });
  if (name == QLatin1String("edges")) return paint([](QPainter& p) { drawMesh(p, false, true, false); });
  if (name == QLatin1String("faces")) return paint([](QPainter& p) { drawMesh(p, true, false, false); });
  if (name == QLatin1String("faces-edges")) return paint([](QPainter& p) { drawMesh(p, true, true, false); });
  if (name == QLatin1String("flat") || name == QLatin1String("smooth")) {
    const bool smooth = name == QLatin1String("smooth");
    return paint([smooth](QPainter& p) {
      if (smooth) {
        QRadialGradient g(QPointF(24, 24), 30);
        g.setColorAt(0, Qt::white);
        g.setColorAt(1, kFill.darker(160));
        p.setBrush(g);
        p.setPen(Qt::NoPen);
        p.drawEllipse(QPointF(32, 32), 24, 24);
      } else {
        const QPointF c(32, 32);
        for (int i = 0; i < 6; ++i) {
          const double a0 = i * M_PI / 3, a1 = (i + 1) * M_PI / 3;
          p.setBrush(kFill.darker(100 + 18 * ((i + 2) % 6)));
          p.setPen(Qt::NoPen);
          p.drawPolygon(QPolygonF({c, c + 24 * QPointF(std::cos(a0), std::sin(a0)), c + 24 * QPointF(std::cos(a1), std::sin(a1))}));
        }
      }
    });
  }
  if (name == QLatin1String("bbox")) return paint([](QPainter& p) {
      p.setPen(QPen(kInk, 3, Qt::DashLine));
      p.setBrush(Qt::NoBrush);
      p.drawRect(10, 10, 44, 44);
      p.setPen(Qt::NoPen);
      p.setBrush(kFill);
      p.drawEllipse(QPointF(32, 32), 14, 12);
    });
  if (name == QLatin1String("fit")) return paint([](QPainter& p) {
      p.setPen(QPen(kInk, 4));
      for (int i = 0; i < 4; ++i) {
        p.save();
        p.translate(32, 32);
        p.rotate(90 * i);
        p.drawPolyline(QPolygonF({QPointF(-24, -12), QPointF(-24, -24), QPointF(-12, -24)}));
        p.restore();
      }
      p.setPen(Qt::NoPen);
      p.setBrush(kFill);
      p.drawEllipse(QPointF(32, 32), 11, 11);
    });
  if (name.startsWith(QLatin1String("view-"))) {
    const QString axis = name.mid(5);
    const int face = axis == QLatin1String("z") ? 0 : axis == QLatin1String("x") ? 2 : axis == QLatin1String("y") ? 1 : -1;
    return paint([face, axis](QPainter& p) {
      drawCube(p, face);
      if (face < 0) return;
      QFont f = p.font();
      f.setBold(true);
      f.setPixelSize(20);
      p.setFont(f);
      p.setPen(Qt::white);
      const QPointF at = face == 0 ? QPointF(25, 30) : face == 1 ? QPointF(15, 50) : QPointF(36, 50);
      p.drawText(at, axis.toUpper());
    });
  }
  if (name == QLatin1String("quality")) return paint([](QPainter& p) {
      const QColor c[4] = {QColor(0xd6, 0x27, 0x28), QColor(0xf5, 0x8c, 0x2d), QColor(0xfa, 0xdb, 0x4c), QColor(0x38, 0x7d, 0xc7)};
      for (int i = 0; i < 4; ++i) {
        p.setPen(Qt::NoPen);
        p.setBrush(c[i]);
        p.drawRect(8 + 12 * i, 56 - 10 * (i + 1), 10, 10 * (i + 1));
      }
    });
  if (name == QLatin1String("clip")) return paint([](QPainter& p) {
      p.setPen(Qt::NoPen);
      p.setBrush(kFill);
      p.drawPie(QRectF(8, 8, 48, 48), 90 * 16, 180 * 16);
      p.setBrush(QColor(0xb0, 0xbe, 0xc5));
      p.drawPie(QRectF(8, 8, 48, 48), -90 * 16, 180 * 16);
      p.setPen(QPen(QColor(0xf9, 0xa8, 0x25), 4));
      p.drawLine(32, 4, 32, 60);
    });
  if (name == QLatin1String("pick")) return paint([](QPainter& p) {
      drawMesh(p, true, true, false);
      p.setBrush(QColor(0xe5, 0x39, 0x35));
      p.setPen(QPen(kInk, 2));
      p.drawPolygon(QPolygonF({QPointF(30, 12), QPointF(56, 18), QPointF(10, 50)}));
    });
  if (name == QLatin1String("rectangle")) return paint([](QPainter& p) {
      drawMesh(p, true, true, false);
      p.setPen(QPen(QColor(0xe5, 0x39, 0x35), 3, Qt::DashLine));
      p.setBrush(Qt::NoBrush);
      p.drawRect(6, 6, 40, 36);
    });
  if (name == QLatin1String("brush")) return paint([](QPainter& p) {
      drawMesh(p, true, true, false);
      p.setPen(QPen(QColor(0xe5, 0x39, 0x35), 3));
      p.setBrush(QColor(0xe5, 0x39, 0x35, 90));
      p.drawEllipse(QPointF(36, 30), 16, 16);
    });
  if (name == QLatin1String("zoom-box")) return paint([](QPainter& p) {
      p.setPen(QPen(kInk, 3, Qt::DashLine));
      p.drawRect(6, 6, 34, 30);
      p.setPen(QPen(kInk, 5));
      p.drawEllipse(QPointF(34, 34), 12, 12);
      p.drawLine(QPointF(43, 43), QPointF(58, 58));
    });
  if (name == QLatin1String("navigate")) return paint([](QPainter& p) {
      p.setPen(QPen(kInk, 4));
      p.setBrush(Qt::NoBrush);
      p.drawArc(QRectF(10, 10, 44, 44), 30 * 16, 300 * 16);
      p.setBrush(kInk);
      p.drawPolygon(QPolygonF({QPointF(52, 16), QPointF(56, 30), QPointF(42, 26)}));
    });
  if (name == QLatin1String("grow") || name == QLatin1String("shrink")) {
    const bool grow = name == QLatin1String("grow");
    return paint([grow](QPainter& p) {
      p.setPen(Qt::NoPen);
      p.setBrush(QColor(0xe5, 0x39, 0x35, grow ? 255 : 110));
      p.drawEllipse(QPointF(32, 32), grow ? 22 : 12, grow ? 22 : 12);
      p.setBrush(QColor(0xe5, 0x39, 0x35, grow ? 110 : 255));
      p.drawEllipse(QPointF(32, 32), grow ? 12 : 22 - 10, grow ? 12 : 12);
      p.setPen(QPen(kInk, 3));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(QPointF(32, 32), 26, 26);
    });
  }
  if (name == QLatin1String("invert")) return paint([](QPainter& p) {
      p.setPen(QPen(kInk, 3));
      p.setBrush(QColor(0xe5, 0x39, 0x35));
      p.drawPie(QRectF(8, 8, 48, 48), 90 * 16, 180 * 16);
      p.setBrush(Qt::white);
      p.drawPie(QRectF(8, 8, 48, 48), -90 * 16, 180 * 16);
    });
  if (name == QLatin1String("transform")) return paint([](QPainter& p) {
      p.setPen(QPen(kInk, 4));
      p.drawLine(32, 6, 32, 58);
      p.drawLine(6, 32, 58, 32);
      p.setBrush(kInk);
      for (int i = 0; i < 4; ++i) {
        p.save();
        p.translate(32, 32);
        p.rotate(90 * i);
        p.drawPolygon(QPolygonF({QPointF(0, -28), QPointF(-7, -18), QPointF(7, -18)}));
        p.restore();
      }
    });
  if (name == QLatin1String("plugins")) return paint([](QPainter& p) {
      p.setPen(QPen(kInk, 3));
      p.setBrush(QColor(0x90, 0xca, 0xf9));
      QPainterPath path;
      path.addRoundedRect(QRectF(10, 18, 44, 36), 6, 6);
      path.addEllipse(QPointF(32, 16), 8, 8);
      p.drawPath(path.simplified());
    });
  if (name == QLatin1String("session")) return style->standardIcon(QStyle::SP_DirIcon);
  if (name == QLatin1String("pipeline")) return paint([](QPainter& p) {
      p.setPen(QPen(kInk, 3));
      p.setBrush(kFill);
      for (int i = 0; i < 3; ++i) p.drawRoundedRect(QRectF(4 + 20 * i, 24, 16, 16), 3, 3);
      p.drawLine(20, 32, 24, 32);
      p.drawLine(40, 32, 44, 32);
    });
  if (name == QLatin1String("delete")) return style->standardIcon(QStyle::SP_TrashIcon);
  if (name == QLatin1String("colour")) return swatch(kFill);
  return {};
}

QIcon category(const QString& category) {
  const QColor base = QColor::fromHsv(int(qHash(category) % 360), 110, 200);
  const QString letter = category.isEmpty() ? QStringLiteral("?") : category.left(1).toUpper();
  return paint([base, letter](QPainter& p) {
    p.setPen(Qt::NoPen);
    p.setBrush(base);
    p.drawRoundedRect(QRectF(4, 4, 56, 56), 12, 12);
    QFont f = p.font();
    f.setBold(true);
    f.setPixelSize(36);
    p.setFont(f);
    p.setPen(Qt::white);
    p.drawText(QRectF(4, 4, 56, 56), Qt::AlignCenter, letter);
  });
}

QIcon swatch(const QColor& color, bool visible) {
  return paint([color, visible](QPainter& p) {
    p.setPen(QPen(kInk, 3));
    p.setBrush(visible ? color : QColor(color.red(), color.green(), color.blue(), 60));
    p.drawRoundedRect(QRectF(8, 8, 48, 48), 10, 10);
  });
}

QIcon kind(DataKind kind) {
  switch (kind) {
    case DataKind::Surface: return named(QStringLiteral("faces-edges"));
    case DataKind::TetMesh: return paint([](QPainter& p) {
        p.setPen(QPen(kInk, 3));
        p.setBrush(kFill);
        const QPolygonF t({QPointF(32, 6), QPointF(58, 52), QPointF(6, 52)});
        p.drawPolygon(t);
        p.drawLine(QPointF(32, 6), QPointF(36, 38));
        p.drawLine(QPointF(36, 38), QPointF(58, 52));
        p.drawLine(QPointF(36, 38), QPointF(6, 52));
      });
    case DataKind::Selection: return named(QStringLiteral("pick"));
    case DataKind::Image: return paint([](QPainter& p) {
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) p.fillRect(8 + 12 * i, 8 + 12 * j, 11, 11, QColor::fromHsv(0, 0, 60 + 45 * ((i * 3 + j * 5) % 4)));
      });
    case DataKind::Molecule: return paint([](QPainter& p) {
        p.setPen(QPen(kInk, 3));
        p.drawLine(20, 20, 44, 44);
        p.drawLine(44, 44, 20, 50);
        p.setBrush(QColor(0xe5, 0x39, 0x35));
        p.drawEllipse(QPointF(20, 20), 10, 10);
        p.setBrush(QColor(0x1e, 0x88, 0xe5));
        p.drawEllipse(QPointF(44, 44), 10, 10);
        p.setBrush(Qt::white);
        p.drawEllipse(QPointF(20, 50), 7, 7);
      });
    case DataKind::None: break;
  }
  return {};
}

}  // namespace bimesh::studio::icons
