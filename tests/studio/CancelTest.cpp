// Cancelling a running stage (the test plugin test.slow, loaded through BIMESH_PLUGIN_PATH)
// stops it quickly and leaves the document exactly as it was.
#include "StudioTestSupport.h"

#include <QElapsedTimer>
#include <QUndoStack>

using namespace bimesh;
using namespace bimesh::studio;

class CancelTest : public QObject {
  Q_OBJECT
private slots:
  void cancelLeavesTheDocumentAsItWas() {
    const auto dir = support::scratch("cancel");
    Studio studio;  // default plugin search path: BIMESH_PLUGIN_PATH holds test.slow
    if (!studio.registry().find("test.slow")) QSKIP("test.slow is not on BIMESH_PLUGIN_PATH");
    const ModelId id = support::openAndWait(studio, support::writeSphere(dir));
    studio.document().rename(id, QStringLiteral("before"));
    const support::DocumentSnapshot before = support::snapshot(studio.document());

    QString error;
    StageJob* job = studio.runner().start({"test.slow", {{"surface", id}}, {{"seconds", 60.0}}, false}, &error);
    QVERIFY2(job, qPrintable(error));
    QVERIFY(QTest::qWaitFor([&] { return job->message() == QStringLiteral("waiting"); }, 10000));
    bool committed = true, done = false;
    RunStatus status = RunStatus::Ok;
    connect(&studio.runner(), &StageRunner::jobFinished, this, [&](StageJob* j, bool c) {
      committed = c;
      status = j->result().status;
      done = true;
    });
    QElapsedTimer t;
    t.start();
    job->cancel();
    QVERIFY(QTest::qWaitFor([&] { return done; }, 10000));
    QVERIFY2(t.elapsed() < 3000, "cancel took too long");
    QCOMPARE(status, RunStatus::Cancelled);
    QVERIFY(!committed);
    QCOMPARE(support::snapshot(studio.document()), before);
    QVERIFY(studio.runner().jobs().isEmpty());
    QVERIFY(studio.log().entries().constLast().text.contains(QStringLiteral("cancelled")));
  }

  void editsDuringARunAreKept() {
    // The run works on a snapshot: deleting its input meanwhile is fine, and the result stands alone.
    const auto dir = support::scratch("cancel_edit");
    Studio studio;
    if (!studio.registry().find("test.slow")) QSKIP("test.slow is not on BIMESH_PLUGIN_PATH");
    const ModelId id = support::openAndWait(studio, support::writeSphere(dir));
    const Data data = studio.document().model(id)->data;
    bool done = false, committed = false;
    connect(&studio.runner(), &StageRunner::jobFinished, this, [&](StageJob*, bool c) {
      committed = c;
      done = true;
    });
    QVERIFY(studio.runner().start({"test.slow", {{"surface", id}}, {{"seconds", 0.3}}, false}));
    studio.document().removeModels({id});
    QVERIFY(QTest::qWaitFor([&] { return done; }, 10000));
    QVERIFY(committed);
    QCOMPARE(studio.document().models().size(), std::size_t(1));
    QCOMPARE(studio.document().models()[0].source, ModelId(0));
    QCOMPARE(studio.document().models()[0].data.identity(), data.identity());
  }

  void closingWithARunningJobDoesNotHang() {
    const auto dir = support::scratch("cancel_close");
    QElapsedTimer t;
    t.start();
    {
      Studio studio;
      if (!studio.registry().find("test.slow")) QSKIP("test.slow is not on BIMESH_PLUGIN_PATH");
      const ModelId id = support::openAndWait(studio, support::writeSphere(dir));
      QVERIFY(studio.runner().start({"test.slow", {{"surface", id}}, {{"seconds", 60.0}}, false}));
    }
    QVERIFY(t.elapsed() < 10000);
  }
};

BIMESH_STUDIO_TEST(CancelTest, "cancel");
#include "CancelTest.moc"
