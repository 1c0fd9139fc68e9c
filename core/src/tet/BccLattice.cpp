#include <bimesh/quality/Quality.h>
#include <bimesh/tet/BccLattice.h>

#include "geometry/HugePages.h"
#include "util/KeyIndex.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace bimesh {
namespace {

// Integer lattice positions: the root cube is 2^(depth+1) units wide, so that corners, centres,
// edge midpoints and face centres of every leaf are whole numbers.
struct IPoint {
  std::int64_t c[3];
};

std::uint64_t pack(const IPoint& p) {
  return (std::uint64_t(p.c[0]) << 42) | (std::uint64_t(p.c[1]) << 21) | std::uint64_t(p.c[2]);
}

IPoint mid(const IPoint& a, const IPoint& b) {
  return {{(a.c[0] + b.c[0]) / 2, (a.c[1] + b.c[1]) / 2, (a.c[2] + b.c[2]) / 2}};
}

struct Cell {
  IPoint corner;  // lowest corner
  std::int64_t size;
  IPoint centre() const { return {{corner.c[0] + size / 2, corner.c[1] + size / 2, corner.c[2] + size / 2}}; }
  IPoint at(int i, int j, int k) const {
    return {{corner.c[0] + i * size, corner.c[1] + j * size, corner.c[2] + k * size}};
  }
};

Cell cellOf(const Octant& o, int depth) {
  const std::int64_t s = std::int64_t(1) << (depth + 1 - o.level);
  return {{{std::int64_t(o.x) * s, std::int64_t(o.y) * s, std::int64_t(o.z) * s}}, s};
}

// The corners of face (axis, side) of a cell, in cyclic order.
std::array<IPoint, 4> faceCorners(const Cell& c, int axis, int side) {
  const int b = (axis + 1) % 3, d = (axis + 2) % 3;
  std::array<IPoint, 4> q;
  const int offs[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i) {
    int idx[3];
    idx[axis] = side;
    idx[b] = offs[i][0];
    idx[d] = offs[i][1];
    q[i] = c.at(idx[0], idx[1], idx[2]);
  }
  return q;
}

}  // namespace

BccLattice buildBccLattice(const Octree& octree, bool boundaryFaces, const Progress* progress) {
  BccLattice lattice;
  const int depth = octree.depth();
  const std::int64_t R = std::int64_t(1) << (depth + 1);
  const double unit = octree.size() / double(R);
  lattice.finestCell = octree.cellSize(depth);
  const auto& leaves = octree.leaves();

  // Nodes: corners and centres of the leaves (and face centres on the root boundary), numbered
  // in leaf order.
  util::KeyIndex corners(leaves.size() * 4);
  for (const Octant& o : leaves) {
    const Cell c = cellOf(o, depth);
    for (int k = 0; k < 8; ++k) corners.insert(pack(c.at(k & 1, (k >> 1) & 1, (k >> 2) & 1)));
  }
  util::KeyIndex nodes(leaves.size() * 5);
  std::vector<IPoint> positions;
  auto addNode = [&](const IPoint& p) {
    const std::int32_t id = nodes.insert(pack(p));
    if (std::size_t(id) == positions.size()) positions.push_back(p);
    return id;
  };
  for (const Octant& o : leaves) {
    const Cell c = cellOf(o, depth);
    for (int k = 0; k < 8; ++k) addNode(c.at(k & 1, (k >> 1) & 1, (k >> 2) & 1));
    addNode(c.centre());
    if (!boundaryFaces) continue;
    const std::uint32_t n = 1u << o.level;
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        const std::uint32_t coord = axis == 0 ? o.x : axis == 1 ? o.y : o.z;
        if ((side == 0 && coord == 0) || (side == 1 && coord + 1 == n)) {
          const auto q = faceCorners(c, axis, side);
          addNode(mid(q[0], q[2]));
        }
      }
  }
  if (progress) progress->throwIfCancelled();
  lattice.points.resize(positions.size());
  lattice.keys.resize(positions.size());
  lattice.onBoundary.resize(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const IPoint& p = positions[i];
    lattice.points[i] = octree.origin() + unit * Vec3(double(p.c[0]), double(p.c[1]), double(p.c[2]));
    lattice.keys[i] = pack(p);
    lattice.onBoundary[i] = p.c[0] == 0 || p.c[1] == 0 || p.c[2] == 0 || p.c[0] == R || p.c[1] == R || p.c[2] == R;
  }

  auto buildLeaf = [&](std::size_t li, std::vector<Tet>& out) {
    const Octant& o = leaves[li];
    const Cell cell = cellOf(o, depth);
    const std::int32_t cA = nodes.find(pack(cell.centre()));
    auto id = [&](const IPoint& p) { return nodes.find(pack(p)); };
    auto emit = [&](std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) {
      Tet t{a, b, c, d};
      const Vec3& p = lattice.points[a];
      if ((lattice.points[b] - p).cross(lattice.points[c] - p).dot(lattice.points[d] - p) < 0) std::swap(t[2], t[3]);
      out.push_back(t);
    };
    const std::uint32_t n = 1u << o.level;
    for (int axis = 0; axis < 3; ++axis) {
      for (int side = 0; side < 2; ++side) {
        Octant nb = o;
        std::uint32_t& coord = axis == 0 ? nb.x : axis == 1 ? nb.y : nb.z;
        const auto q = faceCorners(cell, axis, side);
        if ((side == 0 && coord == 0) || (side == 1 && coord + 1 == n)) {
          if (!boundaryFaces) continue;
          // The root's boundary: a fan from the face centre over the face and its hanging nodes.
          std::vector<std::int32_t> ring;
          for (int i = 0; i < 4; ++i) {
            ring.push_back(id(q[i]));
            const IPoint m = mid(q[i], q[(i + 1) % 4]);
            if (corners.contains(pack(m))) ring.push_back(id(m));
          }
          const std::int32_t fc = id(mid(q[0], q[2]));
          for (std::size_t i = 0; i < ring.size(); ++i) emit(cA, fc, ring[i], ring[(i + 1) % ring.size()]);
          continue;
        }
        coord = side == 0 ? coord - 1 : coord + 1;
        const Octant* other = octree.leafCovering(nb);
        if (!other) continue;  // finer on the other side: its leaves build this face
        if (other->level == o.level) {
          if (side == 0) continue;  // built once, from the lower leaf
          const std::int32_t cB = id(cellOf(*other, depth).centre());
          for (int i = 0; i < 4; ++i) {
            const IPoint& a = q[i];
            const IPoint& b = q[(i + 1) % 4];
            const IPoint m = mid(a, b);
            if (corners.contains(pack(m))) {
              emit(cA, cB, id(a), id(m));
              emit(cA, cB, id(m), id(b));
            } else {
              emit(cA, cB, id(a), id(b));
            }
          }
          continue;
        }
        // The neighbour is one level coarser: split this small face by its better diagonal.
        const std::int32_t cC = id(cellOf(*other, depth).centre());
        const std::int32_t v[4] = {id(q[0]), id(q[1]), id(q[2]), id(q[3])};
        double best = -1;
        int diagonal = 0;
        for (int d = 0; d < 2; ++d) {
          const std::int32_t t1[3] = {v[d], v[d + 1], v[(d + 2) % 4]}, t2[3] = {v[d], v[(d + 2) % 4], v[(d + 3) % 4]};
          double worst = 180;
          for (const auto* t : {t1, t2})
            for (std::int32_t apex : {cA, cC})
              worst = std::min(worst, minDihedralAngle(lattice.points[apex], lattice.points[t[0]], lattice.points[t[1]],
                                                       lattice.points[t[2]]));
          if (worst > best + 1e-12) {
            best = worst;
            diagonal = d;
          }
        }
        const int d = diagonal;
        for (std::int32_t apex : {cC, cA}) {
          emit(apex, v[d], v[d + 1], v[(d + 2) % 4]);
          emit(apex, v[d], v[(d + 2) % 4], v[(d + 3) % 4]);
        }
      }
    }
  };

  // Tets, leaf by leaf: chunks of leaves in parallel, each into its own array, joined in leaf
  // order (one array per chunk rather than per leaf: the allocations were a good part of the time).
  constexpr std::size_t kLeavesPerChunk = 2048;
  const std::size_t chunks = (leaves.size() + kLeavesPerChunk - 1) / kLeavesPerChunk;
  std::vector<std::vector<Tet>> perChunk(chunks);
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t chunk) {
    std::vector<Tet>& out = perChunk[chunk];
    out.reserve(kLeavesPerChunk * 12);
    const std::size_t end = std::min(leaves.size(), (chunk + 1) * kLeavesPerChunk);
    for (std::size_t li = chunk * kLeavesPerChunk; li < end; ++li) buildLeaf(li, out);
  });
  std::size_t total = 0;
  for (const auto& l : perChunk) total += l.size();
  detail::reserveHuge(lattice.tets, total);
  for (auto& l : perChunk) {
    lattice.tets.insert(lattice.tets.end(), l.begin(), l.end());
    l = std::vector<Tet>();  // freed (`= {}` would only clear it)
  }
  return lattice;
}

}  // namespace bimesh
