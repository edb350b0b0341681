#include "sprite_drawing.hpp"

#include <QPainter>
#include <QPainterPath>
#include <QTransform>

#include <cmath>
#include <optional>

namespace meko::editor {
namespace {

// How far each screen corner is pushed out from the triangle's centre (device pixels).
constexpr double seamPixels = 0.6;

// The affine map taking the picture triangle `t` onto the screen triangle `s`.
std::optional<QTransform> pictureToScreen(const QPointF (&t)[3], const QPointF (&s)[3])
{
    const QPointF dt1 = t[1] - t[0], dt2 = t[2] - t[0], ds1 = s[1] - s[0], ds2 = s[2] - s[0];
    const double det = dt1.x() * dt2.y() - dt2.x() * dt1.y();
    if (!(std::abs(det) > 1e-12)) return std::nullopt;
    // [ds1 ds2] times the inverse of [dt1 dt2].
    const double i11 = dt2.y() / det, i12 = -dt2.x() / det, i21 = -dt1.y() / det, i22 = dt1.x() / det;
    const double a = ds1.x() * i11 + ds2.x() * i21, b = ds1.x() * i12 + ds2.x() * i22;
    const double c = ds1.y() * i11 + ds2.y() * i21, d = ds1.y() * i12 + ds2.y() * i22;
    const double dx = s[0].x() - a * t[0].x() - b * t[0].y();
    const double dy = s[0].y() - c * t[0].x() - d * t[0].y();
    return QTransform(a, c, b, d, dx, dy);
}

QPainterPath enlarged(const QPointF (&s)[3])
{
    const QPointF centre = (s[0] + s[1] + s[2]) / 3.0;
    QPainterPath path;
    for (int i = 0; i < 3; ++i) {
        const QPointF out = s[i] - centre;
        const double length = std::hypot(out.x(), out.y());
        const QPointF corner = length > 0.0 ? s[i] + out * (seamPixels / length) : s[i];
        i == 0 ? path.moveTo(corner) : path.lineTo(corner);
    }
    path.closeSubpath();
    return path;
}

// The picture pixels a triangle covers, a pixel more each way, inside the picture.
QRectF sourceBox(const QPointF (&t)[3], const QImage& picture)
{
    const double x0 = std::min({t[0].x(), t[1].x(), t[2].x()}) - 1.0;
    const double y0 = std::min({t[0].y(), t[1].y(), t[2].y()}) - 1.0;
    const double x1 = std::max({t[0].x(), t[1].x(), t[2].x()}) + 1.0;
    const double y1 = std::max({t[0].y(), t[1].y(), t[2].y()}) + 1.0;
    return QRectF(QPointF(x0, y0), QPointF(x1, y1)).intersected(QRectF(picture.rect()));
}

} // namespace

Sprite spriteOf(const Asset& asset, const QImage& picture)
{
    Sprite sprite;
    if (picture.isNull() || !asset.texture.textured() ||
        asset.texture.coords.size() != asset.positions.size())
        return sprite;
    sprite.picture = picture;
    sprite.pixels.reserve(asset.texture.coords.size());
    for (const Vec2 uv : asset.texture.coords)
        sprite.pixels.emplace_back(uv.x * picture.width(), uv.y * picture.height());
    return sprite;
}

void drawSpriteTriangle(QPainter& painter, const QImage& picture, const QPointF (&pixels)[3],
                        const QPointF (&corners)[3])
{
    const std::optional<QTransform> map = pictureToScreen(pixels, corners);
    const QRectF box = sourceBox(pixels, picture);
    if (!map || box.isEmpty()) return;
    painter.save();
    painter.setClipPath(enlarged(corners));
    painter.setTransform(*map);
    painter.drawImage(box, picture, box);
    painter.restore();
}

} // namespace meko::editor
