#include "edit/Soup.h"

#include "util/UnionFind.h"

#include <algorithm>

namespace bimesh::soup {

EdgeTable edgeTable(const std::vector<Triangle>& T) {
  struct Use {
    std::uint64_t key;
    EdgeSide side;
  };
  std::vector<Use> uses;
  uses.reserve(3 * T.size());
  for (std::uint32_t f = 0; f < T.size(); ++f)
    for (std::uint8_t k = 0; k < 3; ++k) {
      const std::uint32_t a = std::uint32_t(T[f][k]), b = std::uint32_t(T[f][(k + 1) % 3]);
      uses.push_back({a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a), {f, k}});
    }
  std::stable_sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) { return x.key < y.key; });
  EdgeTable table;
  table.sides.reserve(uses.size());
  for (std::size_t i = 0; i < uses.size(); ++i) {
    if (i == 0 || uses[i].key != uses[i - 1].key) table.begin.push_back(std::uint32_t(i));
    table.sides.push_back(uses[i].side);
  }
  table.begin.push_back(std::uint32_t(uses.size()));
  return table;
}

Joins manifoldJoins(const std::vector<Triangle>& T, const EdgeTable& edges) {
  Joins joins;
  for (std::size_t e = 0; e < edges.edgeCount(); ++e)
    if (edges.uses(e) == 2) joins.emplace_back(edges.sides[edges.begin[e]], edges.sides[edges.begin[e] + 1]);
  return joins;
}

std::vector<std::int32_t> partsThrough(std::size_t faces, const Joins& joins, std::int32_t& count) {
  util::UnionFind sets(faces);
  for (const auto& [a, b] : joins) sets.unite(a.face, b.face);
  std::vector<std::int32_t> label(faces, -1), labelOfRoot(faces, -1);
  count = 0;
  for (std::uint32_t f = 0; f < faces; ++f) {
    std::int32_t& l = labelOfRoot[sets.find(f)];
    if (l < 0) l = count++;
    label[f] = l;
  }
  return label;
}

std::vector<char> orientParts(TriangleArrays& arrays, const Joins& joins, bool byVolume) {
  std::vector<Triangle>& T = arrays.triangles;
  const std::size_t n = T.size();
  std::vector<std::uint32_t> offsets(n + 1, 0);
  for (const auto& [a, b] : joins) {
    ++offsets[a.face + 1];
    ++offsets[b.face + 1];
  }
  for (std::size_t i = 1; i <= n; ++i) offsets[i] += offsets[i - 1];
  // Neighbour across a join, with whether both faces run the edge the same way (one must turn).
  std::vector<std::pair<std::uint32_t, char>> adj(offsets[n]);
  {
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (const auto& [a, b] : joins) {
      const char same = from(T, a) == from(T, b);
      adj[fill[a.face]++] = {b.face, same};
      adj[fill[b.face]++] = {a.face, same};
    }
  }
  std::vector<char> flip(n, 0), seen(n, 0);
  std::vector<std::uint32_t> order;
  order.reserve(n);
  for (std::uint32_t seed = 0; seed < n; ++seed) {
    if (seen[seed]) continue;
    const std::size_t first = order.size();
    seen[seed] = 1;
    order.push_back(seed);
    for (std::size_t q = first; q < order.size(); ++q) {
      const std::uint32_t f = order[q];
      for (std::uint32_t k = offsets[f]; k < offsets[f + 1]; ++k) {
        const auto [g, same] = adj[k];
        if (seen[g]) continue;
        seen[g] = 1;
        flip[g] = char(flip[f] ^ same);
        order.push_back(g);
      }
    }
    double balance = 0;  // signed volume (about a point of the part, for accuracy), or faces kept minus reversed
    const Vec3 o = arrays.points[T[seed][0]];
    for (std::size_t q = first; q < order.size(); ++q) {
      const Triangle& t = T[order[q]];
      const Vec3 a = arrays.points[t[0]] - o, b = arrays.points[t[1]] - o, c = arrays.points[t[2]] - o;
      const double v = byVolume ? a.dot(b.cross(c)) : 1.0;
      balance += flip[order[q]] ? -v : v;
    }
    if (balance < 0)
      for (std::size_t q = first; q < order.size(); ++q) flip[order[q]] ^= 1;
  }
  for (std::size_t f = 0; f < n; ++f)
    if (flip[f]) std::swap(T[f][1], T[f][2]);
  return flip;
}

std::size_t splitFans(TriangleArrays& arrays, const Joins& joins, std::vector<std::int32_t>* origin) {
  std::vector<Triangle>& T = arrays.triangles;
  util::UnionFind corners(3 * T.size());
  auto corner = [](std::uint32_t f, int k) { return std::uint32_t(3 * f + std::uint32_t(k % 3)); };
  for (const auto& [a, b] : joins) {
    // a runs p -> q; b runs q -> p (consistent) or p -> q.
    const bool opposite = from(T, a) == to(T, b);
    corners.unite(corner(a.face, a.k), corner(b.face, opposite ? b.k + 1 : b.k));
    corners.unite(corner(a.face, a.k + 1), corner(b.face, opposite ? b.k : b.k + 1));
  }
  std::vector<std::int64_t> fanOf(arrays.points.size(), -1);  // the fan that keeps each vertex
  std::vector<std::int32_t> copyOfFan(3 * T.size(), -1);       // by root corner, for the other fans
  std::size_t added = 0;
  for (std::uint32_t f = 0; f < T.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::int32_t v = T[f][k];
      const std::uint32_t root = corners.find(corner(f, k));
      if (fanOf[v] < 0) fanOf[v] = root;
      if (fanOf[v] == std::int64_t(root)) continue;
      if (copyOfFan[root] < 0) {
        copyOfFan[root] = std::int32_t(arrays.points.size());
        const Vec3 p = arrays.points[v];
        arrays.points.push_back(p);
        if (origin) origin->push_back(v);
        ++added;
      }
      T[f][k] = copyOfFan[root];
    }
  return added;
}

std::size_t dropUnusedPoints(TriangleArrays& arrays) {
  std::vector<std::int32_t> index(arrays.points.size(), -1);
  for (const Triangle& t : arrays.triangles)
    for (std::int32_t v : t) index[v] = 0;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < arrays.points.size(); ++i) {
    if (index[i] < 0) continue;
    index[i] = std::int32_t(kept);
    arrays.points[kept++] = arrays.points[i];
  }
  const std::size_t dropped = arrays.points.size() - kept;
  arrays.points.resize(kept);
  for (Triangle& t : arrays.triangles)
    for (std::int32_t& v : t) v = index[v];
  return dropped;
}

}  // namespace bimesh::soup
