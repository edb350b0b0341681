#include "preview_scene.hpp"

#include <QPainter>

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
    auto finite = [](Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); };

    painter.setPen(QPen(QColor(90, 80, 70), 2.0));
    for (const Segment& segment : world.obstacles().segments())
        painter.drawLine(map(segment.a), map(segment.b));
    for (std::uint32_t b = 0; b < world.bodies().size(); ++b) {
        const BodyId id{b};
        painter.setPen(Qt::NoPen);
        painter.setBrush(triangleFill);
        for (const AssetTriangle& t : world.triangles(id)) {
            const Vec2 a = world.position(t.a), bb = world.position(t.b), c = world.position(t.c);
            if (!finite(a) || !finite(bb) || !finite(c)) continue;
            const QPointF corners[3] = {map(a), map(bb), map(c)};
            painter.drawPolygon(corners, 3);
        }
        const Body& body = world.body(id);
        for (std::uint32_t s = body.first_spring; s < body.first_spring + body.spring_count; ++s) {
            const Vec2 a = world.position(world.spring_i()[s]);
            const Vec2 c = world.position(world.spring_j()[s]);
            if (!finite(a) || !finite(c)) continue;
            painter.setPen(springPen(world.spring_kinds()[s]));
            painter.drawLine(map(a), map(c));
        }
    }
    painter.setPen(QColor(80, 80, 80));
    painter.drawText(rect().adjusted(8, 6, -8, -6), Qt::AlignTop | Qt::AlignLeft, mMessage);
}

} // namespace meko::editor
