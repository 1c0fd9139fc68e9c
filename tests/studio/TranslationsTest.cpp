// The studio in German: the language setting picks the translations main() installs, the studio's
// own texts and the plugins' stage texts come out German (and English again for "en"), and every
// text of every real stage has a German translation in the context the GUI asks for.
#include "StudioTestSupport.h"

#include "StageText.h"
#include "Translations.h"
#include "ui/LanguageMenu.h"

#include <QFile>
#include <QLibraryInfo>
#include <QLocale>
#include <QSignalSpy>
#include <QTranslator>

#include <algorithm>

using namespace bimesh;
using namespace bimesh::studio;

namespace {

const StageInfo& stageInfo(Studio& studio, std::string_view id) {
  const StagePtr stage = studio.registry().find(std::string(id));
  if (!stage) throw std::runtime_error("no stage " + std::string(id));
  return stage->info();
}

// Units such as "°", "Å" and "%" are symbols, not words, and are left unmarked.
bool isWord(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); });
}

}  // namespace

class TranslationsTest : public QObject {
  Q_OBJECT
private slots:
  void init() { setLanguageSetting(QString()); }
  void cleanup() {
    setLanguageSetting(QString());
    installTranslations(*QCoreApplication::instance(), QStringLiteral("en"));
  }

  void theSettingChoosesTheLanguage() {
    Studio studio(Studio::Plugins::None);
    studio.plugins().loadFolder(BIMESH_PLUGIN_DIR);
    const StageInfo& remesh = stageInfo(studio, "surface.remesh");
    const StageInfo& fillHoles = stageInfo(studio, "surface.fill_holes");  // the editing stages share a context
    const ParamSpec* resolution = remesh.findParam("resolution");
    QVERIFY(resolution);

    setLanguageSetting(QStringLiteral("de"));
    QCOMPARE(languageSetting(), QStringLiteral("de"));
    QVERIFY(installTranslations(*QCoreApplication::instance(), languageSetting()));
    QCOMPARE(QCoreApplication::translate("bimesh::studio::MainWindow", "&File"), QStringLiteral("&Datei"));
    QCOMPARE(LanguageMenu().title(), QStringLiteral("Sp&rache"));
    QCOMPARE(stageTitle(remesh), QStringLiteral("Oberfläche neu vernetzen"));
    QCOMPARE(stageCategory(remesh), QStringLiteral("Oberfläche"));
    QCOMPARE(stageText(remesh, resolution->label), QStringLiteral("Auflösung"));
    QCOMPARE(stageTitle(fillHoles), QStringLiteral("Löcher füllen"));
    QCOMPARE(QLocale().toString(1.5), QStringLiteral("1,5"));
    if (QFile::exists(QLibraryInfo::path(QLibraryInfo::TranslationsPath) + QStringLiteral("/qtbase_de.qm")))
      QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), QStringLiteral("Abbrechen"));

    setLanguageSetting(QStringLiteral("en"));
    QVERIFY(installTranslations(*QCoreApplication::instance(), languageSetting()));
    QCOMPARE(QCoreApplication::translate("bimesh::studio::MainWindow", "&File"), QStringLiteral("&File"));
    QCOMPARE(stageTitle(remesh), QStringLiteral("Remesh surface"));
    QCOMPARE(stageTitle(fillHoles), QStringLiteral("Fill holes"));
    QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), QStringLiteral("Cancel"));
    QCOMPARE(QLocale().toString(1.5), QStringLiteral("1.5"));

    // A language without a translation keeps the English texts and says so.
    QVERIFY(!installTranslations(*QCoreApplication::instance(), QStringLiteral("sw")));
    QCOMPARE(stageTitle(remesh), QStringLiteral("Remesh surface"));
  }

  void theMenuListsTheTranslationsAndStoresTheChoice() {
    QVERIFY(availableLanguages().contains(QStringLiteral("en")));
    QVERIFY(availableLanguages().contains(QStringLiteral("de")));
    QCOMPARE(languageName(QStringLiteral("de")), QStringLiteral("Deutsch"));
    QCOMPARE(languageName(QStringLiteral("en")), QStringLiteral("English"));

    LanguageMenu menu;
    QAction* system = nullptr;
    QAction* german = nullptr;
    for (QAction* a : menu.actions()) {
      if (a->isSeparator()) continue;
      if (a->data().toString().isEmpty()) system = a;
      if (a->text() == QStringLiteral("Deutsch")) german = a;
    }
    QVERIFY(system && german);
    QVERIFY(system->isChecked());
    QSignalSpy chosen(&menu, &LanguageMenu::languageChosen);
    german->trigger();
    QCOMPARE(languageSetting(), QStringLiteral("de"));
    QCOMPARE(chosen.count(), 1);
    QVERIFY(german->isChecked());
    system->trigger();
    QCOMPARE(languageSetting(), QString());
    QCOMPARE(chosen.count(), 2);
  }

  void everyStageTextHasAGermanTranslation() {
    QTranslator german;
    bool loaded = false;
    for (const QString& dir : translationDirs())
      if ((loaded = german.load(QStringLiteral("bimesh_de"), dir))) break;
    QVERIFY2(loaded, "bimesh_de.qm not found next to the test");
    Studio studio(Studio::Plugins::None);
    studio.plugins().loadFolder(BIMESH_PLUGIN_DIR);
    QStringList missing;
    int texts = 0;
    for (const StagePtr& stage : studio.registry().stages()) {
      const StageInfo& info = stage->info();
      const std::string& context = stageTranslationContext(info);
      auto check = [&](const std::string& text) {
        if (text.empty() || !isWord(text)) return;
        ++texts;
        if (german.translate(context.c_str(), text.c_str()).isEmpty())
          missing << QStringLiteral("[%1] %2").arg(QString::fromStdString(context), QString::fromStdString(text));
      };
      check(info.title);
      check(info.category);
      check(info.help);
      for (const auto* ports : {&info.inputs, &info.outputs})
        for (const PortSpec& port : *ports) {
          check(port.label);
          check(port.help);
        }
      for (const ParamSpec& spec : info.params) {
        check(spec.label);
        check(spec.help);
        check(spec.unit);
        for (const Choice& c : spec.choices) {
          check(c.label);
          check(c.help);
        }
      }
    }
    QVERIFY2(texts > 250, qPrintable(QStringLiteral("only %1 stage texts found").arg(texts)));
    QVERIFY2(missing.isEmpty(), qPrintable(missing.join(QLatin1Char('\n'))));
  }
};

BIMESH_STUDIO_TEST(TranslationsTest, "translations");
#include "TranslationsTest.moc"
