#include <bimesh/core/Error.h>
#include <bimesh/geometry/SurfaceDistance.h>
#include <bimesh/geometry/TriangleBvh.h>
#include <bimesh/quality/Quality.h>
#include <bimesh/tet/TetSmooth.h>

#include "tet/VertexClasses.h"
#include "util/PhaseTimer.h"

#include <tbb/parallel_for.h>

#include <Eigen/Dense>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <map>
#include <tuple>
#include <unordered_map>

namespace bimesh {
namespace {

constexpr double kDeg = 180.0 / M_PI;
// The six edges of a tet, as pairs of its vertex slots.
constexpr int kTetEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

double signedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).cross(c - a).dot(d - a) / 6.0;
}

// Cosines of the extreme dihedral angles of a tet: the largest cosine is the smallest angle.
struct CosRange {
  double maxCos = -1, minCos = 1;
};

void dihedralCosines(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, CosRange& r) {
  const Vec3* p[4] = {&a, &b, &c, &d};
  Vec3 n[4];
  for (int i = 0; i < 4; ++i) {
    const Vec3& x = *p[kTetFaceVertices[i][0]];
    const Vec3 m = (*p[kTetFaceVertices[i][1]] - x).cross(*p[kTetFaceVertices[i][2]] - x);
    const double len = m.norm();
    n[i] = len > 0 ? Vec3(m / len) : Vec3::Zero();
  }
  static constexpr int kOpposite[6][2] = {{2, 3}, {1, 3}, {1, 2}, {0, 3}, {0, 2}, {0, 1}};
  for (const auto& o : kOpposite) {
    const double c = -n[o[0]].dot(n[o[1]]);
    r.maxCos = std::max(r.maxCos, c);
    r.minCos = std::min(r.minCos, c);
  }
}

// Plain 3-vector arithmetic for the sweeps' kernels, which run for every tet of every star tried:
// Eigen's two-lane packets for 3-vectors cost more shuffles than they save there. A lane is one
// double, or two (two tets at once in one SSE2 register, GCC/Clang vector extensions), each
// computed exactly as one alone would be.
using Double2 = double __attribute__((vector_size(16)));
using Mask2 = std::int64_t __attribute__((vector_size(16)));

template <class T>
struct V3 {
  T x, y, z;
};
using D3 = V3<double>;
inline D3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
template <class T>
V3<T> operator-(const V3<T>& a, const V3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
V3<T> cross(const V3<T>& u, const V3<T>& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
template <class T>
T dot(const V3<T>& u, const V3<T>& v) {
  return u.x * v.x + u.y * v.y + u.z * v.z;
}
// std::max and std::min, lane by lane.
template <class T>
T larger(T a, T b) {
  return a < b ? b : a;
}
template <class T>
T smaller(T a, T b) {
  return b < a ? b : a;
}
inline double magnitude(double d) { return std::abs(d); }
inline Double2 magnitude(Double2 d) { return Double2(Mask2(d) & ~Mask2{INT64_MIN, INT64_MIN}); }

inline D3 lanes(const Vec3& p) { return {p[0], p[1], p[2]}; }
inline V3<Double2> lanes(const Vec3& p, const Vec3& q) {
  return {Double2{p[0], q[0]}, Double2{p[1], q[1]}, Double2{p[2], q[2]}};
}

// One face (a, b, c) of the star of x0 in Chen's ODT formula: its doubled area vector pointing
// into the tet (towards x0) times the squared distances of its corners from x0, and its height
// term (minus six times the tet's volume).
template <class T>
void chenTerms(const V3<T>& a, const V3<T>& b, const V3<T>& c, const V3<T>& x0, V3<T>& term, T& height) {
  V3<T> area = cross(b - a, c - a);
  height = dot(area, x0 - a);
  const auto flip = height < 0;
  area = {flip ? -area.x : area.x, flip ? -area.y : area.y, flip ? -area.z : area.z};
  const V3<T> da = a - x0, db = b - x0, dc = c - x0;
  const T squares = (dot(da, da) + dot(db, db)) + dot(dc, dc);
  term = {area.x * squares, area.y * squares, area.z * squares};
}

// Chen's ODT position of x0 from the faces opposite it in its star, `corner(i, k)` the k-th
// corner of face i; false for a star without volume. Each face's doubled area vector pointing
// into its tet and six times the volumes: the factors cancel in the quotient. Two faces at a
// time; the sums still add one face after the other.
template <class Corner>
bool chenPosition(const Vec3& x0, std::size_t faces, Corner corner, Vec3& out) {
  D3 num{0, 0, 0};
  double volumes6 = 0;
  std::size_t i = 0;
  for (; i + 1 < faces; i += 2) {
    V3<Double2> term;
    Double2 height;
    chenTerms(lanes(corner(i, 0), corner(i + 1, 0)), lanes(corner(i, 1), corner(i + 1, 1)),
              lanes(corner(i, 2), corner(i + 1, 2)), lanes(x0, x0), term, height);
    for (int k = 0; k < 2; ++k) {
      num = {num.x + term.x[k], num.y + term.y[k], num.z + term.z[k]};
      volumes6 += std::abs(height[k]);
    }
  }
  if (i < faces) {
    D3 term;
    double height;
    chenTerms(lanes(corner(i, 0)), lanes(corner(i, 1)), lanes(corner(i, 2)), lanes(x0), term, height);
    num = {num.x + term.x, num.y + term.y, num.z + term.z};
    volumes6 += std::abs(height);
  }
  if (!(volumes6 > 0)) return false;
  out = x0 - Vec3(num.x, num.y, num.z) / (2.0 * volumes6);
  return true;
}

// The sweeps compare dihedral cosines only with each other, so they keep them as c·|c|, which
// orders the same as c and needs no square root: for tets (x, a, b, c) of a star given relative
// to x, their extreme keys, and whether each is clearly positive. Only the three faces at x need
// cross products (the fourth face's area vector is minus their sum).
template <class T>
auto tetKeys(const V3<T>& A, const V3<T>& B, const V3<T>& C, T& maxKey, T& minKey) {
  V3<T> n[4];
  n[1] = cross(C, B);
  n[2] = cross(A, C);
  n[3] = cross(B, A);
  n[0] = {-((n[1].x + n[2].x) + n[3].x), -((n[1].y + n[2].y) + n[3].y), -((n[1].z + n[2].z) + n[3].z)};
  const T volume6 = -dot(A, n[1]);
  const T len = larger(larger(dot(A, A), dot(B, B)), dot(C, C));
  T inverse[4];
  for (int i = 0; i < 4; ++i) inverse[i] = 1.0 / dot(n[i], n[i]);
  static constexpr int kPairs[6][2] = {{2, 3}, {1, 3}, {1, 2}, {0, 3}, {0, 2}, {0, 1}};
  maxKey = T{} - 1.0;
  minKey = T{} + 1.0;
  for (const auto& p : kPairs) {
    const T d = -dot(n[p[0]], n[p[1]]);
    const T key = d * magnitude(d) * inverse[p[0]] * inverse[p[1]];
    maxKey = larger(maxKey, key);
    minKey = smaller(minKey, key);
  }
  // The volume above 1e-12 of the longest edge's cube.
  return (volume6 > 0) & (volume6 * volume6 > 36e-24 * len * len * len);
}

bool starTetKeys(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c, CosRange& r) {
  CosRange k;
  if (!tetKeys(sub(a, x), sub(b, x), sub(c, x), k.maxCos, k.minCos)) return false;
  r.maxCos = std::max(r.maxCos, k.maxCos);
  r.minCos = std::min(r.minCos, k.minCos);
  return true;
}

// The same for two tets at once; false if either is not clearly positive.
bool starTetKeys(const Vec3& x, const Vec3* t0[3], const Vec3* t1[3], CosRange& r0, CosRange& r1) {
  V3<Double2> rel[3];
  for (int k = 0; k < 3; ++k)
    rel[k] = {Double2{(*t0[k])[0], (*t1[k])[0]} - x[0], Double2{(*t0[k])[1], (*t1[k])[1]} - x[1],
              Double2{(*t0[k])[2], (*t1[k])[2]} - x[2]};
  Double2 maxKey, minKey;
  const Mask2 valid = tetKeys(rel[0], rel[1], rel[2], maxKey, minKey);
  if (!(valid[0] && valid[1])) return false;
  r0 = {std::max(r0.maxCos, maxKey[0]), std::min(r0.minCos, minKey[0])};
  r1 = {std::max(r1.maxCos, maxKey[1]), std::min(r1.minCos, minKey[1])};
  return true;
}

std::uint64_t faceKey(std::int32_t a, std::int32_t b, std::int32_t c) {
  std::int32_t v[3] = {a, b, c};
  std::sort(v, v + 3);
  return (std::uint64_t(v[0]) << 42) ^ (std::uint64_t(v[1]) << 21) ^ std::uint64_t(v[2]);
}
std::uint64_t edgeKey(std::int32_t a, std::int32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

// The mesh being improved: tets that can be added and removed, with vertex -> tet lists.
struct Boundary;

class WorkMesh {
public:
  explicit WorkMesh(const TetMesh& m) : points(m.points), tets(m.tets), regions(m.regions), alive(m.tets.size(), 1) {
    if (regions.empty()) regions.assign(tets.size(), kRegionInside);
    around.resize(points.size());
    for (std::size_t t = 0; t < tets.size(); ++t)
      for (auto v : tets[t]) around[v].push_back(std::int32_t(t));
  }
  std::vector<Vec3> points;
  std::vector<Tet> tets;
  std::vector<std::int32_t> regions;
  std::vector<char> alive;
  std::vector<std::vector<std::int32_t>> around;

  void remove(std::int32_t t) {
    alive[t] = 0;
    for (auto v : tets[t]) {
      auto& a = around[v];
      a.erase(std::find(a.begin(), a.end(), t));
    }
  }
  std::int32_t add(const Tet& t, std::int32_t region) {
    const std::int32_t id = std::int32_t(tets.size());
    tets.push_back(t);
    regions.push_back(region);
    alive.push_back(1);
    for (auto v : t) around[v].push_back(id);
    return id;
  }
  // Tets holding all of the given vertices.
  std::vector<std::int32_t> holding(std::initializer_list<std::int32_t> vs) const {
    std::vector<std::int32_t> out;
    const std::int32_t first = *vs.begin();
    for (std::int32_t t : around[first]) {
      bool all = true;
      for (std::int32_t v : vs)
        if (std::find(tets[t].begin(), tets[t].end(), v) == tets[t].end()) all = false;
      if (all) out.push_back(t);
    }
    return out;
  }
  TetMesh toMesh(const TetMesh& original, const Boundary& boundary) const;
};

enum class VertexKind : std::uint8_t { Inner, Surface, Crease, Corner };

// The boundary and interface of the mesh as it was: faces, the kind of each vertex, its original
// fan (for projecting back) and crease neighbours.
struct Boundary {
  std::vector<TetFace> faces;
  std::vector<std::int32_t> markers;
  std::vector<VertexKind> kind;
  std::vector<std::vector<std::int32_t>> fan;  // surface faces around each vertex
  std::vector<std::pair<std::int32_t, std::int32_t>> creaseNeighbours;
  std::vector<Vec3> original;                   // positions at the start
  // For each smooth boundary vertex, a quadratic height field fitted to its original ring: the
  // smooth surface the polyhedral boundary samples. Projecting onto it (rather than onto the flat
  // faces, which lie inside a convex surface) keeps the volume.
  struct Patch {
    Vec3 origin, u, w, n;
    double c[6] = {0, 0, 0, 0, 0, 0};  // z = c0 x^2 + c1 xy + c2 y^2 + c3 x + c4 y + c5
    bool valid = false;
  };
  std::vector<Patch> patches;
  // How far each boundary vertex may slide from where it was: a share of its shortest boundary
  // edge, so its faces never stretch across the bumps of the boundary.
  std::vector<double> maxSlide;
  std::unordered_map<std::uint64_t, char> faceSet;  // boundary and interface faces
  std::unordered_map<std::uint64_t, char> edgeSet;  // their edges
  // Boundary faces changed by the improvement's 2-2 flips: the input's faces that are gone, and
  // the new ones with their markers (a new face flipped away again is simply dropped).
  std::unordered_map<std::uint64_t, char> removedInputFaces;
  std::unordered_map<std::uint64_t, std::pair<TetFace, std::int32_t>> addedFaces;
  std::unordered_map<std::uint64_t, std::int32_t> faceIndex;  // boundary face key -> index in faces
  bool facesListed = false;  // the input lists every boundary face with a marker: they may change
};

TetMesh WorkMesh::toMesh(const TetMesh& original, const Boundary& boundary) const {
  TetMesh m;
  m.points = points;
  for (std::size_t f = 0; f < original.faces.size(); ++f) {
    const TetFace& t = original.faces[f];
    if (boundary.removedInputFaces.count(faceKey(t[0], t[1], t[2]))) continue;
    m.faces.push_back(t);
    if (f < original.faceMarkers.size()) m.faceMarkers.push_back(original.faceMarkers[f]);
  }
  std::vector<std::uint64_t> added;
  for (const auto& entry : boundary.addedFaces) added.push_back(entry.first);
  std::sort(added.begin(), added.end());  // the same output on every run
  for (std::uint64_t key : added) {
    const auto& [face, marker] = boundary.addedFaces.at(key);
    m.faces.push_back(face);
    m.faceMarkers.push_back(marker);
  }
  for (std::size_t t = 0; t < tets.size(); ++t) {
    if (!alive[t]) continue;
    m.tets.push_back(tets[t]);
    m.regions.push_back(regions[t]);
  }
  if (original.regions.empty()) m.regions.clear();
  return m;
}

Boundary findBoundary(const TetMesh& m, double featureAngle) {
  Boundary b;
  b.original = m.points;
  const auto nb = tetNeighbors(m);
  // The sets are only looked up: reserved, they are filled without rehashing.
  std::unordered_map<std::uint64_t, std::int32_t> givenMarkers;
  givenMarkers.reserve(m.faces.size());
  b.faceSet.reserve(m.faces.size());
  b.faceIndex.reserve(m.faces.size());
  b.edgeSet.reserve(3 * m.faces.size() / 2);
  for (std::size_t f = 0; f < m.faces.size(); ++f) givenMarkers[faceKey(m.faces[f][0], m.faces[f][1], m.faces[f][2])] = m.faceMarkers[f];
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      const std::int32_t o = nb[t][i];
      if (o >= 0 && m.region(o) == m.region(t)) continue;
      if (o >= 0 && m.region(t) > m.region(o)) continue;  // an interface face, taken once
      const Tet& k = m.tets[t];
      const TetFace f{k[kTetFaceVertices[i][0]], k[kTetFaceVertices[i][1]], k[kTetFaceVertices[i][2]]};
      b.faces.push_back(f);
      const auto it = givenMarkers.find(faceKey(f[0], f[1], f[2]));
      b.markers.push_back(it != givenMarkers.end() ? it->second : (o >= 0 ? kMarkerStructureSurface : kMarkerStructureSurface));
      b.faceSet[faceKey(f[0], f[1], f[2])] = 1;
      b.faceIndex[faceKey(f[0], f[1], f[2])] = std::int32_t(b.faces.size() - 1);
    }
  b.kind.assign(m.points.size(), VertexKind::Inner);
  b.fan.resize(m.points.size());
  b.creaseNeighbours.assign(m.points.size(), {-1, -1});
  std::unordered_map<std::uint64_t, std::vector<std::int32_t>> edgeFaces;
  for (std::size_t f = 0; f < b.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      b.fan[b.faces[f][k]].push_back(std::int32_t(f));
      b.kind[b.faces[f][k]] = VertexKind::Surface;
      const std::uint64_t e = edgeKey(b.faces[f][k], b.faces[f][(k + 1) % 3]);
      edgeFaces[e].push_back(std::int32_t(f));
      b.edgeSet[e] = 1;
    }
  auto normal = [&](std::int32_t f) {
    const TetFace& t = b.faces[f];
    return (m.points[t[1]] - m.points[t[0]]).cross(m.points[t[2]] - m.points[t[0]]).normalized();
  };
  const double cosFeature = std::cos(featureAngle / kDeg);
  std::vector<int> creaseDegree(m.points.size(), 0);
  for (const auto& [e, faces] : edgeFaces) {
    bool crease = faces.size() != 2;
    if (!crease) {
      crease = b.markers[faces[0]] != b.markers[faces[1]];
      // Faces of one sheet meet with opposite orientation along a shared edge; compare normals.
      if (!crease) crease = normal(faces[0]).dot(normal(faces[1])) < cosFeature;
    }
    if (!crease) continue;
    const std::int32_t u = std::int32_t(e >> 32), v = std::int32_t(e & 0xffffffffu);
    for (auto [x, y] : {std::pair{u, v}, std::pair{v, u}}) {
      ++creaseDegree[x];
      auto& cn = b.creaseNeighbours[x];
      (cn.first < 0 ? cn.first : cn.second) = y;
    }
  }
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (creaseDegree[v] == 2) b.kind[v] = VertexKind::Crease;
    else if (creaseDegree[v] > 0) b.kind[v] = VertexKind::Corner;
  }
  b.maxSlide.assign(m.points.size(), 0.0);
  for (const TetFace& f : b.faces)
    for (int k = 0; k < 3; ++k) {
      const double len = (m.points[f[k]] - m.points[f[(k + 1) % 3]]).norm();
      for (auto v : {f[k], f[(k + 1) % 3]})
        b.maxSlide[v] = b.maxSlide[v] == 0.0 ? 0.35 * len : std::min(b.maxSlide[v], 0.35 * len);
    }
  b.patches.resize(m.points.size());
  tbb::parallel_for(std::size_t(0), m.points.size(), [&](std::size_t v) {
    if (b.kind[v] != VertexKind::Surface) return;
    Boundary::Patch& p = b.patches[v];
    std::vector<std::int32_t> ring;
    Vec3 n = Vec3::Zero();
    for (std::int32_t f : b.fan[v]) {
      const TetFace& t = b.faces[f];
      n += (m.points[t[1]] - m.points[t[0]]).cross(m.points[t[2]] - m.points[t[0]]);
      for (auto u : t)
        if (std::size_t(u) != v && std::find(ring.begin(), ring.end(), u) == ring.end()) ring.push_back(u);
    }
    if (ring.size() < 5 || n.norm() == 0) return;
    p.origin = m.points[v];
    p.n = n.normalized();
    p.u = p.n.unitOrthogonal();
    p.w = p.n.cross(p.u);
    // Least squares through the ring; the height at the vertex itself is kept at zero.
    Eigen::MatrixXd A(ring.size(), 5);
    Eigen::VectorXd z(ring.size());
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Vec3 d = m.points[ring[k]] - p.origin;
      const double x = d.dot(p.u), y = d.dot(p.w);
      A.row(k) << x * x, x * y, y * y, x, y;
      z[k] = d.dot(p.n);
    }
    const Eigen::VectorXd c = A.colPivHouseholderQr().solve(z);
    if (!c.allFinite()) return;
    for (int k = 0; k < 5; ++k) p.c[k] = c[k];
    p.valid = true;
  });
  return b;
}

// The star of a vertex: its tets' other three vertices, oriented so that (x, a, b, c) is positive.
struct Star {
  const std::array<std::int32_t, 3>* faces = nullptr;
  std::size_t size = 0;
  const std::array<std::int32_t, 3>* begin() const { return faces; }
  const std::array<std::int32_t, 3>* end() const { return faces + size; }
  bool empty() const { return size == 0; }
};

struct OwnedStar {
  std::vector<std::array<std::int32_t, 3>> storage;
  Star view() const { return {storage.data(), storage.size()}; }
};

OwnedStar starOf(const WorkMesh& w, std::int32_t v) {
  OwnedStar s;
  for (std::int32_t t : w.around[v]) {
    const Tet& k = w.tets[t];
    int i = 0;
    while (k[i] != v) ++i;
    // The face opposite v in the order that makes (v, a, b, c) positive.
    const auto& f = kTetFaceVertices[i];
    s.storage.push_back({k[f[0]], k[f[1]], k[f[2]]});
  }
  return s;
}

// All stars at once, for the sweeps (which do not change the topology), with each face's tet and
// the extreme dihedral cosines of every tet kept up to date as vertices move.
struct SweepStars {
  std::vector<std::int32_t> offsets;
  std::vector<std::array<std::int32_t, 3>> faces;
  std::vector<std::int32_t> tetOf;
  std::vector<CosRange> quality;
  Star star(std::int32_t v) const { return {faces.data() + offsets[v], std::size_t(offsets[v + 1] - offsets[v])}; }
};

SweepStars sweepStars(const WorkMesh& w) {
  SweepStars s;
  s.offsets.assign(w.points.size() + 1, 0);
  for (std::size_t v = 0; v < w.points.size(); ++v) s.offsets[v + 1] = s.offsets[v] + std::int32_t(w.around[v].size());
  s.faces.resize(s.offsets.back());
  s.tetOf.resize(s.offsets.back());
  tbb::parallel_for(std::size_t(0), w.points.size(), [&](std::size_t v) {
    std::int32_t k = s.offsets[v];
    for (std::int32_t t : w.around[v]) {
      const Tet& tet = w.tets[t];
      int i = 0;
      while (tet[i] != std::int32_t(v)) ++i;
      const auto& f = kTetFaceVertices[i];
      s.faces[k] = {tet[f[0]], tet[f[1]], tet[f[2]]};
      s.tetOf[k++] = t;
    }
  });
  s.quality.resize(w.tets.size());
  tbb::parallel_for(std::size_t(0), w.tets.size(), [&](std::size_t t) {
    if (!w.alive[t]) return;
    const Tet& k = w.tets[t];
    CosRange r;
    // A tet too flat for the validity test counts as the worst there is: any valid place of its
    // vertices is better.
    if (!starTetKeys(w.points[k[0]], w.points[k[1]], w.points[k[2]], w.points[k[3]], r)) r = {1.0, -1.0};
    s.quality[t] = r;
  });
  return s;
}

// The extreme dihedral cosine keys (c·|c|) of a star, and which of its tets have them.
struct StarQuality {
  bool valid = true;
  double maxCos = -1, minCos = 1;
  std::size_t maxAt = 0, minAt = 0;
  // Without branches: which tet is the worst is unpredictable, and mispredictions cost more.
  void add(std::size_t i, const CosRange& r) {
    const bool larger = r.maxCos > maxCos, smaller = r.minCos < minCos;
    maxAt = larger ? i : maxAt;
    maxCos = larger ? r.maxCos : maxCos;
    minAt = smaller ? i : minAt;
    minCos = smaller ? r.minCos : minCos;
  }
};

// The star's quality with the vertex at x; with `perTet`, each tet's keys as well. With a
// `limit`, it gives up (valid = false) as soon as one tet falls outside the limit's keys, so the
// checks of a refused move end early; the tets that set the limit's extremes go first, as a
// refused move most likely fails on them.
StarQuality starQuality(const WorkMesh& w, const Star& s, const Vec3& x, CosRange* perTet = nullptr,
                        const StarQuality* limit = nullptr) {
  StarQuality q;
  auto accepts = [&](std::size_t i, const CosRange& r) {
    if (limit && (r.maxCos > limit->maxCos || r.minCos < limit->minCos)) return false;
    q.add(i, r);
    if (perTet) perTet[i] = r;
    return true;
  };
  auto passes = [&](std::size_t i) {
    const auto& f = s.faces[i];
    CosRange r;
    return starTetKeys(x, w.points[f[0]], w.points[f[1]], w.points[f[2]], r) && accepts(i, r);
  };
  auto bothPass = [&](std::size_t i, std::size_t j) {
    const auto &f = s.faces[i], &g = s.faces[j];
    const Vec3* t0[3] = {&w.points[f[0]], &w.points[f[1]], &w.points[f[2]]};
    const Vec3* t1[3] = {&w.points[g[0]], &w.points[g[1]], &w.points[g[2]]};
    CosRange r0, r1;
    return starTetKeys(x, t0, t1, r0, r1) && accepts(i, r0) && accepts(j, r1);
  };
  const StarQuality refused{false, -1.0, 1.0};  // as a limit, this lets no move pass
  const std::size_t first = limit ? limit->maxAt : 0, second = limit ? limit->minAt : 0;
  // The tets in order (the limit's first), two at a time.
  std::size_t pending = s.size;
  auto visit = [&](std::size_t i) {
    if (pending == s.size) {
      pending = i;
      return true;
    }
    const std::size_t j = pending;
    pending = s.size;
    return bothPass(j, i);
  };
  if (s.size > first && !visit(first)) return refused;
  if (second != first && s.size > second && !visit(second)) return refused;
  for (std::size_t i = 0; i < s.size; ++i)
    if (i != first && i != second && !visit(i)) return refused;
  if (pending != s.size && !passes(pending)) return refused;
  return q;
}

// The ODT energy of the star with the vertex at x (x0 its current place): interpolation error of
// |y - x0|^2 over the star's tets.
double odtEnergy(const WorkMesh& w, const Star& s, const Vec3& x0, const Vec3& x) {
  const Vec3 X = x - x0;
  double e = 0;
  for (const auto& f : s) {
    const Vec3 v[3] = {w.points[f[0]] - x0, w.points[f[1]] - x0, w.points[f[2]] - x0};
    const double vol = signedVolume(X, v[0], v[1], v[2]);
    const double sq = X.squaredNorm() + v[0].squaredNorm() + v[1].squaredNorm() + v[2].squaredNorm();
    const Vec3 sum = X + v[0] + v[1] + v[2];
    e += vol * (sq / 4.0 - (sq + sum.squaredNorm()) / 20.0);
  }
  return e;
}

Vec3 closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
  return a + t * d;
}

// Boundary triangles at or above this smallest angle may get worse down to it.
constexpr double kBoundaryAngleFloor = 25.0;
const double kBoundaryFloorCos = std::cos(kBoundaryAngleFloor / kDeg);
// What the improvement raises the smallest angle of boundary triangles towards.
constexpr double kBoundaryTriangleAim = 30.0;
// Two boundary faces whose normals differ by less than this may trade their shared edge (edge
// removal on the boundary: the boundary hardly moves).
constexpr double kBoundaryFlipAngle = 20.0;

class Smoother {
public:
  Smoother(WorkMesh& w, const Boundary& b, const TetSmoothOptions& o, double maxDeviation)
      : w_(w), b_(b), o_(o), maxDeviation_(maxDeviation) {}

  // Back onto the original boundary: the smooth patch fitted to the vertex's original ring (or its
  // original fan), or its original crease.
  // How far a boundary vertex may leave the original boundary.
  double maxDeviation() const { return maxDeviation_; }

  Vec3 projectBack(std::int32_t v, const Vec3& target) const {
    Vec3 x = target;
    const Vec3 slide = x - b_.original[v];
    if (slide.norm() > b_.maxSlide[v]) x = b_.original[v] + slide * (b_.maxSlide[v] / slide.norm());
    if (b_.kind[v] == VertexKind::Crease) {
      const auto [a, c] = b_.creaseNeighbours[v];
      const Vec3 p1 = closestOnSegment(x, b_.original[a], b_.original[v]);
      const Vec3 p2 = closestOnSegment(x, b_.original[v], b_.original[c]);
      return (p1 - x).squaredNorm() < (p2 - x).squaredNorm() ? p1 : p2;
    }
    const Boundary::Patch& p = b_.patches[v];
    if (!p.valid) return closestOnFan(v, x);
    const Vec3 d = x - p.origin;
    const double u = d.dot(p.u), w = d.dot(p.w);
    const double z = p.c[0] * u * u + p.c[1] * u * w + p.c[2] * w * w + p.c[3] * u + p.c[4] * w;
    const Vec3 onPatch = p.origin + u * p.u + w * p.w + z * p.n;
    // Where the patch strays from the faces (a bumpy boundary), stay near the faces. The nearest
    // point of the faces is needed only when a point of them near x does not already show that
    // the patch point is close enough.
    const double toPatch = (onPatch - x).norm();
    if (toPatch + (x - b_.original[v]).norm() <= maxDeviation_) return onPatch;
    for (std::int32_t f : b_.fan[v]) {
      const TetFace& t = b_.faces[f];
      const Vec3 q = closestPointOnTriangle(x, b_.original[t[0]], b_.original[t[1]], b_.original[t[2]]);
      if (toPatch + (x - q).norm() <= maxDeviation_) return onPatch;
    }
    const Vec3 onFan = closestOnFan(v, x);
    const double off = (onPatch - onFan).norm();
    return off <= maxDeviation_ ? onPatch : Vec3(onFan + (onPatch - onFan) * (maxDeviation_ / off));
  }

  Vec3 closestOnFan(std::int32_t v, const Vec3& x) const {
    Vec3 best = x;
    double bestD = 1e300;
    for (std::int32_t f : b_.fan[v]) {
      const TetFace& t = b_.faces[f];
      const Vec3 q = closestPointOnTriangle(x, b_.original[t[0]], b_.original[t[1]], b_.original[t[2]]);
      const double d = (q - x).squaredNorm();
      if (d < bestD) {
        bestD = d;
        best = q;
      }
    }
    return best;
  }

  // The cosine of the smallest angle of the boundary triangles around v with v at x: a boundary
  // vertex may not spoil them, as a tet on a bad boundary triangle cannot be a good tet.
  double fanLargestCos(std::int32_t v, const Vec3& x) const {
    double largestCos = -1.0;
    for (std::int32_t f : b_.fan[v]) {
      const TetFace& t = b_.faces[f];
      Vec3 p[3];
      for (int k = 0; k < 3; ++k) p[k] = t[k] == v ? x : w_.points[t[k]];
      for (int k = 0; k < 3; ++k) {
        const Vec3 u = p[(k + 1) % 3] - p[k], w = p[(k + 2) % 3] - p[k];
        const double norms = std::sqrt(u.squaredNorm() * w.squaredNorm());
        largestCos = std::max(largestCos, norms > 0 ? u.dot(w) / norms : 1.0);
      }
    }
    return largestCos;
  }

  // A boundary move keeps the fan's smallest angle above the floor (or at least not lower), and
  // the fan near where the vertex was: sliding off a ridge that is not a crease would cut it off.
  bool fanAcceptable(std::int32_t v, const Vec3& x, const Vec3& x0) const {
    return fanAnglesAcceptable(v, x, x0) && fanStaysNear(v, x);
  }
  // With v moved from x0 to x. The fan before matters only when an angle falls below the floor,
  // which the sweeps' boundary rarely has: that test needs no square roots.
  bool fanAnglesAcceptable(std::int32_t v, const Vec3& x, const Vec3& x0) const {
    if (!fanHasAngleBelowFloor(v, x)) return true;
    return fanLargestCos(v, x) <= std::max(fanLargestCos(v, x0), kBoundaryFloorCos);
  }
  bool fanHasAngleBelowFloor(std::int32_t v, const Vec3& x) const {
    static const double floorCos2 = kBoundaryFloorCos * kBoundaryFloorCos;
    for (std::int32_t f : b_.fan[v]) {
      const TetFace& t = b_.faces[f];
      const Vec3* p[3];
      for (int k = 0; k < 3; ++k) p[k] = t[k] == v ? &x : &w_.points[t[k]];
      // The edges leaving each corner: e[k] from corner k to the next; the angle at corner k is
      // between e[k] and -e[k+2].
      const D3 e[3] = {sub(*p[1], *p[0]), sub(*p[2], *p[1]), sub(*p[0], *p[2])};
      const double len2[3] = {dot(e[0], e[0]), dot(e[1], e[1]), dot(e[2], e[2])};
      for (int k = 0; k < 3; ++k) {
        const double d = -dot(e[k], e[(k + 2) % 3]), norms = len2[k] * len2[(k + 2) % 3];
        if (!(norms > 0) || (d > 0 && d * d > floorCos2 * norms)) return true;
      }
    }
    return false;
  }
  bool fanStaysNear(std::int32_t v, const Vec3& x) const {
    const Vec3& was = b_.original[v];
    const double limit = maxDeviation_ * maxDeviation_;
    // x is a corner of every fan triangle.
    if ((x - was).squaredNorm() <= limit) return true;
    for (std::int32_t f : b_.fan[v]) {
      const TetFace& t = b_.faces[f];
      Vec3 p[3];
      for (int k = 0; k < 3; ++k) p[k] = t[k] == v ? x : w_.points[t[k]];
      if ((closestPointOnTriangle(was, p[0], p[1], p[2]) - was).squaredNorm() <= limit) return true;
    }
    return false;
  }

  // The ODT target of vertex v (unvalidated); returns false when it has none.
  bool target(std::int32_t v, const Star& s, Vec3& out) const {
    const Vec3 x0 = w_.points[v];
    switch (b_.kind[v]) {
      case VertexKind::Corner: return false;
      case VertexKind::Inner: {
        if (!o_.moveInner) return false;
        return chenPosition(x0, s.size, [&](std::size_t i, int k) -> const Vec3& { return w_.points[s.faces[i][k]]; }, out);
      }
      case VertexKind::Surface:
      case VertexKind::Crease: {
        if (!o_.moveBoundary) return false;
        // The star's area vectors summed, and the terms of the energy on a plane (see below), in
        // one pass.
        D3 areaSum{0, 0, 0};
        double volumes6 = 0;
        double mixed[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
        D3 linear{0, 0, 0};
        for (const auto& f : s) {
          const D3 v0 = sub(w_.points[f[0]], x0), v1 = sub(w_.points[f[1]], x0), v2 = sub(w_.points[f[2]], x0);
          const D3 m = cross(v1 - v0, v2 - v0);
          // det(v0, v1, v2) = m·v0 (six times the tet's volume); m points into the tet (towards
          // x0) when it is negative.
          const double D = dot(m, v0);
          const double towards = D > 0 ? -1.0 : 1.0;
          areaSum = {areaSum.x + towards * m.x, areaSum.y + towards * m.y, areaSum.z + towards * m.z};
          const D3 V{(v0.x + v1.x) + v2.x, (v0.y + v1.y) + v2.y, (v0.z + v1.z) + v2.z};
          const double c2 = 0.2 * ((dot(v0, v0) + dot(v1, v1)) + dot(v2, v2)) - 0.05 * dot(V, V);
          volumes6 += D;
          const double mv[3] = {m.x, m.y, m.z}, Vv[3] = {V.x, V.y, V.z};
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) mixed[i][j] += mv[i] * Vv[j];
          const double d1 = 0.1 * D;
          linear = {linear.x - (d1 * V.x + c2 * m.x), linear.y - (d1 * V.y + c2 * m.y), linear.z - (d1 * V.z + c2 * m.z)};
        }
        if (Vec3(areaSum.x, areaSum.y, areaSum.z).norm() == 0) return false;
        if (b_.kind[v] == VertexKind::Crease) {
          // Along the crease: the energy's parabola through three points a tenth of the
          // shortest edge apart.
          double size = 1e300;
          for (const auto& f : s)
            for (std::int32_t k : f) size = std::min(size, (w_.points[k] - x0).norm());
          const double h = 0.1 * size;
          if (!(h > 0)) return false;
          const double e0 = odtEnergy(w_, s, x0, x0);
          const auto [a, c] = b_.creaseNeighbours[v];
          const Vec3 dir = (w_.points[c] - w_.points[a]).normalized();
          const double ep = odtEnergy(w_, s, x0, x0 + h * dir), em = odtEnergy(w_, s, x0, x0 - h * dir);
          const double curv = ep + em - 2 * e0;
          if (!(curv > 0)) return false;
          out = projectBack(v, x0 - dir * (h * (ep - em) / (2.0 * curv)));
          return true;
        }
        // The tangent plane: normal to the sum of the star's area vectors (then |star| does not
        // change to first order, and the energy is exactly quadratic on it). With X = x - x0 and
        // a face's corners v_k relative to x0, a tet's volume is (D - X·m)/6 (D = det(v0, v1, v2),
        // m its face's doubled area vector) and the ODT integrand 0.15|X|² - 0.1 X·V + c
        // (V = Σv_k, c = 0.2 Σ|v_k|² - 0.05|V|²): their products summed give the quadratic's
        // terms in one pass (the cubic ones cancel on the plane).
        const Vec3 n = Vec3(areaSum.x, areaSum.y, areaSum.z).normalized();
        const Vec3 su = n.unitOrthogonal(), sv = n.cross(su);
        // The energy's Hessian on the plane (times 6), 2 P^T M P with P = (su, sv) and
        // M = 0.15·volumes6·I + 0.05 (mixed + mixed^T), and its gradient at x0; then Cramer's rule.
        auto form = [&](const Vec3& p, const Vec3& q) {
          double sum = 0;
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) sum += p[i] * mixed[i][j] * q[j];
          return sum;
        };
        const double h00 = 0.3 * volumes6 + 0.2 * form(su, su), h11 = 0.3 * volumes6 + 0.2 * form(sv, sv);
        const double h01 = 0.1 * (form(su, sv) + form(sv, su));
        const double det = h00 * h11 - h01 * h01;
        if (!(det > 0 && h00 > 0)) return false;
        const Vec3 lin(linear.x, linear.y, linear.z);
        const double g0 = -su.dot(lin), g1 = -sv.dot(lin);
        const double u = (h11 * g0 - h01 * g1) / det, w = (h00 * g1 - h01 * g0) / det;
        out = projectBack(v, x0 + u * su + w * sv);
        return true;
      }
    }
    return false;
  }

  // Moves v towards its ODT target (the whole way, or half, or a quarter) as far as the move is
  // valid and not worse; true if it moved.
  bool relax(std::int32_t v) {
    const OwnedStar owned = starOf(w_, v);
    const Star s = owned.view();
    return relax(v, s, starQuality(w_, s, w_.points[v]), nullptr);
  }

  // The same during the sweeps: the star's current quality comes from the kept per-tet values,
  // which are updated when the vertex moves.
  bool relax(std::int32_t v, SweepStars& stars) {
    const Star s = stars.star(v);
    StarQuality before;
    for (std::size_t i = 0; i < s.size; ++i) before.add(i, stars.quality[stars.tetOf[stars.offsets[v] + i]]);
    thread_local std::vector<CosRange> perTet;
    perTet.resize(s.size);
    if (!relax(v, s, before, perTet.data())) return false;
    for (std::size_t i = 0; i < s.size; ++i) stars.quality[stars.tetOf[stars.offsets[v] + i]] = perTet[i];
    return true;
  }

private:
  bool relax(std::int32_t v, const Star& s, const StarQuality& before, CosRange* perTet) {
    Vec3 x;
    if (s.empty() || !target(v, s, x) || !x.allFinite()) return false;
    const Vec3 x0 = w_.points[v];
    if ((x - x0).squaredNorm() == 0) return false;
    StarQuality limit = before;
    limit.maxCos += 1e-12;
    limit.minCos -= 1e-12;
    const bool onBoundary = b_.kind[v] != VertexKind::Inner;
    for (double step : {1.0, 0.5, 0.25}) {
      Vec3 y = x0 + step * (x - x0);
      if (step < 1.0 && onBoundary) y = projectBack(v, y);
      // The test that refuses most moves first: it usually stops at the star's worst tet.
      if (!starQuality(w_, s, y, perTet, o_.keepWorstAngles ? &limit : nullptr).valid) continue;
      if (onBoundary && !(fanAnglesAcceptable(v, y, x0) && fanStaysNear(v, y))) continue;
      w_.points[v] = y;
      return true;
    }
    return false;
  }

  WorkMesh& w_;
  const Boundary& b_;
  const TetSmoothOptions& o_;
  double maxDeviation_;
};

// Greedy colouring of vertices (no two of a tet share a colour).
std::vector<std::vector<std::int32_t>> colourClasses(const WorkMesh& w, const Boundary& b) {
  return tet::vertexClasses(
      w.points.size(), [&](std::size_t v) { return !w.around[v].empty() && b.kind[v] != VertexKind::Corner; },
      [&](std::size_t v, auto visit) {
        for (std::int32_t t : w.around[v])
          for (auto u : w.tets[t]) visit(u);
      });
}

// ---- Improvement ----------------------------------------------------------------------------

// A tet's score: below 1 by how far it misses the targets; for a tet that meets them and a bulk
// aim is set, 1 plus how close its smallest angle is to the aim (up to 2). The worst score of a
// configuration rules, so a tet is never pushed back below the targets to raise another's bulk.
struct Scorer {
  double minTarget, maxTarget;
  double bulkMin = 0;
  // Cosine bounds of a bar: a tet whose largest dihedral cosine is above maxCos, or whose smallest
  // is below minCos, scores below the bar; one whose largest is below clearMaxCos and whose
  // smallest is above clearMinCos does not. The margin of 1e-12 is far above the rounding of cos
  // and acos, so the bounds never decide a tet the other way than its score would.
  struct Bar {
    double maxCos = 1e300, minCos = -1e300;
    double clearMaxCos = -1e300, clearMinCos = 1e300;
  };
  Bar bar(double value) const {
    Bar b;
    if (bulkMin > 0 && value > 2.0) {
      b.maxCos = -1e300;  // every score is below
      return b;
    }
    // Below the bar exactly when the smallest angle is below `lo` or the largest above `hi`
    // (see fromCosines).
    double lo = value * minTarget, hi = 180.0 - value * (180.0 - maxTarget);
    if (bulkMin > 0 && value > 1.0) {
      lo = std::max(minTarget, (value - 1.0) * bulkMin);
      hi = maxTarget;
    }
    const double cosLo = std::cos(std::clamp(lo, 0.0, 180.0) / kDeg), cosHi = std::cos(std::clamp(hi, 0.0, 180.0) / kDeg);
    b.maxCos = lo > 0 ? cosLo + 1e-12 : 1e300;
    b.clearMaxCos = lo > 0 ? cosLo - 1e-12 : 1e300;
    b.minCos = hi < 180 ? cosHi - 1e-12 : -1e300;
    b.clearMinCos = hi < 180 ? cosHi + 1e-12 : -1e300;
    return b;
  }
  // Whether a tet of extreme cosines r scores below `value`, `bar` being bar(value).
  bool below(const CosRange& r, double value, const Bar& bar) const {
    if (r.maxCos > bar.maxCos || r.minCos < bar.minCos) return true;
    if (r.maxCos < bar.clearMaxCos && r.minCos > bar.clearMinCos) return false;
    return fromCosines(r) < value;
  }
  bool tetBelow(const WorkMesh& w, const Tet& t, double value, const Bar& bar) const {
    CosRange r;
    return !cosines(w.points[t[0]], w.points[t[1]], w.points[t[2]], w.points[t[3]], r) || below(r, value, bar);
  }
  double operator()(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) const {
    CosRange r;
    return cosines(a, b, c, d, r) ? fromCosines(r) : -1.0;
  }
  // A tet's extreme dihedral cosines; false if it is inverted or flat (its score is -1).
  static bool cosines(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, CosRange& r) {
    if (!(signedVolume(a, b, c, d) > 0)) return false;
    dihedralCosines(a, b, c, d, r);
    return true;
  }
  // The score is a monotonic function of the two extreme cosines, so that of a set of tets, the
  // lowest of their scores, is the score of their extreme cosines: two acos for the whole set.
  double fromCosines(const CosRange& r) const {
    const double lo = std::acos(std::clamp(r.maxCos, -1.0, 1.0)) * kDeg, hi = std::acos(std::clamp(r.minCos, -1.0, 1.0)) * kDeg;
    const double targets = std::min(lo / minTarget, (180.0 - hi) / (180.0 - maxTarget));
    if (targets < 1.0 || bulkMin <= 0) return targets;
    return 1.0 + std::min(lo / bulkMin, 1.0);
  }
  // The score of a tet with nothing left to improve.
  double goal() const { return bulkMin > 0 ? 2.0 : 1.0; }
  double tet(const WorkMesh& w, const Tet& t) const {
    return (*this)(w.points[t[0]], w.points[t[1]], w.points[t[2]], w.points[t[3]]);
  }
};

// The 6 axis and 8 diagonal directions, for the max-min searches of a free vertex.
const std::vector<Vec3>& compassDirections() {
  static const std::vector<Vec3> dirs = [] {
    std::vector<Vec3> d;
    for (int a = 0; a < 3; ++a)
      for (double sg : {1.0, -1.0}) d.push_back(sg * Vec3::Unit(a));
    for (int c = 0; c < 8; ++c) d.push_back(Vec3((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1).normalized());
    return d;
  }();
  return dirs;
}

// Compass search for the best place of a vertex: steps along `dirs` from 0.3·size, halved when
// no step helps, down to 0.002·size. `place` makes a trial point admissible (or refuses it),
// `score(x, bar)` rates it; it may give up with any value below `bar` once x cannot beat it.
template <class Place, class Score>
void compassSearch(Vec3& best, double& bestScore, double size, const std::vector<Vec3>& dirs, Place place, Score score) {
  for (double step = 0.3 * size; step > 0.002 * size; step *= 0.5) {
    bool improved = true;
    for (int rounds = 0; improved && rounds < 10; ++rounds) {
      improved = false;
      for (const Vec3& d : dirs) {
        Vec3 x = best + step * d;
        if (!place(x)) continue;
        const double bar = bestScore + 1e-12;
        const double sc = score(x, bar);
        if (sc > bar) {
          bestScore = sc;
          best = x;
          improved = true;
        }
      }
    }
  }
}

// What a search keeps between its calls of worstScore: the order of its tets (the one that
// stopped a call moves to the front, as the next places tried usually fail on one of the last
// few) and the cosine bounds of the last bar.
struct WorstScan {
  std::vector<std::uint32_t> order;
  double barValue = std::numeric_limits<double>::quiet_NaN();
  Scorer::Bar bounds;
  const Scorer::Bar& boundsFor(const Scorer& score, double bar) {
    if (!(bar == barValue)) {
      barValue = bar;
      bounds = score.bar(bar);
    }
    return bounds;
  }
};

// The lowest score of `count` tets (`cosinesOf(i, r)` their extreme cosines, false if inverted),
// or, once it is certain to be below the bar, -1: the rest need not be looked at.
template <class CosinesOf>
double worstScore(const Scorer& score, std::size_t count, CosinesOf cosinesOf, const Scorer::Bar& bar, WorstScan& scan) {
  if (count == 0) return 1e300;
  auto& order = scan.order;
  if (order.size() != count) {
    order.resize(count);
    for (std::size_t i = 0; i < count; ++i) order[i] = std::uint32_t(i);
  }
  CosRange all;
  for (std::size_t p = 0; p < count; ++p) {
    CosRange r;
    const bool valid = cosinesOf(order[p], r);
    all = {std::max(all.maxCos, r.maxCos), std::min(all.minCos, r.minCos)};
    if (!valid || all.maxCos > bar.maxCos || all.minCos < bar.minCos) {
      std::rotate(order.begin(), order.begin() + std::ptrdiff_t(p), order.begin() + std::ptrdiff_t(p) + 1);
      return -1.0;
    }
  }
  return score.fromCosines(all);
}

class Improver {
public:
  Improver(WorkMesh& w, Boundary& b, const Smoother& smoother, const Scorer& score)
      : w_(w), b_(b), smoother_(smoother), score_(score) {}
  std::size_t flips = 0, removals = 0, moves = 0, boundaryFlips = 0, capsRemoved = 0, verticesInserted = 0,
              triangleMoves = 0;
  bool insertVertices = false;

  // Works on tet t; true if something changed.
  bool work(std::int32_t t) {
    if (!w_.alive[t]) return false;
    const Tet k = w_.tets[t];
    const double worst = score_.tet(w_, k);
    if (worst >= score_.goal()) return false;
    // Topological changes first: edge removal (including 3-2 flips), then 2-3 flips.
    for (const auto& e : kTetEdges)
      if (removeEdge(k[e[0]], k[e[1]])) return true;
    for (int i = 0; i < 4; ++i) {
      const auto& f = kTetFaceVertices[i];
      if (flip23(k[f[0]], k[f[1]], k[f[2]])) return true;
    }
    // Its thin boundary triangles, which hold it back.
    bool fansMoved = false;
    for (auto v : k) fansMoved |= improveBoundaryTriangles(v);
    if (fansMoved) return true;
    // A tet missing the targets with three or four vertices on the boundary (a cap that could not
    // be removed, one across a thin part, one on a bad boundary triangle): the boundary holds its
    // vertices back, a new vertex inside need not be held.
    const auto onBoundary = [&](std::int32_t v) { return b_.kind[v] != VertexKind::Inner; };
    if (insertVertices && worst < 1.0 && std::count_if(k.begin(), k.end(), onBoundary) >= 3)
      for (const auto& e : kTetEdges)
        if (interiorEdge(k[e[0]], k[e[1]]) && splitEdge(k[e[0]], k[e[1]])) return true;
    bool moved = false;
    for (auto v : k) moved |= optimiseVertex(v);
    if (!moved && insertVertices && !inTrial_ && worst < 1.0) return insertAndRepair(t);
    return moved;
  }

  // The last resort for a bad tet that no single change improves (such as a wedge whose two
  // boundary faces meet at a bad angle: every split of an interior edge keeps that angle): a new
  // inner vertex inside it, placed max-min even where that is worse at first, then the
  // improvement of the tets around it (the boundary's faces kept as they are).
  // Kept only if the tets that changed end better than those they replaced; else it is undone.
  bool insertAndRepair(std::int32_t t) {
    const std::size_t tetsBefore = w_.tets.size(), pointsBefore = w_.points.size();
    const std::vector<Vec3> pointsBeforeTrial = w_.points;
    const std::vector<char> aliveBeforeTrial = w_.alive;
    const auto counters = std::make_tuple(flips, removals, moves, verticesInserted, triangleMoves);
    if (!splitCavity(t)) return false;
    const std::int32_t m = std::int32_t(pointsBefore);
    inTrial_ = true;
    for (int round = 0; round < 6; ++round) {
      std::vector<std::int32_t> near;
      for (std::int32_t a : w_.around[m])
        for (auto v : w_.tets[a])
          for (std::int32_t b : w_.around[v]) near.push_back(b);
      std::sort(near.begin(), near.end());
      near.erase(std::unique(near.begin(), near.end()), near.end());
      bool changed = false;
      for (std::int32_t n : near)
        if (w_.alive[n] && score_.tet(w_, w_.tets[n]) < 1.0) changed |= work(n);
      changed |= optimiseVertex(m);
      if (!changed) break;
    }
    inTrial_ = false;
    const auto touches = [&](const Tet& k) {
      return std::any_of(k.begin(), k.end(), [&](std::int32_t v) {
        return std::size_t(v) < pointsBefore && w_.points[v] != pointsBeforeTrial[v];
      });
    };
    double before = 1e300, after = 1e300;
    for (std::size_t i = 0; i < tetsBefore; ++i)
      if (aliveBeforeTrial[i] && (!w_.alive[i] || touches(w_.tets[i]))) {
        const Tet& k = w_.tets[i];
        before = std::min(before, score_(pointsBeforeTrial[k[0]], pointsBeforeTrial[k[1]], pointsBeforeTrial[k[2]],
                                         pointsBeforeTrial[k[3]]));
      }
    for (std::size_t i = 0; i < w_.tets.size(); ++i)
      if (w_.alive[i] && (i >= tetsBefore || touches(w_.tets[i]))) after = std::min(after, score_.tet(w_, w_.tets[i]));
    if (after > before + 1e-9) return true;
    // Undo: tets only ever get appended or marked dead, so the new ones go and the dead come back.
    for (std::size_t i = w_.tets.size(); i-- > tetsBefore;)
      if (w_.alive[i]) w_.remove(std::int32_t(i));
    w_.tets.resize(tetsBefore);
    w_.regions.resize(tetsBefore);
    w_.alive.resize(tetsBefore);
    for (std::size_t i = 0; i < tetsBefore; ++i)
      if (aliveBeforeTrial[i] && !w_.alive[i]) {
        w_.alive[i] = 1;
        for (auto v : w_.tets[i]) w_.around[v].push_back(std::int32_t(i));
      }
    w_.points = pointsBeforeTrial;
    w_.around.resize(pointsBefore);
    b_.kind.resize(pointsBefore);
    b_.fan.resize(pointsBefore);
    b_.creaseNeighbours.resize(pointsBefore);
    b_.original.resize(pointsBefore);
    b_.patches.resize(pointsBefore);
    b_.maxSlide.resize(pointsBefore);
    std::tie(flips, removals, moves, verticesInserted, triangleMoves) = counters;
    return false;
  }

  // A max-min move of v alone (no topological change); true if it moved.
  bool moveVertex(std::int32_t v) { return optimiseVertex(v); }

  // A boundary vertex whose triangles have an angle below kBoundaryTriangleAim moves along the
  // boundary to where their smallest angle is largest, as long as its tets keep meeting the
  // targets (or, those that miss them, do not get worse): a tet on a boundary triangle of 16°
  // has a dihedral angle near 16° or near 164° unless its other faces are thin too, so meshes
  // whose boundary was split by their generator (TetGen's Steiner points) stay stuck without.
  bool improveBoundaryTriangles(std::int32_t v) {
    if (b_.kind[v] != VertexKind::Surface) return false;
    const double angleBefore = std::acos(std::clamp(smoother_.fanLargestCos(v, w_.points[v]), -1.0, 1.0)) * kDeg;
    if (angleBefore >= kBoundaryTriangleAim) return false;
    const std::uint64_t fingerprint = starFingerprint(v);
    if (failedBefore(failedFanMoves_, v, fingerprint)) return false;
    if (!searchFan(v, angleBefore)) {
      failedFanMoves_[v] = fingerprint;
      return false;
    }
    return true;
  }

private:
  // A fingerprint of the star of v: its tets in order, their corners and the corners' places.
  // The searches of a vertex depend on nothing else that changes, so one that failed fails again
  // while its star's fingerprint is the same (and is not repeated).
  std::uint64_t starFingerprint(std::int32_t v) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    auto mix = [&h](std::uint64_t x) {
      h = (h ^ x) * 0xff51afd7ed558ccdull;
      h ^= h >> 32;
    };
    mix(std::uint64_t(v));
    for (std::int32_t t : w_.around[v])
      for (std::int32_t u : w_.tets[t]) {
        mix(std::uint64_t(std::uint32_t(u)));
        for (int k = 0; k < 3; ++k) mix(std::bit_cast<std::uint64_t>(w_.points[u][k]));
      }
    return h;
  }
  static bool failedBefore(std::vector<std::uint64_t>& failed, std::int32_t v, std::uint64_t fingerprint) {
    if (failed.size() <= std::size_t(v)) failed.resize(std::size_t(v) + 1, 0);
    return failed[v] == fingerprint;
  }

  bool searchFan(std::int32_t v, double angleBefore) {
    const Vec3 x0 = w_.points[v];
    const OwnedStar owned = starOf(w_, v);
    const Star s = owned.view();
    const double floor = std::min(starWorst(s, x0), 1.0) - 1e-12;
    double size;
    Vec3 areaSum;
    starSizeAndNormal(s, x0, size, areaSum);
    if (areaSum.norm() == 0) return false;
    const std::vector<Vec3> dirs = planeDirections(areaSum.normalized());
    auto place = [&](Vec3& x) {
      x = smoother_.projectBack(v, x);
      return smoother_.fanStaysNear(v, x);
    };
    Vec3 best = x0;
    double bestScore = angleBefore;
    // The fan first (cheap); the star only for a place that would be better.
    WorstScan scan;
    auto score = [&](const Vec3& x, double) {
      const double angle = std::acos(std::clamp(smoother_.fanLargestCos(v, x), -1.0, 1.0)) * kDeg;
      return angle > bestScore + 1e-9 && starWorst(s, x, floor, scan) >= floor ? angle : -1.0;
    };
    compassSearch(best, bestScore, size, dirs, place, score);
    if (!(bestScore > angleBefore + 1e-9)) return false;
    w_.points[v] = best;
    ++triangleMoves;
    return true;
  }

  // The worst score of the star s of a vertex placed at x; with a bar, see worstScore.
  double starWorst(const Star& s, const Vec3& x) const {
    WorstScan scan;
    return starWorst(s, x, -1e300, scan);
  }
  double starWorst(const Star& s, const Vec3& x, double bar, WorstScan& scan) const {
    auto cosinesOf = [&](std::size_t i, CosRange& r) {
      const auto& f = s.faces[i];
      return Scorer::cosines(x, w_.points[f[0]], w_.points[f[1]], w_.points[f[2]], r);
    };
    return worstScore(score_, s.size, cosinesOf, scan.boundsFor(score_, bar), scan);
  }

  // The star's shortest edge from x0 (the scale of a search) and the sum of its opposite faces'
  // area vectors turned towards x0 (the normal of a boundary vertex's tangent plane).
  void starSizeAndNormal(const Star& s, const Vec3& x0, double& size, Vec3& areaSum) const {
    size = 1e300;
    areaSum = Vec3::Zero();
    for (const auto& f : s) {
      for (auto u : f) size = std::min(size, (w_.points[u] - x0).norm());
      Vec3 area = 0.5 * (w_.points[f[1]] - w_.points[f[0]]).cross(w_.points[f[2]] - w_.points[f[0]]);
      if (area.dot(x0 - w_.points[f[0]]) < 0) area = -area;
      areaSum += area;
    }
  }

  // Eight directions in the plane normal to the unit vector n.
  static std::vector<Vec3> planeDirections(const Vec3& n) {
    const Vec3 u = n.unitOrthogonal(), w = n.cross(u);
    std::vector<Vec3> dirs;
    for (int k = 0; k < 8; ++k) dirs.push_back(std::cos(k * M_PI / 4) * u + std::sin(k * M_PI / 4) * w);
    return dirs;
  }

  bool interiorEdge(std::int32_t a, std::int32_t b) const { return !b_.edgeSet.count(edgeKey(a, b)); }

  // Splits the interior edge (c, d) at a new inner vertex, each tet of its ring into two, when a
  // max-min search finds a place for the vertex where the worst new tet beats the ring's worst.
  bool splitEdge(std::int32_t c, std::int32_t d) {
    const std::vector<std::int32_t> ring = w_.holding({c, d});
    if (ring.empty() || ring.size() > 12) return false;
    const std::int32_t m = std::int32_t(w_.points.size());  // the new vertex's index
    std::vector<Tet> halves;
    for (std::int32_t t : ring)
      for (std::int32_t replaced : {d, c}) {
        Tet k = w_.tets[t];
        for (auto& v : k)
          if (v == replaced) v = m;
        halves.push_back(k);
      }
    return insertVertex(ring, halves, 0.5 * (w_.points[c] + w_.points[d]), (w_.points[d] - w_.points[c]).norm());
  }

  // Fills t and its neighbours across its inner faces (of its region) from a new inner vertex:
  // their outer faces, each with the vertex, which goes to the max-min place of the new tets
  // (valid, but not necessarily better than what they replace).
  bool splitCavity(std::int32_t t) {
    const auto nb = [&](std::int32_t tet, int i) {
      const Tet& k = w_.tets[tet];
      for (std::int32_t o : w_.holding({k[kTetFaceVertices[i][0]], k[kTetFaceVertices[i][1]], k[kTetFaceVertices[i][2]]}))
        if (o != tet) return o;
      return std::int32_t(-1);
    };
    std::vector<std::int32_t> cavity{t};
    for (int i = 0; i < 4; ++i)
      if (const std::int32_t o = nb(t, i); o >= 0 && w_.regions[o] == w_.regions[t]) cavity.push_back(o);
    const std::int32_t m = std::int32_t(w_.points.size());
    std::vector<Tet> filled;
    for (std::int32_t c : cavity)
      for (int i = 0; i < 4; ++i) {
        const std::int32_t o = nb(c, i);
        if (o >= 0 && std::find(cavity.begin(), cavity.end(), o) != cavity.end()) continue;
        Tet k = w_.tets[c];
        k[i] = m;  // the face opposite slot i, with the new vertex in place of the tet's own
        filled.push_back(k);
      }
    const Tet& k = w_.tets[t];
    double size = 0;
    for (const auto& e : kTetEdges) size = std::max(size, (w_.points[k[e[0]]] - w_.points[k[e[1]]]).norm());
    const Vec3 centre = 0.25 * (w_.points[k[0]] + w_.points[k[1]] + w_.points[k[2]] + w_.points[k[3]]);
    return insertVertex(cavity, filled, centre, size, true);
  }

  // Replaces the tets `cavity` by `filled` (which use the index of a new vertex), the new vertex
  // placed by a max-min search from `start`; only if the worst new tet beats the worst replaced
  // (or, `anyValid`, if no new tet is inverted).
  bool insertVertex(const std::vector<std::int32_t>& cavity, const std::vector<Tet>& filled, const Vec3& start,
                    double size, bool anyValid = false) {
    const std::int32_t m = std::int32_t(w_.points.size());
    double before = 1e300;
    for (std::int32_t t : cavity) before = std::min(before, score_.tet(w_, w_.tets[t]));
    WorstScan scan;
    auto worstAt = [&](const Vec3& x, double bar) {
      auto cosinesOf = [&](std::size_t t, CosRange& r) {
        const Tet& k = filled[t];
        const Vec3* p[4];
        for (int i = 0; i < 4; ++i) p[i] = k[i] == m ? &x : &w_.points[k[i]];
        return Scorer::cosines(*p[0], *p[1], *p[2], *p[3], r);
      };
      return worstScore(score_, filled.size(), cosinesOf, scan.boundsFor(score_, bar), scan);
    };
    Vec3 best = start;
    double bestScore = worstAt(best, -1e300);
    compassSearch(best, bestScore, size, compassDirections(), [](const Vec3&) { return true; }, worstAt);
    if (!(bestScore > (anyValid ? 0.0 : before + 1e-9))) return false;
    w_.points.push_back(best);
    w_.around.emplace_back();
    b_.kind.push_back(VertexKind::Inner);
    b_.fan.emplace_back();
    b_.creaseNeighbours.emplace_back(-1, -1);
    b_.original.push_back(best);
    b_.patches.emplace_back();
    b_.maxSlide.push_back(0.0);
    const std::int32_t region = w_.regions[cavity.front()];
    for (std::int32_t t : cavity) w_.remove(t);
    for (const Tet& k : filled) w_.add(k, region);
    ++verticesInserted;
    return true;
  }

  void replaceBoundaryFace(std::size_t index, const TetFace& face, std::int32_t marker) {
    const TetFace old = b_.faces[index];
    const std::uint64_t oldKey = faceKey(old[0], old[1], old[2]), newKey = faceKey(face[0], face[1], face[2]);
    if (!b_.addedFaces.erase(oldKey)) b_.removedInputFaces[oldKey] = 1;
    b_.addedFaces[newKey] = {face, marker};
    b_.faceSet.erase(oldKey);
    b_.faceSet[newKey] = 1;
    b_.faceIndex.erase(oldKey);
    b_.faceIndex[newKey] = std::int32_t(index);
    b_.faces[index] = face;
  }

  // Replaces the ring of tets around edge (a, b) by tets on a triangulation of the ring polygon,
  // when the worst new tet beats the worst old one.
  bool removeEdge(std::int32_t a, std::int32_t b) {
    const bool onBoundary = !interiorEdge(a, b);
    if (onBoundary && (!b_.facesListed || inTrial_)) return false;  // a trial's undo keeps the boundary's faces
    const std::vector<std::int32_t> ring = w_.holding({a, b});
    if (onBoundary && ring.size() == 1) return removeCap(a, b, ring[0]);
    if (ring.size() < (onBoundary ? 2u : 3u) || ring.size() > 9) return false;
    const std::int32_t region = w_.regions[ring[0]];
    for (std::int32_t t : ring)
      if (w_.regions[t] != region) return false;
    // Order the ring vertices around the edge.
    std::vector<std::pair<std::int32_t, std::int32_t>> pairs;  // (u, v) with (a, b, u, v) positive
    for (std::int32_t t : ring) {
      std::int32_t other[2], n = 0;
      for (auto x : w_.tets[t])
        if (x != a && x != b) other[n++] = x;
      if (signedVolume(w_.points[a], w_.points[b], w_.points[other[0]], w_.points[other[1]]) > 0)
        pairs.emplace_back(other[0], other[1]);
      else
        pairs.emplace_back(other[1], other[0]);
    }
    // Around an inner edge the ring closes; around a boundary edge it is a chain from the vertex
    // of one boundary face to that of the other, and the polygon closes across the boundary.
    std::size_t start = 0;
    if (onBoundary) {
      auto isSecond = [&](std::int32_t v) {
        return std::any_of(pairs.begin(), pairs.end(), [&](const auto& p) { return p.second == v; });
      };
      while (start < pairs.size() && isSecond(pairs[start].first)) ++start;
      if (start == pairs.size()) return false;
    }
    std::vector<std::int32_t> poly{pairs[start].first};
    for (std::size_t k = 0; k < pairs.size() - (onBoundary ? 0 : 1); ++k) {
      const std::int32_t last = poly.back();
      auto it = std::find_if(pairs.begin(), pairs.end(), [&](const auto& p) { return p.first == last; });
      if (it == pairs.end()) return false;
      poly.push_back(it->second);
    }
    const std::size_t n = poly.size();
    BoundaryFaces faces;
    if (onBoundary && !boundaryFacesToFlip(a, b, poly.front(), poly.back(), faces)) return false;
    double old = 1e300;
    for (std::int32_t t : ring) old = std::min(old, score_.tet(w_, w_.tets[t]));
    // Best triangulation of the polygon (Klincsek): each triangle gives one tet with a and one
    // with b. The polygon's orientation seen from b decides how they are oriented; a triangle
    // that is reflex there gives a negative tet and scores -1.
    const Vec3& pb = w_.points[b];
    double cone = 0;
    for (std::size_t k = 1; k + 1 < n; ++k) cone += signedVolume(w_.points[poly[0]], w_.points[poly[k]], w_.points[poly[k + 1]], pb);
    const bool towardsB = cone > 0;
    auto orientedTets = [&](std::size_t i, std::size_t k, std::size_t j) {
      const std::int32_t x = poly[i], y = poly[k], z = poly[j];
      return towardsB ? std::array<Tet, 2>{Tet{x, y, z, b}, Tet{y, x, z, a}} : std::array<Tet, 2>{Tet{y, x, z, b}, Tet{x, y, z, a}};
    };
    auto triScore = [&](std::size_t i, std::size_t k, std::size_t j) {
      const auto t = orientedTets(i, k, j);
      return std::min(score_.tet(w_, t[0]), score_.tet(w_, t[1]));
    };
    std::vector<std::vector<double>> best(n, std::vector<double>(n, 1e300));
    std::vector<std::vector<int>> split(n, std::vector<int>(n, -1));
    for (std::size_t gap = 2; gap < n; ++gap)
      for (std::size_t i = 0; i + gap < n; ++i) {
        const std::size_t j = i + gap;
        best[i][j] = -1e300;
        for (std::size_t k = i + 1; k < j; ++k) {
          double q = triScore(i, k, j);
          if (k > i + 1) q = std::min(q, best[i][k]);
          if (j > k + 1) q = std::min(q, best[k][j]);
          if (q > best[i][j]) {
            best[i][j] = q;
            split[i][j] = int(k);
          }
        }
      }
    if (!(best[0][n - 1] > old + 1e-9) || best[0][n - 1] <= 0) return false;
    std::vector<std::array<std::size_t, 3>> tris;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
    while (!stack.empty()) {
      auto [i, j] = stack.back();
      stack.pop_back();
      if (j < i + 2) continue;
      const std::size_t k = std::size_t(split[i][j]);
      tris.push_back({i, k, j});
      stack.push_back({i, k});
      stack.push_back({k, j});
    }
    if (onBoundary) {
      // The triangle on the closing edge gives the two new boundary faces: they must not fold.
      const auto closing = std::find_if(tris.begin(), tris.end(), [&](const auto& t) { return t[0] == 0 && t[2] == n - 1; });
      if (closing == tris.end()) return false;
      const auto tets = orientedTets((*closing)[0], (*closing)[1], (*closing)[2]);
      const std::int32_t inner = poly[(*closing)[1]];
      faces.newWithB = outerFace(tets[0], inner);
      faces.newWithA = outerFace(tets[1], inner);
      if (!newFacesAcceptable(faces)) return false;
    }
    for (std::int32_t t : ring) w_.remove(t);
    for (const auto& tr : tris)
      for (const Tet& k : orientedTets(tr[0], tr[1], tr[2])) w_.add(k, region);
    if (onBoundary) {
      retireBoundaryEdge(a, b, poly.front(), poly.back(), faces);
      ++boundaryFlips;
    } else {
      ++removals;
    }
    return true;
  }

  // A cap: the only tet on boundary edge (a, b), so two of its faces are boundary faces. It goes,
  // and its other two faces become the boundary, when that moves the boundary no farther than a
  // boundary vertex may move (the distance between edges (a, b) and (c, d)), the new faces face
  // the same way and their angles are acceptable, and edge (c, d) is not on the boundary already.
  bool removeCap(std::int32_t a, std::int32_t b, std::int32_t t) {
    const Tet k = w_.tets[t];
    std::int32_t other[2], n = 0;
    for (auto x : k)
      if (x != a && x != b) other[n++] = x;
    const std::int32_t c = other[0], d = other[1];
    if (!interiorEdge(c, d) || b_.faceSet.count(faceKey(a, c, d)) || b_.faceSet.count(faceKey(b, c, d))) return false;
    const auto f1 = b_.faceIndex.find(faceKey(a, b, c)), f2 = b_.faceIndex.find(faceKey(a, b, d));
    if (f1 == b_.faceIndex.end() || f2 == b_.faceIndex.end() || b_.markers[f1->second] != b_.markers[f2->second])
      return false;
    const Vec3 &pa = w_.points[a], &pb = w_.points[b], &pc = w_.points[c], &pd = w_.points[d];
    const Vec3 across = (pb - pa).cross(pd - pc);
    if (!(across.norm() > 0) || std::abs((pc - pa).dot(across.normalized())) > smoother_.maxDeviation()) return false;
    BoundaryFaces f;
    f.withA = std::size_t(f1->second);
    f.withB = std::size_t(f2->second);
    f.marker = b_.markers[f1->second];
    auto normal = [&](const TetFace& x) {
      return Vec3((w_.points[x[1]] - w_.points[x[0]]).cross(w_.points[x[2]] - w_.points[x[0]]).normalized());
    };
    f.normal = normal(b_.faces[f.withA]) + normal(b_.faces[f.withB]);
    // The faces opposite b and a, turned to face out of what remains.
    auto reversed = [](TetFace x) { return TetFace{x[0], x[2], x[1]}; };
    f.newWithA = reversed(outerFace(k, b));
    f.newWithB = reversed(outerFace(k, a));
    if (!newFacesAcceptable(f)) return false;
    w_.remove(t);
    retireBoundaryEdge(a, b, c, d, f);
    ++capsRemoved;
    return true;
  }

  // The two boundary faces on edge (a, b), when its removal may swap them for faces on (c, d).
  struct BoundaryFaces {
    std::size_t withA = 0, withB = 0;  // indices of (a b c) and (a b d) in the boundary faces
    std::int32_t marker = 0;
    Vec3 normal = Vec3::Zero();  // their outward normals, summed
    TetFace newWithA{}, newWithB{};
  };

  bool boundaryFacesToFlip(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d, BoundaryFaces& out) const {
    if (c == d || !w_.holding({c, d}).empty()) return false;
    const auto f1 = b_.faceIndex.find(faceKey(a, b, c)), f2 = b_.faceIndex.find(faceKey(a, b, d));
    if (f1 == b_.faceIndex.end() || f2 == b_.faceIndex.end()) return false;
    if (b_.markers[f1->second] != b_.markers[f2->second]) return false;
    auto normal = [&](std::size_t f) {
      const TetFace& t = b_.faces[f];
      return Vec3((w_.points[t[1]] - w_.points[t[0]]).cross(w_.points[t[2]] - w_.points[t[0]]).normalized());
    };
    const Vec3 n1 = normal(std::size_t(f1->second)), n2 = normal(std::size_t(f2->second));
    if (!(n1.dot(n2) > std::cos(kBoundaryFlipAngle / kDeg))) return false;
    out.withA = std::size_t(f1->second);
    out.withB = std::size_t(f2->second);
    out.marker = b_.markers[f1->second];
    out.normal = n1 + n2;
    return true;
  }

  // The two new boundary faces of a flip face the way the old ones did, and their smallest angle
  // stays above the floor (or above the old faces', if lower): the boundary's triangles are part
  // of the mesh a solver gets, and a tet on a thin one cannot be good.
  bool newFacesAcceptable(const BoundaryFaces& f) const {
    for (const TetFace& t : {f.newWithA, f.newWithB}) {
      const Vec3 n = (w_.points[t[1]] - w_.points[t[0]]).cross(w_.points[t[2]] - w_.points[t[0]]);
      if (!(n.dot(f.normal) > 0)) return false;
    }
    auto smallestAngle = [&](const TetFace& x) {
      const auto ang = triangleAngles(w_.points[x[0]], w_.points[x[1]], w_.points[x[2]]);
      return std::min({ang[0], ang[1], ang[2]});
    };
    const double before = std::min(smallestAngle(b_.faces[f.withA]), smallestAngle(b_.faces[f.withB]));
    return std::min(smallestAngle(f.newWithA), smallestAngle(f.newWithB)) >= std::min(before, kBoundaryAngleFloor);
  }

  // A tet's face opposite one of its vertices, oriented out of the tet.
  static TetFace outerFace(const Tet& k, std::int32_t opposite) {
    int i = 0;
    while (k[i] != opposite) ++i;
    const auto& f = kTetFaceVertices[i];
    return TetFace{k[f[0]], k[f[1]], k[f[2]]};
  }

  // Boundary faces (a b c) and (a b d) became (a d c)-like faces on the new edge (c, d).
  void retireBoundaryEdge(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d, const BoundaryFaces& f) {
    replaceBoundaryFace(f.withA, f.newWithA, f.marker);
    replaceBoundaryFace(f.withB, f.newWithB, f.marker);
    // Fans: each of a, b, c and d now holds just those of the two faces it is a corner of.
    for (std::int32_t v : {a, b, c, d}) {
      auto& fan = b_.fan[v];
      for (std::size_t i : {f.withA, f.withB}) {
        fan.erase(std::remove(fan.begin(), fan.end(), std::int32_t(i)), fan.end());
        const TetFace& t = b_.faces[i];
        if (t[0] == v || t[1] == v || t[2] == v) fan.push_back(std::int32_t(i));
      }
    }
    b_.edgeSet.erase(edgeKey(a, b));
    b_.edgeSet[edgeKey(c, d)] = 1;
  }

  // Interior face (x, y, z) and its two tets: three tets around the new edge between the
  // two far vertices, when better.
  bool flip23(std::int32_t x, std::int32_t y, std::int32_t z) {
    if (b_.faceSet.count(faceKey(x, y, z))) return false;
    const std::vector<std::int32_t> two = w_.holding({x, y, z});
    if (two.size() != 2 || w_.regions[two[0]] != w_.regions[two[1]]) return false;
    auto apex = [&](std::int32_t tet) {
      for (auto v : w_.tets[tet])
        if (v != x && v != y && v != z) return v;
      return std::int32_t(-1);
    };
    const std::int32_t d = apex(two[0]), e = apex(two[1]);
    const double old = std::min(score_.tet(w_, w_.tets[two[0]]), score_.tet(w_, w_.tets[two[1]]));
    std::array<Tet, 3> news = {Tet{x, y, d, e}, Tet{y, z, d, e}, Tet{z, x, d, e}};
    // All three must turn the same way: only then does the new edge d-e pass through x y z.
    if (signedVolume(w_.points[x], w_.points[y], w_.points[d], w_.points[e]) < 0)
      for (Tet& k : news) std::swap(k[2], k[3]);
    double worst = 1e300;
    for (const Tet& k : news) worst = std::min(worst, score_.tet(w_, k));
    if (!(worst > old + 1e-9) || worst <= 0) return false;
    const std::int32_t region = w_.regions[two[0]];
    w_.remove(two[0]);
    w_.remove(two[1]);
    for (const Tet& k : news) w_.add(k, region);
    ++flips;
    return true;
  }

  // Max-min optimisation of one vertex: pattern search for the position where its star's worst
  // tet is best (in 3D inside, on the tangent plane or crease on the boundary, projected back).
  bool optimiseVertex(std::int32_t v) {
    const VertexKind kind = b_.kind[v];
    if (kind == VertexKind::Corner) return false;
    const std::uint64_t fingerprint = starFingerprint(v);
    if (failedBefore(failedMoves_, v, fingerprint)) return false;
    if (!searchVertex(v)) {
      failedMoves_[v] = fingerprint;
      return false;
    }
    return true;
  }
  bool searchVertex(std::int32_t v) {
    const VertexKind kind = b_.kind[v];
    const OwnedStar owned = starOf(w_, v);
    const Star s = owned.view();
    WorstScan scan;
    auto worstAt = [&](const Vec3& x, double bar) { return starWorst(s, x, bar, scan); };
    const Vec3 x0 = w_.points[v];
    double size;
    Vec3 areaSum;
    starSizeAndNormal(s, x0, size, areaSum);
    std::vector<Vec3> dirs;
    if (kind == VertexKind::Inner) {
      dirs = compassDirections();
    } else if (kind == VertexKind::Crease) {
      const auto [a, c] = b_.creaseNeighbours[v];
      const Vec3 d = (w_.points[c] - w_.points[a]).normalized();
      dirs = {d, -d};
    } else {
      if (areaSum.norm() == 0) return false;
      dirs = planeDirections(areaSum.normalized());
    }
    Vec3 best = x0;
    double bestScore = worstAt(x0, -1e300);
    const double start = bestScore;
    auto place = [&](Vec3& x) {
      if (kind == VertexKind::Inner) return true;
      x = smoother_.projectBack(v, x);
      return smoother_.fanAcceptable(v, x, x0);
    };
    compassSearch(best, bestScore, size, dirs, place, worstAt);
    if (!(bestScore > start + 1e-9)) return false;
    w_.points[v] = best;
    ++moves;
    return true;
  }

  WorkMesh& w_;
  Boundary& b_;
  bool inTrial_ = false;  // within insertAndRepair: no second trial, no change of boundary faces
  // The star fingerprints at which the searches of each vertex last failed.
  std::vector<std::uint64_t> failedMoves_, failedFanMoves_;
  const Smoother& smoother_;
  const Scorer& score_;
};

// ODT optimises the mesh as a whole: the very worst tets can stay as they were, as the ODT
// places of their vertices need not raise them. Max-min moves of the vertices of the worst tets
// (a thousandth of them, at least 16) end the smoothing; each raises the worst of its star.
std::size_t raiseWorstTets(WorkMesh& work, Boundary& boundary, const Smoother& smoother, const TetSmoothOptions& o,
                           const Progress& progress) {
  const Scorer score{o.targetMinAngle, o.targetMaxAngle};
  Improver mover(work, boundary, smoother, score);
  std::vector<std::pair<double, std::int32_t>> scores(work.tets.size());
  const Scorer::Bar targets = score.bar(1.0);
  for (int round = 0; round < 4; ++round) {
    progress.throwIfCancelled();
    // Only the tets below the targets are picked: the others need no exact score.
    tbb::parallel_for(std::size_t(0), work.tets.size(), [&](std::size_t t) {
      const bool below = work.alive[t] && score.tetBelow(work, work.tets[t], 1.0, targets);
      scores[t] = {below ? score.tet(work, work.tets[t]) : 1e300, std::int32_t(t)};
    });
    const std::size_t count = std::min(scores.size(), std::max<std::size_t>(16, scores.size() / 1000));
    std::partial_sort(scores.begin(), scores.begin() + std::ptrdiff_t(count), scores.end());
    std::vector<std::int32_t> vertices;
    for (std::size_t i = 0; i < count && scores[i].first < 1.0; ++i)
      for (std::int32_t v : work.tets[scores[i].second]) vertices.push_back(v);
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    std::size_t moved = 0;
    for (std::int32_t v : vertices) {
      const bool inner = boundary.kind[v] == VertexKind::Inner;
      if (inner ? !o.moveInner : !o.moveBoundary) continue;
      moved += mover.moveVertex(v);
    }
    if (moved == 0) break;
  }
  return mover.moves;
}

// Passes over the tets below the scorer's goal, each worked on in turn, until a pass changes
// nothing; with a smoother, ODT settles the vertices of what changed after each pass.
int improveTets(WorkMesh& work, Improver& improver, const Scorer& score, Smoother* smoother, int passes,
                const Progress& progress, double from, double to) {
  int pass = 0;
  const Scorer::Bar goal = score.bar(score.goal());
  // The tets below the goal at each pass; a tet that is as it was at the last scan (the same
  // corners, not moved, alive or not) keeps its answer.
  std::vector<char> bad, scannedAlive;
  std::vector<Tet> scannedTets;
  std::vector<Vec3> scannedPoints;
  for (; pass < passes; ++pass) {
    progress.throwIfCancelled();
    progress.report(from + (to - from) * pass / passes, "improving the worst tets");
    bad.resize(work.tets.size(), 0);
    tbb::parallel_for(std::size_t(0), work.tets.size(), [&](std::size_t t) {
      const Tet& k = work.tets[t];
      const bool unchanged = t < scannedTets.size() && scannedAlive[t] == work.alive[t] && scannedTets[t] == k &&
                             std::all_of(k.begin(), k.end(), [&](std::int32_t v) { return scannedPoints[v] == work.points[v]; });
      if (!unchanged) bad[t] = work.alive[t] && score.tetBelow(work, k, score.goal(), goal);
    });
    // Into kept storage (as large as the mesh's): fresh pages for each pass cost more than the copy.
    scannedTets.reserve(work.tets.capacity());
    scannedAlive.reserve(work.alive.capacity());
    scannedPoints.reserve(work.points.capacity());
    scannedTets = work.tets;
    scannedAlive = work.alive;
    scannedPoints = work.points;
    std::size_t changed = 0;
    std::vector<std::int32_t> touched;
    for (std::size_t t = 0; t < bad.size(); ++t) {
      if ((t & 4095) == 0) progress.throwIfCancelled();  // a pass over a big mesh takes seconds
      if (!bad[t] || !work.alive[t]) continue;
      const Tet before = work.tets[t];
      if (improver.work(std::int32_t(t))) {
        ++changed;
        touched.insert(touched.end(), before.begin(), before.end());
      }
    }
    if (changed == 0) return pass;
    if (!smoother) continue;
    // ODT settles the regions that changed (it never makes the worst angles worse).
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (std::int32_t v : touched) smoother->relax(v);
  }
  return pass;
}

void addQuality(Metrics& m, const std::string& prefix, const TetQuality& quality) {
  Metrics q;
  addTetMetrics(q, quality, true);
  m.merge(prefix, q);
}

}  // namespace

Vec3 odtInnerPosition(const std::vector<Vec3>& points, const std::vector<Tet>& star, std::int32_t vertex) {
  std::vector<std::array<std::int32_t, 3>> faces;
  for (const Tet& t : star) {
    std::array<std::int32_t, 3> f;
    int n = 0;
    for (auto v : t)
      if (v != vertex) f[n++] = v;
    faces.push_back(f);
  }
  Vec3 out = points[vertex];
  chenPosition(points[vertex], faces.size(), [&](std::size_t i, int k) -> const Vec3& { return points[faces[i][k]]; }, out);
  return out;
}

TetSmoothResult smoothTets(const TetMesh& input, const TetSmoothOptions& o, const Progress& progress) {
  TetSmoothResult result;
  if (input.tets.empty()) throw InputError("the mesh has no tetrahedra");
  util::PhaseTimer timer(result.metrics);
  const TetQuality q0 = analyzeTets(input);
  if (q0.inverted) throw InputError("the mesh has " + std::to_string(q0.inverted) + " inverted or flat tetrahedra; smoothing needs a valid mesh");
  if (q0.facesSharedByMoreThanTwo)
    throw InputError("the mesh is not conforming: " + std::to_string(q0.facesSharedByMoreThanTwo) + " faces belong to more than two tetrahedra");
  TetMesh start = input;
  // The input's analysis is that of the mesh before unless orienting turned its tets.
  addQuality(result.metrics, "before", orientPositively(start) ? analyzeTets(start) : q0);
  timer.lap("check");

  Boundary boundary = findBoundary(start, o.featureAngle);
  boundary.facesListed = start.faces.size() == boundary.faces.size() && start.faceMarkers.size() == start.faces.size();
  WorkMesh work(start);
  Smoother smoother(work, boundary, o, o.maxBoundaryDeviation * start.bounds().diagonal());
  std::size_t relocations = 0, moved = 0;
  const auto classes = colourClasses(work, boundary);
  SweepStars stars = sweepStars(work);
  timer.lap("setup");
  const auto clock = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  // A vertex whose move was refused gets the same answer again until it or a neighbour moves,
  // so each sweep tries only the vertices whose star changed in the one before.
  std::vector<char> active(work.points.size(), 1), activeNext(work.points.size(), 0);
  std::size_t skipped = 0;
  for (int it = 0; it < o.iterations; ++it) {
    progress.throwIfCancelled();
    progress.report(0.8 * it / std::max(1, o.iterations), "ODT sweeps");
    std::size_t now = 0;
    for (const auto& cls : classes) {
      std::vector<char> did(cls.size(), 0);
      tbb::parallel_for(std::size_t(0), cls.size(), [&](std::size_t k) {
        if (active[cls[k]]) did[k] = smoother.relax(cls[k], stars);
      });
      for (std::size_t k = 0; k < cls.size(); ++k) {
        const std::int32_t v = cls[k];
        if (!active[v]) {
          ++skipped;
          continue;
        }
        ++relocations;
        if (!did[k]) continue;
        ++now;
        activeNext[v] = 1;
        for (const auto& f : stars.star(v))
          for (std::int32_t u : f) activeNext[u] = 1;
      }
    }
    moved += now;
    if (now == 0) break;
    active.swap(activeNext);
    std::fill(activeNext.begin(), activeNext.end(), 0);
  }
  result.metrics.set("odt.relocations_skipped", skipped);
  const double sweepSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();
  result.metrics.set("odt.relocations_tried", relocations);
  result.metrics.set("odt.moves", moved);
  result.metrics.set("odt.relocations_per_second", double(relocations) / std::max(1e-9, sweepSeconds));
  // Per core: the sweeps' processor time over all threads (other programs' load does not count).
  const double cpuSeconds = double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  result.metrics.set("odt.relocations_per_cpu_second", double(relocations) / std::max(1e-9, cpuSeconds));
  timer.lap("sweeps");
  if (o.iterations > 0) result.metrics.set("odt.worst_vertex_moves", raiseWorstTets(work, boundary, smoother, o, progress));
  timer.lap("worst_tets");

  if (o.improve) {
    // Aim a little beyond the targets, so that the last improvements clear them with a margin.
    const Scorer targets{o.targetMinAngle * 1.06, 180.0 - (180.0 - o.targetMaxAngle) * 1.06};
    Improver first(work, boundary, smoother, targets);
    first.insertVertices = o.insertVertices;
    if (o.moveBoundary)
      for (int pass = 0; pass < 4; ++pass) {
        progress.throwIfCancelled();
        std::size_t moved = 0;
        for (std::size_t v = 0; v < work.points.size(); ++v) {
          if ((v & 4095) == 0) progress.throwIfCancelled();
          moved += first.improveBoundaryTriangles(std::int32_t(v));
        }
        if (moved == 0) break;
      }
    result.metrics.set("improve.passes", improveTets(work, first, targets, &smoother, o.improvePasses, progress, 0.8, 0.9));
    // Then the bulk, with the targets met kept: no ODT in between (it would give the bulk's
    // gains back, as it only guards the worst angles).
    Scorer bulk = targets;
    bulk.bulkMin = o.bulkMinAngle;
    Improver second(work, boundary, smoother, bulk);
    second.insertVertices = o.insertVertices;
    timer.lap("improve");
    if (o.bulkMinAngle > 0)
      result.metrics.set("improve.bulk_passes", improveTets(work, second, bulk, nullptr, o.improvePasses, progress, 0.9, 0.95));
    timer.lap("bulk");
    result.metrics.set("improve.flips23", first.flips + second.flips);
    result.metrics.set("improve.edge_removals", first.removals + second.removals);
    result.metrics.set("improve.vertex_moves", first.moves + second.moves);
    result.metrics.set("improve.boundary_flips", first.boundaryFlips + second.boundaryFlips);
    result.metrics.set("improve.caps_removed", first.capsRemoved + second.capsRemoved);
    result.metrics.set("improve.vertices_inserted", first.verticesInserted + second.verticesInserted);
    result.metrics.set("improve.boundary_triangle_moves", first.triangleMoves + second.triangleMoves);
    result.metrics.set("improve.bulk_changes", second.flips + second.removals + second.moves + second.boundaryFlips);
  }
  result.mesh = work.toMesh(start, boundary);
  addQuality(result.metrics, "after", analyzeTets(result.mesh));
  double v0 = 0, v1 = 0;
  for (std::size_t t = 0; t < start.tets.size(); ++t) v0 += start.signedVolume(t);
  for (std::size_t t = 0; t < result.mesh.tets.size(); ++t) v1 += result.mesh.signedVolume(t);
  result.metrics.set("volume_change", (v1 - v0) / v0);
  if (!boundary.faces.empty()) {
    TriangleArrays before, after;
    before.points = start.points;
    after.points = result.mesh.points;
    before.triangles.assign(boundary.faces.begin(), boundary.faces.end());
    after.triangles = before.triangles;
    const double diag = start.bounds().diagonal();
    result.metrics.set("boundary_hausdorff_relative", surfaceDistance(after, before, 20000, 5).hausdorff / diag);
  }
  timer.lap("measure");
  return result;
}

}  // namespace bimesh
