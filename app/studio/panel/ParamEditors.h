#pragma once
// One editor widget per declared stage parameter, chosen by its type: a check box for Bool, a
// spin box for Int and Real (with the declared range), a number with a "% of diagonal" /
// "absolute" unit for Length, a combo box for Choice and a line edit for String.

#include <bimesh/stage/Stage.h>

#include <QWidget>

namespace bimesh::studio {

class ParamEditor : public QWidget {
  Q_OBJECT
public:
  static ParamEditor* create(const StageInfo& info, const ParamSpec& spec, QWidget* parent = nullptr);

  const ParamSpec& spec() const { return spec_; }
  // The value as the stage gets it; a relative length is its text ("1.5%"), so a recorded
  // pipeline replays exactly what ran.
  virtual ParamValue value() const = 0;
  // Takes any value compatible with the type (numbers for lengths, text forms).
  virtual void setValue(const ParamValue& value) = 0;
  void reset() { setValue(spec_.defaultValue); }
  // The widget the user edits: QCheckBox, QSpinBox, QDoubleSpinBox, QComboBox or QLineEdit.
  virtual QWidget* editor() const = 0;
  // The bounding-box diagonal that relative lengths refer to, 0 when unknown.
  virtual void setReferenceDiagonal(double) {}

signals:
  void valueChanged();

protected:
  ParamEditor(ParamSpec spec, QWidget* parent);
  ParamSpec spec_;
};

// The tooltip of a parameter: its help, range, unit and default.
QString paramToolTip(const StageInfo& info, const ParamSpec& spec);

}  // namespace bimesh::studio
