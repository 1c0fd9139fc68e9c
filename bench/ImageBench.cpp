// Iso-surface of a big density map: a 512^3 float map (a few hundred Gaussian blobs over noise,
// like a cryo-EM map) is written as MRC, read back, and iso-surfaced at its header's contour.
// Reports the time of each step, the peak memory against the map's own size and a checksum of
// the mesh (its points' bits and faces' vertices, in order), so that versions can be compared.
//
// Usage: bimesh_bench_image [SIDE [MAP.mrc]]   (default 512; with MAP.mrc, that map is read if it
// exists, else the synthetic map is written there and kept)

#include <bimesh/image/ImageVolume.h>
#include <bimesh/image/Isosurface.h>
#include <bimesh/io/MeshIO.h>

#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <sys/resource.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

using namespace bimesh;

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double peakMegabytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // kB on Linux
}

double currentMegabytes() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * double(sysconf(_SC_PAGESIZE)) / 1048576;
}

// FNV-1a over the points' coordinates (bits) and the faces' vertex indices, in mesh order.
std::uint64_t checksum(const SurfaceMesh& mesh) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](std::uint64_t v) {
    for (int b = 0; b < 8; ++b) h = (h ^ ((v >> (8 * b)) & 0xff)) * 1099511628211ull;
  };
  for (auto v : mesh.vertices())
    for (int c = 0; c < 3; ++c) mix(std::bit_cast<std::uint64_t>(mesh.point(v)[c]));
  for (auto f : mesh.faces())
    for (auto v : mesh.fv_range(f)) mix(std::uint64_t(v.idx()));
  return h;
}

std::shared_ptr<ImageVolume> syntheticMap(int side) {
  auto map = std::make_shared<ImageVolume>();
  ImageVolume& im = *map;
  im.dims = {side, side, side};
  im.spacing = Vec3::Constant(1.1);
  im.unit = "Å";
  im.voxels.assign(im.voxelCount(), 0.0f);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> where(0.15 * side, 0.85 * side), size(0.01 * side, 0.03 * side);
  struct Blob {
    Vec3 c;
    double s;
  };
  std::vector<Blob> blobs;
  for (int b = 0; b < 300; ++b) blobs.push_back({Vec3(where(rng), where(rng), where(rng)), size(rng)});
  tbb::parallel_for(0, side, [&](int k) {
    std::mt19937 noise{unsigned(k)};
    std::normal_distribution<float> n(0.0f, 0.05f);
    // Only the blobs within their cut-off (4 sigma) of this plane, then of this row.
    std::vector<Blob> plane, row;
    for (const Blob& b : blobs)
      if (std::abs(k - b.c.z()) < 4 * b.s) plane.push_back(b);
    for (int j = 0; j < side; ++j) {
      row.clear();
      for (const Blob& b : plane)
        if (std::abs(j - b.c.y()) < 4 * b.s) row.push_back(b);
      for (int i = 0; i < side; ++i) {
        float v = n(noise);
        for (const Blob& b : row) {
          const double d2 = (Vec3(i, j, k) - b.c).squaredNorm() / (b.s * b.s);
          if (d2 < 16) v += float(std::exp(-0.5 * d2));
        }
        im.voxels[im.index(i, j, k)] = v;
      }
    }
  });
  return map;
}

}  // namespace

int main(int argc, char** argv) {
  const int side = argc > 1 ? std::atoi(argv[1]) : 512;
  double load[1] = {0};
  getloadavg(load, 1);
  std::printf("%d^3 float map (%.0f MB); %d threads; load average %.1f when started\n", side,
              double(side) * side * side * 4 / 1048576, tbb::info::default_concurrency(), load[0]);
  const bool given = argc > 2;
  const std::filesystem::path path =
      given ? std::filesystem::path(argv[2]) : std::filesystem::temp_directory_path() / ("bimesh-bench-" + std::to_string(side) + ".mrc");
  if (!given || !std::filesystem::exists(path)) writeFile(path, Data(std::shared_ptr<const ImageVolume>(syntheticMap(side))));
  const double before = peakMegabytes();

  auto start = std::chrono::steady_clock::now();
  double cpu = cpuSeconds();
  ReadResult read = readFile(path);
  auto image = read.data.get<ImageVolume>();
  std::printf("read MRC:     %.2f s (CPU %.2f s), peak memory so far %.0f MB\n", seconds(start), cpuSeconds() - cpu,
              peakMegabytes());
  const double mapMegabytes = double(image->voxels.size()) * 4 / 1048576;

  start = std::chrono::steady_clock::now();
  cpu = cpuSeconds();
  ProgressSink sink;
  IsosurfaceResult r = extractIsosurface(*image, {}, Progress(sink));
  std::printf("iso-surface:  %.2f s (CPU %.2f s) at level %.3f: %zu triangles, %zu vertices, %g slabs\n", seconds(start),
              cpuSeconds() - cpu, r.level, r.mesh->n_faces(), r.mesh->n_vertices(), r.metrics.number("slabs"));
  std::printf("phases:");
  for (const Metric& m : r.metrics.items())
    if (m.key.rfind("seconds.", 0) == 0) std::printf(" %s %.2f s", m.key.c_str() + 8, r.metrics.number(m.key));
  std::printf("\n");
  std::printf("peak memory:  %.0f MB (%.0f MB while generating the map) for a %.0f MB map: %.2f x the map; now %.0f MB\n",
              peakMegabytes(), before, mapMegabytes, peakMegabytes() / mapMegabytes, currentMegabytes());
  std::printf("mesh checksum %016llx\n", (unsigned long long)checksum(*r.mesh));
  if (!given) std::filesystem::remove(path);
  return 0;
}
