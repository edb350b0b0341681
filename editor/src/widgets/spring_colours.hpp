#pragma once

#include <QColor>
#include <QPen>

#include "meko/asset.hpp"
#include "meko/palette/spring_palette.hpp"

namespace meko::editor {

inline QColor toQColor(palette::Colour c)
{
    return QColor(c.r, c.g, c.b, c.a);
}

// Fill colour of mesh triangles.
inline const QColor triangleFill = toQColor(palette::triangle_fill);

// The pen a spring of `kind` is drawn with, in meko's palette (hull dark blue, internal green,
// external orange dashed); hull springs are drawn wider.
inline QPen springPen(SpringKind kind)
{
    QPen pen(toQColor(palette::spring_colour(kind)), kind == SpringKind::hull ? 2.2 : 1.2);
    if (palette::dashed(kind)) pen.setStyle(Qt::DashLine);
    return pen;
}

} // namespace meko::editor
