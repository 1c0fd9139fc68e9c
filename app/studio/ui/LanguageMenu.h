#pragma once
// View › Language: the system's language or one of the translations found, kept in the settings.
// The choice applies from the next start: the menus, docks and panels are built translated.

#include <QMenu>

class QActionGroup;

namespace bimesh::studio {

class LanguageMenu : public QMenu {
  Q_OBJECT
public:
  explicit LanguageMenu(QWidget* parent = nullptr);

signals:
  // After the setting was changed to `language` (empty: the system's).
  void languageChosen(const QString& language);

private:
  void choose(const QString& language);

  QActionGroup* group_ = nullptr;
};

}  // namespace bimesh::studio
