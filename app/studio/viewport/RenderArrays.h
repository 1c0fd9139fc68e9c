#pragma once
// GPU-ready arrays for one set of display triangles: an interleaved position + normal + colour
// vertex buffer with a uint32 index buffer (shared vertices when every triangle looks alike, one
// vertex per corner when triangles differ in colour), the points' positions and the unique edges
// as index pairs.

#include "viewport/DisplayMesh.h"

#include <bimesh/core/Geometry.h>

#include <QByteArray>
#include <QColor>

namespace bimesh::studio {

struct RenderStyle {
  bool qualityColors = false;  // colour each triangle by its value (DisplayTriangles::values)
  double qualityLo = 0, qualityHi = 60;
  bool edges = true;           // build the edge index pairs
};

struct RenderArrays {
  static constexpr int kFloatsPerVertex = 9;  // position, normal, colour
  QByteArray vertices;
  QByteArray indices;          // uint32, three per triangle
  std::uint32_t vertexCount = 0;
  std::uint32_t indexCount = 0;
  QByteArray points;           // float xyz per point
  std::uint32_t pointCount = 0;
  QByteArray edges;            // uint32 pairs into `points`
  std::uint32_t edgeIndexCount = 0;
  BoundingBox bounds;
  std::size_t triangleCount = 0;
};

// In normal colouring the vertex colour multiplies the model's colour (white for its surface,
// a tint for faces exposed by a cut); in quality colouring it is the colour itself.
RenderArrays buildRenderArrays(const DisplayTriangles& triangles, const RenderStyle& style);

// The 12 edges of a box as points and index pairs (the bounding box, the clip plane's frame).
RenderArrays boxLines(const BoundingBox& box);
// A square of side `size` in the plane, centred at the point of the plane nearest `center`.
RenderArrays planeFrame(const Vec3& normal, double offset, const Vec3& center, double size);
// Points only (atoms).
RenderArrays pointArrays(const std::vector<std::array<float, 3>>& points);

}  // namespace bimesh::studio
