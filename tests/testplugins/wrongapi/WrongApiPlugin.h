#pragma once
// A test-only plugin that claims another stage API: the host must refuse it with a message.

#include <bimesh/plugin/StagePlugin.h>

#include <QObject>

class WrongApiPlugin : public QObject, public bimesh::StagePlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID BIMESH_STAGE_PLUGIN_IID FILE "wrongapi.json")
  Q_INTERFACES(bimesh::StagePlugin)

public:
  std::vector<bimesh::StagePtr> stages() const override { return {}; }
};
