#pragma once

#include <bimesh/plugin/StagePlugin.h>

#include <QObject>

class EditPlugin : public QObject, public bimesh::StagePlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID BIMESH_STAGE_PLUGIN_IID FILE "edit.json")
  Q_INTERFACES(bimesh::StagePlugin)

public:
  std::vector<bimesh::StagePtr> stages() const override;
};
