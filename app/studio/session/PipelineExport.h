#pragma once
// "Export pipeline": the STEPS.json that `bimesh pipeline` replays to make the chosen models'
// data again, bit for bit. It loads the files the models started from, runs the recorded stage
// runs with the exact parameter values given, and saves the results. Data made by GUI edits
// (a transform) cannot be recomputed by a stage, so it is written next to the pipeline and
// loaded from there. A face selection given to a stage becomes that stage's "faces" text
// parameter (face ids and ranges), which the editing stages take for exactly this.

#include "document/Model.h"

#include <bimesh/stage/Pipeline.h>
#include <bimesh/stage/Registry.h>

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
  // With keepSelections: the face selections the runs take, by node (a session stores them).
  std::map<std::string, std::vector<std::int32_t>> selections;
  QStringList notes;  // what the user should know (edits written as files)
};

struct PipelineOptions {
  // To look up which stages take a "faces" parameter; without it, selections cannot be exported.
  const StageRegistry* registry = nullptr;
  // Keep selection inputs as named data (listed in PipelinePlan::selections) instead of turning
  // them into parameters: for sessions, which store them themselves.
  bool keepSelections = false;
};

// Throws bimesh::Error naming the model and the reason when its data cannot be recorded.
PipelinePlan planPipeline(const Document& doc, const std::vector<ExportTarget>& targets, const QString& pipelineFile,
                          const PipelineOptions& options = {});
// Face ids as the "faces" parameter text: sorted, runs as ranges ("3 4 17-40").
std::string faceListText(std::vector<std::int32_t> faces);
// The folder for edited data next to a pipeline or session file: "steps.json" -> "steps.data".
QString dataFolderFor(const QString& file);
// Writes the data files, then the pipeline, each atomically.
void writePipeline(const PipelinePlan& plan, const QString& pipelineFile);
// The file extension data of this kind is kept in when the GUI writes it for a replay.
const char* exactFormatExtension(DataKind kind);

}  // namespace bimesh::studio
