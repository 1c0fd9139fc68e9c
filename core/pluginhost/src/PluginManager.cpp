#include <bimesh/plugin/PluginManager.h>
#include <bimesh/plugin/StagePlugin.h>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QLibrary>
#include <QPluginLoader>

#include <algorithm>
#include <cstdlib>
#include <set>

namespace bimesh {

struct PluginManager::Loaders {
  std::vector<std::unique_ptr<QPluginLoader>> list;
};

PluginManager::PluginManager(StageRegistry& registry) : registry_(registry), loaders_(std::make_unique<Loaders>()) {}

// Loaders are released without unloading: stages created by a plugin may outlive the manager.
PluginManager::~PluginManager() {
  for (auto& l : loaders_->list) l.release();
}

std::vector<std::string> PluginManager::defaultSearchPath() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("BIMESH_PLUGIN_PATH"); env && *env) {
    for (const QString& p : QString::fromLocal8Bit(env).split(':', Qt::SkipEmptyParts)) out.push_back(p.toStdString());
  }
  QString exeDir = QCoreApplication::instance() ? QCoreApplication::applicationDirPath() : QString();
  if (exeDir.isEmpty()) exeDir = QFileInfo(QStringLiteral("/proc/self/exe")).canonicalFilePath().section('/', 0, -2);
  if (!exeDir.isEmpty()) {
    out.push_back(QDir(exeDir).filePath(QStringLiteral("plugins")).toStdString());
    out.push_back(QDir(exeDir).filePath(QStringLiteral("../lib/bimesh/plugins")).toStdString());
  }
  return out;
}

std::size_t PluginManager::loadDefault() {
  std::size_t n = 0;
  std::set<QString> seen;
  for (const std::string& folder : defaultSearchPath()) {
    const QString canonical = QFileInfo(QString::fromStdString(folder)).canonicalFilePath();
    if (canonical.isEmpty() || !seen.insert(canonical).second) continue;
    n += loadFolder(canonical.toStdString());
  }
  return n;
}

std::size_t PluginManager::loadFolder(const std::string& folder) {
  QDir dir(QString::fromStdString(folder));
  if (!dir.exists()) return 0;
  std::size_t n = 0;
  const QStringList files = dir.entryList(QDir::Files, QDir::Name);
  for (const QString& f : files) {
    if (!QLibrary::isLibrary(f)) continue;
    if (loadFile(dir.filePath(f).toStdString())) ++n;
  }
  return n;
}

std::vector<PluginRecord> PluginManager::failures() const {
  std::vector<PluginRecord> out;
  std::copy_if(records_.begin(), records_.end(), std::back_inserter(out), [](const PluginRecord& r) { return !r.loaded; });
  return out;
}

bool PluginManager::loadFile(const std::string& file) {
  PluginRecord rec;
  rec.file = file;
  auto finish = [&](bool ok, std::string error = {}) {
    rec.loaded = ok;
    rec.error = std::move(error);
    records_.push_back(std::move(rec));
    return ok;
  };
  auto loader = std::make_unique<QPluginLoader>(QString::fromStdString(file));
  // Reading the metadata does not run any plugin code.
  const QJsonObject meta = loader->metaData();
  if (meta.isEmpty()) return finish(false, "not a Qt plugin (no metadata): " + loader->errorString().toStdString());
  const QString iid = meta.value(QStringLiteral("IID")).toString();
  const QJsonObject data = meta.value(QStringLiteral("MetaData")).toObject();
  rec.id = data.value(QStringLiteral("id")).toString().toStdString();
  rec.name = data.value(QStringLiteral("name")).toString().toStdString();
  rec.version = data.value(QStringLiteral("version")).toString().toStdString();
  rec.description = data.value(QStringLiteral("description")).toString().toStdString();
  rec.api = data.value(QStringLiteral("api")).toInt(0);
  if (!iid.startsWith(QStringLiteral("org.bimesh.StagePlugin/")))
    return finish(false, "not a bimesh stage plugin (interface " + iid.toStdString() + ")");
  if (rec.id.empty()) return finish(false, "its metadata has no \"id\"");
  if (rec.api != kStageApiVersion || iid != QStringLiteral(BIMESH_STAGE_PLUGIN_IID))
    return finish(false, "built for stage API " + std::to_string(rec.api) + ", but this bimesh provides API " +
                             std::to_string(kStageApiVersion) + "; rebuild the plugin against this version");
  for (const auto& r : records_)
    if (r.loaded && r.id == rec.id) return finish(false, "plugin id '" + rec.id + "' is already loaded from " + r.file);

  QObject* instance = loader->instance();
  if (!instance) return finish(false, "cannot be loaded: " + loader->errorString().toStdString());
  auto* plugin = qobject_cast<StagePlugin*>(instance);
  if (!plugin) return finish(false, "does not implement the bimesh StagePlugin interface");
  std::vector<StagePtr> stages;
  try {
    stages = plugin->stages();
  } catch (const std::exception& e) {
    return finish(false, std::string("failed while listing its stages: ") + e.what());
  }
  std::string problems;
  for (const StagePtr& s : stages) {
    try {
      registry_.add(s, rec.id);
      rec.stages.push_back(s->info().id);
    } catch (const std::exception& e) {
      problems += (problems.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  loaders_->list.push_back(std::move(loader));
  if (!problems.empty() && rec.stages.empty()) return finish(false, problems);
  return finish(true, problems);
}

}  // namespace bimesh
