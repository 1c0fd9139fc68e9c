#pragma once
// The read-only message log of a session: stage results, timings, reader warnings, errors.

#include <QDateTime>
#include <QList>
#include <QObject>
#include <QString>

namespace bimesh::studio {

class Log : public QObject {
  Q_OBJECT
public:
  enum class Level { Info, Warning, Error };
  struct Entry {
    QDateTime time;
    Level level = Level::Info;
    QString text;
  };

  using QObject::QObject;
  void info(const QString& text) { add(Level::Info, text); }
  void warning(const QString& text) { add(Level::Warning, text); }
  void error(const QString& text) { add(Level::Error, text); }
  void add(Level level, const QString& text);
  const QList<Entry>& entries() const { return entries_; }

signals:
  void added(const bimesh::studio::Log::Entry& entry);

private:
  QList<Entry> entries_;
};

}  // namespace bimesh::studio
