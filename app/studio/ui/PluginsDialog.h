#pragma once
// Help › Plugins: every plugin file found, loaded or not, with its id, version, stage API,
// stages and the reason it was refused; and the folders that were searched.

#include <bimesh/plugin/PluginManager.h>

#include <QDialog>

namespace bimesh::studio {

class PluginListModel;

class PluginsDialog : public QDialog {
  Q_OBJECT
public:
  PluginsDialog(std::vector<PluginRecord> records, const std::vector<std::string>& searchPath, QWidget* parent = nullptr);
  PluginListModel* model() const { return model_; }

private:
  PluginListModel* model_;
};

}  // namespace bimesh::studio
