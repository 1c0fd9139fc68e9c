#pragma once
// Information and log: what the current model is (kind, sizes, bounds, file, how it was made;
// for an image, where its slices cut) above the read-only log of the session (stage messages, timings, metrics, errors).

#include "document/Model.h"

#include <QWidget>

class QLabel;
class QPlainTextEdit;

namespace bimesh::studio {

class Document;
class ImageSlicesBox;
class Log;

class InfoDock : public QWidget {
  Q_OBJECT
public:
  InfoDock(Document& doc, Log& log, QWidget* parent = nullptr);
  void setModel(ModelId id);
  QPlainTextEdit* logView() const { return log_; }
  // Shown beside the information while the current model is an image.
  ImageSlicesBox* slicesBox() const { return slices_; }

private:
  void refresh();
  Document& doc_;
  ModelId id_ = 0;
  QLabel* info_;
  ImageSlicesBox* slices_;
  QPlainTextEdit* log_;
};

}  // namespace bimesh::studio
