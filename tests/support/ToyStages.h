#pragma once
// Stages defined in tests, to check the contract without plugins.

#include <bimesh/core/Error.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/stage/Stage.h>

#include <atomic>
#include <thread>

namespace bimesh::test {

// Scales a surface by `factor`; fails on factor 0; with `wait` it loops until cancelled.
class ScaleStage : public Stage {
public:
  ScaleStage() {
    info_.id = "toy.scale";
    info_.version = "1.0";
    info_.title = "Scale";
    info_.inputs = {{"surface", kinds(DataKind::Surface), "Surface", "", false}};
    info_.outputs = {{"surface", kinds(DataKind::Surface), "Surface", "", false}};
    info_.params = {ParamSpec::real("factor", "Factor", 2.0, -100, 100),
                    ParamSpec::length("offset", "Offset", Length{0.0, false}, -1e9),
                    ParamSpec::boolean("wait", "Wait for cancel", false)};
  }
  const StageInfo& info() const override { return info_; }
  StageOutput run(const StageInputs& in, const ParamSet& p, Progress& progress) const override {
    auto mesh = in.require<SurfaceMesh>("surface");
    const double f = p.getReal("factor");
    if (f == 0) throw StageFailure("factor 0 would collapse the surface");
    if (p.getBool("wait")) {
      started = true;
      while (true) {
        progress.throwIfCancelled();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }
    auto out = std::make_shared<SurfaceMesh>(*mesh);
    for (auto v : out->vertices()) out->set_point(v, out->point(v) * f + SurfaceMesh::Point(p.getLength("offset"), 0, 0));
    progress.report(0.5, "scaled");
    StageOutput o;
    o.add("surface", Data(std::shared_ptr<const SurfaceMesh>(out)));
    o.metrics.set("factor", f);
    o.metrics.set("vertices", out->n_vertices());
    o.info("scaled by " + std::to_string(f));
    return o;
  }
  static inline std::atomic<bool> started{false};

private:
  StageInfo info_;
};

// Returns data it did not declare: a contract violation the runner must catch.
class LiarStage : public Stage {
public:
  LiarStage() {
    info_.id = "toy.liar";
    info_.inputs = {{"surface", kinds(DataKind::Surface), "Surface", "", false}};
    info_.outputs = {{"tets", kinds(DataKind::TetMesh), "Tets", "", false}};
  }
  const StageInfo& info() const override { return info_; }
  StageOutput run(const StageInputs& in, const ParamSet&, Progress&) const override {
    StageOutput o;
    o.add("tets", in.get("surface"));
    return o;
  }

private:
  StageInfo info_;
};

}  // namespace bimesh::test
