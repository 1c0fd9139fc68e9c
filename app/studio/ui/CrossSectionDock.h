#pragma once
// The cross-section controls: a clip plane along X, Y, Z, the view direction or any direction
// (azimuth, elevation), at any depth through the scene; tet meshes cut into solid cells.

#include "viewport/ViewOptions.h"

#include <QWidget>

#include <functional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace bimesh::studio {

class CrossSectionDock : public QWidget {
  Q_OBJECT
public:
  explicit CrossSectionDock(QWidget* parent = nullptr);
  void setBounds(const BoundingBox& bounds);
  // Asked for when the orientation is "view direction".
  void setViewDirectionSource(std::function<Vec3()> source) { viewDirection_ = std::move(source); }
  ClipPlane plane() const;
  void setEnabledCut(bool on);
  // Orientation presets: 0..2 = X, Y, Z; 3 = view direction; 4 = custom.
  void setOrientation(int index);
  void setDepth(double fraction);

signals:
  void planeChanged(const bimesh::studio::ClipPlane& plane);
  // "Look at the cut face": the camera should look along this direction (the plane's normal).
  void viewAlongRequested(const bimesh::Vec3& forward);

private:
  void emitPlane();
  void faceTheViewer();
  Vec3 normal() const;
  double axisSign_ = 1.0;
  BoundingBox bounds_;
  std::function<Vec3()> viewDirection_;
  Vec3 frozenView_ = Vec3::UnitX();
  QCheckBox* enabled_;
  QComboBox* orientation_;
  QDoubleSpinBox* azimuth_;
  QDoubleSpinBox* elevation_;
  QSlider* depth_;
  QLabel* depthLabel_;
  QCheckBox* flip_;
  QCheckBox* cells_;
};

}  // namespace bimesh::studio
