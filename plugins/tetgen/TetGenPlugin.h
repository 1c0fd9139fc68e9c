#pragma once

#include <bimesh/plugin/StagePlugin.h>

#include <QObject>

class TetGenPlugin : public QObject, public bimesh::StagePlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID BIMESH_STAGE_PLUGIN_IID FILE "tetgen.json")
  Q_INTERFACES(bimesh::StagePlugin)

public:
  std::vector<bimesh::StagePtr> stages() const override;
};
