#pragma once
// Information and log: what the current model is (kind, sizes, bounds, file, how it was made)
// above the read-only log of the session (stage messages, timings, metrics, errors).

#include "document/Model.h"

#include <QWidget>

class QLabel;
class QPlainTextEdit;

namespace bimesh::studio {

class Document;
class Log;

class InfoDock : public QWidget {
  Q_OBJECT
public:
  InfoDock(Document& doc, Log& log, QWidget* parent = nullptr);
  void setModel(ModelId id);
  QPlainTextEdit* logView() const { return log_; }

private:
  void refresh();
  Document& doc_;
  ModelId id_ = 0;
  QLabel* info_;
  QPlainTextEdit* log_;
};

}  // namespace bimesh::studio
