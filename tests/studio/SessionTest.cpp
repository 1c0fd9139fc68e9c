// A saved session opens again to the same models: names, colours, visibility, the tree, and
// bit-identical data recomputed from the recorded runs.
#include "StudioTestSupport.h"
#include "support/TestMeshes.h"

#include <QUndoStack>

#include "document/Transform.h"
#include "session/Session.h"
#include "support/ToyStages.h"

using namespace bimesh;
using namespace bimesh::studio;

class SessionTest : public QObject {
  Q_OBJECT
private slots:
  void roundTrip() {
    const auto dir = support::scratch("session");
    const QString file = QString::fromStdString((dir / "work.bimesh-session").string());
    std::vector<Model> before;
    {
      Studio studio(Studio::Plugins::None);
      studio.registry().add(std::make_shared<bimesh::test::ScaleStage>());
      studio.registry().add(std::make_shared<support::KeepFacesStage>());
      Document& doc = studio.document();
      const ModelId a = support::openAndWait(studio, support::writeSphere(dir));
      auto r = support::runAndWait(studio, {"toy.scale", {{"surface", a}}, {{"factor", 1.25}, {"offset", std::string("10%")}}, false});
      QVERIFY(r.committed);
      const ModelId b = doc.children(a).at(0);
      doc.rename(b, QStringLiteral("scaled sphere"));
      doc.setColor(b, QColor(1, 2, 3));
      const Data moved = transformData(doc.model(a)->data, makeTransform({5, 0, 0}, {0, 0, 0}, {1, 1, 1}, {0, 0, 0}));
      doc.replaceData(a, moved, doc.provenance().addEdit(QStringLiteral("Transform"), moved, QStringLiteral("moved")), QStringLiteral("Transform"));
      auto sel = std::make_shared<FaceSelection>();
      sel->faces = {3, 4, 5};
      Model s;
      s.name = QStringLiteral("picked");
      s.data = Data(std::shared_ptr<const FaceSelection>(sel));
      s.source = b;
      s.node = doc.provenance().addEdit(QStringLiteral("Face selection"), s.data, s.name);
      const ModelId selId = doc.addModel(s, QStringLiteral("Select"));
      // A run that takes the selection: the session must give it back before replaying.
      auto keep = support::runAndWait(studio, {"test.keep_faces", {{"surface", b}, {"selection", selId}}, {}, false});
      QVERIFY2(keep.committed, qPrintable(QString::fromStdString(keep.result.error)));
      saveSession(doc, file);
      before = doc.models();
      QVERIFY(isSessionFile(file));
    }
    Studio studio(Studio::Plugins::None);
    studio.registry().add(std::make_shared<bimesh::test::ScaleStage>());
    studio.registry().add(std::make_shared<support::KeepFacesStage>());
    Document& doc = studio.document();
    support::openAndWait(studio, support::writeSphere(dir, "other.off"));  // replaced by the session
    SessionJob job(readSession(file), studio.registry(), file);
    job.start(studio.ioPool());
    QVERIFY(support::waitFor(&job));
    const QStringList problems = job.apply(doc);
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join('\n')));
    QCOMPARE(doc.models().size(), before.size());
    QCOMPARE(doc.undoStack()->count(), 0);
    for (std::size_t i = 0; i < before.size(); ++i) {
      const Model& want = before[i];
      const Model* got = nullptr;
      for (const Model& m : doc.models())
        if (m.name == want.name) got = &m;
      QVERIFY2(got, qPrintable(want.name));
      QCOMPARE(got->color, want.color);
      QCOMPARE(got->visible, want.visible);
      QString why;
      QVERIFY2(support::sameData(got->data, want.data, &why), qPrintable(want.name + ": " + why));
      const Model* parent = doc.model(got->source);
      const QString wantParent = [&] {
        for (const Model& m : before)
          if (m.id == want.source) return m.name;
        return QString();
      }();
      QCOMPARE(parent ? parent->name : QString(), wantParent);
    }
  }

  void badSessionsAreRefusedWithTheFileName() {
    const auto dir = support::scratch("session_bad");
    const std::string file = (dir / "bad.bimesh-session").string();
    bimesh::test::writeText(file, "{\"bimesh_session\": 1, \"models\": [");
    try {
      readSession(QString::fromStdString(file));
      QFAIL("a broken session was read");
    } catch (const Error& e) {
      QVERIFY(QString::fromUtf8(e.what()).contains(QStringLiteral("bad.bimesh-session")));
    }
  }
};

BIMESH_STUDIO_TEST(SessionTest, "session");
#include "SessionTest.moc"
