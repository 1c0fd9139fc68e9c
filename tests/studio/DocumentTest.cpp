// The document model without any window: adding, renaming, colouring, hiding, deleting models,
// derived models under their source, and opening files (good and bad).
#include "StudioTestSupport.h"
#include "support/TestMeshes.h"

#include "commands/ModelCommands.h"

#include <QSignalSpy>
#include <QUndoStack>

using namespace bimesh;
using namespace bimesh::studio;

class DocumentTest : public QObject {
  Q_OBJECT
private slots:
  void addRenameColourHide() {
    Document doc;
    QSignalSpy added(&doc, &Document::modelAdded);
    QSignalSpy changed(&doc, &Document::modelChanged);
    Model m;
    m.name = QStringLiteral("first");
    const ModelId id = doc.addModel(m, QStringLiteral("Add"));
    QCOMPARE(added.count(), 1);
    QVERIFY(doc.model(id));
    QVERIFY(doc.model(id)->color.isValid());
    doc.rename(id, QStringLiteral("renamed"));
    doc.setColor(id, QColor(Qt::red));
    doc.setVisible(id, false);
    QCOMPARE(doc.model(id)->name, QStringLiteral("renamed"));
    QCOMPARE(doc.model(id)->color, QColor(Qt::red));
    QVERIFY(!doc.model(id)->visible);
    QCOMPARE(changed.count(), 3);
    QCOMPARE(doc.undoStack()->count(), 4);
    // No-op changes make no history.
    doc.rename(id, QStringLiteral("renamed"));
    doc.rename(id, QStringLiteral("   "));
    doc.setVisible(id, false);
    QCOMPARE(doc.undoStack()->count(), 4);
  }

  void deletingKeepsDerivedModelsAndDropsSelections() {
    Document doc;
    Model a;
    a.name = QStringLiteral("a");
    const ModelId ida = doc.addModel(a, QStringLiteral("Add a"));
    Model b;
    b.name = QStringLiteral("b");
    b.source = ida;
    const ModelId idb = doc.addModel(b, QStringLiteral("Add b"));
    Model sel;
    sel.name = QStringLiteral("selection");
    sel.source = ida;
    auto faces = std::make_shared<FaceSelection>();
    faces->faces = {1, 2};
    sel.data = Data(std::shared_ptr<const FaceSelection>(faces));
    const ModelId ids = doc.addModel(sel, QStringLiteral("Select"));
    QCOMPARE(doc.children(ida).size(), std::size_t(2));

    doc.removeModels({ida});
    QVERIFY(!doc.model(ida));
    QVERIFY(!doc.model(ids));  // a selection goes with its surface
    QVERIFY(doc.model(idb));
    QCOMPARE(doc.model(idb)->source, ModelId(0));  // moved up

    doc.undoStack()->undo();
    QVERIFY(doc.model(ida));
    QVERIFY(doc.model(ids));
    QCOMPARE(doc.model(idb)->source, ida);
    QCOMPARE(doc.indexOf(ida), 0);  // back in its place
  }

  void opensFilesAndReportsBadOnes() {
    const auto dir = support::scratch("document_open");
    Studio studio(Studio::Plugins::None);
    const QString good = support::writeSphere(dir);
    const ModelId id = support::openAndWait(studio, good);
    QVERIFY(id);
    const Model* m = studio.document().model(id);
    QCOMPARE(m->name, QStringLiteral("sphere"));
    QCOMPARE(m->data.kind(), DataKind::Surface);
    QCOMPARE(m->filePath, good);
    QVERIFY(studio.document().provenance().node(m->node));

    const QString bad = QString::fromStdString((dir / "broken.off").string());
    bimesh::test::writeText(bad.toStdString(), "OFF\n3 1 0\n0 0 0\n1 0\n");
    QString error;
    QObject::connect(&studio, &Studio::openFailed, [&](const QString&, const QString& e) { error = e; });
    QCOMPARE(support::openAndWait(studio, bad), ModelId(0));
    QVERIFY2(error.contains(QStringLiteral("broken.off")), qPrintable(error));
    QCOMPARE(studio.document().models().size(), std::size_t(1));
    QVERIFY(studio.log().entries().constLast().level == Log::Level::Error);
  }

  void stageResultsAreDerivedModels() {
    const auto dir = support::scratch("document_stage");
    Studio studio(Studio::Plugins::None);
    studio.registry().add(std::make_shared<support::EchoParamsStage>());
    const ModelId src = support::openAndWait(studio, support::writeSphere(dir));
    const auto before = studio.document().undoStack()->count();
    const support::RunOutcome r = support::runAndWait(studio, {"test.echo", {{"surface", src}}, {}, false});
    QVERIFY(r.committed);
    QCOMPARE(studio.document().undoStack()->count(), before + 1);  // one step
    const auto kids = studio.document().children(src);
    QCOMPARE(kids.size(), std::size_t(1));
    const Model* out = studio.document().model(kids[0]);
    QVERIFY(out->name.startsWith(QStringLiteral("sphere")));
    QVERIFY(!studio.document().model(src)->visible);  // the result covers its input
    QVERIFY(out->visible);
    const DataNode* node = studio.document().provenance().node(out->node);
    QVERIFY(node && node->kind == DataNode::Kind::Stage);
    QCOMPARE(out->name, QStringLiteral("sphere · Echo parameters"));
    // A result of a result: the tree shows the chain, the name stays short.
    const ModelId first = kids[0];
    QVERIFY(support::runAndWait(studio, {"test.echo", {{"surface", first}}, {}, false}).committed);
    QCOMPARE(studio.document().model(studio.document().children(first).at(0))->name, QStringLiteral("sphere · Echo parameters"));
  }

  void badRequestsAreRefused() {
    Studio studio(Studio::Plugins::None);
    studio.registry().add(std::make_shared<support::EchoParamsStage>());
    QString error;
    QVERIFY(!studio.runner().start({"no.such", {}, {}, false}, &error));
    QVERIFY(error.contains(QStringLiteral("no.such")));
    QVERIFY(!studio.runner().start({"test.echo", {}, {}, false}, &error));
    QVERIFY2(error.contains(QStringLiteral("Surface")), qPrintable(error));
    QVERIFY(!studio.runner().start({"test.echo", {{"surface", 42}}, {}, false}, &error));
  }
};

BIMESH_STUDIO_TEST(DocumentTest, "document");
#include "DocumentTest.moc"
