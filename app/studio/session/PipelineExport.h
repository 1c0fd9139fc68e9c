#pragma once
// "Export pipeline": the STEPS.json that `bimesh pipeline` replays to make the chosen models'
// data again, bit for bit. It loads the files the models started from, runs the recorded stage
// runs with the exact parameter values given, and saves the results. Data made by GUI edits
// (a transform) cannot be recomputed by a stage, so it is written next to the pipeline and
// loaded from there.

#include "document/Model.h"

#include <bimesh/stage/Pipeline.h>

#include <QString>

#include <filesystem>
#include <utility>
#include <vector>

namespace bimesh::studio {

class Document;

struct ExportTarget {
  ModelId model = 0;
  QString savePath;  // where the replay saves it; relative paths are relative to the pipeline
};

struct PipelinePlan {
  Pipeline pipeline;
  // Edited data the pipeline loads, to be written before it.
  std::vector<std::pair<Data, std::filesystem::path>> dataFiles;
  QStringList notes;  // what the user should know (edits written as files)
};

// Throws bimesh::Error naming the model and the reason when its data cannot be recorded.
PipelinePlan planPipeline(const Document& doc, const std::vector<ExportTarget>& targets, const QString& pipelineFile);
// The folder for edited data next to a pipeline or session file: "steps.json" -> "steps.data".
QString dataFolderFor(const QString& file);
// Writes the data files, then the pipeline, each atomically.
void writePipeline(const PipelinePlan& plan, const QString& pipelineFile);
// The file extension data of this kind is kept in when the GUI writes it for a replay.
const char* exactFormatExtension(DataKind kind);

}  // namespace bimesh::studio
