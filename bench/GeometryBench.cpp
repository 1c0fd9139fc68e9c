// Timings of the geometry kernel on a noisy torus of about a million triangles: tree build,
// closest points and winding numbers near the surface (where the grid nodes of a narrow band
// are), self-intersection search and surface distance. Also checks that one thread and all
// threads give bit-identical results.
//
// Usage: bimesh_bench_geometry [TRIANGLES]   (default 1000000)

#include <bimesh/geometry/SelfIntersection.h>
#include <bimesh/geometry/SpatialOrder.h>
#include <bimesh/geometry/SurfaceDistance.h>
#include <bimesh/geometry/TriangleBvh.h>
#include <bimesh/geometry/WindingNumber.h>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <limits>
#include <memory>
#include <random>

using namespace bimesh;

namespace {

// Torus (R = 2, r = 0.5) of n x m quads, every vertex moved by up to 10% of the shorter edge.
TriangleArrays noisyTorus(std::size_t triangles, double& edge) {
  const int m = std::max(8, int(std::sqrt(double(triangles) / 4.0)));
  const int n = std::max(8, int(double(triangles) / (2.0 * m)));
  edge = std::min(2 * M_PI * 2.0 / n, 2 * M_PI * 0.5 / m);
  TriangleArrays a;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> noise(-0.1 * edge, 0.1 * edge);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      a.points.push_back(Vec3((2.0 + 0.5 * std::cos(v)) * std::cos(u), (2.0 + 0.5 * std::cos(v)) * std::sin(u),
                              0.5 * std::sin(v)) +
                         Vec3(noise(rng), noise(rng), noise(rng)));
    }
  auto id = [&](int i, int j) { return std::int32_t((i % n) * m + (j % m)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      a.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      a.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return a;
}

// Face centres pushed 0.1 to 3 edge lengths off along random directions.
std::vector<Vec3> nearSurface(const TriangleArrays& a, double edge, std::size_t count) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> offset(0.1 * edge, 3.0 * edge);
  std::uniform_int_distribution<std::size_t> pick(0, a.triangles.size() - 1);
  std::vector<Vec3> out(count);
  for (Vec3& q : out) {
    const Triangle& t = a.triangles[pick(rng)];
    const Vec3 centre = (a.points[t[0]] + a.points[t[1]] + a.points[t[2]]) / 3.0;
    q = centre + offset(rng) * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
  }
  return out;
}

// Wall and process CPU time of the best of a few runs: the machine may be shared, and a
// single-threaded run's CPU time is what one core gives when nothing else competes for it.
struct Timing {
  double wall = 0, cpu = 0;
};

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

Timing bestOf(int runs, const std::function<void()>& work) {
  Timing best{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (int r = 0; r < runs; ++r) {
    const auto wall = std::chrono::steady_clock::now();
    const double cpu = cpuSeconds();
    work();
    best.wall = std::min(best.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count());
    best.cpu = std::min(best.cpu, cpuSeconds() - cpu);
  }
  return best;
}

template <class Work>
auto withThreads(int threads, Work&& work) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  return work();
}

bool sameTree(const TriangleBvh& a, const TriangleBvh& b) {
  if (a.nodes().size() != b.nodes().size()) return false;
  for (std::size_t i = 0; i < a.nodes().size(); ++i) {
    const auto &x = a.nodes()[i], &y = b.nodes()[i];
    if (x.first != y.first || x.count != y.count || x.lo != y.lo || x.hi != y.hi) return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t requested = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  const int cores = tbb::info::default_concurrency();
  double load[1] = {0};
  getloadavg(load, 1);
  double edge = 0;
  const TriangleArrays mesh = noisyTorus(requested, edge);
  std::printf("noisy torus: %zu triangles, %zu points; %d threads; load average %.1f when started\n",
              mesh.triangles.size(), mesh.points.size(), cores, load[0]);
  std::printf("(per core: a single-threaded run, by its CPU time and by wall time)\n");
  bool deterministic = true;

  TriangleBvh tree, serialTree;
  const Timing buildAll = bestOf(3, [&] { tree = TriangleBvh(mesh.points, mesh.triangles); });
  const Timing buildOne = withThreads(1, [&] { return bestOf(3, [&] { serialTree = TriangleBvh(mesh.points, mesh.triangles); }); });
  deterministic &= sameTree(tree, serialTree);
  std::printf("bvh build:           %.3f s on %d threads; one core %.3f s (CPU), %.3f s (wall); %zu nodes\n",
              buildAll.wall, cores, buildOne.cpu, buildOne.wall, tree.nodes().size());

  // Narrow-band grid nodes come in blocks of neighbours: the Morton order of the queries stands
  // for that; the random order is the worst case.
  const std::vector<Vec3> queries = nearSurface(mesh, edge, 1000000);
  std::vector<Vec3> coherent;
  for (std::uint32_t i : mortonOrder(queries)) coherent.push_back(queries[i]);
  auto closestTiming = [&](const std::vector<Vec3>& qs, std::vector<double>& d2, int threads) {
    return withThreads(threads, [&] {
      return bestOf(3, [&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, qs.size(), 1024), [&](const auto& r) {
          for (std::size_t i = r.begin(); i < r.end(); ++i) d2[i] = tree.closest(qs[i]).distanceSquared;
        });
      });
    });
  };
  const double n = double(queries.size());
  std::vector<double> d2(queries.size()), d2Serial(queries.size()), d2Random(queries.size());
  const Timing closestOne = closestTiming(coherent, d2Serial, 1), closestAll = closestTiming(coherent, d2, cores);
  const Timing closestRandom = closestTiming(queries, d2Random, 1);
  deterministic &= d2 == d2Serial;
  std::printf("closest point:       %.0f k near-surface queries in Morton order: one core %.2f M/s (CPU), %.2f M/s (wall); "
              "%.2f M/s on %d threads; in random order %.2f M/s (CPU) per core\n",
              1e-3 * n, 1e-6 * n / closestOne.cpu, 1e-6 * n / closestOne.wall, 1e-6 * n / closestAll.wall, cores,
              1e-6 * n / closestRandom.cpu);

  std::unique_ptr<FastWindingNumber> wn;
  const Timing wnBuild = bestOf(3, [&] { wn = std::make_unique<FastWindingNumber>(mesh.points, mesh.triangles); });
  // evaluate() runs the queries in Morton order itself.
  const std::vector<Vec3> wnQueries(queries.begin(), queries.begin() + std::ptrdiff_t(queries.size() / 4));
  const double m = double(wnQueries.size());
  std::vector<double> w, wSerial;
  const Timing wnOne = withThreads(1, [&] {
    const FastWindingNumber serial(mesh.points, mesh.triangles);
    return bestOf(2, [&] { serial.evaluate(wnQueries, wSerial); });
  });
  const Timing wnAll = bestOf(2, [&] { wn->evaluate(wnQueries, w); });
  deterministic &= w == wSerial;
  std::size_t inside = 0;
  for (double x : w) inside += x > 0.5;
  std::printf("winding number:      build %.3f s on %d threads; %.0f k near-surface queries (%zu inside): one core "
              "%.0f k/s (CPU), %.0f k/s (wall); %.0f k/s on %d threads\n",
              wnBuild.wall, cores, 1e-3 * m, inside, 1e-3 * m / wnOne.cpu, 1e-3 * m / wnOne.wall, 1e-3 * m / wnAll.wall,
              cores);

  std::vector<std::pair<std::int32_t, std::int32_t>> pairs, pairsSerial;
  const Timing selfAll = bestOf(1, [&] { pairs = findSelfIntersections(mesh.points, mesh.triangles); });
  const Timing selfOne = withThreads(1, [&] { return bestOf(1, [&] { pairsSerial = findSelfIntersections(mesh.points, mesh.triangles); }); });
  deterministic &= pairs == pairsSerial;
  std::printf("self-intersections:  %.3f s on %d threads, one core %.3f s (CPU) (tree included); %zu pairs\n",
              selfAll.wall, cores, selfOne.cpu, pairs.size());

  TriangleArrays scaled = mesh;
  for (Vec3& p : scaled.points) p *= 1.001;
  SurfaceDistanceResult distance, distanceSerial;
  const Timing distanceAll = bestOf(1, [&] { distance = surfaceDistance(mesh, scaled); });
  withThreads(1, [&] { distanceSerial = surfaceDistance(mesh, scaled); });
  deterministic &= distance.hausdorff == distanceSerial.hausdorff && distance.mean == distanceSerial.mean;
  std::printf("surface distance:    %.3f s on %d threads (2 trees, 2 x %zu samples); hausdorff %.3g, mean %.3g\n",
              distanceAll.wall, cores, std::size_t(100000) + mesh.points.size(), distance.hausdorff, distance.mean);

  std::printf("1 thread and %d threads agree bit for bit: %s\n", cores, deterministic ? "yes" : "NO");
  return deterministic ? 0 : 1;
}
