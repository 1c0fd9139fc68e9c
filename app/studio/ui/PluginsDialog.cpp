#include "ui/PluginsDialog.h"

#include "ui/PluginListModel.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QTableView>
#include <QVBoxLayout>

namespace bimesh::studio {

PluginsDialog::PluginsDialog(std::vector<PluginRecord> records, const std::vector<std::string>& searchPath, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Plugins"));
  model_ = new PluginListModel(std::move(records), this);
  auto* layout = new QVBoxLayout(this);
  const int failures = model_->failureCount();
  auto* summary = new QLabel(this);
  summary->setWordWrap(true);
  summary->setText(failures == 0 ? tr("%n plugin(s) loaded. This bimesh provides stage API %1.", nullptr, model_->rowCount()).arg(kStageApiVersion)
                                 : tr("%1 of %2 plugin files could not be loaded; the reasons are listed below. "
                                      "This bimesh provides stage API %3.")
                                       .arg(failures)
                                       .arg(model_->rowCount())
                                       .arg(kStageApiVersion));
  layout->addWidget(summary);
  auto* table = new QTableView(this);
  table->setModel(model_);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->verticalHeader()->hide();
  table->horizontalHeader()->setStretchLastSection(true);
  table->resizeColumnsToContents();
  table->setWordWrap(true);
  layout->addWidget(table, 1);
  QStringList folders;
  for (const std::string& p : searchPath) folders << QString::fromStdString(p).toHtmlEscaped();
  auto* path = new QLabel(tr("Searched, in this order (set BIMESH_PLUGIN_PATH to add folders):<br>%1").arg(folders.join(QStringLiteral("<br>"))), this);
  path->setTextInteractionFlags(Qt::TextSelectableByMouse);
  path->setWordWrap(true);
  layout->addWidget(path);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  table->setColumnWidth(PluginListModel::Error, 340);
  table->resizeRowsToContents();
  resize(1100, 380);
}

}  // namespace bimesh::studio
