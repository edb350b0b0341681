#include "preview_scene.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <cmath>

#include "meko/world.hpp"
#include "preview_holds.hpp"
#include "spring_colours.hpp"

namespace meko::editor {
namespace {

// What the mouse holds is drawn in one colour that no spring kind has.
const QColor holdColour(200, 40, 90);
constexpr double pinMarkerPixels = 7.0;

} // namespace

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

void PreviewScene::setHolds(const PreviewHolds* holds)
{
    mHolds = holds;
    update();
}

double PreviewScene::pixelsPerMetre() const
{
    return std::min(width() / mFrame.width(), height() / mFrame.height());
}

QPointF PreviewScene::viewOffset() const
{
    const double scale = pixelsPerMetre();
    return {(width() - mFrame.width() * scale) / 2.0, (height() - mFrame.height() * scale) / 2.0};
}

QPointF PreviewScene::toPixel(Vec2 point) const
{
    // Scene y points up: the frame's bottom() is its highest y, drawn at the top.
    const double scale = pixelsPerMetre();
    const QPointF offset = viewOffset();
    return {offset.x() + (point.x - mFrame.left()) * scale, offset.y() + (mFrame.bottom() - point.y) * scale};
}

Vec2 PreviewScene::toWorld(QPointF pixel) const
{
    const double scale = pixelsPerMetre();
    const QPointF offset = viewOffset();
    return {mFrame.left() + (pixel.x() - offset.x()) / scale,
            mFrame.bottom() - (pixel.y() - offset.y()) / scale};
}

void PreviewScene::mousePressEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton || !mWorld || mFrame.isEmpty())
        return QWidget::mousePressEvent(event);
    const Vec2 point = toWorld(event->position());
    if (event->modifiers() & Qt::ControlModifier)
        emit pinClicked(point);
    else
        emit dragStarted(point);
}

void PreviewScene::mouseMoveEvent(QMouseEvent* event)
{
    // Without mouse tracking moves come only while a button is down; without a drag they do nothing.
    if (!mWorld || mFrame.isEmpty()) return QWidget::mouseMoveEvent(event);
    emit dragMoved(toWorld(event->position()));
}

void PreviewScene::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton) return QWidget::mouseReleaseEvent(event);
    emit dragEnded();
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
    auto map = [this](Vec2 p) { return toPixel(p); };
    const World& world = *mWorld;

    painter.setPen(QPen(QColor(90, 80, 70), 2.0));
    for (const Segment& segment : world.obstacles().segments())
        painter.drawLine(map(segment.a), map(segment.b));
    drawBodies(painter, map);
    drawHolds(painter);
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

void PreviewScene::drawHolds(QPainter& painter)
{
    if (!mHolds) return;
    const World& world = *mWorld;
    painter.setPen(QPen(Qt::white, 1.0));
    painter.setBrush(holdColour);
    const QPointF half(pinMarkerPixels / 2.0, pinMarkerPixels / 2.0);
    for (const PreviewHolds::Pin& pin : mHolds->pins()) {
        if (!world.is_valid(pin.id)) continue; // its body was taken out
        const QPointF at = toPixel(world.pin_target(pin.id));
        painter.drawRect(QRectF(at - half, at + half));
    }
    const std::optional<AttachmentId> drag = mHolds->drag(world);
    if (!drag) return;
    const QPointF grabbed = toPixel(world.attachment_point(*drag, 0));
    painter.setPen(QPen(holdColour, 1.5));
    painter.setBrush(holdColour);
    painter.drawLine(grabbed, toPixel(mHolds->target()));
    painter.drawEllipse(grabbed, 2.5, 2.5);
}

} // namespace meko::editor
