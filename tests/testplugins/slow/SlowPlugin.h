#pragma once
// A test-only plugin: a stage that works until it is cancelled (for cancellation tests of the
// hosts). Never installed.

#include <bimesh/plugin/StagePlugin.h>

#include <QObject>

class SlowPlugin : public QObject, public bimesh::StagePlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID BIMESH_STAGE_PLUGIN_IID FILE "slow.json")
  Q_INTERFACES(bimesh::StagePlugin)

public:
  std::vector<bimesh::StagePtr> stages() const override;
};
