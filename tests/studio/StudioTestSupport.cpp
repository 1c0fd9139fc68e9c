#include "StudioTestSupport.h"

#include <QUndoStack>

#include "support/TestMeshes.h"

#include <bimesh/image/ImageVolume.h>

#include <QSignalSpy>

#include <cmath>
#include <sstream>

namespace bimesh::studio::support {

std::map<std::string, TestFactory>& testRegistry() {
  static std::map<std::string, TestFactory> r;
  return r;
}

std::filesystem::path scratch(const std::string& name) { return bimesh::test::scratchDir("studio_" + name); }

QString writeSphere(const std::filesystem::path& dir, const std::string& file, int levels) {
  auto mesh = std::make_shared<SurfaceMesh>(buildSurfaceMesh(bimesh::test::icosphere(levels, 2.0)));
  std::filesystem::create_directories(dir);
  const auto path = dir / file;
  writeFile(path, Data(std::shared_ptr<const SurfaceMesh>(mesh)));
  return QString::fromStdString(path.string());
}

QString writeCubeTets(const std::filesystem::path& dir, const std::string& file, int n) {
  auto mesh = std::make_shared<TetMesh>(bimesh::test::cubeTets(n, 1.0));
  std::filesystem::create_directories(dir);
  const auto path = dir / file;
  writeFile(path, Data(std::shared_ptr<const TetMesh>(mesh)));
  return QString::fromStdString(path.string());
}

QString writeBlobMap(const std::filesystem::path& dir, const std::string& file) {
  auto image = std::make_shared<ImageVolume>();
  image->dims = {24, 24, 24};
  image->spacing = Vec3::Constant(2.0);
  image->unit = "Å";
  image->voxels.resize(image->voxelCount());
  for (int k = 0; k < 24; ++k)
    for (int j = 0; j < 24; ++j)
      for (int i = 0; i < 24; ++i) {
        auto blob = [&](double x, double y, double z) { return std::exp(-((i - x) * (i - x) + (j - y) * (j - y) + (k - z) * (k - z)) / 18.0); };
        image->voxels[image->index(i, j, k)] = float(blob(9, 11, 12) + blob(15, 12, 12));
      }
  std::filesystem::create_directories(dir);
  const auto path = dir / file;
  writeFile(path, Data(std::shared_ptr<const ImageVolume>(image)));
  return QString::fromStdString(path.string());
}

QString writeTinyPdb(const std::filesystem::path& dir, const std::string& file) {
  std::filesystem::create_directories(dir);
  const auto path = dir / file;
  writeFileAtomically(path,
                      "ATOM      1  N   THR A   1      17.047  14.099   3.625  1.00 13.79           N  \n"
                      "ATOM      2  CA  THR A   1      16.967  12.784   4.338  1.00 10.80           C  \n"
                      "ATOM      3  C   THR A   1      15.685  12.755   5.133  1.00  9.19           C  \n"
                      "ATOM      4  O   THR A   1      15.268  13.825   5.594  1.00  9.85           O  \n"
                      "ATOM      5  CB  THR A   1      18.170  12.703   5.337  1.00 13.02           C  \n"
                      "ATOM      6  OG1 THR A   1      19.334  12.829   4.463  1.00 15.06           O  \n"
                      "ATOM      7  CG2 THR A   1      18.150  11.546   6.304  1.00 14.23           C  \n"
                      "ATOM      8  N   THR A   2      15.115  11.555   5.265  1.00  7.81           N  \n"
                      "ATOM      9  CA  THR A   2      13.856  11.469   6.066  1.00  8.31           C  \n"
                      "ATOM     10  C   THR A   2      14.164  10.785   7.379  1.00  5.80           C  \n"
                      "ATOM     11  O   THR A   2      14.993   9.862   7.443  1.00  6.94           O  \n"
                      "ATOM     12  CB  THR A   2      12.732  10.711   5.261  1.00 10.32           C  \n"
                      "ATOM     13  OG1 THR A   2      13.308   9.439   4.926  1.00 12.81           O  \n"
                      "ATOM     14  CG2 THR A   2      12.484  11.442   3.895  1.00 11.90           C  \n"
                      "ATOM     15  N   CYS A   3      13.488  11.241   8.417  1.00  5.24           N  \n"
                      "ATOM     16  CA  CYS A   3      13.660  10.707   9.787  1.00  5.39           C  \n"
                      "END\n");
  return QString::fromStdString(path.string());
}

bool waitFor(Job* job, int timeoutMs) {
  if (!job) return false;
  QPointer<Job> guard(job);
  bool finished = false;
  QObject::connect(job, &Job::finished, job, [&finished] { finished = true; });
  return QTest::qWaitFor([&] { return finished || !guard; }, timeoutMs);
}

ModelId openAndWait(Studio& studio, const QString& path) {
  ModelId id = 0;
  bool failed = false;
  auto c1 = QObject::connect(&studio, &Studio::fileOpened, [&](ModelId m, const QString&) { id = m; });
  auto c2 = QObject::connect(&studio, &Studio::openFailed, [&](const QString&, const QString&) { failed = true; });
  studio.openFiles({path});
  // A timeout leaves id at 0, which the callers check.
  (void)QTest::qWaitFor([&] { return id != 0 || failed; }, 30000);
  QObject::disconnect(c1);
  QObject::disconnect(c2);
  return id;
}

RunOutcome runAndWait(Studio& studio, const StageRequest& request, int timeoutMs) {
  RunOutcome out;
  StageJob* job = studio.runner().start(request, &out.error);
  if (!job) return out;
  out.started = true;
  bool done = false;
  auto c = QObject::connect(&studio.runner(), &StageRunner::jobFinished, [&](StageJob* j, bool committed) {
    if (j != job) return;
    out.committed = committed;
    out.result = j->result();
    done = true;
  });
  // A timeout leaves out.committed false, which the callers check.
  (void)QTest::qWaitFor([&] { return done; }, timeoutMs);
  QObject::disconnect(c);
  return out;
}

bool sameData(const Data& a, const Data& b, QString* why) {
  auto fail = [&](const QString& w) {
    if (why) *why = w;
    return false;
  };
  if (a.kind() != b.kind()) return fail(QStringLiteral("kinds differ"));
  if (auto sa = a.get<SurfaceMesh>()) {
    auto sb = b.get<SurfaceMesh>();
    const TriangleArrays x = toArrays(*sa, false), y = toArrays(*sb, false);
    if (x.points.size() != y.points.size() || x.triangles != y.triangles) return fail(QStringLiteral("topology differs"));
    for (std::size_t i = 0; i < x.points.size(); ++i)
      if (x.points[i] != y.points[i]) return fail(QStringLiteral("point %1 differs").arg(i));
    return true;
  }
  if (auto ta = a.get<TetMesh>()) {
    auto tb = b.get<TetMesh>();
    if (ta->tets != tb->tets || ta->regions != tb->regions || ta->faces != tb->faces || ta->faceMarkers != tb->faceMarkers)
      return fail(QStringLiteral("elements differ"));
    if (ta->points.size() != tb->points.size()) return fail(QStringLiteral("point counts differ"));
    for (std::size_t i = 0; i < ta->points.size(); ++i)
      if (ta->points[i] != tb->points[i]) return fail(QStringLiteral("point %1 differs").arg(i));
    return true;
  }
  if (auto fa = a.get<FaceSelection>()) return fa->faces == b.get<FaceSelection>()->faces || fail(QStringLiteral("selections differ"));
  return a.identity() == b.identity() || fail(QStringLiteral("not comparable"));
}

DocumentSnapshot snapshot(const Document& doc) {
  DocumentSnapshot s;
  for (const Model& m : doc.models())
    s.models.push_back({m.id, m.source, m.name, m.filePath, m.color.rgba(), m.visible, m.node, m.data.identity()});
  s.undoCount = doc.undoStack()->count();
  s.undoIndex = doc.undoStack()->index();
  s.runs = doc.provenance().runs().size();
  s.nodes = doc.provenance().nodes().size();
  return s;
}

EchoParamsStage::EchoParamsStage() {
  info_.id = "test.echo";
  info_.version = "1.0.0";
  info_.title = "Echo parameters";
  info_.category = "Test";
  info_.help = "Copies its input and reports the parameters it got";
  info_.inputs = {{"surface", kinds(DataKind::Surface), "Surface", "The surface to copy", false}};
  info_.outputs = {{"surface", kinds(DataKind::Surface), "Surface", "", false}};
  info_.params = {
      ParamSpec::boolean("flag", "Flag", false).withHelp("A yes/no switch"),
      ParamSpec::integer("count", "Count", 12, 2, 500).withUnit("cells").withHelp("How many cells"),
      ParamSpec::real("ratio", "Ratio", 0.25, 0.0, 1.0).withHelp("A fraction"),
      ParamSpec::length("size", "Size", Length{0.015, true}).withHelp("A length"),
      ParamSpec::choice("mode", "Mode", "a", {{"a", "Mode A", "the first"}, {"b", "Mode B", "the second"}, {"c", "Mode C", ""}}),
      ParamSpec::string("label", "Label", "none").withHelp("Free text"),
      ParamSpec::real("expert", "Expert knob", 3.5, -10, 10).asAdvanced().withHelp("Only for experts")};
}

StageOutput EchoParamsStage::run(const StageInputs& inputs, const ParamSet& p, Progress& progress) const {
  StageOutput out;
  out.add("surface", inputs.get("surface"));
  out.metrics.set("got.flag", p.getBool("flag"));
  out.metrics.set("got.count", p.getInt("count"));
  out.metrics.set("got.ratio", p.getReal("ratio"));
  out.metrics.set("got.size", p.getLength("size"));
  out.metrics.set("got.mode", p.getString("mode"));
  out.metrics.set("got.label", p.getString("label"));
  out.metrics.set("got.expert", p.getReal("expert"));
  return out;
}

KeepFacesStage::KeepFacesStage() {
  info_.id = "test.keep_faces";
  info_.version = "1.0.0";
  info_.title = "Keep faces";
  info_.category = "Test";
  info_.inputs = {{"surface", kinds(DataKind::Surface), "Surface", "", false},
                  {"selection", kinds(DataKind::Selection), "Face selection", "", true}};
  info_.outputs = {{"surface", kinds(DataKind::Surface), "Surface", "", false}};
  info_.params = {ParamSpec::string("faces", "Face ids", "").asAdvanced()};
}

StageOutput KeepFacesStage::run(const StageInputs& inputs, const ParamSet& params, Progress&) const {
  auto mesh = inputs.require<SurfaceMesh>("surface");
  std::vector<char> keep(mesh->n_faces(), 0);
  if (auto sel = inputs.optional<FaceSelection>("selection"))
    for (std::int32_t f : sel->faces) keep.at(std::size_t(f)) = 1;
  std::istringstream text(params.getString("faces"));
  for (std::string item; text >> item;) {
    const auto dash = item.find('-');
    const int a = std::stoi(item.substr(0, dash)), b = dash == std::string::npos ? a : std::stoi(item.substr(dash + 1));
    for (int f = a; f <= b; ++f) keep.at(std::size_t(f)) = 1;
  }
  TriangleArrays all = toArrays(*mesh, false), kept;
  kept.points = all.points;
  for (std::size_t f = 0; f < all.triangles.size(); ++f)
    if (keep[f]) kept.triangles.push_back(all.triangles[f]);
  if (kept.triangles.empty()) throw InputError("no faces to keep");
  StageOutput out;
  out.add("surface", Data(std::shared_ptr<const SurfaceMesh>(std::make_shared<SurfaceMesh>(buildSurfaceMesh(kept)))));
  return out;
}

}  // namespace bimesh::studio::support
