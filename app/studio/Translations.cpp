#include "Translations.h"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace bimesh::studio {

namespace {

const QString kSettingKey = QStringLiteral("ui/language");
// The texts of the sources are English, so English needs no translation file.
const QString kSourceLanguage = QStringLiteral("en");
// Our translators are children of the application under this name, so a second call finds them.
const QString kTranslatorName = QStringLiteral("bimesh-studio-translator");

bool install(QCoreApplication& app, const QLocale& locale, const QString& file, const QStringList& dirs) {
  auto* translator = new QTranslator(&app);
  translator->setObjectName(kTranslatorName);
  for (const QString& dir : dirs)
    if (translator->load(locale, file, QStringLiteral("_"), dir)) {
      QCoreApplication::installTranslator(translator);
      return true;
    }
  delete translator;
  return false;
}

}  // namespace

QString languageSetting() { return QSettings().value(kSettingKey).toString(); }

void setLanguageSetting(const QString& language) {
  QSettings s;
  if (language.isEmpty()) s.remove(kSettingKey);
  else s.setValue(kSettingKey, language);
}

QStringList translationDirs() {
  const QString bin = QCoreApplication::applicationDirPath();
  return {bin + QStringLiteral("/translations"), bin + QStringLiteral("/../share/bimesh/translations")};
}

QStringList availableLanguages() {
  QStringList languages{kSourceLanguage};
  for (const QString& dir : translationDirs())
    for (const QString& file : QDir(dir).entryList({QStringLiteral("bimesh_*.qm")}, QDir::Files, QDir::Name)) {
      const QString language = file.mid(7, file.size() - 7 - 3);  // bimesh_<language>.qm
      if (!languages.contains(language)) languages << language;
    }
  return languages;
}

QString languageName(const QString& language) {
  const QLocale locale(language);
  // QLocale("en") is en_US, whose own name is "American English"; the sources are just English,
  // which is also what the C locale shows.
  if (locale.language() == QLocale::English || locale.language() == QLocale::C)
    return QLocale::languageToString(QLocale::English);
  const QString name = locale.nativeLanguageName();
  if (name.isEmpty()) return language;
  return locale.toUpper(name.left(1)) + name.mid(1);  // "français" starts a menu entry
}

bool installTranslations(QCoreApplication& app, const QString& language) {
  for (QTranslator* old : app.findChildren<QTranslator*>(kTranslatorName, Qt::FindDirectChildrenOnly)) {
    QCoreApplication::removeTranslator(old);
    delete old;
  }
  const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
  QLocale::setDefault(locale);
  if (locale.language() == QLocale::English || locale.language() == QLocale::C) return true;
  install(app, locale, QStringLiteral("qtbase"), {QLibraryInfo::path(QLibraryInfo::TranslationsPath)});
  return install(app, locale, QStringLiteral("bimesh"), translationDirs());
}

}  // namespace bimesh::studio
