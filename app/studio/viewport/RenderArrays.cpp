#include "viewport/RenderArrays.h"

#include "quality/ColorMap.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace bimesh::studio {

namespace {

using F3 = std::array<float, 3>;

F3 sub(const F3& a, const F3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
F3 cross(const F3& a, const F3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

// A cut face is drawn lighter and cooler than the model's own surface.
constexpr F3 kSurfaceTint{1.f, 1.f, 1.f};
constexpr F3 kInteriorTint{0.78f, 0.86f, 1.05f};

void putPoints(const std::vector<F3>& positions, RenderArrays& out) {
  out.pointCount = std::uint32_t(positions.size());
  out.points.resize(qsizetype(positions.size() * sizeof(F3)));
  std::memcpy(out.points.data(), positions.data(), positions.size() * sizeof(F3));
  for (const F3& p : positions) out.bounds.extend(Vec3(p[0], p[1], p[2]));
}

}  // namespace

RenderArrays buildRenderArrays(const DisplayTriangles& dt, const RenderStyle& style) {
  RenderArrays out;
  out.triangleCount = dt.triangles.size();
  putPoints(dt.positions, out);

  const bool perTriangle = style.soup || style.qualityColors ||
                           std::any_of(dt.interior.begin(), dt.interior.end(), [](std::uint8_t i) { return i != 0; });
  if (perTriangle) {
    // Flat shading needs no normals: the fragment shader takes them from the derivatives.
    auto rgba = [](float r, float g, float b) {
      auto byte = [](float v) { return std::uint32_t(std::lround(std::clamp(v, 0.f, 1.f) * 255.f)); };
      return byte(r) | byte(g) << 8 | byte(b) << 16 | 0xffu << 24;
    };
    const std::uint32_t surface = rgba(kSurfaceTint[0], kSurfaceTint[1], kSurfaceTint[2]);
    const std::uint32_t interior = rgba(kInteriorTint[0], kInteriorTint[1], kInteriorTint[2]);
    out.soupVertexCount = std::uint32_t(dt.triangles.size() * 3);
    out.soup.resize(qsizetype(std::size_t(out.soupVertexCount) * RenderArrays::kSoupStride));
    char* v = out.soup.data();
    for (std::size_t t = 0; t < dt.triangles.size(); ++t) {
      std::uint32_t c = t < dt.interior.size() && dt.interior[t] ? interior : surface;
      if (style.qualityColors) {
        const float value = t < dt.values.size() ? dt.values[t] : NAN;
        if (!std::isfinite(value)) {
          c = rgba(0.5f, 0.5f, 0.5f);
        } else {
          const QColor q = qualityColor((value - style.qualityLo) / std::max(1e-9, style.qualityHi - style.qualityLo));
          c = rgba(float(q.redF()), float(q.greenF()), float(q.blueF()));
        }
      }
      for (std::uint32_t p : dt.triangles[t]) {
        std::memcpy(v, dt.positions[p].data(), 12);
        std::memcpy(v + 12, &c, 4);
        v += RenderArrays::kSoupStride;
      }
    }
  } else {
    // Area-weighted vertex normals, for smooth shading.
    std::vector<F3> normals(dt.positions.size(), F3{0, 0, 0});
    for (const auto& t : dt.triangles) {
      const F3 n = cross(sub(dt.positions[t[1]], dt.positions[t[0]]), sub(dt.positions[t[2]], dt.positions[t[0]]));
      for (std::uint32_t v : t)
        for (int k = 0; k < 3; ++k) normals[v][k] += n[k];
    }
    out.vertexCount = std::uint32_t(dt.positions.size());
    out.vertices.resize(qsizetype(dt.positions.size() * RenderArrays::kIndexedStride));
    auto* v = reinterpret_cast<float*>(out.vertices.data());
    for (std::size_t i = 0; i < dt.positions.size(); ++i, v += 6) {
      F3 n = normals[i];
      const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      n = len > 0 ? F3{n[0] / len, n[1] / len, n[2] / len} : F3{0, 0, 1};
      std::copy(dt.positions[i].begin(), dt.positions[i].end(), v);
      std::copy(n.begin(), n.end(), v + 3);
    }
    out.indexCount = std::uint32_t(dt.triangles.size() * 3);
    out.indices.resize(qsizetype(out.indexCount * sizeof(std::uint32_t)));
    std::memcpy(out.indices.data(), dt.triangles.data(), out.indexCount * sizeof(std::uint32_t));
  }

  if (style.edges) {
    std::vector<std::uint64_t> keys;
    keys.reserve(dt.triangles.size() * 3);
    for (const auto& t : dt.triangles)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
        keys.push_back(a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a));
      }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    out.edgeIndexCount = std::uint32_t(keys.size() * 2);
    out.edges.resize(qsizetype(out.edgeIndexCount * sizeof(std::uint32_t)));
    auto* e = reinterpret_cast<std::uint32_t*>(out.edges.data());
    for (std::uint64_t key : keys) {
      *e++ = std::uint32_t(key >> 32);
      *e++ = std::uint32_t(key & 0xffffffffu);
    }
  }
  return out;
}

RenderArrays boxLines(const BoundingBox& box) {
  RenderArrays out;
  if (box.empty()) return out;
  std::vector<F3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back({float(i & 1 ? box.max.x() : box.min.x()), float(i & 2 ? box.max.y() : box.min.y()),
                       float(i & 4 ? box.max.z() : box.min.z())});
  putPoints(corners, out);
  const std::uint32_t pairs[24] = {0, 1, 2, 3, 4, 5, 6, 7, 0, 2, 1, 3, 4, 6, 5, 7, 0, 4, 1, 5, 2, 6, 3, 7};
  out.edgeIndexCount = 24;
  out.edges = QByteArray(reinterpret_cast<const char*>(pairs), sizeof pairs);
  return out;
}

RenderArrays planeFrame(const Vec3& normalIn, double offset, const Vec3& center, double size) {
  RenderArrays out;
  const Vec3 n = normalIn.normalized();
  const Vec3 c = center - (n.dot(center) - offset) * n;
  const Vec3 u = n.unitOrthogonal(), w = n.cross(u);
  const double h = 0.5 * size;
  std::vector<F3> corners;
  const Vec3 square[4] = {c - h * u - h * w, c + h * u - h * w, c + h * u + h * w, c - h * u + h * w};
  for (const Vec3& p : square)
    corners.push_back({float(p.x()), float(p.y()), float(p.z())});
  putPoints(corners, out);
  const std::uint32_t pairs[8] = {0, 1, 1, 2, 2, 3, 3, 0};
  out.edgeIndexCount = 8;
  out.edges = QByteArray(reinterpret_cast<const char*>(pairs), sizeof pairs);
  return out;
}

RenderArrays screenQuad() {
  DisplayTriangles dt;
  dt.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  dt.triangles = {{0, 1, 2}, {0, 2, 3}};
  RenderStyle style;
  style.soup = true;
  style.edges = false;
  return buildRenderArrays(dt, style);
}

RenderArrays pointArrays(const std::vector<std::array<float, 3>>& points) {
  RenderArrays out;
  putPoints(points, out);
  return out;
}

}  // namespace bimesh::studio
