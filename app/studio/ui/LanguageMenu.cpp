#include "ui/LanguageMenu.h"

#include "Translations.h"

#include <QActionGroup>
#include <QLocale>
#include <QMessageBox>

namespace bimesh::studio {

LanguageMenu::LanguageMenu(QWidget* parent) : QMenu(tr("La&nguage"), parent), group_(new QActionGroup(this)) {
  setObjectName(QStringLiteral("languageMenu"));
  const QString current = languageSetting();
  auto add = [&](const QString& text, const QString& language) {
    QAction* a = addAction(text);
    a->setCheckable(true);
    a->setData(language);
    a->setChecked(language == current);
    group_->addAction(a);
    connect(a, &QAction::triggered, this, [this, language] { choose(language); });
  };
  add(tr("System default (%1)").arg(languageName(QLocale::system().name())), QString());
  addSeparator();
  for (const QString& language : availableLanguages()) add(languageName(language), language);
  // A setting for a language whose translation is gone: the system's applies, so say so.
  if (!group_->checkedAction()) group_->actions().first()->setChecked(true);
}

void LanguageMenu::choose(const QString& language) {
  if (language == languageSetting()) return;
  setLanguageSetting(language);
  emit languageChosen(language);
  // Not modal, so nothing waits on it; the window is built in the new language at the next start.
  auto* box = new QMessageBox(QMessageBox::Information, tr("Language"),
                              tr("bimesh studio will use %1 from its next start.")
                                  .arg(language.isEmpty() ? tr("the system's language") : languageName(language)),
                              QMessageBox::Ok, parentWidget());
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

}  // namespace bimesh::studio
