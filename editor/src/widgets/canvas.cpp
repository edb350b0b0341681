#include "canvas.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "addvertex.hpp"
#include "closehull.hpp"
#include "document.hpp"
#include "insertvertex.hpp"
#include "movevertex.hpp"
#include "removevertex.hpp"

namespace meko::editor {
namespace {

constexpr double vertexPickPixels = 8.0;
constexpr double edgePickPixels = 6.0;
constexpr double minGridPixels = 24.0;

const QColor background(251, 251, 248);
const QColor minorGrid(228, 228, 222);
const QColor axisColour(180, 180, 172);
const QColor hullColour(38, 70, 110);
const QColor badColour(210, 40, 40);
const QColor fillColour(120, 160, 210, 60);
const QColor selectedColour(235, 130, 20);
constexpr double underlayOpacity = 0.35;

} // namespace

Canvas::Canvas(Document* document, QWidget* parent) : QWidget(parent), mDocument(document)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(200, 200);
    connect(mDocument, &Document::hullChanged, this, [this] {
        if (mSelected >= static_cast<int>(mDocument->points().size())) mSelected = -1;
        update();
    });
    connect(mDocument, &Document::documentReset, this, [this] {
        mSelected = -1;
        mDragVertex = -1;
        fitToView();
    });
}

void Canvas::setView(double scale, QPointF origin)
{
    mScale = scale;
    mOrigin = origin;
    mAutoFit = false;
    update();
}

QPointF Canvas::toWidget(Vec2 point) const
{
    return {mOrigin.x() + point.x * mScale, mOrigin.y() - point.y * mScale};
}

Vec2 Canvas::toScene(QPointF pixel) const
{
    return {(pixel.x() - mOrigin.x()) / mScale, (mOrigin.y() - pixel.y()) / mScale};
}

double Canvas::gridStep() const
{
    const double minStep = minGridPixels / mScale;
    double power = std::pow(10.0, std::floor(std::log10(minStep)));
    for (;;) {
        for (double m : {1.0, 2.0, 5.0})
            if (m * power >= minStep * (1.0 - 1e-12)) return m * power;
        power *= 10.0;
    }
}

void Canvas::setUnderlay(const QImage& image, QRectF sceneRect)
{
    mUnderlay = image;
    mUnderlayRect = sceneRect;
    update();
}

void Canvas::setUnderlayShown(bool shown)
{
    mUnderlayShown = shown;
    update();
}

void Canvas::setSnapToGrid(bool snap)
{
    mSnap = snap;
    update();
}

void Canvas::setShowGrid(bool show)
{
    mShowGrid = show;
    update();
}

void Canvas::fitToView()
{
    mAutoFit = true;
    if (width() <= 0 || height() <= 0) return;
    const auto& points = mDocument->points();
    double minX = -1.0, maxX = 1.0, minY = -1.0, maxY = 1.0;
    if (!points.empty()) {
        minX = maxX = points.front().x;
        minY = maxY = points.front().y;
        for (Vec2 p : points) {
            minX = std::min(minX, p.x);
            maxX = std::max(maxX, p.x);
            minY = std::min(minY, p.y);
            maxY = std::max(maxY, p.y);
        }
    }
    // A single vertex or a line still needs a visible extent.
    const double spanX = std::max(maxX - minX, 0.5);
    const double spanY = std::max(maxY - minY, 0.5);
    mScale = 0.8 * std::min(width() / spanX, height() / spanY);
    const Vec2 centre{(minX + maxX) / 2.0, (minY + maxY) / 2.0};
    mOrigin = QPointF(width() / 2.0 - centre.x * mScale, height() / 2.0 + centre.y * mScale);
    update();
}

void Canvas::zoomBy(double factor, QPointF anchor)
{
    const Vec2 fixed = toScene(anchor);
    mScale = std::clamp(mScale * factor, 1e-3, 1e7);
    mOrigin = QPointF(anchor.x() - fixed.x * mScale, anchor.y() + fixed.y * mScale);
    mAutoFit = false;
    update();
}

void Canvas::deleteSelectedVertex()
{
    if (mSelected < 0 || mSelected >= static_cast<int>(mDocument->points().size())) return;
    mDocument->undoStack()->push(new RemoveVertex(mDocument, mSelected));
    mSelected = -1;
}

void Canvas::toggleClosed()
{
    mDocument->undoStack()->push(new CloseHull(mDocument, !mDocument->isClosed()));
}

int Canvas::vertexAt(QPointF pixel) const
{
    const auto& points = mDocument->points();
    int best = -1;
    double bestDistance = vertexPickPixels;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const QPointF d = toWidget(points[k]) - pixel;
        const double distance = std::hypot(d.x(), d.y());
        if (distance <= bestDistance) {
            bestDistance = distance;
            best = static_cast<int>(k);
        }
    }
    return best;
}

int Canvas::vertexAtScene(Vec2 point) const
{
    const auto& points = mDocument->points();
    // Snapped points are multiples of the grid step, equal up to rounding.
    const double same = 1e-6 * gridStep();
    for (std::size_t k = 0; k < points.size(); ++k)
        if (length(points[k] - point) <= same) return static_cast<int>(k);
    return -1;
}

std::optional<Canvas::EdgeHit> Canvas::edgeAt(QPointF pixel) const
{
    const auto& points = mDocument->points();
    const int n = static_cast<int>(points.size());
    const int edges = mDocument->isClosed() ? n : n - 1;
    std::optional<EdgeHit> best;
    double bestDistance = edgePickPixels / mScale;
    const Vec2 p = toScene(pixel);
    for (int e = 0; e < edges; ++e) {
        const Vec2 a = points[static_cast<std::size_t>(e)];
        const Vec2 b = points[static_cast<std::size_t>((e + 1) % n)];
        const double len2 = length_squared(b - a);
        if (len2 <= 0.0) continue;
        const double t = std::clamp(dot(p - a, b - a) / len2, 0.0, 1.0);
        const Vec2 foot = a + (b - a) * t;
        const double distance = length(p - foot);
        if (distance <= bestDistance) {
            bestDistance = distance;
            best = EdgeHit{e, foot};
        }
    }
    return best;
}

Vec2 Canvas::snapped(Vec2 point) const
{
    if (!mSnap) return point;
    const double step = gridStep();
    return {std::round(point.x / step) * step, std::round(point.y / step) * step};
}

void Canvas::mousePressEvent(QMouseEvent* event)
{
    const QPointF pixel = event->position();
    if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
        mPanning = true;
        mPanLast = pixel;
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    setFocus();
    QUndoStack* stack = mDocument->undoStack();
    const int n = static_cast<int>(mDocument->points().size());
    if (const int vertex = vertexAt(pixel); vertex >= 0) {
        if (!mDocument->isClosed() && vertex == 0 && n >= 3) {
            stack->push(new CloseHull(mDocument, true));
            return;
        }
        mSelected = mDragVertex = vertex;
        ++mDragNumber;
        update();
        return;
    }
    if (mDocument->isClosed()) {
        if (const auto hit = edgeAt(pixel)) {
            stack->push(new InsertVertex(mDocument, hit->edge + 1, snapped(hit->point)));
            mSelected = mDragVertex = hit->edge + 1;
            ++mDragNumber;
        } else {
            mSelected = -1;
        }
        update();
        return;
    }
    // Picking uses the raw cursor, but the vertex would land on the snapped point: when that is an
    // existing vertex, the click means that vertex (the first one closes the hull), not a duplicate.
    const Vec2 target = snapped(toScene(pixel));
    if (const int same = vertexAtScene(target); same >= 0) {
        if (same == 0 && n >= 3) {
            stack->push(new CloseHull(mDocument, true));
            return;
        }
        mSelected = mDragVertex = same;
        ++mDragNumber;
        update();
        return;
    }
    stack->push(new AddVertex(mDocument, target));
    mSelected = mDragVertex = n;
    ++mDragNumber;
}

void Canvas::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF pixel = event->position();
    const Vec2 scene = toScene(pixel);
    emit cursorMoved(scene.x, scene.y);
    mHover = pixel;
    if (mPanning) {
        mOrigin += pixel - mPanLast;
        mPanLast = pixel;
        mAutoFit = false;
        update();
        return;
    }
    const auto& points = mDocument->points();
    if (mDragVertex >= 0 && mDragVertex < static_cast<int>(points.size()) &&
        (event->buttons() & Qt::LeftButton)) {
        const Vec2 from = points[static_cast<std::size_t>(mDragVertex)];
        const Vec2 to = snapped(scene);
        if (!(from == to))
            mDocument->undoStack()->push(new MoveVertex(mDocument, mDragVertex, from, to, mDragNumber));
        return;
    }
    setCursor(vertexAt(pixel) >= 0 ? Qt::PointingHandCursor : Qt::CrossCursor);
    update();
}

void Canvas::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton) mDragVertex = -1;
    if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
        mPanning = false;
        unsetCursor();
    }
}

void Canvas::wheelEvent(QWheelEvent* event)
{
    // 120 units per wheel notch; one notch zooms by 20%.
    zoomBy(std::pow(1.2, event->angleDelta().y() / 120.0), event->position());
}

void Canvas::keyPressEvent(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_Delete:
    case Qt::Key_Backspace: deleteSelectedVertex(); break;
    case Qt::Key_C: toggleClosed(); break;
    case Qt::Key_F: fitToView(); break;
    case Qt::Key_G: setSnapToGrid(!mSnap); break;
    case Qt::Key_Plus:
    case Qt::Key_Equal: zoomBy(1.2, rect().center()); break;
    case Qt::Key_Minus: zoomBy(1.0 / 1.2, rect().center()); break;
    default: QWidget::keyPressEvent(event);
    }
}

void Canvas::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    if (mAutoFit) fitToView();
}

void Canvas::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.fillRect(rect(), background);
    painter.setRenderHint(QPainter::Antialiasing);
    paintUnderlay(painter);
    if (mShowGrid) paintGrid(painter);
    paintHull(painter);
    painter.setPen(QColor(90, 90, 90));
    const QString mode = mSnap ? tr("snap %1").arg(gridStep()) : tr("snap off");
    painter.drawText(rect().adjusted(8, 6, -8, -6), Qt::AlignTop | Qt::AlignLeft,
                     tr("%1 vertices · %2").arg(mDocument->points().size()).arg(mode));
}

void Canvas::paintUnderlay(QPainter& painter) const
{
    if (!underlayShown()) return;
    const QRectF& r = mUnderlayRect;
    const QRectF target(toWidget({r.left(), r.bottom()}), toWidget({r.right(), r.top()}));
    painter.save();
    painter.setOpacity(underlayOpacity);
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    painter.drawImage(target, mUnderlay);
    painter.restore();
}

void Canvas::paintGrid(QPainter& painter) const
{
    const double step = gridStep();
    const Vec2 low = toScene(QPointF(0, height()));
    const Vec2 high = toScene(QPointF(width(), 0));
    painter.setPen(QPen(minorGrid, 1.0));
    for (double x = std::floor(low.x / step) * step; x <= high.x; x += step) {
        const double px = toWidget({x, 0.0}).x();
        painter.drawLine(QPointF(px, 0), QPointF(px, height()));
    }
    for (double y = std::floor(low.y / step) * step; y <= high.y; y += step) {
        const double py = toWidget({0.0, y}).y();
        painter.drawLine(QPointF(0, py), QPointF(width(), py));
    }
    painter.setPen(QPen(axisColour, 1.2));
    painter.drawLine(QPointF(mOrigin.x(), 0), QPointF(mOrigin.x(), height()));
    painter.drawLine(QPointF(0, mOrigin.y()), QPointF(width(), mOrigin.y()));
}

void Canvas::paintHull(QPainter& painter) const
{
    const auto& points = mDocument->points();
    const int n = static_cast<int>(points.size());
    if (n == 0) return;
    QPolygonF polygon;
    for (Vec2 p : points) polygon << toWidget(p);
    if (mDocument->isMeshable()) {
        QPainterPath path;
        path.addPolygon(polygon);
        path.closeSubpath();
        painter.fillPath(path, fillColour);
    }
    const auto& bad = mDocument->validation().badEdges;
    const int edges = mDocument->isClosed() ? n : n - 1;
    for (int e = 0; e < edges; ++e) {
        const bool offending = std::binary_search(bad.begin(), bad.end(), e);
        painter.setPen(QPen(offending ? badColour : hullColour, offending ? 3.5 : 2.0));
        painter.drawLine(polygon[e], polygon[(e + 1) % n]);
    }
    if (!mDocument->isClosed() && mHover && mDragVertex < 0) {
        painter.setPen(QPen(hullColour, 1.0, Qt::DashLine));
        painter.drawLine(polygon[n - 1], toWidget(snapped(toScene(*mHover))));
    }
    for (int k = 0; k < n; ++k) {
        const bool selected = k == mSelected;
        painter.setPen(QPen(selected ? selectedColour : hullColour, 1.5));
        painter.setBrush(selected ? selectedColour : QColor(255, 255, 255));
        const double r = selected ? 6.0 : 4.5;
        painter.drawEllipse(polygon[k], r, r);
        if (k == 0 && !mDocument->isClosed() && n >= 3) {
            painter.setBrush(Qt::NoBrush);
            painter.setPen(QPen(QColor(40, 150, 60), 1.5));
            painter.drawEllipse(polygon[k], r + 4.0, r + 4.0);
        }
    }
    painter.setBrush(Qt::NoBrush);
}

} // namespace meko::editor
