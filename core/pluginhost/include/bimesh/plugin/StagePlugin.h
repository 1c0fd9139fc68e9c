#pragma once
// The interface a stage plugin implements. A plugin is a Qt plugin (QPluginLoader) whose JSON
// metadata names it and the stage API it was built for:
//
//   { "id": "example.scale", "name": "Scale surfaces", "version": "1.0.0",
//     "api": 1, "stages": ["surface.scale"] }
//
// The host reads the metadata without running plugin code and refuses plugins built for another
// API version (kStageApiVersion) with a message that says so. See docs/stage-contract.md.

#include <bimesh/stage/Stage.h>

#include <QtPlugin>

#include <vector>

namespace bimesh {

class StagePlugin {
public:
  virtual ~StagePlugin() = default;
  // The stages this plugin provides. Called once, after loading; the stages live as long as the
  // host (plugins are never unloaded).
  virtual std::vector<StagePtr> stages() const = 0;
};

}  // namespace bimesh

// The interface id carries the API version, so a plugin of another version is not even cast.
#define BIMESH_STAGE_PLUGIN_IID "org.bimesh.StagePlugin/1"
Q_DECLARE_INTERFACE(bimesh::StagePlugin, BIMESH_STAGE_PLUGIN_IID)
