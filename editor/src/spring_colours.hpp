#pragma once

#include <QColor>
#include <QPen>

#include "meko/asset.hpp"

namespace meko::editor {

// Fill colour of mesh triangles.
inline const QColor triangleFill(120, 160, 210, 70);

// The pen a spring of `kind` is drawn with: hull dark blue, internal green, external orange dashed.
inline QPen springPen(SpringKind kind)
{
    switch (kind) {
    case SpringKind::hull: return QPen(QColor(38, 70, 110), 2.2);
    case SpringKind::internal: return QPen(QColor(40, 150, 80), 1.2);
    case SpringKind::external: return QPen(QColor(230, 120, 20), 1.2, Qt::DashLine);
    }
    return QPen(Qt::black);
}

} // namespace meko::editor
