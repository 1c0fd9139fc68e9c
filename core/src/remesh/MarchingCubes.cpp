#include <bimesh/remesh/MarchingCubes.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>

namespace bimesh {
namespace {

// ---- Cube topology ------------------------------------------------------------------------
// Corner c sits at offset (c & 1, c >> 1 & 1, c >> 2 & 1). Edge e joins kEdgeCorners[e][0]
// (the lower corner) to kEdgeCorners[e][1] along axis kEdgeAxis[e].
constexpr int kEdgeCorners[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                     {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
constexpr int kEdgeAxis[12] = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2};
// Faces with their corners in cyclic order.
constexpr int kFaceCorners[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                    {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};

Vec3 cornerOffset(int c) { return Vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1); }

int edgeBetween(int a, int b) {
  for (int e = 0; e < 12; ++e)
    if ((kEdgeCorners[e][0] == a && kEdgeCorners[e][1] == b) || (kEdgeCorners[e][0] == b && kEdgeCorners[e][1] == a))
      return e;
  return -1;
}

// For each of the 256 inside/outside labellings: the polygons, as loops of cube edges, oriented
// so that their normal points from the inside corners to the outside ones.
struct CaseTable {
  std::vector<std::vector<int>> loops[256];

  CaseTable() {
    for (int mask = 0; mask < 256; ++mask) {
      auto inside = [&](int c) { return (mask >> c) & 1; };
      // Join the crossings on each face; on an ambiguous face cut off each inside corner.
      std::vector<std::pair<int, int>> segments;
      for (const auto& f : kFaceCorners) {
        int crossings[4], n = 0;
        for (int s = 0; s < 4; ++s)
          if (inside(f[s]) != inside(f[(s + 1) % 4])) crossings[n++] = s;
        auto edgeOfSide = [&](int s) { return edgeBetween(f[s], f[(s + 1) % 4]); };
        if (n == 2) {
          segments.emplace_back(edgeOfSide(crossings[0]), edgeOfSide(crossings[1]));
        } else if (n == 4) {
          for (int s = 0; s < 4; ++s)
            if (inside(f[s])) segments.emplace_back(edgeOfSide((s + 3) % 4), edgeOfSide(s));
        }
      }
      // Every crossing edge lies on two faces, so it ends two segments: the segments form cycles.
      std::map<int, std::vector<int>> adjacent;
      for (auto [a, b] : segments) {
        adjacent[a].push_back(b);
        adjacent[b].push_back(a);
      }
      std::set<int> used;
      for (const auto& [start, nbs] : adjacent) {
        if (used.count(start)) continue;
        std::vector<int> loop{start};
        used.insert(start);
        int prev = -1, cur = start;
        while (true) {
          const auto& n = adjacent[cur];
          const int next = n[0] != prev ? n[0] : n[1];
          if (next == start) break;
          loop.push_back(next);
          used.insert(next);
          prev = cur;
          cur = next;
        }
        // Orient: Newell normal of the edge midpoints against the inside-to-outside direction.
        Vec3 normal = Vec3::Zero(), outward = Vec3::Zero();
        for (std::size_t i = 0; i < loop.size(); ++i) {
          const int e = loop[i], en = loop[(i + 1) % loop.size()];
          const Vec3 p = 0.5 * (cornerOffset(kEdgeCorners[e][0]) + cornerOffset(kEdgeCorners[e][1]));
          const Vec3 q = 0.5 * (cornerOffset(kEdgeCorners[en][0]) + cornerOffset(kEdgeCorners[en][1]));
          normal += p.cross(q);
          const int a = kEdgeCorners[e][0], b = kEdgeCorners[e][1];
          outward += inside(a) ? Vec3(cornerOffset(b) - cornerOffset(a)) : Vec3(cornerOffset(a) - cornerOffset(b));
        }
        if (normal.dot(outward) < 0) std::reverse(loop.begin(), loop.end());
        loops[mask].push_back(std::move(loop));
      }
    }
  }
};

const CaseTable& caseTable() {
  static const CaseTable table;
  return table;
}

// ---- Vertices -----------------------------------------------------------------------------
// A surface vertex is a cut point on a grid edge (key: 4 * lower node + axis) or a zero node
// (key: 4 * node + 3).
using VertexKey = std::uint64_t;

struct CubeVertex {
  VertexKey key;
  Vec3 position;
  std::uint8_t faces;  // the cube faces it lies on (bit per face)
};

std::uint8_t facesOfCorner(int c) {
  std::uint8_t m = 0;
  for (int f = 0; f < 6; ++f)
    for (int s = 0; s < 4; ++s)
      if (kFaceCorners[f][s] == c) m |= std::uint8_t(1 << f);
  return m;
}

std::uint8_t facesOfEdge(int e) { return facesOfCorner(kEdgeCorners[e][0]) & facesOfCorner(kEdgeCorners[e][1]); }

// Keys of vertices added inside a cube (polygon centres) have the top bit set.
constexpr VertexKey kCentreKey = VertexKey(1) << 63;

struct CubeView {
  const ScalarGrid& f;
  int i, j, k;
  std::size_t node(int c) const { return f.index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1)); }
  float value(int c) const { return f.values[node(c)]; }
  int mask() const {
    int m = 0;
    for (int c = 0; c < 8; ++c)
      if (value(c) >= 0.0f) m |= 1 << c;
    return m;
  }
  CubeVertex vertex(int e) const {
    const int a = kEdgeCorners[e][0], b = kEdgeCorners[e][1];
    const float fa = value(a), fb = value(b);
    const bool aInside = fa >= 0.0f;
    const int in = aInside ? a : b, out = aInside ? b : a;
    const float fin = aInside ? fa : fb, fout = aInside ? fb : fa;
    const Vec3 pin = f.position(i + (in & 1), j + ((in >> 1) & 1), k + ((in >> 2) & 1));
    if (fin == 0.0f) return {4 * VertexKey(node(in)) + 3, pin, facesOfCorner(in)};
    const Vec3 pout = f.position(i + (out & 1), j + ((out >> 1) & 1), k + ((out >> 2) & 1));
    // Computed from the inside end in every cube that shares the edge: bit-identical positions.
    const double t = double(fin) / (double(fin) - double(fout));
    return {4 * VertexKey(node(a)) + VertexKey(kEdgeAxis[e]), pin + t * (pout - pin), facesOfEdge(e)};
  }
};

// The polygons of one cube with welded vertices: consecutive repeats removed; a loop that
// passes a vertex twice is split there.
template <class Emit>
void cubePolygons(const CubeView& cube, Emit&& emit) {
  const int mask = cube.mask();
  if (mask == 0 || mask == 255) return;
  std::vector<CubeVertex> loop;
  for (const auto& edges : caseTable().loops[mask]) {
    loop.clear();
    for (int e : edges) {
      CubeVertex v = cube.vertex(e);
      if (loop.empty() || loop.back().key != v.key) loop.push_back(v);
    }
    while (loop.size() > 1 && loop.front().key == loop.back().key) loop.pop_back();
    // Split at a repeated vertex (only a zero node can repeat).
    std::vector<std::vector<CubeVertex>> parts{loop};
    for (std::size_t p = 0; p < parts.size(); ++p) {
      auto& poly = parts[p];
      bool split = false;
      for (std::size_t a = 0; a < poly.size() && !split; ++a)
        for (std::size_t b = a + 2; b < poly.size() && !split; ++b) {
          if (poly[a].key != poly[b].key) continue;
          std::vector<CubeVertex> second(poly.begin() + b, poly.end());
          second.insert(second.end(), poly.begin(), poly.begin() + a);
          std::vector<CubeVertex> first(poly.begin() + a, poly.begin() + b);
          poly = std::move(first);
          parts.push_back(std::move(second));
          split = true;
        }
      if (split) --p;
    }
    for (auto& poly : parts)
      if (poly.size() >= 3) emit(poly);
  }
}

double minAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
  auto angle = [](const Vec3& u, const Vec3& v) {
    const double d = u.norm() * v.norm();
    return d > 0 ? std::acos(std::clamp(u.dot(v) / d, -1.0, 1.0)) : 0.0;
  };
  return std::min({angle(b - a, c - a), angle(a - b, c - b), angle(a - c, b - c)});
}

// Triangulates a loop to maximise the smallest angle (dynamic programming over sub-polygons).
// A diagonal between two vertices on the same cube face is not allowed: the cube on the other
// side of that face might choose the same diagonal, and the edge would get four triangles.
// When no triangulation avoids them, the loop is fanned from a new vertex at its centre.
void triangulate(const std::vector<CubeVertex>& poly, VertexKey centreKey, std::vector<CubeVertex>& extraVertices,
                 std::vector<std::array<VertexKey, 3>>& out) {
  const std::size_t n = poly.size();
  if (n == 3) {
    out.push_back({poly[0].key, poly[1].key, poly[2].key});
    return;
  }
  constexpr std::size_t kMax = 16;
  constexpr double kForbidden = -1.0;
  double best[kMax][kMax];
  int split[kMax][kMax];
  auto chordAllowed = [&](std::size_t i, std::size_t j) {
    return j == i + 1 || (i == 0 && j == n - 1) || (poly[i].faces & poly[j].faces) == 0;
  };
  if (n <= kMax) {
    for (std::size_t gap = 2; gap < n; ++gap) {
      for (std::size_t i = 0; i + gap < n; ++i) {
        const std::size_t j = i + gap;
        best[i][j] = kForbidden;
        if (!chordAllowed(i, j)) continue;
        for (std::size_t m = i + 1; m < j; ++m) {
          const double left = m > i + 1 ? best[i][m] : 4.0, right = j > m + 1 ? best[m][j] : 4.0;
          if (left == kForbidden || right == kForbidden) continue;
          const double q = std::min({minAngle(poly[i].position, poly[m].position, poly[j].position), left, right});
          if (q > best[i][j]) {
            best[i][j] = q;
            split[i][j] = int(m);
          }
        }
      }
    }
  }
  if (n > kMax || best[0][n - 1] == kForbidden) {
    Vec3 centre = Vec3::Zero();
    for (const CubeVertex& v : poly) centre += v.position;
    extraVertices.push_back({centreKey, centre / double(n), 0});
    for (std::size_t i = 0; i < n; ++i) out.push_back({poly[i].key, poly[(i + 1) % n].key, centreKey});
    return;
  }
  struct Range {
    std::size_t i, j;
  };
  std::vector<Range> stack{{0, n - 1}};
  while (!stack.empty()) {
    const Range r = stack.back();
    stack.pop_back();
    if (r.j < r.i + 2) continue;
    const std::size_t m = std::size_t(split[r.i][r.j]);
    out.push_back({poly[r.i].key, poly[m].key, poly[r.j].key});
    stack.push_back({r.i, m});
    stack.push_back({m, r.j});
  }
}

// ---- Snapping -----------------------------------------------------------------------------
// The surface in the eight cubes around a node, as welded polygons. Small: a few dozen vertices.
struct Patch {
  std::vector<VertexKey> keys;              // distinct vertices
  std::vector<std::vector<int>> polygons;   // indices into keys
  bool degenerate = false;                  // a polygon passes a vertex twice
};

int keyIndex(std::vector<VertexKey>& keys, VertexKey k) {
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i] == k) return int(i);
  keys.push_back(k);
  return int(keys.size()) - 1;
}

Patch patchAround(const ScalarGrid& f, int i, int j, int k) {
  Patch p;
  std::vector<VertexKey> loop;
  for (int dk = -1; dk <= 0; ++dk)
    for (int dj = -1; dj <= 0; ++dj)
      for (int di = -1; di <= 0; ++di) {
        const CubeView cube{f, i + di, j + dj, k + dk};
        const int mask = cube.mask();
        if (mask == 0 || mask == 255) continue;
        for (const auto& edges : caseTable().loops[mask]) {
          loop.clear();
          for (int e : edges) {
            const VertexKey key = cube.vertex(e).key;
            if (loop.empty() || loop.back() != key) loop.push_back(key);
          }
          while (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
          if (loop.size() <= 2) {  // shrank to a point or an edge: the face is gone (an edge collapse)
            for (VertexKey key : loop) keyIndex(p.keys, key);
            continue;
          }
          std::vector<int> poly;
          for (VertexKey key : loop) {
            const int id = keyIndex(p.keys, key);
            if (std::find(poly.begin(), poly.end(), id) != poly.end()) p.degenerate = true;
            poly.push_back(id);
          }
          p.polygons.push_back(std::move(poly));
        }
      }
  return p;
}

// Euler characteristic, and for each vertex a component label (the smallest key in it).
struct PatchShape {
  long euler = 0;
  std::size_t components = 0;
  std::vector<std::pair<VertexKey, VertexKey>> labels;  // (vertex key, component label)
};

PatchShape shapeOf(const Patch& p) {
  PatchShape s;
  std::vector<std::pair<int, int>> edges;
  std::vector<int> parent(p.keys.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& poly : p.polygons)
    for (std::size_t a = 0; a < poly.size(); ++a) {
      const int u = poly[a], v = poly[(a + 1) % poly.size()];
      edges.emplace_back(std::min(u, v), std::max(u, v));
      parent[find(u)] = find(v);
    }
  std::sort(edges.begin(), edges.end());
  const long e = long(std::unique(edges.begin(), edges.end()) - edges.begin());
  // Vertices that lost all their faces do not count.
  std::vector<char> used(p.keys.size(), 0);
  for (const auto& poly : p.polygons)
    for (int v : poly) used[v] = 1;
  long v = 0;
  std::vector<VertexKey> label(p.keys.size(), ~VertexKey(0));
  for (std::size_t i = 0; i < p.keys.size(); ++i) {
    if (!used[i]) continue;
    ++v;
    label[find(int(i))] = std::min(label[find(int(i))], p.keys[i]);
  }
  for (std::size_t i = 0; i < p.keys.size(); ++i) {
    if (!used[i]) continue;
    s.components += find(int(i)) == int(i);
    s.labels.emplace_back(p.keys[i], label[find(int(i))]);
  }
  std::sort(s.labels.begin(), s.labels.end());
  s.euler = v - e + long(p.polygons.size());
  return s;
}

// True when the faces around vertex `key` form one closed fan, oriented consistently.
bool closedFan(const Patch& p, VertexKey key) {
  int centre = -1;
  for (std::size_t i = 0; i < p.keys.size(); ++i)
    if (p.keys[i] == key) centre = int(i);
  if (centre < 0) return true;  // not on the surface
  std::vector<std::pair<int, int>> link;  // (previous, next) around the centre
  for (const auto& poly : p.polygons)
    for (std::size_t a = 0; a < poly.size(); ++a)
      if (poly[a] == centre) link.emplace_back(poly[(a + poly.size() - 1) % poly.size()], poly[(a + 1) % poly.size()]);
  if (link.empty()) return true;
  int v = link[0].first;
  for (std::size_t steps = 0; steps < link.size(); ++steps) {
    int next = -1, found = 0;
    for (const auto& [prev, n] : link)
      if (prev == v) {
        next = n;
        ++found;
      }
    if (found != 1) return false;
    v = next;
    if (v == link[0].first) return steps + 1 == link.size();
  }
  return false;
}

// Snapping node (i, j, k) keeps the surface's topology: the local surface has the same Euler
// characteristic, the same components joining the same vertices on the border of the eight
// cubes (which the snap cannot move), and every zero node near it keeps one closed fan.
bool snapIsSafe(const ScalarGrid& f, int i, int j, int k, const PatchShape& before) {
  const Patch after = patchAround(f, i, j, k);
  if (after.degenerate) return false;
  const PatchShape shape = shapeOf(after);
  if (shape.euler != before.euler || shape.components != before.components) return false;
  // Compare the component labels of the vertices both states share.
  std::size_t a = 0, b = 0;
  std::vector<std::pair<VertexKey, VertexKey>> pairs;  // (label before, label after)
  while (a < before.labels.size() && b < shape.labels.size()) {
    if (before.labels[a].first < shape.labels[b].first) ++a;
    else if (shape.labels[b].first < before.labels[a].first) ++b;
    else pairs.emplace_back(before.labels[a++].second, shape.labels[b++].second);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (std::size_t n = 1; n < pairs.size(); ++n)
    if (pairs[n].first == pairs[n - 1].first) return false;  // a component split
  std::vector<VertexKey> afterLabels;
  for (const auto& pr : pairs) afterLabels.push_back(pr.second);
  std::sort(afterLabels.begin(), afterLabels.end());
  if (std::adjacent_find(afterLabels.begin(), afterLabels.end()) != afterLabels.end()) return false;  // merged
  // Zero nodes around (including this one) must stay manifold.
  const int nx = f.nodes[0], ny = f.nodes[1], nz = f.nodes[2];
  for (int dk = -1; dk <= 1; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int x = i + di, y = j + dj, z = k + dk;
        if (x < 1 || y < 1 || z < 1 || x > nx - 2 || y > ny - 2 || z > nz - 2 || f.at(x, y, z) != 0.0f) continue;
        const Patch& around = (di == 0 && dj == 0 && dk == 0) ? after : patchAround(f, x, y, z);
        if (around.degenerate || !closedFan(around, 4 * VertexKey(f.index(x, y, z)) + 3)) return false;
      }
  return true;
}

bool isCandidate(const ScalarGrid& f, int i, int j, int k, double delta) {
  const float fa = f.at(i, j, k);
  if (fa == 0.0f) return false;
  const bool in = fa >= 0.0f;
  const int nb[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  for (const auto& d : nb) {
    const float fb = f.at(i + d[0], j + d[1], k + d[2]);
    if ((fb >= 0.0f) == in) continue;
    const double t = std::abs(double(fa)) / (std::abs(double(fa)) + std::abs(double(fb)));
    if (t < delta) return true;
  }
  return false;
}

}  // namespace

SnapReport snapToNodes(ScalarGrid& field, double delta, const Progress* progress) {
  SnapReport report;
  const int nx = field.nodes[0], ny = field.nodes[1], nz = field.nodes[2];
  if (nx < 3 || ny < 3 || nz < 3 || delta <= 0) return report;
  // Candidates first (read only), then 27 classes of nodes three apart in every direction: a
  // snap writes one node and reads nodes at most two away, so the nodes of one class do not see
  // each other's writes; a class runs in parallel and the result does not depend on the thread
  // count.
  std::vector<std::uint32_t> classes[27];
  {
    std::vector<std::vector<std::uint32_t>> perSlab(nz);
    tbb::parallel_for(1, nz - 1, [&](int k) {
      for (int j = 1; j < ny - 1; ++j)
        for (int i = 1; i < nx - 1; ++i)
          if (isCandidate(field, i, j, k, delta)) perSlab[k].push_back(std::uint32_t(field.index(i, j, k)));
    });
    for (const auto& slab : perSlab)
      for (std::uint32_t n : slab) {
        const auto c = field.coords(n);
        classes[(c[0] % 3) + 3 * (c[1] % 3) + 9 * (c[2] % 3)].push_back(n);
        ++report.candidates;
      }
  }
  std::vector<char> snapped(field.nodeCount(), 0);
  for (int cls = 0; cls < 27; ++cls) {
    if (progress) {
      progress->throwIfCancelled();
      progress->report(cls / 27.0);
    }
    const auto& nodes = classes[cls];
    tbb::parallel_for(std::size_t(0), nodes.size(), [&](std::size_t n) {
      const auto c = field.coords(nodes[n]);
      if (!isCandidate(field, c[0], c[1], c[2], delta)) return;  // an earlier class changed it
      const PatchShape before = shapeOf(patchAround(field, c[0], c[1], c[2]));
      float& value = field.values[nodes[n]];
      const float old = value;
      value = 0.0f;
      if (snapIsSafe(field, c[0], c[1], c[2], before)) {
        snapped[nodes[n]] = 1;
      } else {
        value = old;
        snapped[nodes[n]] = 2;
      }
    });
  }
  for (char s : snapped) {
    report.snapped += s == 1;
    report.refused += s == 2;
  }
  return report;
}

std::size_t spreadCloseCuts(ScalarGrid& field, double delta) {
  const int nx = field.nodes[0], ny = field.nodes[1], nz = field.nodes[2];
  if (nx < 3 || ny < 3 || nz < 3 || delta <= 0 || delta >= 0.5) return 0;
  std::vector<std::uint32_t> classes[27];
  for (int k = 1; k < nz - 1; ++k)
    for (int j = 1; j < ny - 1; ++j)
      for (int i = 1; i < nx - 1; ++i)
        if (isCandidate(field, i, j, k, delta)) classes[(i % 3) + 3 * (j % 3) + 9 * (k % 3)].push_back(std::uint32_t(field.index(i, j, k)));
  // A class's nodes are three apart: none reads another's value, so each class runs in parallel.
  std::vector<char> moved(field.nodeCount(), 0);
  const double grow = delta / (1 - delta) * 1.001, shrink = (1 - delta) / delta;
  for (const auto& nodes : classes)
    tbb::parallel_for(std::size_t(0), nodes.size(), [&](std::size_t n) {
      const auto c = field.coords(nodes[n]);
      float& value = field.values[nodes[n]];
      const double fa = std::abs(double(value));
      const bool in = value >= 0.0f;
      // Cut t = |fa| / (|fa| + |fb|) on each crossing edge: at least delta needs |fa| >= lo,
      // at most 1 - delta (no new sliver at the far node) needs |fa| <= hi.
      double lo = 0, hi = std::numeric_limits<double>::infinity();
      const int nb[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
      for (const auto& d : nb) {
        const float fb = field.at(c[0] + d[0], c[1] + d[1], c[2] + d[2]);
        if ((fb >= 0.0f) == in || fb == 0.0f) continue;
        lo = std::max(lo, grow * std::abs(double(fb)));
        hi = std::min(hi, shrink * std::abs(double(fb)));
      }
      const double target = std::min(lo, hi);
      if (!(target > fa)) return;
      value = float(in ? target : -target);
      moved[nodes[n]] = 1;
    });
  std::size_t count = 0;
  for (char m : moved) count += m;
  return count;
}

TriangleArrays marchingCubes(const ScalarGrid& field, const Progress* progress) {
  const int nx = field.nodes[0], ny = field.nodes[1], nz = field.nodes[2];
  TriangleArrays out;
  if (nx < 2 || ny < 2 || nz < 2) return out;
  struct Slab {
    std::vector<CubeVertex> vertices;
    std::vector<std::array<VertexKey, 3>> triangles;
  };
  std::vector<Slab> slabs(nz - 1);
  caseTable();  // build the table before the threads need it
  tbb::parallel_for(0, nz - 1, [&](int k) {
    if (progress && progress->cancelled()) return;
    Slab& s = slabs[k];
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        const CubeView cube{field, i, j, k};
        VertexKey polygon = 0;
        cubePolygons(cube, [&](const std::vector<CubeVertex>& poly) {
          s.vertices.insert(s.vertices.end(), poly.begin(), poly.end());
          // At most 4 polygons per cube (and a few more after splits): 16 slots per cube.
          const VertexKey centreKey = kCentreKey | (16 * VertexKey(field.index(i, j, k)) + (polygon++ & 15));
          triangulate(poly, centreKey, s.vertices, s.triangles);
        });
      }
  });
  if (progress) progress->throwIfCancelled();
  std::vector<CubeVertex> vertices;
  std::size_t triangleCount = 0;
  for (Slab& s : slabs) {
    vertices.insert(vertices.end(), s.vertices.begin(), s.vertices.end());
    triangleCount += s.triangles.size();
    s.vertices = decltype(s.vertices)();  // freed (`= {}` would only clear it)
  }
  std::sort(vertices.begin(), vertices.end(), [](const CubeVertex& a, const CubeVertex& b) { return a.key < b.key; });
  vertices.erase(std::unique(vertices.begin(), vertices.end(), [](const CubeVertex& a, const CubeVertex& b) { return a.key == b.key; }),
                 vertices.end());
  out.points.reserve(vertices.size());
  for (const CubeVertex& v : vertices) out.points.push_back(v.position);
  auto indexOf = [&](VertexKey key) {
    auto it = std::lower_bound(vertices.begin(), vertices.end(), key, [](const CubeVertex& v, VertexKey k) { return v.key < k; });
    return std::int32_t(it - vertices.begin());
  };
  out.triangles.reserve(triangleCount);
  for (const Slab& s : slabs)
    for (const auto& t : s.triangles) out.triangles.push_back({indexOf(t[0]), indexOf(t[1]), indexOf(t[2])});
  return out;
}

}  // namespace bimesh
