#include "ui/TransformDialog.h"

#include "document/Transform.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace bimesh::studio {

TransformDialog::TransformDialog(const BoundingBox& bounds, QWidget* parent) : QDialog(parent), bounds_(bounds) {
  setWindowTitle(tr("Transform model"));
  auto* grid = new QGridLayout;
  const char* axes[3] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) grid->addWidget(new QLabel(QString::fromLatin1(axes[i]), this), 0, i + 1, Qt::AlignCenter);
  auto spin = [this](double lo, double hi, double value, const QString& suffix, int decimals) {
    auto* s = new QDoubleSpinBox(this);
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setValue(value);
    s->setSuffix(suffix);
    s->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    return s;
  };
  const double extent = std::max(1.0, bounds.diagonal());
  grid->addWidget(new QLabel(tr("Translate:"), this), 1, 0);
  grid->addWidget(new QLabel(tr("Rotate:"), this), 2, 0);
  grid->addWidget(new QLabel(tr("Scale:"), this), 3, 0);
  for (int i = 0; i < 3; ++i) {
    t_[i] = spin(-1e3 * extent, 1e3 * extent, 0, QString(), 6);
    r_[i] = spin(-360, 360, 0, QStringLiteral("°"), 3);
    s_[i] = spin(-1e6, 1e6, 1, QString(), 6);
    grid->addWidget(t_[i], 1, i + 1);
    grid->addWidget(r_[i], 2, i + 1);
    grid->addWidget(s_[i], 3, i + 1);
  }
  uniform_ = new QCheckBox(tr("Same scale on every axis"), this);
  uniform_->setChecked(true);
  for (int i = 1; i < 3; ++i) s_[i]->setEnabled(false);
  connect(uniform_, &QCheckBox::toggled, this, [this](bool on) {
    for (int i = 1; i < 3; ++i) {
      s_[i]->setEnabled(!on);
      if (on) s_[i]->setValue(s_[0]->value());
    }
  });
  connect(s_[0], &QDoubleSpinBox::valueChanged, this, [this](double v) {
    if (uniform_->isChecked())
      for (int i = 1; i < 3; ++i) s_[i]->setValue(v);
  });
  auto* layout = new QVBoxLayout(this);
  auto* note = new QLabel(tr("Rotation and scaling are about the centre of the model's bounding box. The model's data "
                             "changes; Edit › Undo brings it back."),
                          this);
  note->setWordWrap(true);
  layout->addWidget(note);
  layout->addLayout(grid);
  layout->addWidget(uniform_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

Eigen::Matrix4d TransformDialog::transform() const {
  const Eigen::Vector3d t(t_[0]->value(), t_[1]->value(), t_[2]->value());
  const Eigen::Vector3d r(r_[0]->value(), r_[1]->value(), r_[2]->value());
  const Eigen::Vector3d s(s_[0]->value(), s_[1]->value(), s_[2]->value());
  return makeTransform(t, r, s, bounds_.empty() ? Vec3::Zero() : bounds_.center());
}

QString TransformDialog::description() const {
  QStringList parts;
  if (t_[0]->value() || t_[1]->value() || t_[2]->value())
    parts << tr("translate %1, %2, %3").arg(t_[0]->value()).arg(t_[1]->value()).arg(t_[2]->value());
  if (r_[0]->value() || r_[1]->value() || r_[2]->value())
    parts << tr("rotate %1°, %2°, %3°").arg(r_[0]->value()).arg(r_[1]->value()).arg(r_[2]->value());
  if (s_[0]->value() != 1 || s_[1]->value() != 1 || s_[2]->value() != 1)
    parts << tr("scale %1, %2, %3").arg(s_[0]->value()).arg(s_[1]->value()).arg(s_[2]->value());
  return parts.isEmpty() ? tr("Transform") : tr("Transform (%1)").arg(parts.join(QStringLiteral("; ")));
}

}  // namespace bimesh::studio
