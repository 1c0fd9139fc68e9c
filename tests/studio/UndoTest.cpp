// Undo and redo of every kind of change: after undo the document holds bit-identical data
// (the same objects, never recomputed); redo brings back the very objects made before.
#include "StudioTestSupport.h"

#include "document/Transform.h"
#include "support/ToyStages.h"

#include <QSignalSpy>
#include <QUndoStack>

using namespace bimesh;
using namespace bimesh::studio;

class UndoTest : public QObject {
  Q_OBJECT
private slots:
  void roundTripsEveryStep() {
    const auto dir = support::scratch("undo");
    Studio studio(Studio::Plugins::None);
    studio.registry().add(std::make_shared<bimesh::test::ScaleStage>());
    Document& doc = studio.document();
    QUndoStack* undo = doc.undoStack();

    const ModelId a = support::openAndWait(studio, support::writeSphere(dir));
    QVERIFY(a);
    const Data original = doc.model(a)->data;
    const TriangleArrays originalArrays = toArrays(*original.get<SurfaceMesh>(), false);

    std::vector<support::DocumentSnapshot> states{support::snapshot(doc)};
    auto step = [&](auto&& change) {
      change();
      states.push_back(support::snapshot(doc));
    };
    ModelId b = 0;
    step([&] {
      auto r = support::runAndWait(studio, {"toy.scale", {{"surface", a}}, {{"factor", 3.0}}, false});
      QVERIFY(r.committed);
      b = doc.children(a).at(0);
    });
    step([&] { doc.rename(b, QStringLiteral("big")); });
    step([&] { doc.setColor(b, QColor(10, 20, 30)); });
    step([&] { doc.setVisible(a, true); });
    step([&] {  // a stage result replacing its input's data
      auto r = support::runAndWait(studio, {"toy.scale", {{"surface", b}}, {{"factor", 0.5}}, true});
      QVERIFY(r.committed);
    });
    step([&] {
      Data moved = transformData(doc.model(a)->data, makeTransform({1, 2, 3}, {0, 0, 90}, {1, 1, 1}, {0, 0, 0}));
      doc.replaceData(a, moved, doc.provenance().addEdit(QStringLiteral("Transform"), moved, doc.model(a)->name), QStringLiteral("Transform"));
    });
    step([&] { doc.removeModels({a}); });
    QCOMPARE(undo->count(), int(states.size()));  // the open is a step too
    QCOMPARE(doc.models().size(), std::size_t(1));

    // Undo all the way, checking each state on the way.
    std::vector<support::DocumentSnapshot> redoStates;
    for (int i = int(states.size()) - 2; i >= 0; --i) {
      redoStates.push_back(support::snapshot(doc));
      undo->undo();
      const support::DocumentSnapshot now = support::snapshot(doc);
      QCOMPARE(now.models, states[std::size_t(i)].models);
    }
    QCOMPARE(doc.models().size(), std::size_t(1));
    QCOMPARE(doc.model(a)->data.identity(), original.identity());
    QString why;
    QVERIFY2(support::sameData(doc.model(a)->data, original, &why), qPrintable(why));
    const TriangleArrays back = toArrays(*doc.model(a)->data.get<SurfaceMesh>(), false);
    QCOMPARE(back.triangles, originalArrays.triangles);
    QVERIFY(back.points == originalArrays.points);

    // Redo: the same objects come back, nothing is recomputed.
    for (std::size_t i = 1; i < states.size(); ++i) {
      undo->redo();
      QCOMPARE(support::snapshot(doc).models, states[i].models);
    }
  }

  void historyStaysWithinItsMemoryBudget() {
    const auto dir = support::scratch("undo_budget");
    Studio studio(Studio::Plugins::None);
    Document& doc = studio.document();
    std::vector<ModelId> ids;
    for (int i = 0; i < 4; ++i) ids.push_back(support::openAndWait(studio, support::writeSphere(dir, "s" + std::to_string(i) + ".off")));
    QSignalSpy trimmed(&doc, &Document::historyTrimmed);
    for (ModelId id : ids) doc.removeModels({id});
    QVERIFY(doc.historyBytes() > 0);
    const qint64 all = doc.historyBytes();
    // Room for about one removed sphere: the oldest deletions are dropped.
    doc.setHistoryBudget(all / 4 + 1);
    QVERIFY(trimmed.count() >= 1);
    QVERIFY(doc.historyBytes() <= all / 4 + 1);
    QCOMPARE(doc.undoStack()->count(), 8);  // the steps stay listed, marked as dropped
    QVERIFY(doc.undoStack()->command(0)->isObsolete());
    QVERIFY(!doc.undoStack()->command(7)->isObsolete());
    // The newest step still undoes; the dropped ones vanish from the history when reached.
    doc.undoStack()->undo();
    QCOMPARE(doc.models().size(), std::size_t(1));
    QCOMPARE(doc.models()[0].id, ids[3]);
    while (doc.undoStack()->canUndo()) doc.undoStack()->undo();
    QVERIFY(doc.undoStack()->count() < 8);
    QVERIFY(doc.models().size() >= 1);
    for (const Model& m : doc.models()) QVERIFY(!m.data.empty());
  }
};

BIMESH_STUDIO_TEST(UndoTest, "undo");
#include "UndoTest.moc"
