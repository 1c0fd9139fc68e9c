#include "ui/InfoDock.h"

#include "Log.h"
#include "document/Document.h"
#include "ui/ImageSlicesBox.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QSplitter>
#include <QVBoxLayout>

namespace bimesh::studio {

InfoDock::InfoDock(Document& doc, Log& log, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* split = new QSplitter(Qt::Vertical, this);
  auto* top = new QWidget(split);
  auto* row = new QHBoxLayout(top);
  row->setContentsMargins(0, 0, 0, 0);
  info_ = new QLabel(top);
  info_->setObjectName(QStringLiteral("modelInfo"));
  info_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  info_->setWordWrap(true);
  info_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  info_->setMargin(4);
  slices_ = new ImageSlicesBox(top);
  row->addWidget(info_, 1);
  row->addWidget(slices_, 0, Qt::AlignTop);
  log_ = new QPlainTextEdit(split);
  log_->setObjectName(QStringLiteral("log"));
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(20000);
  log_->setLineWrapMode(QPlainTextEdit::WidgetWidth);
  split->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(split);

  auto append = [this](const Log::Entry& e) {
    const QString time = e.time.toString(QStringLiteral("HH:mm:ss"));
    const QString color = e.level == Log::Level::Error ? QStringLiteral("#c62828") : e.level == Log::Level::Warning ? QStringLiteral("#ef6c00") : QString();
    const QString text = e.text.toHtmlEscaped().replace(QLatin1Char(' '), QStringLiteral("&nbsp;"));
    log_->appendHtml(color.isEmpty() ? QStringLiteral("<span style='color:gray'>%1</span> %2").arg(time, text)
                                     : QStringLiteral("<span style='color:gray'>%1</span> <span style='color:%2'>%3</span>").arg(time, color, text));
  };
  for (const Log::Entry& e : log.entries()) append(e);
  connect(&log, &Log::added, this, append);
  connect(&doc_, &Document::modelChanged, this, [this](ModelId id) {
    if (id == id_) refresh();
  });
  connect(&doc_, &Document::modelRemoved, this, [this](ModelId id) {
    if (id == id_) setModel(0);
  });
  refresh();
}

void InfoDock::setModel(ModelId id) {
  id_ = id;
  refresh();
}

void InfoDock::refresh() {
  const Model* m = doc_.model(id_);
  if (!m) {
    info_->setText(tr("<i>No model selected. Open a file with File › Open or drop one on the window.</i>"));
    return;
  }
  const BoundingBox b = m->data.bounds();
  QString how;
  if (const DataNode* n = doc_.provenance().node(m->node)) {
    switch (n->kind) {
      case DataNode::Kind::File: how = tr("read from %1").arg(n->path.toHtmlEscaped()); break;
      case DataNode::Kind::Edit: how = tr("edited in the studio (%1)").arg(n->description.toHtmlEscaped()); break;
      case DataNode::Kind::Stage: {
        const RunRecord& r = doc_.provenance().runs()[std::size_t(n->run)];
        QStringList params;
        for (const auto& [k, v] : r.params) params << QStringLiteral("%1=%2").arg(QString::fromStdString(k), QString::fromStdString(formatParamValue(v)));
        how = tr("made by %1 %2").arg(QString::fromStdString(r.stage), params.join(QStringLiteral(", ")).toHtmlEscaped());
        break;
      }
    }
  }
  QString text = QStringLiteral("<b>%1</b><br>%2").arg(m->name.toHtmlEscaped(), QString::fromStdString(m->data.summary()).toHtmlEscaped());
  if (!b.empty())
    text += tr("<br>bounds: [%1, %2] × [%3, %4] × [%5, %6]<br>diagonal: %7")
                .arg(b.min.x(), 0, 'g', 5).arg(b.max.x(), 0, 'g', 5).arg(b.min.y(), 0, 'g', 5).arg(b.max.y(), 0, 'g', 5)
                .arg(b.min.z(), 0, 'g', 5).arg(b.max.z(), 0, 'g', 5).arg(b.diagonal(), 0, 'g', 5);
  if (!how.isEmpty()) text += QStringLiteral("<br>") + how;
  if (!m->filePath.isEmpty()) text += tr("<br>file: %1").arg(m->filePath.toHtmlEscaped());
  info_->setText(text);
}

}  // namespace bimesh::studio
