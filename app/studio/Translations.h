#pragma once
// The language of the studio: Qt's and bimesh's translations for the language chosen in the
// settings (View › Language), or for the system locale when none was chosen.

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace bimesh::studio {

// The chosen language ("de", "en", ...), empty for the system's; stored as "ui/language".
QString languageSetting();
void setLanguageSetting(const QString& language);

// Where bimesh_<lang>.qm are looked for: next to the executable (build tree), then the
// installed share/bimesh/translations.
QStringList translationDirs();
// "en" (the texts of the sources) and every language a bimesh_<lang>.qm is found for.
QStringList availableLanguages();
// The language's name in itself ("Deutsch", "English"), for menus.
QString languageName(const QString& language);

// Installs the translations of `language` (empty: the system locale), replacing the ones an
// earlier call installed, and makes it the default locale for numbers. Returns false when
// bimesh has no translation for it, so the texts stay English.
bool installTranslations(QCoreApplication& app, const QString& language);

}  // namespace bimesh::studio
