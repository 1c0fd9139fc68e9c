#pragma once
// Transform a model: translate, rotate (degrees about X, Y, Z) and scale about its centre. The
// result replaces the model's data as one undoable edit.

#include <bimesh/core/Geometry.h>

#include <Eigen/Core>
#include <QDialog>

class QCheckBox;
class QDoubleSpinBox;

namespace bimesh::studio {

class TransformDialog : public QDialog {
  Q_OBJECT
public:
  TransformDialog(const BoundingBox& bounds, QWidget* parent = nullptr);
  Eigen::Matrix4d transform() const;
  QString description() const;

private:
  BoundingBox bounds_;
  QDoubleSpinBox* t_[3];
  QDoubleSpinBox* r_[3];
  QDoubleSpinBox* s_[3];
  QCheckBox* uniform_;
};

}  // namespace bimesh::studio
