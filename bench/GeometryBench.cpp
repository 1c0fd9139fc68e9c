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
#include <functional>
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

double seconds(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Best of a few runs, as the machine is shared.
double bestOf(int runs, const std::function<void()>& work) {
  double best = seconds(work);
  for (int r = 1; r < runs; ++r) best = std::min(best, seconds(work));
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
  double edge = 0;
  const TriangleArrays mesh = noisyTorus(requested, edge);
  std::printf("noisy torus: %zu triangles, %zu points, %d threads\n", mesh.triangles.size(), mesh.points.size(), cores);
  bool deterministic = true;

  TriangleBvh tree;
  const double buildAll = bestOf(3, [&] { tree = TriangleBvh(mesh.points, mesh.triangles); });
  TriangleBvh serialTree;
  const double buildOne = withThreads(1, [&] { return bestOf(3, [&] { serialTree = TriangleBvh(mesh.points, mesh.triangles); }); });
  deterministic &= sameTree(tree, serialTree);
  std::printf("bvh build:           %.3f s (%d threads), %.3f s (1 thread), %zu nodes\n", buildAll, cores, buildOne,
              tree.nodes().size());

  // Narrow-band grid nodes come in blocks of neighbours: the Morton order of the queries stands
  // for that; the random order is the worst case.
  const std::vector<Vec3> queries = nearSurface(mesh, edge, 1000000);
  std::vector<Vec3> coherent;
  for (std::uint32_t i : mortonOrder(queries)) coherent.push_back(queries[i]);
  auto closestRate = [&](const std::vector<Vec3>& qs, std::vector<double>& d2, int threads) {
    return withThreads(threads, [&] {
      return double(qs.size()) / bestOf(3, [&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, qs.size(), 1024), [&](const auto& r) {
          for (std::size_t i = r.begin(); i < r.end(); ++i) d2[i] = tree.closest(qs[i]).distanceSquared;
        });
      });
    });
  };
  std::vector<double> d2(queries.size()), d2Serial(queries.size()), d2Random(queries.size());
  const double closestOne = closestRate(coherent, d2Serial, 1), closestAll = closestRate(coherent, d2, cores);
  const double closestRandom = closestRate(queries, d2Random, 1);
  deterministic &= d2 == d2Serial;
  std::printf("closest point:       %.2f M queries/s per core, %.2f M/s on %d threads (%zu near-surface queries, "
              "Morton order); %.2f M/s per core in random order\n",
              1e-6 * closestOne, 1e-6 * closestAll, cores, queries.size(), 1e-6 * closestRandom);

  std::unique_ptr<FastWindingNumber> wn;
  const double wnBuild = bestOf(3, [&] { wn = std::make_unique<FastWindingNumber>(mesh.points, mesh.triangles); });
  // evaluate() runs the queries in Morton order itself.
  const std::vector<Vec3> wnQueries(queries.begin(), queries.begin() + std::ptrdiff_t(queries.size() / 4));
  std::vector<double> w, wSerial;
  const double wnOne = withThreads(1, [&] {
    const FastWindingNumber serial(mesh.points, mesh.triangles);
    return bestOf(2, [&] { serial.evaluate(wnQueries, wSerial); });
  });
  const double wnAll = bestOf(2, [&] { wn->evaluate(wnQueries, w); });
  deterministic &= w == wSerial;
  std::printf("winding number:      %.3f s build, %.0f k queries/s per core, %.0f k/s on %d threads (%zu queries)\n",
              wnBuild, 1e-3 * double(wnQueries.size()) / wnOne, 1e-3 * double(wnQueries.size()) / wnAll, cores,
              wnQueries.size());
  std::size_t inside = 0;
  for (double x : w) inside += x > 0.5;
  std::printf("                     %zu of %zu near-surface queries inside\n", inside, w.size());

  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
  const double selfAll = seconds([&] { pairs = findSelfIntersections(mesh.points, mesh.triangles); });
  const auto pairsSerial = withThreads(1, [&] { return findSelfIntersections(mesh.points, mesh.triangles); });
  deterministic &= pairs == pairsSerial;
  std::printf("self-intersections:  %.3f s on %d threads (tree included), %zu pairs\n", selfAll, cores, pairs.size());

  TriangleArrays scaled = mesh;
  for (Vec3& p : scaled.points) p *= 1.001;
  SurfaceDistanceResult distance;
  const double distanceAll = seconds([&] { distance = surfaceDistance(mesh, scaled); });
  const SurfaceDistanceResult distanceSerial = withThreads(1, [&] { return surfaceDistance(mesh, scaled); });
  deterministic &= distance.hausdorff == distanceSerial.hausdorff && distance.mean == distanceSerial.mean;
  std::printf("surface distance:    %.3f s on %d threads (2 trees, 2 x %zu samples), hausdorff %.3g, mean %.3g\n",
              distanceAll, cores, std::size_t(100000) + mesh.points.size(), distance.hausdorff, distance.mean);

  std::printf("1 thread and %d threads agree bit for bit: %s\n", cores, deterministic ? "yes" : "NO");
  return deterministic ? 0 : 1;
}
