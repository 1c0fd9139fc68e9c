#pragma once
// Session files (.bimesh-session, JSON): the models' names, colours and visibility, the files
// they were read from and the recorded stage runs that made the rest. Opening a session
// replays those runs in the background (bit for bit the same data), then replaces the
// document. Data made by GUI edits is written next to the session; face selections are kept
// inline.
//
//   { "bimesh_session": 1,
//     "pipeline": { "bimesh_pipeline": 1, "steps": [ ...load and run steps... ] },
//     "models": [ { "name": "single-TT", "data": "single-TT", "color": "#d8b36a",
//                   "visible": true, "source": -1, "path": "..." } ],
//     "selections": { "sel": [0, 5, 17] } }

#include "jobs/Job.h"

#include <bimesh/stage/Pipeline.h>
#include <bimesh/stage/Registry.h>

#include <QColor>
#include <QString>

#include <map>
#include <memory>
#include <vector>

namespace bimesh::studio {

class Document;

inline constexpr const char* kSessionSuffix = "bimesh-session";

// Writes the session; throws bimesh::Error naming the problem.
void saveSession(const Document& doc, const QString& file);
// Whether a file is a session (by name or by its first bytes).
bool isSessionFile(const QString& file);

struct SessionModel {
  QString name;
  std::string node;
  QColor color;
  bool visible = true;
  int source = -1;  // index into models
  QString path;
};

struct SessionPlan {
  Pipeline pipeline;  // load and run steps, paths made absolute
  std::vector<SessionModel> models;
  std::map<std::string, std::vector<std::int32_t>> selections;
};
// Throws bimesh::Error naming the file and the problem.
SessionPlan readSession(const QString& file);

// Replays a session's pipeline in the background; apply() then replaces the document.
class SessionJob : public Job {
  Q_OBJECT
public:
  SessionJob(SessionPlan plan, const StageRegistry& registry, QString file, QObject* parent = nullptr);
  void start(QThreadPool* pool);
  // Replaces the document with the session's models (clearing the history). Returns the
  // problems met: files that could not be read, runs that failed, models left out.
  QStringList apply(Document& doc) const;
  QString file() const { return file_; }

protected:
  void done() override {}

private:
  struct Outcome {
    std::map<std::string, Data> data;
    QStringList problems;
    bool cancelled = false;
  };
  SessionPlan plan_;
  const StageRegistry& registry_;
  QString file_;
  std::shared_ptr<Outcome> outcome_;
};

}  // namespace bimesh::studio
