#include "TestMeshes.h"

#include <bimesh/core/Error.h>
#include <bimesh/io/MeshIO.h>

#include <cmath>
#include <cstdlib>
#include <sys/wait.h>
#include <unistd.h>
#include <fstream>
#include <map>
#include <sstream>

namespace bimesh::test {

TriangleArrays cubeSurface() {
  TriangleArrays a;
  for (int i = 0; i < 8; ++i) a.points.push_back(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  // Each face as two triangles, counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    a.triangles.push_back({q[0], q[1], q[2]});
    a.triangles.push_back({q[0], q[2], q[3]});
  }
  return a;
}

TriangleArrays icosphere(int levels, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleArrays a;
  a.points = {Vec3(-1, t, 0), Vec3(1, t, 0),  Vec3(-1, -t, 0), Vec3(1, -t, 0), Vec3(0, -1, t),  Vec3(0, 1, t),
              Vec3(0, -1, -t), Vec3(0, 1, -t), Vec3(t, 0, -1),  Vec3(t, 0, 1),  Vec3(-t, 0, -1), Vec3(-t, 0, 1)};
  a.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int i, int j) {
      const auto key = std::minmax(i, j);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      a.points.push_back(0.5 * (a.points[i] + a.points[j]));
      return mid[key] = int(a.points.size()) - 1;
    };
    std::vector<Triangle> next;
    for (const Triangle& tr : a.triangles) {
      const int ab = midpoint(tr[0], tr[1]), bc = midpoint(tr[1], tr[2]), ca = midpoint(tr[2], tr[0]);
      next.push_back({tr[0], ab, ca});
      next.push_back({tr[1], bc, ab});
      next.push_back({tr[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    a.triangles = std::move(next);
  }
  for (Vec3& p : a.points) p = radius * p.normalized();
  return a;
}

TriangleArrays torus(double R, double r, int n, int m) {
  TriangleArrays a;
  for (int i = 0; i < n; ++i) {
    const double u = 2 * M_PI * i / n;
    for (int j = 0; j < m; ++j) {
      const double v = 2 * M_PI * j / m;
      a.points.push_back(Vec3((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)));
    }
  }
  auto id = [&](int i, int j) { return ((i % n) * m) + (j % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      a.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      a.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return a;
}

TetMesh cubeTets(int n, double h) {
  TetMesh mesh;
  auto id = [&](int i, int j, int k) { return std::int32_t((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) mesh.points.push_back(Vec3(i * h, j * h, k * h));
  // Kuhn subdivision: the 6 tets along the main diagonal, one per axis permutation.
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k};
          Tet t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          mesh.tets.push_back(t);
          mesh.regions.push_back(2 * i < n ? kRegionInside : kRegionOutside);
        }
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    if (mesh.signedVolume(t) < 0) std::swap(mesh.tets[t][2], mesh.tets[t][3]);
  mesh.faces = boundaryFaces(mesh);
  for (const TetFace& f : mesh.faces) {
    const bool left = mesh.points[f[0]].x() == 0 && mesh.points[f[1]].x() == 0 && mesh.points[f[2]].x() == 0;
    mesh.faceMarkers.push_back(left ? kMarkerOuterBoundary : kMarkerStructureSurface);
  }
  return mesh;
}

namespace {
// The test process's scratch directory, removed when the process ends (BIMESH_KEEP_TEST_FILES=1
// keeps it, to look at the files of a failed test).
struct ScratchRoot {
  std::filesystem::path path = std::filesystem::temp_directory_path() / ("bimesh-test-" + std::to_string(::getpid()));
  ~ScratchRoot() {
    if (std::getenv("BIMESH_KEEP_TEST_FILES")) return;
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};
}  // namespace

std::filesystem::path scratchDir(const std::string& name) {
  static const ScratchRoot root;
  auto dir = root.path / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path sharedData() {
#ifdef BIMESH_SHARED_DATA_DIR
  const std::filesystem::path p(BIMESH_SHARED_DATA_DIR);
  if (std::filesystem::exists(p / "MANIFEST.md")) return p;
#endif
  return {};
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string errorReading(const std::filesystem::path& path) {
  try {
    readFile(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

int runLogged(const std::string& commandLine, const std::filesystem::path& log) {
  const std::string command = commandLine + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace bimesh::test
