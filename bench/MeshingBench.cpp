// The three meshing steps at scale, phase by phase:
//   surface.remesh of a contour-tiled surface of about a million triangles at 256 cells;
//   tet.generate: lattice and cutting throughput (tets per second) and peak memory per tet;
//   tet.smooth: ODT vertex relocations per second, on one thread and on all, then the whole
//   stage with improve=true, phase by phase.
// Run from a Release build: build/bin/bimesh_bench_meshing [triangles]
//   or build/bin/bimesh_bench_meshing TETS.vtu  (tet.smooth alone, on a given tet mesh)

#include "support/TiledSurfaces.h"

#include <bimesh/io/MeshIO.h>
#include <bimesh/quality/Quality.h>
#include <bimesh/remesh/Remesh.h>
#include <bimesh/tet/TetGenerate.h>
#include <bimesh/tet/TetSmooth.h>

#include <tbb/global_control.h>

#include <malloc.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

using namespace bimesh;

namespace {

// A field of /proc/self/status in megabytes (VmHWM: peak resident, VmRSS: resident now).
double statusMegabytes(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == field) {
      double kb;
      in >> kb;
      return kb / 1024.0;
    }
    in.ignore(1 << 20, '\n');
  }
  return 0;
}

// Hands freed heap back to the system and restarts the peak-resident count at the current size,
// so a phase's own peak can be read (otherwise it reuses what earlier phases freed, unseen).
void resetPeakMemory() {
  malloc_trim(0);
  std::ofstream("/proc/self/clear_refs") << "5";
}

// A long wiggly tube tiled from `slices` contours of `points` points each: 2 * slices * points triangles.
TriangleArrays bigTiledTube(int slices, int points) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.05, 0.05);
  test::TiledShape shape;
  shape.slices = slices;
  shape.sliceSpacing = 0.25;
  shape.contour = [&](int s) {
    std::vector<Eigen::Vector2d> c;
    const double r = 6.0 + 1.5 * std::sin(0.05 * s) + 0.8 * std::sin(0.013 * s);
    const Eigen::Vector2d centre(4 * std::sin(0.01 * s), 3 * std::cos(0.007 * s));
    for (int k = 0; k < points; ++k) {
      const double t = 0.3 * s + 2 * M_PI * k / points;
      const double bump = 1.0 + 0.15 * std::sin(5 * t + 0.02 * s);
      c.push_back(centre + (r * bump + noise(rng)) * Eigen::Vector2d(std::cos(t), std::sin(t)));
    }
    return c;
  };
  return test::tileContours(shape);
}

void printSeconds(const Metrics& m) {
  for (const Metric& x : m.items())
    if (x.key.rfind("seconds.", 0) == 0) std::printf("    %-24s %8.2f s\n", x.key.c_str() + 8, std::get<double>(x.value));
}

void benchOdt(const TetMesh& mesh) {
  std::printf("tet.smooth: ODT sweeps (no improvement pass), %zu tets\n", mesh.tets.size());
  ProgressSink sink;
  for (int threads : {1, 0}) {
    std::unique_ptr<tbb::global_control> limit;
    if (threads) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
    TetSmoothOptions so;
    so.iterations = 5;
    const TetSmoothResult r = smoothTets(mesh, so, Progress(sink));
    std::printf("    %s: %.2f million relocations per second, %.2f million per processor second (%.0f tried, setup %.2f s); "
                "min dihedral %.2f -> %.2f°\n",
                threads ? "one thread" : "all threads", r.metrics.number("odt.relocations_per_second") / 1e6,
                r.metrics.number("odt.relocations_per_cpu_second") / 1e6,
                r.metrics.number("odt.relocations_tried"), r.metrics.number("seconds.setup"),
                r.metrics.number("before.tets.min_dihedral"), r.metrics.number("after.tets.min_dihedral"));
  }
  // The whole stage as users run it: sweeps, then the improvement of the worst tets and the bulk.
  std::printf("tet.smooth: improve=true, all threads\n");
  TetSmoothOptions so;
  so.improve = true;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  const TetSmoothResult r = smoothTets(mesh, so, Progress(sink));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  printSeconds(r.metrics);
  std::printf("    %-24s %8.2f s   (processor %.2f s; %zu tets, dihedrals %.1f-%.1f°, 1st percentile %.1f°)\n", "total",
              seconds, double(std::clock() - cpu0) / CLOCKS_PER_SEC, r.mesh.tets.size(), r.metrics.number("after.tets.min_dihedral"),
              r.metrics.number("after.tets.max_dihedral"), r.metrics.number("after.tets.p01_dihedral"));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::filesystem::exists(argv[1])) {
    const auto tets = readFile(argv[1]).data.get<TetMesh>();
    if (!tets) {
      std::fprintf(stderr, "%s holds no tetrahedra\n", argv[1]);
      return 1;
    }
    benchOdt(*tets);
    return 0;
  }
  const int target = argc > 1 ? std::atoi(argv[1]) : 1000000;
  const int points = 1000, slices = std::max(10, target / (2 * points));
  ProgressSink sink;

  const TriangleArrays tiled = bigTiledTube(slices, points);
  const SurfaceMesh input = buildSurfaceMesh(tiled);
  std::printf("surface.remesh: tiled tube, %zu triangles, 256 cells on the longest side\n", input.n_faces());
  RemeshOptions ro;
  ro.resolution = 256;
  auto t0 = std::chrono::steady_clock::now();
  const RemeshResult remeshed = remeshSurface(input, ro, Progress(sink));
  const double remeshSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  printSeconds(remeshed.metrics);
  std::printf("    %-24s %8.2f s   (%zu triangles out, angles %.1f-%.1f°)\n", "total", remeshSeconds,
              remeshed.mesh.n_faces(), remeshed.metrics.number("surface.min_angle"), remeshed.metrics.number("surface.max_angle"));

  std::printf("tet.generate: inside the remeshed tube\n");
  TetGenerateOptions to;
  to.measure = false;
  resetPeakMemory();
  const double before = statusMegabytes("VmRSS:");
  t0 = std::chrono::steady_clock::now();
  const TetGenerateResult tets = generateTets(remeshed.mesh, to, Progress(sink));
  const double tetSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  printSeconds(tets.metrics);
  const double tetCount = double(tets.mesh.tets.size());
  std::printf("    %-24s %8.2f s   (%.0f tets, depth %d, dihedrals %.1f-%.1f°)\n", "total", tetSeconds, tetCount,
              int(tets.metrics.number("octree.depth")), tets.metrics.number("tets.min_dihedral"),
              tets.metrics.number("tets.max_dihedral"));
  std::printf("    lattice + cutting: %.2f million tets per second\n",
              tets.metrics.number("lattice_and_cut_tets_per_second") / 1e6);
  const double peak = statusMegabytes("VmHWM:");
  std::printf("    peak memory: %.0f MB, %.0f MB above the start (%.0f bytes per output tet)\n", peak, peak - before,
              (peak - before) * 1048576.0 / tetCount);

  benchOdt(tets.mesh);
  return 0;
}
