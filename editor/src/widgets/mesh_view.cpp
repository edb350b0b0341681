#include "mesh_view.hpp"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "spring_colours.hpp"

namespace meko::editor {

MeshView::MeshView(QWidget* parent) : QWidget(parent)
{
    setMinimumSize(160, 140);
    mTimer.setInterval(30);
    connect(&mTimer, &QTimer::timeout, this, qOverload<>(&QWidget::update));
}

void MeshView::setAsset(std::optional<Asset> asset, const QString& message)
{
    mAsset = std::move(asset);
    mMessage = message;
    update();
}

void MeshView::setFloppyMode(std::vector<Vec2> mode)
{
    mMode = std::move(mode);
    if (mMode.empty()) setAnimating(false);
    update();
}

void MeshView::setAnimating(bool animate)
{
    if (animate && !mMode.empty()) {
        mClock.start();
        mTimer.start();
    } else {
        mTimer.stop();
    }
    update();
}

std::vector<Vec2> MeshView::displayedPositions() const
{
    std::vector<Vec2> positions = mAsset->positions;
    if (!mTimer.isActive() || mMode.size() != positions.size()) return positions;
    double extent = 0.0;
    for (Vec2 p : positions) extent = std::max(extent, length(p));
    // A mode is a velocity; a swing of a fifth of the body size shows its direction clearly.
    const double phase = 2.0 * std::numbers::pi * static_cast<double>(mClock.elapsed()) / 1600.0;
    const double amplitude = 0.2 * extent * std::sin(phase);
    for (std::size_t k = 0; k < positions.size(); ++k) positions[k] += mMode[k] * amplitude;
    return positions;
}

void MeshView::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.fillRect(rect(), QColor(253, 253, 251));
    painter.setRenderHint(QPainter::Antialiasing);
    if (!mAsset || mAsset->positions.empty()) {
        painter.setPen(QColor(110, 110, 110));
        painter.drawText(rect().adjusted(10, 10, -10, -10), Qt::AlignCenter | Qt::TextWordWrap, mMessage);
        return;
    }
    const std::vector<Vec2> positions = displayedPositions();
    double minX = positions.front().x, maxX = minX, minY = positions.front().y, maxY = minY;
    for (Vec2 p : mAsset->positions) {
        minX = std::min(minX, p.x);
        maxX = std::max(maxX, p.x);
        minY = std::min(minY, p.y);
        maxY = std::max(maxY, p.y);
    }
    const double span = std::max({maxX - minX, maxY - minY, 1e-9});
    const double scale = 0.8 * std::min(width(), height()) / span;
    const QPointF centre(width() / 2.0, height() / 2.0);
    const Vec2 middle{(minX + maxX) / 2.0, (minY + maxY) / 2.0};
    auto map = [&](Vec2 p) {
        return QPointF(centre.x() + (p.x - middle.x) * scale, centre.y() - (p.y - middle.y) * scale);
    };

    painter.setPen(Qt::NoPen);
    painter.setBrush(triangleFill);
    for (const AssetTriangle& t : mAsset->triangles) {
        const QPointF corners[3] = {map(positions[t.a]), map(positions[t.b]), map(positions[t.c])};
        painter.drawPolygon(corners, 3);
    }
    for (const AssetSpring& s : mAsset->springs) {
        painter.setPen(springPen(s.kind));
        painter.drawLine(map(positions[s.i]), map(positions[s.j]));
    }
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(30, 30, 30));
    for (Vec2 p : positions) painter.drawEllipse(map(p), 2.6, 2.6);

    painter.setPen(QColor(90, 90, 90));
    painter.drawText(rect().adjusted(8, 6, -8, -6), Qt::AlignTop | Qt::AlignLeft, mMessage);
    int y = height() - 12;
    for (SpringKind kind : {SpringKind::external, SpringKind::internal, SpringKind::hull}) {
        painter.setPen(springPen(kind));
        painter.drawLine(QPointF(10, y), QPointF(34, y));
        painter.setPen(QColor(70, 70, 70));
        painter.drawText(QPointF(40, y + 4), QString::fromUtf8(to_string(kind)));
        y -= 16;
    }
}

} // namespace meko::editor
