#include "panel/StagePanel.h"

#include "PipelineOrder.h"
#include "StageText.h"
#include "Studio.h"
#include "panel/ParamEditors.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QToolButton>
#include <QVBoxLayout>

namespace bimesh::studio {

StagePanel::StagePanel(Studio& studio, QWidget* parent) : QWidget(parent), studio_(studio) {
  auto* outer = new QVBoxLayout(this);
  stageBox_ = new QComboBox(this);
  stageBox_->setObjectName(QStringLiteral("stageSelector"));
  stageBox_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  stageBox_->setMinimumContentsLength(16);
  stageBox_->setToolTip(tr("The stage to run; every stage the loaded plugins provide"));
  for (const StagePtr& s : studio_.registry().stages()) {
    const StageInfo& info = s->info();
    stageBox_->addItem(QStringLiteral("%1 › %2").arg(stageCategory(info), stageTitle(info)), QString::fromStdString(info.id));
    stageBox_->setItemData(stageBox_->count() - 1, stageText(info, info.help), Qt::ToolTipRole);
  }
  outer->addWidget(stageBox_);
  help_ = new QLabel(this);
  help_->setWordWrap(true);
  help_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  outer->addWidget(help_);

  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  form_ = new QWidget(scroll);
  form_->setLayout(new QVBoxLayout);
  scroll->setWidget(form_);
  outer->addWidget(scroll, 1);

  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setVisible(false);
  outer->addWidget(progress_);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("status"));
  status_->setWordWrap(true);
  outer->addWidget(status_);
  auto* buttons = new QHBoxLayout;
  defaults_ = new QPushButton(tr("Defaults"), this);
  defaults_->setToolTip(tr("Set every parameter to its declared default"));
  run_ = new QPushButton(tr("Run"), this);
  run_->setObjectName(QStringLiteral("run"));
  run_->setDefault(true);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setObjectName(QStringLiteral("cancel"));
  cancel_->setEnabled(false);
  buttons->addWidget(defaults_);
  buttons->addStretch(1);
  buttons->addWidget(cancel_);
  buttons->addWidget(run_);
  outer->addLayout(buttons);

  connect(stageBox_, &QComboBox::currentIndexChanged, this, [this] { setStage(stageBox_->currentData().toString()); });
  connect(run_, &QPushButton::clicked, this, [this] { run(); });
  connect(cancel_, &QPushButton::clicked, this, &StagePanel::cancel);
  connect(defaults_, &QPushButton::clicked, this, &StagePanel::resetDefaults);
  Document& doc = studio_.document();
  connect(&doc, &Document::modelAdded, this, &StagePanel::refreshInputs);
  connect(&doc, &Document::modelRemoved, this, &StagePanel::refreshInputs);
  connect(&doc, &Document::modelChanged, this, [this](ModelId, int what) {
    if (what & (ChangedName | ChangedData | ChangedSource)) refreshInputs();
  });
  connect(&doc, &Document::cleared, this, &StagePanel::refreshInputs);

  if (stageBox_->count() > 0) {
    // Before any model is loaded: the pipeline's surface step, what the bundled example needs.
    const StagePtr first = stageFor(studio_.registry(), DataKind::Surface);
    setStage(first ? QString::fromStdString(first->info().id) : stageBox_->itemData(0).toString());
    userChose_ = false;  // only a placeholder until a model is current
  } else help_->setText(tr("No stage plugins are loaded; see Help › Plugins."));
}

void StagePanel::setStage(const QString& id) {
  if (!studio_.registry().find(id.toStdString())) return;
  userChose_ = true;
  if (id == stageId_ && form_->layout()->count() > 0) return;
  rememberValues();
  stageId_ = id;
  const int i = stageBox_->findData(id);
  if (i >= 0 && stageBox_->currentIndex() != i) {
    QSignalBlocker block(stageBox_);
    stageBox_->setCurrentIndex(i);
  }
  rebuild();
  emit stageChanged(id);
}

void StagePanel::rememberValues() {
  if (stageId_.isEmpty() || !familyShown_) return;
  auto& values = remembered_[{stageId_, family_}];
  for (auto it = editors_.cbegin(); it != editors_.cend(); ++it) values[it.key()] = it.value()->value();
}

ModelId StagePanel::familyOf(ModelId id) const {
  const Document& doc = studio_.document();
  for (int guard = 0; guard < 10000; ++guard) {
    const Model* m = doc.model(id);
    if (!m || !m->source || !doc.model(m->source)) return m ? id : 0;
    id = m->source;
  }
  return id;
}

void StagePanel::followInputFamily() {
  // The editors show the values last set for the first input's family, or the defaults.
  StagePtr stage = studio_.registry().find(stageId_.toStdString());
  if (!stage) return;
  ModelId family = 0;
  if (!stage->info().inputs.empty())
    if (QComboBox* first = inputs_.value(QString::fromStdString(stage->info().inputs.front().role)))
      family = familyOf(first->currentData().toULongLong());
  if (familyShown_ && family == family_) return;
  rememberValues();
  const ValuesKey key{stageId_, family};
  // Values set before any model was loaded go to the first one.
  if (familyShown_ && family_ == 0 && !remembered_.contains(key) && remembered_.contains({stageId_, 0}))
    remembered_.insert(key, remembered_.take({stageId_, 0}));
  const auto values = remembered_.value(key);
  for (auto it = editors_.cbegin(); it != editors_.cend(); ++it) {
    if (values.contains(it.key())) it.value()->setValue(values.value(it.key()));
    else it.value()->reset();
  }
  family_ = family;
  familyShown_ = true;
}

void StagePanel::rebuild() {
  // Replace the whole form: a stage's declaration decides every widget in it.
  QWidget* old = form_->findChild<QWidget*>(QStringLiteral("stageForm"), Qt::FindDirectChildrenOnly);
  delete old;
  inputs_.clear();
  editors_.clear();
  advanced_ = nullptr;
  resultMode_ = nullptr;
  StagePtr stage = studio_.registry().find(stageId_.toStdString());
  if (!stage) return;
  const StageInfo& info = stage->info();
  help_->setText(stageText(info, info.help));
  status_->clear();

  auto* page = new QWidget(form_);
  page->setObjectName(QStringLiteral("stageForm"));
  auto* col = new QVBoxLayout(page);
  col->setContentsMargins(0, 0, 0, 0);
  form_->layout()->addWidget(page);

  if (!info.inputs.empty()) {
    auto* box = new QGroupBox(tr("Inputs"), page);
    inputsLayout_ = new QFormLayout(box);
    inputsLayout_->setRowWrapPolicy(QFormLayout::WrapLongRows);
    for (const PortSpec& port : info.inputs) {
      auto* combo = new QComboBox(box);
      combo->setObjectName(QStringLiteral("input_") + QString::fromStdString(port.role));
      combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
      combo->setMinimumContentsLength(12);
      combo->setToolTip(QStringLiteral("%1 (%2)").arg(stageText(info, port.help), QString::fromStdString(describeKinds(port.kinds))));
      inputs_.insert(QString::fromStdString(port.role), combo);
      inputsLayout_->addRow(stageText(info, port.label.empty() ? port.role : port.label) + QLatin1Char(':'), combo);
      connect(combo, &QComboBox::currentIndexChanged, this, &StagePanel::updateDiagonal);
      if (&port == &info.inputs.front()) connect(combo, &QComboBox::currentIndexChanged, this, &StagePanel::refreshInputs);
    }
    col->addWidget(box);
  }

  auto* params = new QGroupBox(tr("Parameters"), page);
  auto* basic = new QFormLayout(params);
  // In a narrow dock a field goes under its label rather than off the edge.
  basic->setRowWrapPolicy(QFormLayout::WrapLongRows);
  advanced_ = new QWidget(params);
  advanced_->setObjectName(QStringLiteral("advanced"));
  auto* adv = new QFormLayout(advanced_);
  adv->setRowWrapPolicy(QFormLayout::WrapLongRows);
  adv->setContentsMargins(0, 0, 0, 0);
  familyShown_ = false;  // the values come with the inputs (followInputFamily)
  int advancedCount = 0;
  for (const ParamSpec& spec : info.params) {
    ParamEditor* e = ParamEditor::create(info, spec, params);
    const QString key = QString::fromStdString(spec.key);
    editors_.insert(key, e);
    auto* label = new QLabel(stageText(info, spec.label.empty() ? spec.key : spec.label) + QLatin1Char(':'), params);
    label->setToolTip(e->toolTip());
    label->setBuddy(e->editor());
    if (spec.advanced) {
      adv->addRow(label, e);
      ++advancedCount;
    } else {
      basic->addRow(label, e);
    }
  }
  if (info.params.empty()) basic->addRow(new QLabel(tr("This stage has no parameters."), params));
  advancedToggle_ = new QToolButton(params);
  advancedToggle_->setObjectName(QStringLiteral("advancedToggle"));
  advancedToggle_->setText(tr("Advanced (%n)", nullptr, advancedCount));
  advancedToggle_->setCheckable(true);
  advancedToggle_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  advancedToggle_->setArrowType(Qt::RightArrow);
  advancedToggle_->setAutoRaise(true);
  connect(advancedToggle_, &QToolButton::toggled, this, [this](bool on) {
    advanced_->setVisible(on);
    advancedToggle_->setArrowType(on ? Qt::DownArrow : Qt::RightArrow);
  });
  advancedToggle_->setVisible(advancedCount > 0);
  basic->addRow(advancedToggle_);
  basic->addRow(advanced_);
  advanced_->setVisible(false);
  col->addWidget(params);

  if (!info.outputs.empty() && !info.inputs.empty()) {
    auto* out = new QGroupBox(tr("Output"), page);
    auto* l = new QFormLayout(out);
    l->setRowWrapPolicy(QFormLayout::WrapLongRows);
    resultMode_ = new QComboBox(out);
    resultMode_->setObjectName(QStringLiteral("resultMode"));
    resultMode_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    resultMode_->setMinimumContentsLength(12);
    resultMode_->addItem(tr("New model under the input"), false);
    resultMode_->addItem(tr("Replace the input's data"), true);
    resultMode_->setToolTip(tr("Either way the step can be undone"));
    l->addRow(tr("Result:"), resultMode_);
    col->addWidget(out);
  }
  col->addStretch(1);
  refreshInputs();
}

void StagePanel::refreshInputs() {
  StagePtr stage = studio_.registry().find(stageId_.toStdString());
  if (!stage) return;
  const Document& doc = studio_.document();
  const StageInfo& info = stage->info();
  for (const PortSpec& port : info.inputs) {
    QComboBox* combo = inputs_.value(QString::fromStdString(port.role));
    if (!combo) continue;
    const ModelId previous = combo->currentData().toULongLong();
    QSignalBlocker block(combo);
    combo->clear();
    if (port.optional) combo->addItem(tr("(none)"), QVariant::fromValue<qulonglong>(0));
    for (const Model& m : doc.models()) {
      if (!accepts(port.kinds, m.data.kind())) continue;
      QString label = m.name;
      if (m.data.kind() == DataKind::Selection)
        if (const Model* parent = doc.model(m.source)) label = tr("%1 (on %2)").arg(m.name, parent->name);
      combo->addItem(label, QVariant::fromValue<qulonglong>(m.id));
    }
    // A selection input follows the first input: its selection, or none. Other inputs keep
    // the user's choice, or take the current model, or the first that fits.
    int pick = combo->findData(QVariant::fromValue<qulonglong>(previous));
    if (accepts(port.kinds, DataKind::Selection) && !info.inputs.empty() && info.inputs.front().role != port.role) {
      const ModelId first = inputs_.value(QString::fromStdString(info.inputs.front().role))->currentData().toULongLong();
      const Model* chosen = doc.model(previous);
      if (!chosen || chosen->source != first) {
        pick = port.optional ? 0 : -1;
        for (ModelId c : doc.children(first))
          if (doc.model(c)->data.kind() == DataKind::Selection) pick = combo->findData(QVariant::fromValue<qulonglong>(c));
      }
    } else if (pick < 0 || previous == 0) {
      const int cur = combo->findData(QVariant::fromValue<qulonglong>(current_));
      if (cur >= 0) pick = cur;
    }
    if (pick < 0 && combo->count() > 0) pick = 0;
    combo->setCurrentIndex(pick);
    if (combo->count() == 0) combo->addItem(tr("(no %1 loaded)").arg(QString::fromStdString(describeKinds(port.kinds))), QVariant::fromValue<qulonglong>(0));
  }
  followInputFamily();
  updateDiagonal();
}

void StagePanel::updateDiagonal() {
  StagePtr stage = studio_.registry().find(stageId_.toStdString());
  if (!stage || stage->info().inputs.empty()) return;
  double diagonal = 0;
  if (QComboBox* first = inputs_.value(QString::fromStdString(stage->info().inputs.front().role)))
    if (const Model* m = studio_.document().model(first->currentData().toULongLong())) diagonal = m->data.bounds().diagonal();
  for (ParamEditor* e : std::as_const(editors_)) e->setReferenceDiagonal(diagonal);
}

void StagePanel::setCurrentModel(ModelId id) {
  current_ = id;
  // Until the user picks a stage, show the one that comes next for this model in the pipeline
  // (surface.remesh for a surface, tet.generate for a remeshed one...), else one for its kind.
  const Model* m = studio_.document().model(id);
  StagePtr stage = studio_.registry().find(stageId_.toStdString());
  if (!userChose_ && m && m->data.kind() != DataKind::Selection) {
    const Provenance& provenance = studio_.document().provenance();
    const DataNode* node = provenance.node(m->node);
    const std::string madeBy =
        node && node->kind == DataNode::Kind::Stage ? provenance.runs().at(std::size_t(node->run)).stage : std::string();
    if (StagePtr next = stageFor(studio_.registry(), m->data.kind(), madeBy); next && next != stage) {
      setStage(QString::fromStdString(next->info().id));
      userChose_ = false;
      stage = next;
    }
  }
  // Point the first input at the model the user is looking at.
  if (stage && !stage->info().inputs.empty()) setInput(QString::fromStdString(stage->info().inputs.front().role), id);
}

ParamEditor* StagePanel::editor(const QString& key) const { return editors_.value(key); }
QComboBox* StagePanel::inputSelector(const QString& role) const { return inputs_.value(role); }

void StagePanel::setInput(const QString& role, ModelId id) {
  QComboBox* combo = inputs_.value(role);
  if (!combo) return;
  const int i = combo->findData(QVariant::fromValue<qulonglong>(id));
  if (i >= 0) combo->setCurrentIndex(i);
  // A selection input follows the surface it belongs to.
  refreshInputs();
}

StageRequest StagePanel::request() const {
  StageRequest r;
  r.stage = stageId_.toStdString();
  StagePtr stage = studio_.registry().find(r.stage);
  if (!stage) return r;
  for (const PortSpec& port : stage->info().inputs)
    if (QComboBox* combo = inputs_.value(QString::fromStdString(port.role)))
      if (const ModelId id = combo->currentData().toULongLong()) r.inputs.emplace_back(port.role, id);
  for (const ParamSpec& spec : stage->info().params)
    if (ParamEditor* e = editors_.value(QString::fromStdString(spec.key))) r.params[spec.key] = e->value();
  r.replaceInput = resultMode_ && resultMode_->currentData().toBool();
  return r;
}

StageJob* StagePanel::run() {
  // One run at a time from the panel: a second click would start a second job on the same input.
  if (running()) return nullptr;
  QString error;
  StageJob* job = studio_.runner().start(request(), &error);
  if (!job) {
    status_->setText(QStringLiteral("<span style='color:#b00020'>%1</span>").arg(error.toHtmlEscaped()));
    studio_.log().error(error);
    return nullptr;
  }
  watch(job);
  emit jobStarted(job);
  return job;
}

void StagePanel::watch(StageJob* job) {
  job_ = job;
  run_->setEnabled(false);
  cancel_->setEnabled(true);
  progress_->setValue(0);
  progress_->setVisible(true);
  status_->setText(tr("Running %1…").arg(job->title()));
  connect(job, &Job::progressChanged, this, [this, job](double f, const QString& message) {
    if (job_ != job) return;
    progress_->setValue(int(f * 1000));
    status_->setText(message.isEmpty() ? tr("Running %1…").arg(job->title()) : message);
  });
  connect(job, &Job::finished, this, [this, job] {
    if (job_ != job) return;
    job_ = nullptr;
    run_->setEnabled(true);
    cancel_->setEnabled(false);
    progress_->setVisible(false);
    const StageResult& r = job->result();
    if (r.ok()) status_->setText(tr("%1: done in %2 s").arg(job->title()).arg(r.seconds, 0, 'f', 2));
    else if (r.status == RunStatus::Cancelled) status_->setText(tr("%1: cancelled").arg(job->title()));
    else status_->setText(QStringLiteral("<span style='color:#b00020'>%1</span>").arg(QString::fromStdString(r.error).toHtmlEscaped()));
  });
}

void StagePanel::cancel() {
  if (job_) job_->cancel();
}

bool StagePanel::running() const { return job_ && job_->isRunning(); }

void StagePanel::resetDefaults() {
  for (ParamEditor* e : std::as_const(editors_)) e->reset();
  remembered_.remove({stageId_, family_});
}

}  // namespace bimesh::studio
