#pragma once

#include <bimesh/plugin/StagePlugin.h>

#include <QObject>

// The Qt plugin object: it only hands its stages to the host.
class ScalePlugin : public QObject, public bimesh::StagePlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID BIMESH_STAGE_PLUGIN_IID FILE "scale.json")
  Q_INTERFACES(bimesh::StagePlugin)

public:
  std::vector<bimesh::StagePtr> stages() const override;
};
