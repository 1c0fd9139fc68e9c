#include "panel/ParamEditors.h"

#include "StageText.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bimesh::studio {

namespace {

// Shows values without trailing zeros while keeping ten decimals of precision.
class CompactDoubleSpinBox : public QDoubleSpinBox {
public:
  using QDoubleSpinBox::QDoubleSpinBox;
  QString textFromValue(double value) const override {
    QString s = locale().toString(value, 'f', decimals());
    s.remove(locale().groupSeparator());
    const QString point = locale().decimalPoint();
    if (s.contains(point)) {
      while (s.endsWith(QLatin1Char('0'))) s.chop(1);
      if (s.endsWith(point)) s.chop(point.size());
    }
    return s;
  }
  // The default hints measure the widest value of the range with every decimal: far too wide.
  QSize minimumSizeHint() const override { return capped(QDoubleSpinBox::minimumSizeHint(), 6); }
  QSize sizeHint() const override { return capped(QDoubleSpinBox::sizeHint(), 10); }

private:
  QSize capped(QSize s, int digits) const {
    const int text = fontMetrics().horizontalAdvance(QString(digits, QLatin1Char('0')) + suffix());
    s.setWidth(std::min(s.width(), text + 36));
    return s;
  }
};

QString unitSuffix(const StageInfo& info, const ParamSpec& spec) {
  return spec.unit.empty() ? QString() : QLatin1Char(' ') + stageText(info, spec.unit);
}

double asNumber(const ParamValue& v, double fallback) {
  if (auto d = std::get_if<double>(&v)) return *d;
  if (auto i = std::get_if<std::int64_t>(&v)) return double(*i);
  if (auto l = std::get_if<Length>(&v)) return l->value;
  return fallback;
}

// A text value ("1.5%", "true") for a non-text parameter is parsed against the spec.
ParamValue parsedIfText(const ParamSpec& spec, const ParamValue& v) {
  if (auto s = std::get_if<std::string>(&v); s && spec.type != ParamType::String && spec.type != ParamType::Choice) {
    try {
      return parseParamValue(spec, *s);
    } catch (const std::exception&) {
      return spec.defaultValue;
    }
  }
  return v;
}

class BoolEditor : public ParamEditor {
public:
  BoolEditor(const StageInfo& info, ParamSpec spec, QWidget* parent) : ParamEditor(std::move(spec), parent) {
    box_ = new QCheckBox(this);
    layout()->addWidget(box_);
    connect(box_, &QCheckBox::toggled, this, &ParamEditor::valueChanged);
    reset();
  }
  ParamValue value() const override { return box_->isChecked(); }
  void setValue(const ParamValue& in) override {
    const ParamValue v = parsedIfText(spec_, in);
    if (auto b = std::get_if<bool>(&v)) box_->setChecked(*b);
    else if (auto i = std::get_if<std::int64_t>(&v)) box_->setChecked(*i != 0);
  }
  QWidget* editor() const override { return box_; }

private:
  QCheckBox* box_;
};

class IntEditor : public ParamEditor {
public:
  IntEditor(const StageInfo& info, ParamSpec spec, QWidget* parent) : ParamEditor(std::move(spec), parent) {
    spin_ = new QSpinBox(this);
    constexpr double lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
    spin_->setRange(int(std::clamp(spec_.min.value_or(lo), lo, hi)), int(std::clamp(spec_.max.value_or(hi), lo, hi)));
    spin_->setSuffix(unitSuffix(info, spec_));
    spin_->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    spin_->setAccelerated(true);
    layout()->addWidget(spin_);
    connect(spin_, &QSpinBox::valueChanged, this, &ParamEditor::valueChanged);
    reset();
  }
  ParamValue value() const override { return std::int64_t(spin_->value()); }
  void setValue(const ParamValue& in) override { spin_->setValue(int(std::llround(asNumber(parsedIfText(spec_, in), spin_->value())))); }
  QWidget* editor() const override { return spin_; }

private:
  QSpinBox* spin_;
};

class RealEditor : public ParamEditor {
public:
  RealEditor(const StageInfo& info, ParamSpec spec, QWidget* parent) : ParamEditor(std::move(spec), parent) {
    spin_ = new CompactDoubleSpinBox(this);
    spin_->setDecimals(10);
    spin_->setRange(spec_.min.value_or(-1e12), spec_.max.value_or(1e12));
    spin_->setSuffix(unitSuffix(info, spec_));
    spin_->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    spin_->setAccelerated(true);
    layout()->addWidget(spin_);
    connect(spin_, &QDoubleSpinBox::valueChanged, this, &ParamEditor::valueChanged);
    reset();
  }
  ParamValue value() const override { return spin_->value(); }
  void setValue(const ParamValue& in) override { spin_->setValue(asNumber(parsedIfText(spec_, in), spin_->value())); }
  QWidget* editor() const override { return spin_; }

private:
  QDoubleSpinBox* spin_;
};

class LengthEditor : public ParamEditor {
public:
  LengthEditor(const StageInfo& info, ParamSpec spec, QWidget* parent) : ParamEditor(std::move(spec), parent) {
    spin_ = new CompactDoubleSpinBox(this);
    spin_->setDecimals(10);
    spin_->setRange(spec_.min && *spec_.min >= 0 ? 0.0 : -1e12, 1e12);
    spin_->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    unit_ = new QComboBox(this);
    unit_->setObjectName(QStringLiteral("unit"));
    // Short unit names, so that the combo box gets the width of its text in a narrow panel (the
    // spin box takes what is left); the long ones are the items' tooltips.
    unit_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    unit_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
    unit_->addItem(tr("% diag."), true);
    unit_->setItemData(0, tr("Percent of the bounding-box diagonal of the first input"), Qt::ToolTipRole);
    unit_->addItem(spec_.unit.empty() ? tr("absolute") : stageText(info, spec_.unit), false);
    unit_->setItemData(1, tr("Absolute, in the units of the input's coordinates"), Qt::ToolTipRole);
    unit_->setToolTip(tr("Relative lengths are a percentage of the bounding-box diagonal of the first input, "
                         "resolved when the stage runs, so a recorded pipeline suits other inputs too."));
    hint_ = new QLabel(this);
    hint_->setObjectName(QStringLiteral("hint"));
    hint_->setEnabled(false);
    hint_->hide();
    // Number and unit on one line, what it means for the current input under them.
    auto* outer = qobject_cast<QHBoxLayout*>(layout());
    auto* column = new QVBoxLayout;
    column->setSpacing(0);
    auto* row = new QHBoxLayout;
    row->addWidget(spin_, 1);
    row->addWidget(unit_);
    column->addLayout(row);
    column->addWidget(hint_);
    outer->addLayout(column, 1);
    connect(spin_, &QDoubleSpinBox::valueChanged, this, [this] { updateHint(); emit valueChanged(); });
    connect(unit_, &QComboBox::currentIndexChanged, this, [this] { updateHint(); emit valueChanged(); });
    reset();
  }
  bool relative() const { return unit_->currentData().toBool(); }
  ParamValue value() const override {
    if (!relative()) return Length{spin_->value(), false};
    return QString::number(spin_->value(), 'g', QLocale::FloatingPointShortest).toStdString() + "%";
  }
  void setValue(const ParamValue& in) override {
    const ParamValue v = parsedIfText(spec_, in);
    if (auto l = std::get_if<Length>(&v)) {
      unit_->setCurrentIndex(l->relative ? 0 : 1);
      spin_->setValue(l->relative ? l->value * 100.0 : l->value);
    } else {
      unit_->setCurrentIndex(1);
      spin_->setValue(asNumber(v, spin_->value()));
    }
  }
  QWidget* editor() const override { return spin_; }
  void setReferenceDiagonal(double d) override {
    diagonal_ = d;
    updateHint();
  }

private:
  void updateHint() {
    hint_->setVisible(diagonal_ > 0);
    if (diagonal_ <= 0) return;
    hint_->setText(relative() ? tr("= %1 for the current input").arg(spin_->value() / 100.0 * diagonal_, 0, 'g', 4)
                              : tr("= %1% of its diagonal").arg(spin_->value() / diagonal_ * 100.0, 0, 'g', 4));
  }
  QDoubleSpinBox* spin_;
  QComboBox* unit_;
  QLabel* hint_;
  double diagonal_ = 0;
};

class ChoiceEditor : public ParamEditor {
public:
  ChoiceEditor(const StageInfo& info, ParamSpec spec, QWidget* parent) : ParamEditor(std::move(spec), parent) {
    combo_ = new QComboBox(this);
    combo_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    combo_->setMinimumContentsLength(10);
    for (const Choice& c : spec_.choices) {
      combo_->addItem(stageText(info, c.label.empty() ? c.value : c.label), QString::fromStdString(c.value));
      if (!c.help.empty()) combo_->setItemData(combo_->count() - 1, stageText(info, c.help), Qt::ToolTipRole);
    }
    layout()->addWidget(combo_);
    connect(combo_, &QComboBox::currentIndexChanged, this, &ParamEditor::valueChanged);
    reset();
  }
  ParamValue value() const override { return combo_->currentData().toString().toStdString(); }
  void setValue(const ParamValue& v) override {
    if (auto s = std::get_if<std::string>(&v)) {
      const int i = combo_->findData(QString::fromStdString(*s));
      if (i >= 0) combo_->setCurrentIndex(i);
    }
  }
  QWidget* editor() const override { return combo_; }

private:
  QComboBox* combo_;
};

class StringEditor : public ParamEditor {
public:
  StringEditor(const StageInfo& info, ParamSpec spec, QWidget* parent) : ParamEditor(std::move(spec), parent) {
    edit_ = new QLineEdit(this);
    layout()->addWidget(edit_);
    connect(edit_, &QLineEdit::textChanged, this, &ParamEditor::valueChanged);
    reset();
  }
  ParamValue value() const override { return edit_->text().toStdString(); }
  void setValue(const ParamValue& v) override { edit_->setText(QString::fromStdString(formatParamValue(v))); }
  QWidget* editor() const override { return edit_; }

private:
  QLineEdit* edit_;
};

}  // namespace

ParamEditor::ParamEditor(ParamSpec spec, QWidget* parent) : QWidget(parent), spec_(std::move(spec)) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  setObjectName(QStringLiteral("param_") + QString::fromStdString(spec_.key));
}

ParamEditor* ParamEditor::create(const StageInfo& info, const ParamSpec& spec, QWidget* parent) {
  ParamEditor* e = nullptr;
  switch (spec.type) {
    case ParamType::Bool: e = new BoolEditor(info, spec, parent); break;
    case ParamType::Int: e = new IntEditor(info, spec, parent); break;
    case ParamType::Real: e = new RealEditor(info, spec, parent); break;
    case ParamType::Length: e = new LengthEditor(info, spec, parent); break;
    case ParamType::Choice: e = new ChoiceEditor(info, spec, parent); break;
    case ParamType::String: e = new StringEditor(info, spec, parent); break;
  }
  e->setToolTip(paramToolTip(info, spec));
  e->editor()->setToolTip(e->toolTip());
  return e;
}

QString paramToolTip(const StageInfo& info, const ParamSpec& spec) {
  QStringList lines;
  if (!spec.help.empty()) lines << stageText(info, spec.help).toHtmlEscaped();
  const QString unit = spec.unit.empty() ? QString() : QLatin1Char(' ') + stageText(info, spec.unit);
  auto num = [](double v) { return QString::number(v, 'g', 10); };
  if (spec.min && spec.max) lines << QObject::tr("Range: %1 to %2%3").arg(num(*spec.min), num(*spec.max), unit);
  else if (spec.min) lines << QObject::tr("At least %1%2").arg(num(*spec.min), unit);
  else if (spec.max) lines << QObject::tr("At most %1%2").arg(num(*spec.max), unit);
  if (spec.type == ParamType::Length)
    lines << QObject::tr("A length in the input's units, or a percentage of its bounding-box diagonal");
  lines << QObject::tr("Default: %1").arg(describeValue(spec.defaultValue).toHtmlEscaped());
  lines << QStringLiteral("<i>%1</i>").arg(QString::fromStdString(spec.key));
  return QStringLiteral("<p>") + lines.join(QStringLiteral("<br>")) + QStringLiteral("</p>");
}

}  // namespace bimesh::studio
