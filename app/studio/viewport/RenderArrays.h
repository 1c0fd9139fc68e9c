#pragma once
// GPU-ready arrays for one set of display triangles. When every triangle looks alike: shared
// vertices (interleaved float position + normal) with a uint32 index buffer. When triangles
// differ in colour (quality colours, faces exposed by a cut): a "soup" of one vertex per corner,
// float position + RGBA8 colour, 16 bytes, drawn flat. Also the points' positions and the unique
// edges as index pairs.

#include "viewport/DisplayMesh.h"

#include <bimesh/core/Geometry.h>

#include <QByteArray>
#include <QColor>

namespace bimesh::studio {

struct RenderStyle {
  bool qualityColors = false;  // colour each triangle by its value (DisplayTriangles::values)
  double qualityLo = 0, qualityHi = 60;
  bool edges = true;           // build the edge index pairs
  bool soup = false;           // per-corner vertices even when every triangle looks alike
};

struct RenderArrays {
  static constexpr int kIndexedStride = 24;  // float position, float normal
  static constexpr int kSoupStride = 16;     // float position, RGBA8 colour
  QByteArray vertices;         // indexed: shared vertices
  QByteArray indices;          // indexed: uint32, three per triangle
  std::uint32_t vertexCount = 0;
  std::uint32_t indexCount = 0;
  QByteArray soup;             // per corner
  std::uint32_t soupVertexCount = 0;
  QByteArray points;           // float xyz per point
  std::uint32_t pointCount = 0;
  QByteArray edges;            // uint32 pairs into `points`
  std::uint32_t edgeIndexCount = 0;
  BoundingBox bounds;
  std::size_t triangleCount = 0;
};

// In normal colouring a soup's colour multiplies the model's colour (white for its surface, a
// tint for faces exposed by a cut); in quality colouring it is the colour itself.
RenderArrays buildRenderArrays(const DisplayTriangles& triangles, const RenderStyle& style);

// The 12 edges of a box as points and index pairs (the bounding box, the clip plane's frame).
RenderArrays boxLines(const BoundingBox& box);
// A square of side `size` in the plane, centred at the point of the plane nearest `center`.
RenderArrays planeFrame(const Vec3& normal, double offset, const Vec3& center, double size);
// Points only (atoms).
RenderArrays pointArrays(const std::vector<std::array<float, 3>>& points);
// Two triangles covering the screen in clip coordinates (the background).
RenderArrays screenQuad();

}  // namespace bimesh::studio
