#pragma once
// Helpers for the bimesh-studio tests: waiting for jobs, small meshes on disk, stages that
// echo their parameters, and exact comparisons of data.

#include "Studio.h"
#include "jobs/LoadJob.h"

#include <bimesh/core/Error.h>
#include <bimesh/io/MeshIO.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/mesh/TetMesh.h>

#include <QObject>
#include <QPointer>
#include <QTest>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace bimesh::studio::support {

// Every test class registers itself; main() runs them (or the one named on the command line).
using TestFactory = std::function<QObject*()>;
std::map<std::string, TestFactory>& testRegistry();
struct RegisterTest {
  RegisterTest(const char* name, TestFactory f) { testRegistry()[name] = std::move(f); }
};
#define BIMESH_STUDIO_TEST(Class, name) \
  static ::bimesh::studio::support::RegisterTest registered_##Class(name, [] { return new Class; })

std::filesystem::path scratch(const std::string& name);
// A surface file (an icosphere, 642 vertices) and a tet mesh file (a cube of Kuhn tets).
QString writeSphere(const std::filesystem::path& dir, const std::string& file = "sphere.off", int levels = 3);
QString writeCubeTets(const std::filesystem::path& dir, const std::string& file = "cube.vtu", int n = 3);
// A density map (MRC) of two overlapping Gaussian blobs, 24³ voxels of 2 Å, and a PDB file of
// crambin's first three residues: inputs the image and molecule stages take in well under a second.
QString writeBlobMap(const std::filesystem::path& dir, const std::string& file = "blobs.mrc");
QString writeTinyPdb(const std::filesystem::path& dir, const std::string& file = "tiny.pdb");

// Opens a file through the studio and waits for its model; 0 on failure.
ModelId openAndWait(Studio& studio, const QString& path);
// Waits until a job has finished (it may be deleted right after).
bool waitFor(Job* job, int timeoutMs = 30000);

struct RunOutcome {
  bool started = false;
  bool committed = false;
  StageResult result;
  QString error;
};
RunOutcome runAndWait(Studio& studio, const StageRequest& request, int timeoutMs = 30000);

// Exact equality of meshes: the same points (bit for bit) and the same elements.
bool sameData(const Data& a, const Data& b, QString* why = nullptr);

// Everything a user can see or undo in the document, to compare before and after.
struct DocumentSnapshot {
  struct Entry {
    ModelId id, source;
    QString name, path;
    QRgb color;
    bool visible;
    std::string node;
    const void* data;
    bool operator==(const Entry&) const = default;
  };
  std::vector<Entry> models;
  int undoCount = 0, undoIndex = 0;
  std::size_t runs = 0, nodes = 0;
  bool operator==(const DocumentSnapshot&) const = default;
};
DocumentSnapshot snapshot(const Document& doc);

// Echoes each parameter it gets in its metrics ("got.<key>"), and copies its input.
class EchoParamsStage : public Stage {
public:
  EchoParamsStage();
  const StageInfo& info() const override { return info_; }
  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override;

private:
  StageInfo info_;
};

// Keeps the faces given by its optional selection input and its "faces" text parameter ("3 5-9"),
// like the editing stages do; the output is a new surface of those faces.
class KeepFacesStage : public Stage {
public:
  KeepFacesStage();
  const StageInfo& info() const override { return info_; }
  StageOutput run(const StageInputs& inputs, const ParamSet& params, Progress& progress) const override;

private:
  StageInfo info_;
};

}  // namespace bimesh::studio::support
