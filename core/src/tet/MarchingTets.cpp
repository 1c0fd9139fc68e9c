#include <bimesh/quality/Quality.h>
#include <bimesh/tet/MarchingTets.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace bimesh {
namespace {

constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

std::uint64_t edgeKey(std::int32_t a, std::int32_t b) {
  return a < b ? (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b) : (std::uint64_t(std::uint32_t(b)) << 32) | std::uint32_t(a);
}

int sign(double v) { return v > 0 ? 1 : v < 0 ? -1 : 0; }

// Ids of output points while cutting: lattice node i is i, cut point k is nodeCount + k, the
// centroid added to one polyhedron is a "local" id resolved when the chunks are joined.
struct Ids {
  std::int32_t nodes;
  std::int32_t cut(std::int32_t k) const { return nodes + k; }
};
constexpr std::int32_t kLocalBase = std::numeric_limits<std::int32_t>::min() / 2;

// One face of a polyhedron: a triangle, or a quadrilateral with a chosen diagonal (0: v0-v2,
// 1: v1-v3) or a free one (the cut surface, chosen with the decomposition).
struct Face {
  std::array<std::int32_t, 4> v{};
  int size = 3;
  int diagonal = -1;  // -1: free (quads only)
  void triangles(int diag, std::vector<std::array<std::int32_t, 3>>& out) const {
    if (size == 3) {
      out.push_back({v[0], v[1], v[2]});
    } else if (diag == 0) {
      out.push_back({v[0], v[1], v[2]});
      out.push_back({v[0], v[2], v[3]});
    } else {
      out.push_back({v[1], v[2], v[3]});
      out.push_back({v[1], v[3], v[0]});
    }
  }
  bool has(std::int32_t x) const {
    for (int i = 0; i < size; ++i)
      if (v[i] == x) return true;
    return false;
  }
  bool diagonalThrough(int diag, std::int32_t x) const {
    return diag == 0 ? (v[0] == x || v[2] == x) : (v[1] == x || v[3] == x);
  }
};

struct Piece {
  std::vector<std::int32_t> vertices;
  std::vector<Face> faces;
};

class TetCutter {
public:
  TetCutter(const std::vector<Vec3>& points, const std::vector<double>& values, const std::vector<std::uint64_t>& cutKeys,
            const std::vector<Vec3>& cutPoints)
      : P_(points), f_(values), cutKeys_(cutKeys), cutPoints_(cutPoints), ids_{std::int32_t(points.size())} {}

  struct Output {
    std::vector<Tet> tets;
    std::vector<std::int32_t> regions;
    std::vector<Vec3> local;  // centroids added here
    std::size_t cut = 0, steiner = 0;
  };

  void cut(const Tet& t, const CutOptions& o, Output& out) const {
    int s[4], pos = 0, neg = 0;
    for (int i = 0; i < 4; ++i) {
      s[i] = sign(f_[t[i]]);
      pos += s[i] > 0;
      neg += s[i] < 0;
    }
    if (neg == 0) {
      // Nothing on the negative side: the positive side's. That includes the rare tet with all
      // four nodes snapped onto the surface (pos == 0): it must go to one side, or the two
      // sides of a two-sided mesh would leave a tet-shaped void between them.
      push(t, o.positiveRegion, out);
      return;
    }
    if (pos == 0) {
      if (o.keepNegative) push(t, o.negativeRegion, out);
      return;
    }
    ++out.cut;
    // The cut surface: cut points and zero vertices (they lie on one plane inside the tet).
    std::vector<std::int32_t> surface;
    for (int i = 0; i < 4; ++i)
      if (s[i] == 0) surface.push_back(t[i]);
    for (const auto& e : kEdges)
      if (s[e[0]] * s[e[1]] < 0) surface.push_back(cutId(t[e[0]], t[e[1]]));
    Face cutFace = surfaceFace(t, surface);
    Piece plus = piece(t, s, +1, cutFace), minus;
    if (!o.keepNegative) {
      decompose(plus, cutFace.size == 4 ? -1 : 0, o.positiveRegion, out);
      return;
    }
    minus = piece(t, s, -1, cutFace);
    // The cut surface is shared: both sides must split it along the same diagonal.
    int bestDiag = 0;
    double best = -1;
    for (int diag = 0; diag < (cutFace.size == 4 ? 2 : 1); ++diag) {
      const double q = std::min(bestQuality(plus, diag), bestQuality(minus, diag));
      if (q > best) {
        best = q;
        bestDiag = diag;
      }
    }
    decompose(plus, bestDiag, o.positiveRegion, out);
    decompose(minus, bestDiag, o.negativeRegion, out);
  }

private:
  Vec3 point(std::int32_t id, const std::vector<Vec3>& local) const {
    if (id >= ids_.nodes) return cutPoints_[id - ids_.nodes];
    if (id >= 0) return P_[id];
    return local[id - kLocalBase];
  }
  Vec3 point(std::int32_t id) const { return id >= ids_.nodes ? cutPoints_[id - ids_.nodes] : P_[id]; }

  std::int32_t cutId(std::int32_t a, std::int32_t b) const {
    const auto it = std::lower_bound(cutKeys_.begin(), cutKeys_.end(), edgeKey(a, b));
    return ids_.cut(std::int32_t(it - cutKeys_.begin()));
  }

  void push(const Tet& t, std::int32_t region, Output& out) const {
    out.tets.push_back(t);
    out.regions.push_back(region);
  }

  // The polygon of the cut surface in the tet, ordered around its plane.
  Face surfaceFace(const Tet& t, const std::vector<std::int32_t>& pts) const {
    Face face;
    face.size = int(pts.size());
    if (pts.size() < 3) {
      face.size = 0;
      return face;
    }
    // All surface points on one tet face (three zero vertices): that face is the surface.
    if (pts.size() == 3) {
      for (const auto& f : kFaces) {
        int on = 0;
        for (int k = 0; k < 3; ++k) on += std::find(pts.begin(), pts.end(), t[f[k]]) != pts.end();
        if (on == 3) {
          face.size = 0;
          return face;
        }
      }
    }
    Vec3 centre = Vec3::Zero();
    for (std::int32_t p : pts) centre += point(p);
    centre /= double(pts.size());
    // The plane normal: the gradient direction of the linear field in the tet.
    const Vec3 a = point(t[0]);
    Eigen::Matrix3d m;
    Vec3 rhs;
    for (int k = 0; k < 3; ++k) {
      m.row(k) = (point(t[k + 1]) - a).transpose();
      rhs[k] = f_[t[k + 1]] - f_[t[0]];
    }
    Vec3 normal = m.colPivHouseholderQr().solve(rhs);
    if (!normal.allFinite() || normal.norm() == 0) normal = Vec3::UnitZ();
    normal.normalize();
    const Vec3 u = normal.unitOrthogonal(), w = normal.cross(u);
    std::vector<std::pair<double, std::int32_t>> byAngle;
    for (std::int32_t p : pts) {
      const Vec3 d = point(p) - centre;
      byAngle.emplace_back(std::atan2(d.dot(w), d.dot(u)), p);
    }
    std::sort(byAngle.begin(), byAngle.end());
    for (std::size_t i = 0; i < byAngle.size(); ++i) face.v[i] = byAngle[i].second;
    face.diagonal = -1;
    return face;
  }

  // The polyhedron on one side (+1 or -1) of the surface: the clipped tet faces and the surface.
  Piece piece(const Tet& t, const int* s, int side, const Face& cutFace) const {
    Piece p;
    for (int i = 0; i < 4; ++i)
      if (s[i] * side >= 0) p.vertices.push_back(t[i]);
    for (const auto& e : kEdges)
      if (s[e[0]] * s[e[1]] < 0) p.vertices.push_back(cutId(t[e[0]], t[e[1]]));
    for (const auto& f : kFaces) {
      Face face;
      std::array<std::int32_t, 6> poly{};
      int n = 0;
      int opposite = -1, same[2] = {-1, -1}, sameCount = 0;
      for (int k = 0; k < 3; ++k) {
        const int a = f[k], b = f[(k + 1) % 3];
        if (s[a] * side >= 0) poly[n++] = t[a];
        if (s[a] * s[b] < 0) poly[n++] = cutId(t[a], t[b]);
        if (s[a] * side < 0) opposite = a;
        if (s[a] * side > 0 && sameCount < 2) same[sameCount++] = a;
      }
      if (n < 3) continue;
      face.size = n;
      for (int k = 0; k < n; ++k) face.v[k] = poly[k];
      if (n == 4) {
        // The lambda rule. Face (a, b, c) with a across the surface, cut points p1 on ab and p2
        // on ac: lambda = |p - a| / |edge|. lambda1 < lambda2: split along p2-b, else p1-c.
        const int a = opposite, b = same[0], c = same[1];
        const double lb = f_[t[a]] / (f_[t[a]] - f_[t[b]]), lc = f_[t[a]] / (f_[t[a]] - f_[t[c]]);
        const std::int32_t p1 = cutId(t[a], t[b]), p2 = cutId(t[a], t[c]);
        const bool alongP2B = lb < lc || (lb == lc && t[b] < t[c]);
        const std::int32_t x = alongP2B ? p2 : p1, y = alongP2B ? t[b] : t[c];
        // Which of the two quad diagonals (v0-v2 or v1-v3) joins x and y.
        face.diagonal = ((face.v[0] == x && face.v[2] == y) || (face.v[0] == y && face.v[2] == x)) ? 0 : 1;
      }
      p.faces.push_back(face);
    }
    if (cutFace.size >= 3) p.faces.push_back(cutFace);
    return p;
  }

  // Tets of a cone from `apex` over the faces not touching it; empty if some face touching it is
  // a quadrilateral not split through it.
  bool cone(const Piece& p, std::int32_t apex, int freeDiag, std::vector<std::array<std::int32_t, 4>>& out) const {
    out.clear();
    std::vector<std::array<std::int32_t, 3>> tris;
    for (const Face& f : p.faces) {
      const int diag = f.diagonal >= 0 ? f.diagonal : freeDiag;
      if (f.has(apex)) {
        if (f.size == 4 && !f.diagonalThrough(diag, apex)) return false;
        continue;
      }
      tris.clear();
      f.triangles(diag, tris);
      for (const auto& tri : tris) out.push_back({apex, tri[0], tri[1], tri[2]});
    }
    return true;
  }

  double quality(const std::vector<std::array<std::int32_t, 4>>& tets, const std::vector<Vec3>& local) const {
    double worst = 180;
    for (const auto& t : tets) {
      const Vec3 a = point(t[0], local), b = point(t[1], local), c = point(t[2], local), d = point(t[3], local);
      const double vol = std::abs((b - a).cross(c - a).dot(d - a));
      const double len = std::max({(b - a).norm(), (c - a).norm(), (d - a).norm(), (c - b).norm(), (d - b).norm(), (d - c).norm()});
      if (vol <= 1e-12 * len * len * len) return -1;  // flat
      worst = std::min(worst, minDihedralAngle(a, b, c, d));
    }
    return worst;
  }

  // The best cone decomposition for a given split of the cut surface; -1 when none exists.
  double bestQuality(const Piece& p, int freeDiag) const {
    std::vector<std::array<std::int32_t, 4>> tets;
    static const std::vector<Vec3> none;
    double best = -1;
    for (std::int32_t apex : p.vertices)
      if (cone(p, apex, freeDiag, tets)) best = std::max(best, quality(tets, none));
    return best < 0 ? 0.0 : best;  // a centroid cone still works
  }

  void decompose(const Piece& p, int freeDiag, std::int32_t region, Output& out) const {
    std::vector<std::array<std::int32_t, 4>> tets, bestTets;
    static const std::vector<Vec3> none;
    double best = -1;
    for (int diag = freeDiag < 0 ? 0 : freeDiag; diag <= (freeDiag < 0 ? 1 : freeDiag); ++diag)
      for (std::int32_t apex : p.vertices) {
        if (!cone(p, apex, diag, tets)) continue;
        const double q = quality(tets, none);
        if (q > best) {
          best = q;
          bestTets = tets;
        }
      }
    if (best < 0) {
      // No vertex sees every face it does not touch: a cone from the centroid.
      Vec3 c = Vec3::Zero();
      for (std::int32_t v : p.vertices) c += point(v);
      c /= double(p.vertices.size());
      const std::int32_t id = kLocalBase + std::int32_t(out.local.size());
      out.local.push_back(c);
      ++out.steiner;
      bestTets.clear();
      std::vector<std::array<std::int32_t, 3>> tris;
      for (const Face& f : p.faces) {
        tris.clear();
        f.triangles(f.diagonal >= 0 ? f.diagonal : std::max(freeDiag, 0), tris);
        for (const auto& tri : tris) bestTets.push_back({id, tri[0], tri[1], tri[2]});
      }
    }
    for (const auto& t : bestTets) {
      Tet k{t[0], t[1], t[2], t[3]};
      const Vec3 a = point(k[0], out.local);
      if ((point(k[1], out.local) - a).cross(point(k[2], out.local) - a).dot(point(k[3], out.local) - a) < 0)
        std::swap(k[2], k[3]);
      push(k, region, out);
    }
  }

  const std::vector<Vec3>& P_;
  const std::vector<double>& f_;
  const std::vector<std::uint64_t>& cutKeys_;
  const std::vector<Vec3>& cutPoints_;
  Ids ids_;
};

}  // namespace

TetMesh cutTets(const std::vector<Vec3>& points, const std::vector<Tet>& tets, std::vector<double>& values,
                const CutOptions& options, CutReport* report, const Progress* progress) {
  const std::size_t nt = tets.size();
  const std::int32_t nn = std::int32_t(points.size());
  CutReport local;
  CutReport& rep = report ? *report : local;
  rep = {};

  // 1. Snapping: a node with a cut point within delta of it goes to zero (decided from the
  //    values before any snap, so the order does not matter).
  std::vector<char> snap(nn, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nt, 4096), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Tet& t = tets[i];
      for (const auto& e : kEdges) {
        const double fa = values[t[e[0]]], fb = values[t[e[1]]];
        if (!(fa * fb < 0)) continue;
        const double s = fa / (fa - fb);  // from a
        if (s < options.delta) std::atomic_ref<char>(snap[t[e[0]]]).store(1, std::memory_order_relaxed);
        if (1 - s < options.delta) std::atomic_ref<char>(snap[t[e[1]]]).store(1, std::memory_order_relaxed);
      }
    }
  });
  for (std::int32_t i = 0; i < nn; ++i)
    if (snap[i]) {
      values[i] = 0.0;
      ++rep.snapped;
    }
  if (progress) progress->throwIfCancelled();

  // 2. Cut points, one per edge with a sign change, in a stable order.
  std::vector<std::uint64_t> cutKeys;
  {
    const std::size_t chunk = 65536, chunks = (nt + chunk - 1) / chunk;
    std::vector<std::vector<std::uint64_t>> perChunk(chunks);
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
      for (std::size_t i = c * chunk; i < std::min(nt, (c + 1) * chunk); ++i) {
        const Tet& t = tets[i];
        for (const auto& e : kEdges)
          if (values[t[e[0]]] * values[t[e[1]]] < 0) perChunk[c].push_back(edgeKey(t[e[0]], t[e[1]]));
      }
    });
    for (const auto& v : perChunk) cutKeys.insert(cutKeys.end(), v.begin(), v.end());
    std::sort(cutKeys.begin(), cutKeys.end());
    cutKeys.erase(std::unique(cutKeys.begin(), cutKeys.end()), cutKeys.end());
  }
  std::vector<Vec3> cutPoints(cutKeys.size());
  tbb::parallel_for(std::size_t(0), cutKeys.size(), [&](std::size_t k) {
    std::int32_t a = std::int32_t(cutKeys[k] >> 32), b = std::int32_t(cutKeys[k] & 0xffffffffu);
    if (values[a] < 0) std::swap(a, b);  // from the positive end: the same bits in every tet
    const double s = values[a] / (values[a] - values[b]);
    cutPoints[k] = points[a] + s * (points[b] - points[a]);
  });
  if (progress) {
    progress->throwIfCancelled();
    progress->report(0.3, "cutting the lattice");
  }

  // 3. Tet by tet, in chunks joined in order.
  const TetCutter cutter(points, values, cutKeys, cutPoints);
  const std::size_t chunk = 16384, chunks = (nt + chunk - 1) / chunk;
  std::vector<TetCutter::Output> outputs(chunks);
  std::atomic<bool> cancelled{false};
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    if (progress && progress->cancelled()) {
      cancelled = true;
      return;
    }
    for (std::size_t i = c * chunk; i < std::min(nt, (c + 1) * chunk); ++i) cutter.cut(tets[i], options, outputs[c]);
  });
  if (cancelled && progress) progress->throwIfCancelled();

  // 4. Join, and keep only the points used.
  std::vector<std::int32_t> remap(std::size_t(nn) + cutPoints.size(), -1);
  TetMesh mesh;
  std::size_t steinerBase = 0;
  for (const auto& out : outputs) steinerBase += out.local.size();
  std::vector<std::int32_t> steinerRemap(steinerBase, -1);
  std::size_t steinerOffset = 0;
  auto resolve = [&](std::int32_t id, std::size_t offset, const std::vector<Vec3>& localPts) -> std::int32_t {
    if (id >= 0) {
      std::int32_t& r = remap[id];
      if (r < 0) {
        r = std::int32_t(mesh.points.size());
        mesh.points.push_back(id >= nn ? cutPoints[id - nn] : points[id]);
        rep.surfaceVertex.push_back(id >= nn || values[id] == 0.0);
        rep.inputPoint.push_back(id < nn ? id : -1);
      }
      return r;
    }
    std::int32_t& r = steinerRemap[offset + std::size_t(id - kLocalBase)];
    if (r < 0) {
      r = std::int32_t(mesh.points.size());
      mesh.points.push_back(localPts[id - kLocalBase]);
      rep.surfaceVertex.push_back(0);
      rep.inputPoint.push_back(-1);
    }
    return r;
  };
  std::size_t total = 0;
  for (const auto& out : outputs) total += out.tets.size();
  mesh.tets.reserve(total);
  mesh.regions.reserve(total);
  for (const auto& out : outputs) {
    for (std::size_t k = 0; k < out.tets.size(); ++k) {
      Tet t;
      for (int j = 0; j < 4; ++j) t[j] = resolve(out.tets[k][j], steinerOffset, out.local);
      mesh.tets.push_back(t);
      mesh.regions.push_back(out.regions[k]);
    }
    steinerOffset += out.local.size();
    rep.cutTets += out.cut;
    rep.steinerPoints += out.steiner;
  }
  return mesh;
}

}  // namespace bimesh
