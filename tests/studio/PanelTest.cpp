// The stage panel generated from a stage's declaration: each parameter type becomes the right
// widget with its default, range, unit and help, advanced ones are tucked away, and values
// typed into the widgets are what the stage gets (and what is recorded for pipelines).
#include "StudioTestSupport.h"

#include "panel/ParamEditors.h"
#include "panel/StagePanel.h"
#include "selection/SelectionController.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QStyleOptionComboBox>
#include <QSpinBox>
#include <QToolButton>

using namespace bimesh;
using namespace bimesh::studio;

namespace {
void typeInto(QWidget* w, const QString& text) {
  w->setFocus();
  QTest::keyClick(w, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(w, text);
  QTest::keyClick(w, Qt::Key_Tab);
}
// Fails at once, like a stage given an input it cannot use.
class FailingStage : public Stage {
public:
  FailingStage() {
    info_.id = "test.fail";
    info_.version = "1.0.0";
    info_.title = "Fail";
    info_.inputs = {{"surface", kinds(DataKind::Surface), "Surface", "", false}};
    info_.outputs = {{"surface", kinds(DataKind::Surface), "Surface", "", false}};
  }
  const StageInfo& info() const override { return info_; }
  StageOutput run(const StageInputs&, const ParamSet&, Progress&) const override { throw InputError("no use"); }

private:
  StageInfo info_;
};
// The width a combo box needs to show `text` whole, as its style draws it.
int comboWidthFor(QComboBox* combo, const QString& text) {
  QStyleOptionComboBox opt;
  opt.initFrom(combo);
  opt.editable = combo->isEditable();
  const QSize contents(combo->fontMetrics().horizontalAdvance(text), combo->fontMetrics().height());
  return combo->style()->sizeFromContents(QStyle::CT_ComboBox, &opt, contents, combo).width();
}
// Takes only tet meshes; its id sorts first.
class TetsOnlyStage : public Stage {
public:
  TetsOnlyStage() {
    info_.id = "a.tets_only";
    info_.version = "1.0.0";
    info_.title = "Tets only";
    info_.category = "Test";
    info_.inputs = {{"tets", kinds(DataKind::TetMesh), "Tets", "", false}};
    info_.outputs = {{"tets", kinds(DataKind::TetMesh), "Tets", "", false}};
  }
  const StageInfo& info() const override { return info_; }
  StageOutput run(const StageInputs&, const ParamSet&, Progress&) const override { return {}; }

private:
  StageInfo info_;
};
}  // namespace

class PanelTest : public QObject {
  Q_OBJECT
private slots:
  void widgetsFollowTheDeclaration() {
    Studio studio(Studio::Plugins::None);
    studio.registry().add(std::make_shared<support::EchoParamsStage>());
    StagePanel panel(studio);
    panel.setStage(QStringLiteral("test.echo"));

    auto* flag = qobject_cast<QCheckBox*>(panel.editor(QStringLiteral("flag"))->editor());
    QVERIFY(flag);
    QVERIFY(!flag->isChecked());

    auto* count = qobject_cast<QSpinBox*>(panel.editor(QStringLiteral("count"))->editor());
    QVERIFY(count);
    QCOMPARE(count->minimum(), 2);
    QCOMPARE(count->maximum(), 500);
    QCOMPARE(count->value(), 12);
    QCOMPARE(count->suffix(), QStringLiteral(" cells"));
    QVERIFY(count->toolTip().contains(QStringLiteral("How many cells")));
    QVERIFY(count->toolTip().contains(QStringLiteral("2 to 500")));

    auto* ratio = qobject_cast<QDoubleSpinBox*>(panel.editor(QStringLiteral("ratio"))->editor());
    QVERIFY(ratio);
    QCOMPARE(ratio->minimum(), 0.0);
    QCOMPARE(ratio->maximum(), 1.0);
    QCOMPARE(ratio->value(), 0.25);

    ParamEditor* size = panel.editor(QStringLiteral("size"));
    auto* sizeSpin = qobject_cast<QDoubleSpinBox*>(size->editor());
    auto* unit = size->findChild<QComboBox*>(QStringLiteral("unit"));
    QVERIFY(sizeSpin && unit);
    QCOMPARE(sizeSpin->value(), 1.5);  // 1.5 % of the diagonal
    QVERIFY(unit->currentData().toBool());
    QCOMPARE(std::get<std::string>(size->value()), std::string("1.5%"));

    auto* mode = qobject_cast<QComboBox*>(panel.editor(QStringLiteral("mode"))->editor());
    QVERIFY(mode);
    QCOMPARE(mode->count(), 3);
    QCOMPARE(mode->currentText(), QStringLiteral("Mode A"));
    QCOMPARE(mode->itemData(1, Qt::ToolTipRole).toString(), QStringLiteral("the second"));

    auto* label = qobject_cast<QLineEdit*>(panel.editor(QStringLiteral("label"))->editor());
    QVERIFY(label);
    QCOMPARE(label->text(), QStringLiteral("none"));

    // Advanced parameters are hidden until asked for.
    ParamEditor* expert = panel.editor(QStringLiteral("expert"));
    QVERIFY(panel.advancedSection()->isAncestorOf(expert));
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(!expert->isVisible());
    panel.findChild<QToolButton*>(QStringLiteral("advancedToggle"))->click();
    QVERIFY(expert->isVisible());

    // Defaults come back.
    count->setValue(99);
    panel.resetDefaults();
    QCOMPARE(count->value(), 12);
  }

  void typedValuesReachTheStage() {
    const auto dir = support::scratch("panel");
    Studio studio(Studio::Plugins::None);
    studio.registry().add(std::make_shared<support::EchoParamsStage>());
    StagePanel panel(studio);
    panel.setStage(QStringLiteral("test.echo"));
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    const ModelId id = support::openAndWait(studio, support::writeSphere(dir));
    QVERIFY(id);
    QCOMPARE(panel.inputSelector(QStringLiteral("surface"))->currentData().toULongLong(), id);

    QTest::keyClick(panel.editor(QStringLiteral("flag"))->editor(), Qt::Key_Space);
    typeInto(panel.editor(QStringLiteral("count"))->editor(), QStringLiteral("17"));
    typeInto(panel.editor(QStringLiteral("ratio"))->editor(), QStringLiteral("0.75"));
    typeInto(panel.editor(QStringLiteral("size"))->editor(), QStringLiteral("2.5"));
    auto* mode = qobject_cast<QComboBox*>(panel.editor(QStringLiteral("mode"))->editor());
    mode->setFocus();
    QTest::keyClick(mode, Qt::Key_Down);
    typeInto(panel.editor(QStringLiteral("label"))->editor(), QStringLiteral("hello"));
    panel.findChild<QToolButton*>(QStringLiteral("advancedToggle"))->click();
    typeInto(panel.editor(QStringLiteral("expert"))->editor(), QStringLiteral("-2.25"));

    Metrics got;
    bool done = false;
    connect(&studio.runner(), &StageRunner::jobFinished, this, [&](StageJob* job, bool) {
      got = job->result().output.metrics;
      done = true;
    });
    QTest::mouseClick(panel.runButton(), Qt::LeftButton);
    QVERIFY(QTest::qWaitFor([&] { return done; }, 10000));

    QCOMPARE(got.number("got.flag"), 1.0);
    QCOMPARE(got.number("got.count"), 17.0);
    QCOMPARE(got.number("got.ratio"), 0.75);
    QCOMPARE(*std::get_if<std::string>(got.find("got.mode")), std::string("b"));
    QCOMPARE(*std::get_if<std::string>(got.find("got.label")), std::string("hello"));
    QCOMPARE(got.number("got.expert"), -2.25);
    // 2.5 % of the sphere's diagonal, resolved by the core exactly as a replay would.
    const double diagonal = studio.document().model(id)->data.bounds().diagonal();
    QVERIFY(got.number("got.size") == 2.5 / 100.0 * diagonal);

    // The run is recorded with the values as given.
    const RunRecord& run = studio.document().provenance().runs().back();
    QCOMPARE(std::get<std::string>(run.params.at("size")), std::string("2.5%"));
    QCOMPARE(std::get<std::int64_t>(run.params.at("count")), std::int64_t(17));
  }

  void switchingUnitsGivesAbsoluteLengths() {
    Studio studio(Studio::Plugins::None);
    studio.registry().add(std::make_shared<support::EchoParamsStage>());
    StagePanel panel(studio);
    panel.setStage(QStringLiteral("test.echo"));
    ParamEditor* size = panel.editor(QStringLiteral("size"));
    size->findChild<QComboBox*>(QStringLiteral("unit"))->setCurrentIndex(1);
    qobject_cast<QDoubleSpinBox*>(size->editor())->setValue(0.4);
    const Length l = std::get<Length>(size->value());
    QCOMPARE(l.value, 0.4);
    QVERIFY(!l.relative);
    size->setValue(std::string("3%"));
    QCOMPARE(std::get<std::string>(size->value()), std::string("3%"));
  }

  void selectionInputFollowsTheSurface() {
    const auto dir = support::scratch("panel_selection");
    Studio studio(Studio::Plugins::None);
    studio.registry().add(std::make_shared<support::KeepFacesStage>());
    StagePanel panel(studio);
    panel.setStage(QStringLiteral("test.keep_faces"));
    const ModelId a = support::openAndWait(studio, support::writeSphere(dir, "a.off"));
    const ModelId b = support::openAndWait(studio, support::writeSphere(dir, "b.off"));
    SelectionController selection(studio.document());
    selection.apply(a, {1, 2, 3}, SelectMode::Replace);
    const ModelId sel = selection.selectionModelOf(a);
    QComboBox* surface = panel.inputSelector(QStringLiteral("surface"));
    QComboBox* faces = panel.inputSelector(QStringLiteral("selection"));
    panel.setInput(QStringLiteral("surface"), a);
    QCOMPARE(faces->currentData().toULongLong(), sel);
    surface->setCurrentIndex(surface->findData(QVariant::fromValue<qulonglong>(b)));
    QCOMPARE(faces->currentData().toULongLong(), qulonglong(0));  // b has no selection: none
    panel.setInput(QStringLiteral("surface"), a);
    QCOMPARE(faces->currentData().toULongLong(), sel);
    const StageRequest r = panel.request();
    QCOMPARE(r.inputs.size(), std::size_t(2));
  }

  void startsOnAStageThatTakesTheCurrentModel() {
    const auto dir = support::scratch("panel_first_stage");
    Studio studio(Studio::Plugins::None);
    studio.registry().add(std::make_shared<TetsOnlyStage>());
    studio.registry().add(std::make_shared<support::KeepFacesStage>());
    studio.registry().add(std::make_shared<support::EchoParamsStage>());
    StagePanel panel(studio);
    // Before any model: a surface stage (none of the pipeline's here: the first by id).
    QCOMPARE(panel.stageId(), QStringLiteral("test.echo"));
    const ModelId tets = support::openAndWait(studio, support::writeCubeTets(dir));
    panel.setCurrentModel(tets);
    QCOMPARE(panel.stageId(), QStringLiteral("a.tets_only"));
    const ModelId a = support::openAndWait(studio, support::writeSphere(dir));
    panel.setCurrentModel(a);
    QCOMPARE(panel.stageId(), QStringLiteral("test.echo"));  // the first by id that takes exactly a surface
    QCOMPARE(panel.inputSelector(QStringLiteral("surface"))->currentData().toULongLong(), qulonglong(a));
    QVERIFY(panel.runButton()->isEnabled());
    // A stage the user chose stays, even if it cannot take the current model.
    panel.setStage(QStringLiteral("a.tets_only"));
    panel.setCurrentModel(a);
    QCOMPARE(panel.stageId(), QStringLiteral("a.tets_only"));
  }

  void startsOnThePipelinesStageForTheModel() {
    const auto dir = support::scratch("panel_pipeline_stage");
    Studio studio(Studio::Plugins::None);
    studio.plugins().loadFolder(BIMESH_PLUGIN_DIR);
    QVERIFY(studio.registry().find("surface.coarsen"));  // sorts before surface.remesh
    StagePanel panel(studio);
    QCOMPARE(panel.stageId(), QStringLiteral("surface.remesh"));
    const std::pair<QString, const char*> cases[] = {{support::writeSphere(dir), "surface.remesh"},
                                                     {support::writeCubeTets(dir), "tet.smooth"},
                                                     {support::writeBlobMap(dir), "image.isosurface"},
                                                     {support::writeTinyPdb(dir), "molecule.surface"},
                                                     {support::writeSphere(dir, "again.off"), "surface.remesh"}};
    for (const auto& [file, stage] : cases) {
      const ModelId id = support::openAndWait(studio, file);
      QVERIFY2(id, qPrintable(file));
      panel.setCurrentModel(id);
      QCOMPARE(panel.stageId(), QLatin1String(stage));
      const StageRequest r = panel.request();
      QCOMPARE(r.inputs.size(), std::size_t(1));
      QCOMPARE(r.inputs.front().second, id);
    }
    // A result offers the pipeline's next step: a remeshed surface its tets, tets their smoothing.
    const ModelId sphere = studio.document().models().front().id;
    auto remeshed = support::runAndWait(studio, {"surface.remesh", {{"surface", sphere}}, {{"resolution", std::int64_t(16)}}, false}, 60000);
    QVERIFY(remeshed.committed);
    panel.setCurrentModel(studio.document().models().back().id);
    QCOMPARE(panel.stageId(), QStringLiteral("tet.generate"));
    auto tets = support::runAndWait(studio, panel.request(), 60000);
    QVERIFY(tets.committed);
    panel.setCurrentModel(studio.document().models().back().id);
    QCOMPARE(panel.stageId(), QStringLiteral("tet.smooth"));
  }

  void runIsDisabledWhileAStageRuns() {
    // One run at a time: while one runs Run is off, progress and Cancel are on; Run comes back
    // after a cancel, a failure and a success.
    const auto dir = support::scratch("panel_running");
    Studio studio;  // test.slow from BIMESH_PLUGIN_PATH
    if (!studio.registry().find("test.slow")) QSKIP("test.slow is not on BIMESH_PLUGIN_PATH");
    studio.registry().add(std::make_shared<FailingStage>());
    StagePanel panel(studio);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    const ModelId id = support::openAndWait(studio, support::writeSphere(dir));
    panel.setStage(QStringLiteral("test.slow"));
    panel.setCurrentModel(id);
    panel.editor(QStringLiteral("seconds"))->setValue(60.0);
    auto* progress = panel.findChild<QProgressBar*>();
    QVERIFY(progress);
    QVERIFY(panel.runButton()->isEnabled());
    QVERIFY(!panel.cancelButton()->isEnabled());
    int finished = 0;
    RunStatus status = RunStatus::Ok;
    connect(&studio.runner(), &StageRunner::jobFinished, this, [&](StageJob* job, bool) {
      status = job->result().status;
      ++finished;
    });

    QTest::mouseClick(panel.runButton(), Qt::LeftButton);
    QCOMPARE(studio.runner().jobs().size(), qsizetype(1));
    QVERIFY(panel.running());
    QVERIFY(!panel.runButton()->isEnabled());
    QVERIFY(panel.cancelButton()->isEnabled());
    QVERIFY(progress->isVisible());
    // A second click (or a call) starts nothing.
    QTest::mouseClick(panel.runButton(), Qt::LeftButton);
    QVERIFY(!panel.run());
    QCOMPARE(studio.runner().jobs().size(), qsizetype(1));
    // The stage chosen meanwhile does not bring Run back either.
    panel.setStage(QStringLiteral("test.fail"));
    QVERIFY(!panel.runButton()->isEnabled());
    panel.setStage(QStringLiteral("test.slow"));

    QTest::mouseClick(panel.cancelButton(), Qt::LeftButton);
    QVERIFY(QTest::qWaitFor([&] { return finished == 1; }, 10000));
    QCOMPARE(status, RunStatus::Cancelled);
    QVERIFY(!panel.running());
    QVERIFY(panel.runButton()->isEnabled());
    QVERIFY(!panel.cancelButton()->isEnabled());
    QVERIFY(!progress->isVisible());
    QVERIFY(studio.runner().jobs().isEmpty());

    panel.setStage(QStringLiteral("test.fail"));
    QTest::mouseClick(panel.runButton(), Qt::LeftButton);
    QVERIFY(QTest::qWaitFor([&] { return finished == 2; }, 10000));
    QVERIFY(status != RunStatus::Ok && status != RunStatus::Cancelled);
    QVERIFY(panel.runButton()->isEnabled());
    QVERIFY(!panel.cancelButton()->isEnabled());
    QVERIFY(panel.findChild<QLabel*>(QStringLiteral("status"))->text().contains(QStringLiteral("no use")));

    panel.setStage(QStringLiteral("test.slow"));
    panel.editor(QStringLiteral("seconds"))->setValue(0.0);
    QTest::mouseClick(panel.runButton(), Qt::LeftButton);
    QVERIFY(!panel.runButton()->isEnabled());
    QVERIFY(QTest::qWaitFor([&] { return finished == 3; }, 10000));
    QCOMPARE(status, RunStatus::Ok);
    QVERIFY(panel.runButton()->isEnabled());
    QVERIFY(!progress->isVisible());
  }

  void lengthUnitsFitTheDock() {
    // The dock is about 390 px wide: every length's number and unit must show whole there.
    Studio studio(Studio::Plugins::None);
    studio.plugins().loadFolder(BIMESH_PLUGIN_DIR);
    studio.registry().add(std::make_shared<support::EchoParamsStage>());
    StagePanel panel(studio);
    panel.resize(380, 900);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    int lengths = 0;
    for (const StagePtr& stage : studio.registry().stages()) {
      panel.setStage(QString::fromStdString(stage->info().id));
      if (auto* toggle = panel.findChild<QToolButton*>(QStringLiteral("advancedToggle"))) toggle->setChecked(true);
      QCoreApplication::sendPostedEvents();
      QCoreApplication::processEvents();
      for (const ParamSpec& spec : stage->info().params) {
        if (spec.type != ParamType::Length) continue;
        ParamEditor* e = panel.editor(QString::fromStdString(spec.key));
        auto* unit = e->findChild<QComboBox*>(QStringLiteral("unit"));
        QVERIFY(unit && unit->isVisible());
        const QString what = QString::fromStdString(stage->info().id + " " + spec.key);
        for (int i = 0; i < unit->count(); ++i)
          QVERIFY2(unit->width() >= comboWidthFor(unit, unit->itemText(i)),
                   qPrintable(QStringLiteral("%1: '%2' is cut off (%3 px of %4)")
                                  .arg(what, unit->itemText(i)).arg(unit->width()).arg(comboWidthFor(unit, unit->itemText(i)))));
        QVERIFY2(unit->itemData(0, Qt::ToolTipRole).toString().contains(QStringLiteral("diagonal")), qPrintable(what));
        QWidget* spin = e->editor();
        QVERIFY2(spin->width() >= spin->minimumSizeHint().width(), qPrintable(what + QStringLiteral(": the number is squeezed")));
        QVERIFY2(unit->mapTo(&panel, QPoint(unit->width(), 0)).x() <= panel.width(), qPrintable(what + QStringLiteral(": off the panel")));
        ++lengths;
      }
    }
    QVERIFY(lengths >= 5);  // refine, coarsen, repair, fill holes, remesh, the echo stage
  }

  void valuesFollowTheModelFamily() {
    // Values set for a model come back for it and the models made from it; another model (of
    // another size, where absolute lengths mean something else) starts from the defaults.
    const auto dir = support::scratch("panel_values");
    Studio studio(Studio::Plugins::None);
    studio.registry().add(std::make_shared<support::EchoParamsStage>());
    StagePanel panel(studio);
    panel.setStage(QStringLiteral("test.echo"));
    auto* count = qobject_cast<QSpinBox*>(panel.editor(QStringLiteral("count"))->editor());
    ParamEditor* size = panel.editor(QStringLiteral("size"));
    // Set before any model is loaded: kept for the first one.
    count->setValue(17);
    const ModelId a = support::openAndWait(studio, support::writeSphere(dir, "a.off"));
    panel.setCurrentModel(a);
    count = qobject_cast<QSpinBox*>(panel.editor(QStringLiteral("count"))->editor());
    QCOMPARE(count->value(), 17);
    size->setValue(Length{0.4, false});

    // Another file: the defaults.
    const ModelId b = support::openAndWait(studio, support::writeSphere(dir, "b.off", 2));
    panel.setCurrentModel(b);
    QCOMPARE(count->value(), 12);
    QCOMPARE(std::get<std::string>(size->value()), std::string("1.5%"));
    count->setValue(30);

    // Back to the first: its values.
    panel.setCurrentModel(a);
    QCOMPARE(count->value(), 17);
    QCOMPARE(std::get<Length>(size->value()).value, 0.4);

    // A result of the first has its size: its values too, also in a new form for the stage.
    const auto run = support::runAndWait(studio, panel.request());
    QVERIFY(run.committed);
    const ModelId result = studio.document().models().back().id;
    QCOMPARE(studio.document().model(result)->source, a);
    panel.setCurrentModel(b);
    panel.setCurrentModel(result);
    QCOMPARE(count->value(), 17);
    panel.setStage(QStringLiteral("test.keep_faces_missing"));  // unknown: nothing changes
    QCOMPARE(panel.stageId(), QStringLiteral("test.echo"));

    // Choosing the model in the input box works like selecting it.
    QComboBox* input = panel.inputSelector(QStringLiteral("surface"));
    input->setCurrentIndex(input->findData(QVariant::fromValue<qulonglong>(b)));
    QCOMPARE(count->value(), 30);

    // Defaults forget the values of this model only.
    panel.resetDefaults();
    QCOMPARE(count->value(), 12);
    panel.setCurrentModel(a);
    QCOMPARE(count->value(), 17);
    panel.setCurrentModel(b);
    QCOMPARE(count->value(), 12);
  }

  void missingInputIsReportedNotRun() {
    Studio studio(Studio::Plugins::None);
    studio.registry().add(std::make_shared<support::EchoParamsStage>());
    StagePanel panel(studio);
    panel.setStage(QStringLiteral("test.echo"));
    QVERIFY(!panel.run());
    QVERIFY(panel.findChild<QLabel*>(QStringLiteral("status"))->text().contains(QStringLiteral("needs an input")));
  }
};

BIMESH_STUDIO_TEST(PanelTest, "panel");
#include "PanelTest.moc"
