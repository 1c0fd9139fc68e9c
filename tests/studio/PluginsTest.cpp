// Plugins that cannot be loaded (built for another stage API, or not a plugin at all) are listed
// with the reason in the plugins dialog, next to the loaded ones; nothing crashes.
#include "StudioTestSupport.h"

#include "support/TestMeshes.h"
#include "ui/PluginListModel.h"
#include "ui/PluginsDialog.h"

#include <QTableView>

using namespace bimesh;
using namespace bimesh::studio;

class PluginsTest : public QObject {
  Q_OBJECT
private slots:
  void brokenPluginsAreReported() {
    const auto dir = support::scratch("plugins");
    const std::string garbage = (dir / "libbimesh_garbage.so").string();
    bimesh::test::writeText(garbage, std::string("\x7f" "ELF this is not a shared library at all \x01\x02\x03", 48));
    Studio studio(Studio::Plugins::None);
    studio.plugins().loadFolder(BIMESH_PLUGIN_DIR);
    QVERIFY(!studio.plugins().loadFile(BIMESH_TEST_PLUGIN_DIR "/libbimesh_test_wrongapi.so"));
    QVERIFY(!studio.plugins().loadFile(garbage));
    QVERIFY(studio.registry().find("mesh.quality"));

    PluginListModel model(studio.plugins().plugins());
    QCOMPARE(model.failureCount(), 2);
    int wrongApi = -1, junk = -1, quality = -1;
    for (int row = 0; row < model.rowCount(); ++row) {
      const QString file = model.index(row, PluginListModel::File).data(Qt::ToolTipRole).toString();
      if (file.endsWith(QStringLiteral("libbimesh_test_wrongapi.so"))) wrongApi = row;
      if (file.endsWith(QStringLiteral("libbimesh_garbage.so"))) junk = row;
      if (model.index(row, PluginListModel::Id).data().toString() == QStringLiteral("bimesh.quality")) quality = row;
    }
    QVERIFY(wrongApi >= 0 && junk >= 0 && quality >= 0);
    QCOMPARE(model.index(wrongApi, PluginListModel::Status).data().toString(), QStringLiteral("not loaded"));
    QCOMPARE(model.index(wrongApi, PluginListModel::Api).data().toInt(), 99);
    QCOMPARE(model.index(wrongApi, PluginListModel::Version).data().toString(), QStringLiteral("9.0.0"));
    QVERIFY(model.index(wrongApi, PluginListModel::Error).data().toString().contains(QStringLiteral("stage API 99")));
    QVERIFY(!model.index(junk, PluginListModel::Error).data().toString().isEmpty());
    QCOMPARE(model.index(quality, PluginListModel::Status).data().toString(), QStringLiteral("loaded"));
    QVERIFY(model.index(quality, PluginListModel::Stages).data().toString().contains(QStringLiteral("mesh.quality")));
    QCOMPARE(model.index(quality, PluginListModel::Api).data().toInt(), kStageApiVersion);

    PluginsDialog dialog(studio.plugins().plugins(), PluginManager::defaultSearchPath());
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    auto* table = dialog.findChild<QTableView*>();
    QVERIFY(table);
    QCOMPARE(table->model()->rowCount(), model.rowCount());
  }
};

BIMESH_STUDIO_TEST(PluginsTest, "plugins");
#include "PluginsTest.moc"
