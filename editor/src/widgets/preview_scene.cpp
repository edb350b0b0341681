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
    for (std::size_t k = 0; k + 2 < g.fill_indices.size(); k += 3) {
        const Vec2 a = g.particles[g.fill_indices[k]], b = g.particles[g.fill_indices[k + 1]],
                   c = g.particles[g.fill_indices[k + 2]];
        if (!finite(a) || !finite(b) || !finite(c)) continue;
        const QPointF corners[3] = {map(a), map(b), map(c)};
        painter.drawPolygon(corners, 3);
    }
    // Hull springs are drawn as the outline, which bends when the body keeps its shape.
    for (SpringKind kind : {SpringKind::internal, SpringKind::external}) {
        painter.setPen(springPen(kind));
        const auto& pairs = g.spring_indices[static_cast<std::size_t>(kind)];
        for (std::size_t k = 0; k + 1 < pairs.size(); k += 2) {
            const Vec2 a = g.particles[pairs[k]], c = g.particles[pairs[k + 1]];
            if (finite(a) && finite(c)) painter.drawLine(map(a), map(c));
        }
    }
    painter.setPen(springPen(SpringKind::hull));
    painter.setBrush(Qt::NoBrush);
    for (const BodyRenderRange& body : g.bodies) {
        QPolygonF outline;
        for (std::uint32_t k = 0; k < body.outline_point_count; ++k) {
            const Vec2 p = g.outline[body.first_outline_point + k];
            if (finite(p)) outline << map(p);
        }
        painter.drawPolygon(outline);
    }
}

} // namespace meko::editor
