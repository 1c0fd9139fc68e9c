#include <bimesh/edit/Measure.h>
#include <bimesh/quality/Quality.h>

#include "edit/Soup.h"
#include "util/UnionFind.h"

#include <algorithm>
#include <numeric>

namespace bimesh {

void measureSurface(const SurfaceMesh& mesh, Metrics& metrics, std::size_t listParts) {
  const TriangleArrays a = toArrays(mesh, true);
  addSurfaceMetrics(metrics, analyzeSurface(a.points, a.triangles), true);

  BoundingBox box;
  for (const Triangle& t : a.triangles)
    for (std::int32_t v : t) box.extend(a.points[v]);
  auto vec = [](const Vec3& v) { return std::vector<double>{v.x(), v.y(), v.z()}; };
  if (!box.empty()) {
    metrics.set("bounds.min", vec(box.min));
    metrics.set("bounds.max", vec(box.max));
  }
  metrics.set("bounds.size", vec(box.size()));
  metrics.set("bounds.diagonal", box.diagonal());

  // Border loops: edges of one face, joined where they share a vertex. A loop's size is its
  // edges: one that passes a pinch vertex twice has one vertex fewer than edges there.
  const soup::EdgeTable edges = soup::edgeTable(a.triangles);
  util::UnionFind loops(a.points.size());
  std::vector<char> onBorder(a.points.size(), 0);
  std::vector<std::pair<std::int32_t, std::int32_t>> border;
  double borderLength = 0;
  for (std::size_t e = 0; e < edges.edgeCount(); ++e) {
    if (edges.uses(e) != 1) continue;
    const soup::EdgeSide s = edges.sides[edges.begin[e]];
    const std::int32_t p = soup::from(a.triangles, s), q = soup::to(a.triangles, s);
    loops.unite(std::uint32_t(p), std::uint32_t(q));
    onBorder[p] = onBorder[q] = 1;
    border.emplace_back(p, q);
    borderLength += (a.points[p] - a.points[q]).norm();
  }
  const std::size_t borderEdges = border.size();
  std::vector<std::size_t> loopEdges(a.points.size(), 0);
  for (const auto& [p, q] : border) ++loopEdges[loops.find(std::uint32_t(p))];
  std::size_t loopCount = 0, largest = 0;
  for (std::size_t v = 0; v < a.points.size(); ++v)
    if (onBorder[v] && loops.find(std::uint32_t(v)) == v) {
      ++loopCount;
      largest = std::max(largest, loopEdges[v]);
    }
  metrics.set("border.loops", loopCount);
  metrics.set("border.edges", borderEdges);
  metrics.set("border.length", borderLength);
  metrics.set("border.largest_loop_edges", largest);

  // Parts connected through vertices, largest first.
  util::UnionFind sets(a.points.size());
  for (const Triangle& t : a.triangles) {
    sets.unite(std::uint32_t(t[0]), std::uint32_t(t[1]));
    sets.unite(std::uint32_t(t[0]), std::uint32_t(t[2]));
  }
  std::vector<std::int32_t> label(a.points.size(), -1);
  std::vector<TriangleArrays> parts;
  std::vector<std::int32_t> local(a.points.size(), -1);
  for (const Triangle& t : a.triangles) {
    std::int32_t& l = label[sets.find(std::uint32_t(t[0]))];
    if (l < 0) {
      l = std::int32_t(parts.size());
      parts.emplace_back();
    }
    TriangleArrays& part = parts[l];
    Triangle u;
    for (int k = 0; k < 3; ++k) {
      if (local[t[k]] < 0) {
        local[t[k]] = std::int32_t(part.points.size());
        part.points.push_back(a.points[t[k]]);
      }
      u[k] = local[t[k]];
    }
    part.triangles.push_back(u);
  }
  std::vector<std::size_t> order(parts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return parts[x].triangles.size() > parts[y].triangles.size(); });
  metrics.set("parts.count", parts.size());
  const std::size_t listed = std::min(listParts, parts.size());
  metrics.set("parts.listed", listed);
  for (std::size_t i = 0; i < listed; ++i) {
    const SurfaceQuality q = analyzeSurface(parts[order[i]].points, parts[order[i]].triangles);
    const std::string key = "parts." + std::to_string(i) + ".";
    metrics.set(key + "faces", q.triangles);
    metrics.set(key + "area", q.area);
    metrics.set(key + "volume", q.volume);
    metrics.set(key + "closed", q.closed && q.manifold);
    if (q.genus) metrics.set(key + "genus", *q.genus);
  }
}

}  // namespace bimesh
