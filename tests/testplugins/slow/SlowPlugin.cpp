#include "SlowPlugin.h"

#include <bimesh/mesh/SurfaceMesh.h>

#include <chrono>
#include <thread>

namespace {
using namespace bimesh;

class SlowStage : public Stage {
public:
  SlowStage() {
    info_.id = "test.slow";
    info_.version = "1.0.0";
    info_.title = "Slow";
    info_.inputs = {{"surface", kinds(DataKind::Surface), "Surface", "", false}};
    info_.outputs = {{"surface", kinds(DataKind::Surface), "Surface", "", false}};
    info_.params = {ParamSpec::real("seconds", "Seconds", 60, 0, 3600)};
  }
  const StageInfo& info() const override { return info_; }
  StageOutput run(const StageInputs& in, const ParamSet& p, Progress& progress) const override {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(p.getReal("seconds"));
    progress.report(0.0, "waiting");
    while (std::chrono::steady_clock::now() < end) {
      progress.throwIfCancelled();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    StageOutput out;
    out.add("surface", in.get("surface"));
    return out;
  }

private:
  StageInfo info_;
};
}  // namespace

std::vector<bimesh::StagePtr> SlowPlugin::stages() const { return {std::make_shared<SlowStage>()}; }
