#pragma once
// The studio's icons, painted at run time (no image files, crisp at any scale): display modes,
// standard views, selection tools, stage categories, colour swatches.

#include <bimesh/core/Data.h>

#include <QColor>
#include <QIcon>
#include <QString>

namespace bimesh::studio::icons {

// Names: points, edges, faces, faces-edges, flat, smooth, bbox, fit, view-x, view-y, view-z,
// view-iso, quality, clip, pick, rectangle, brush, zoom-box, navigate, grow, shrink, invert,
// plugins, session, pipeline, transform, delete, colour.
QIcon named(const QString& name);
// A glyph for a stage category (first letter on a coloured tile, colour by name).
QIcon category(const QString& category);
QIcon swatch(const QColor& color, bool visible = true);
QIcon kind(DataKind kind);

}  // namespace bimesh::studio::icons
