#pragma once

#include <QImage>
#include <QPointF>

#include <vector>

#include "meko/asset.hpp"

class QPainter;

namespace meko::editor {

// A body's picture and each of its particles' pixel on it (asset order), from the asset's texture
// coordinates.
struct Sprite {
    QImage picture;
    std::vector<QPointF> pixels;
};

// The sprite of `asset` drawn with `picture`; none (null picture) when either is missing.
Sprite spriteOf(const Asset& asset, const QImage& picture);

// Draws the part of `picture` inside the triangle with corners `pixels` (picture pixels) onto the
// triangle `corners` (device pixels): the affine map of one onto the other, clipped to the screen
// triangle enlarged by a fraction of a pixel so that neighbours leave no seam.
void drawSpriteTriangle(QPainter& painter, const QImage& picture, const QPointF (&pixels)[3],
                        const QPointF (&corners)[3]);

} // namespace meko::editor
