#include "preview_scene.hpp"

#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <cmath>

#include "meko/world.hpp"
#include "spring_colours.hpp"

namespace meko::editor {

PreviewScene::PreviewScene(QWidget* parent) : QWidget(parent)
{
    setMinimumSize(200, 120);
}

void PreviewScene::setWorld(const World* world, QRectF frame, const QString& message)
{
    mWorld = world;
    mGeometry.clear();
    mFrame = frame;
    mMessage = message;
    update();
}

void PreviewScene::setSprites(std::vector<Sprite> columnSprites, const std::vector<std::size_t>* columnOfBody)
{
    mColumnSprites = std::move(columnSprites);
    mColumnOfBody = columnOfBody;
    update();
}

void PreviewScene::setSpritesShown(bool shown)
{
    mSpritesShown = shown;
    update();
}

const Sprite* PreviewScene::spriteOfBody(std::size_t body) const
{
    if (!mSpritesShown || !mColumnOfBody || body >= mColumnOfBody->size()) return nullptr;
    const std::size_t column = (*mColumnOfBody)[body];
    if (column >= mColumnSprites.size() || mColumnSprites[column].picture.isNull()) return nullptr;
    return &mColumnSprites[column];
}

void PreviewScene::drawSprite(QPainter& painter, const std::function<QPointF(Vec2)>& map,
                              const BodyRenderRange& body, const Sprite& sprite)
{
    const RenderGeometry& g = mGeometry.geometry();
    if (sprite.pixels.size() != body.particle_count) return;
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    for (std::uint32_t k = 0; k + 2 < body.fill_index_count; k += 3) {
        QPointF pixels[3];
        QPointF corners[3];
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t particle = g.fill_indices[body.first_fill_index + k + i];
            const Vec2 p = g.particles[particle];
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
            pixels[i] = sprite.pixels[particle - body.first_particle];
            corners[i] = map(p);
        }
        drawSpriteTriangle(painter, sprite.picture, pixels, corners);
    }
    painter.setRenderHint(QPainter::Antialiasing);
}

void PreviewScene::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.fillRect(rect(), QColor(246, 248, 250));
    painter.setRenderHint(QPainter::Antialiasing);
    if (!mWorld || mFrame.isEmpty()) {
        painter.setPen(QColor(110, 110, 110));
        painter.drawText(rect(), Qt::AlignCenter, mMessage);
        return;
    }
    const double scale = std::min(width() / mFrame.width(), height() / mFrame.height());
    const QPointF offset((width() - mFrame.width() * scale) / 2.0,
                         (height() - mFrame.height() * scale) / 2.0);
    auto map = [&](Vec2 p) {
        return QPointF(offset.x() + (p.x - mFrame.left()) * scale,
                       offset.y() + (mFrame.bottom() - p.y) * scale);
    };
    const World& world = *mWorld;

    painter.setPen(QPen(QColor(90, 80, 70), 2.0));
    for (const Segment& segment : world.obstacles().segments())
        painter.drawLine(map(segment.a), map(segment.b));
    drawBodies(painter, map);
    painter.setPen(QColor(80, 80, 80));
    painter.drawText(rect().adjusted(8, 6, -8, -6), Qt::AlignTop | Qt::AlignLeft, mMessage);
}

void PreviewScene::drawBodies(QPainter& painter, const std::function<QPointF(Vec2)>& map)
{
    const World& world = *mWorld;
    // Bodies dropped into the running world join the geometry (topology once, positions per frame).
    if (mGeometry.body_count() != world.bodies().size()) {
        mGeometry.clear();
        mGeometry.add_world(world);
    }
    mGeometry.update(world);
    const RenderGeometry& g = mGeometry.geometry();
    auto finite = [](Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); };

    painter.setPen(Qt::NoPen);
    painter.setBrush(triangleFill);
    for (std::size_t b = 0; b < g.bodies.size(); ++b) {
        const BodyRenderRange& body = g.bodies[b];
        if (const Sprite* sprite = spriteOfBody(b)) {
            drawSprite(painter, map, body, *sprite);
            continue;
        }
        for (std::uint32_t k = body.first_fill_index; k + 2 < body.first_fill_index + body.fill_index_count;
             k += 3) {
            const Vec2 p0 = g.particles[g.fill_indices[k]], p1 = g.particles[g.fill_indices[k + 1]],
                       p2 = g.particles[g.fill_indices[k + 2]];
            if (!finite(p0) || !finite(p1) || !finite(p2)) continue;
            const QPointF corners[3] = {map(p0), map(p1), map(p2)};
            painter.drawPolygon(corners, 3);
        }
    }
    // Hull springs are drawn as the outline, which bends when the body keeps its shape. A body drawn
    // with its sprite shows neither.
    for (SpringKind kind : {SpringKind::internal, SpringKind::external}) {
        painter.setPen(springPen(kind));
        const auto& pairs = g.spring_indices[static_cast<std::size_t>(kind)];
        for (std::size_t b = 0; b < g.bodies.size(); ++b) {
            if (spriteOfBody(b)) continue;
            const BodyRenderRange& body = g.bodies[b];
            const std::size_t first = body.first_spring_index[static_cast<std::size_t>(kind)];
            const std::size_t count = body.spring_index_count[static_cast<std::size_t>(kind)];
            for (std::size_t k = first; k + 1 < first + count; k += 2) {
                const Vec2 a = g.particles[pairs[k]], c = g.particles[pairs[k + 1]];
                if (finite(a) && finite(c)) painter.drawLine(map(a), map(c));
            }
        }
    }
    painter.setPen(springPen(SpringKind::hull));
    painter.setBrush(Qt::NoBrush);
    for (std::size_t b = 0; b < g.bodies.size(); ++b) {
        if (spriteOfBody(b)) continue;
        const BodyRenderRange& body = g.bodies[b];
        QPolygonF outline;
        for (std::uint32_t k = 0; k < body.outline_point_count; ++k) {
            const Vec2 p = g.outline[body.first_outline_point + k];
            if (finite(p)) outline << map(p);
        }
        painter.drawPolygon(outline);
    }
}

} // namespace meko::editor
