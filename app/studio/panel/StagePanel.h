#pragma once
// The stage panel: a form generated from a stage's declaration — its inputs (models of the
// accepted kinds), its parameters (one editor per type, with defaults, ranges, units and help;
// advanced ones behind a toggle) — with Run and Cancel.

#include "document/Model.h"
#include "jobs/StageJob.h"

#include <QHash>
#include <QMap>
#include <QPair>
#include <QPointer>
#include <QWidget>

class QComboBox;
class QFormLayout;
class QLabel;
class QPushButton;
class QToolButton;
class QProgressBar;

namespace bimesh::studio {

class ParamEditor;
class Studio;

class StagePanel : public QWidget {
  Q_OBJECT
public:
  explicit StagePanel(Studio& studio, QWidget* parent = nullptr);

  void setStage(const QString& id);
  QString stageId() const { return stageId_; }
  // Follows the models dock: new inputs default to the current model. Until a stage was chosen
  // (setStage), switches to a stage that can run on the model.
  void setCurrentModel(ModelId id);

  ParamEditor* editor(const QString& key) const;
  QComboBox* inputSelector(const QString& role) const;
  void setInput(const QString& role, ModelId id);
  QWidget* advancedSection() const { return advanced_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  StageRequest request() const;
  // True while a run started from the panel has not finished: Run is disabled meanwhile.
  bool running() const;

public slots:
  StageJob* run();
  void cancel();
  void resetDefaults();

signals:
  void stageChanged(const QString& id);
  void jobStarted(bimesh::studio::StageJob* job);

private:
  void rebuild();
  void refreshInputs();
  void updateDiagonal();
  void rememberValues();
  void followInputFamily();
  ModelId familyOf(ModelId id) const;
  void watch(StageJob* job);

  Studio& studio_;
  QString stageId_;
  ModelId current_ = 0;
  bool userChose_ = false;  // false while the stage is only the panel's first pick
  QComboBox* stageBox_;
  QLabel* help_;
  QWidget* form_ = nullptr;
  QFormLayout* inputsLayout_ = nullptr;
  QWidget* advanced_ = nullptr;
  QToolButton* advancedToggle_ = nullptr;
  QComboBox* resultMode_ = nullptr;
  QHash<QString, QComboBox*> inputs_;
  QHash<QString, ParamEditor*> editors_;
  // The values last set, per stage and model family (a model opened from a file and all that
  // was made from it, which have its size), while the app runs. Absolute lengths or levels that
  // suit one model rarely suit another: a model of another family starts from the defaults.
  using ValuesKey = QPair<QString, ModelId>;
  QHash<ValuesKey, QMap<QString, ParamValue>> remembered_;
  ModelId family_ = 0;          // the family whose values the editors show
  bool familyShown_ = false;    // false right after the form was built
  QPushButton* run_;
  QPushButton* cancel_;
  QPushButton* defaults_;
  QLabel* status_;
  QProgressBar* progress_;
  QPointer<StageJob> job_;
};

}  // namespace bimesh::studio
