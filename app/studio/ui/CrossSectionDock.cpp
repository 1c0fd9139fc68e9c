#include "ui/CrossSectionDock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bimesh::studio {

CrossSectionDock::CrossSectionDock(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout(this);
  enabled_ = new QCheckBox(tr("Cut the view"), this);
  enabled_->setObjectName(QStringLiteral("clipEnabled"));
  enabled_->setToolTip(tr("Hide everything in front of a plane"));
  form->addRow(enabled_);
  orientation_ = new QComboBox(this);
  orientation_->setObjectName(QStringLiteral("clipOrientation"));
  orientation_->addItems({tr("Along X"), tr("Along Y"), tr("Along Z"), tr("Facing the view"), tr("Custom direction")});
  form->addRow(tr("Normal:"), orientation_);
  azimuth_ = new QDoubleSpinBox(this);
  azimuth_->setRange(-180, 180);
  azimuth_->setSuffix(QStringLiteral("°"));
  azimuth_->setToolTip(tr("Angle of the plane's normal about Z, from X"));
  elevation_ = new QDoubleSpinBox(this);
  elevation_->setRange(-90, 90);
  elevation_->setSuffix(QStringLiteral("°"));
  elevation_->setToolTip(tr("Angle of the plane's normal above the XY plane"));
  form->addRow(tr("Azimuth:"), azimuth_);
  form->addRow(tr("Elevation:"), elevation_);
  auto* useView = new QPushButton(tr("Take the view direction"), this);
  useView->setToolTip(tr("Set the normal to where the camera looks now"));
  form->addRow(useView);
  depth_ = new QSlider(Qt::Horizontal, this);
  depth_->setObjectName(QStringLiteral("clipDepth"));
  depth_->setRange(0, 1000);
  depth_->setValue(500);
  depthLabel_ = new QLabel(this);
  form->addRow(tr("Depth:"), depth_);
  form->addRow(QString(), depthLabel_);
  flip_ = new QCheckBox(tr("Keep the other side"), this);
  form->addRow(flip_);
  cells_ = new QCheckBox(tr("Show tetrahedra behind the plane as solid cells"), this);
  cells_->setObjectName(QStringLiteral("clipCells"));
  cells_->setChecked(true);
  cells_->setToolTip(tr("Otherwise a tet mesh is cut like a hollow surface"));
  form->addRow(cells_);
  auto* lookAtCut = new QPushButton(tr("Look at the cut face"), this);
  lookAtCut->setObjectName(QStringLiteral("lookAtCut"));
  lookAtCut->setToolTip(tr("Turn the camera to look straight along the plane's normal at the cut (and cut, if not yet)"));
  form->addRow(lookAtCut);

  auto changed = [this] { emitPlane(); };
  connect(enabled_, &QCheckBox::toggled, this, [this](bool on) {
    if (on) faceTheViewer();
    emitPlane();
  });
  connect(orientation_, &QComboBox::currentIndexChanged, this, [this] {
    const bool custom = orientation_->currentIndex() == 4;
    azimuth_->setEnabled(custom);
    elevation_->setEnabled(custom);
    // The normal points away from the viewer: the near half goes, the cut faces the camera.
    if (orientation_->currentIndex() == 3 && viewDirection_) frozenView_ = viewDirection_();
    faceTheViewer();
    emitPlane();
  });
  connect(useView, &QPushButton::clicked, this, [this] {
    if (!viewDirection_) return;
    const Vec3 n = viewDirection_();
    QSignalBlocker a(azimuth_), e(elevation_), o(orientation_);
    azimuth_->setValue(std::atan2(n.y(), n.x()) * 180.0 / M_PI);
    elevation_->setValue(std::asin(std::clamp(n.z(), -1.0, 1.0)) * 180.0 / M_PI);
    orientation_->setCurrentIndex(4);
    azimuth_->setEnabled(true);
    elevation_->setEnabled(true);
    emitPlane();
  });
  connect(lookAtCut, &QPushButton::clicked, this, [this] {
    if (!enabled_->isChecked()) enabled_->setChecked(true);
    // The kept half lies on the normal's side: looking along it faces the cut.
    emit viewAlongRequested(plane().normal);
  });
  connect(azimuth_, &QDoubleSpinBox::valueChanged, this, changed);
  connect(elevation_, &QDoubleSpinBox::valueChanged, this, changed);
  connect(depth_, &QSlider::valueChanged, this, changed);
  connect(flip_, &QCheckBox::toggled, this, changed);
  connect(cells_, &QCheckBox::toggled, this, changed);
  azimuth_->setEnabled(false);
  elevation_->setEnabled(false);
  emitPlane();
}

void CrossSectionDock::setBounds(const BoundingBox& b) {
  bounds_ = b;
  emitPlane();
}

void CrossSectionDock::setEnabledCut(bool on) { enabled_->setChecked(on); }
void CrossSectionDock::setOrientation(int index) { orientation_->setCurrentIndex(index); }
void CrossSectionDock::setDepth(double fraction) { depth_->setValue(int(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000))); }

void CrossSectionDock::faceTheViewer() {
  // An axis plane keeps the half away from the camera, so the cut faces the viewer; the sign
  // is fixed now and does not flip as the camera moves on.
  const int i = orientation_->currentIndex();
  if (i > 2 || !viewDirection_) return;
  axisSign_ = Vec3::Unit(i).dot(viewDirection_()) >= 0 ? 1.0 : -1.0;
}

Vec3 CrossSectionDock::normal() const {
  switch (orientation_->currentIndex()) {
    case 0: return axisSign_ * Vec3::UnitX();
    case 1: return axisSign_ * Vec3::UnitY();
    case 2: return axisSign_ * Vec3::UnitZ();
    case 3: return frozenView_.normalized();
    default: {
      const double az = azimuth_->value() * M_PI / 180.0, el = elevation_->value() * M_PI / 180.0;
      return Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    }
  }
}

ClipPlane CrossSectionDock::plane() const {
  ClipPlane p;
  p.enabled = enabled_->isChecked() && !bounds_.empty();
  p.cells = cells_->isChecked();
  Vec3 n = normal();
  double lo = 0, hi = 0;
  if (!bounds_.empty()) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (int i = 0; i < 8; ++i) {
      const Vec3 c(i & 1 ? bounds_.max.x() : bounds_.min.x(), i & 2 ? bounds_.max.y() : bounds_.min.y(), i & 4 ? bounds_.max.z() : bounds_.min.z());
      lo = std::min(lo, n.dot(c));
      hi = std::max(hi, n.dot(c));
    }
  }
  double offset = lo + (hi - lo) * depth_->value() / 1000.0;
  if (flip_->isChecked()) {
    n = -n;
    offset = -offset;
  }
  p.normal = n;
  p.offset = offset;
  return p;
}

void CrossSectionDock::emitPlane() {
  const ClipPlane p = plane();
  depthLabel_->setText(tr("offset %1 along (%2, %3, %4)")
                           .arg(p.offset, 0, 'g', 5)
                           .arg(p.normal.x(), 0, 'f', 2)
                           .arg(p.normal.y(), 0, 'f', 2)
                           .arg(p.normal.z(), 0, 'f', 2));
  emit planeChanged(p);
}

}  // namespace bimesh::studio
