#pragma once

#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QWidget>

#include <optional>

#include "meko/vec2.hpp"

class QPainter;

namespace meko::editor {

class Document;

// The hull canvas. Left click adds a vertex to an open hull, on the first vertex closes it, on a
// closed hull's edge inserts one; dragging a vertex moves it (one undo step per drag); Delete
// removes the selected vertex. The wheel zooms around the cursor, the right or middle button
// pans. Scene y points up.
class Canvas : public QWidget {
    Q_OBJECT

public:
    explicit Canvas(Document* document, QWidget* parent = nullptr);

    // Sets the view: `scale` pixels per scene unit, `origin` the widget position of scene (0, 0).
    void setView(double scale, QPointF origin);
    double viewScale() const { return mScale; }
    QPointF viewOrigin() const { return mOrigin; }
    // Maps a scene point to widget pixels and back.
    QPointF toWidget(Vec2 point) const;
    Vec2 toScene(QPointF pixel) const;

    // Scene units between grid lines at the current zoom: 1, 2 or 5 times a power of ten, at
    // least 24 pixels apart.
    double gridStep() const;
    bool snapToGrid() const { return mSnap; }
    bool showGrid() const { return mShowGrid; }
    // Index of the selected vertex, -1 when none.
    int selectedVertex() const { return mSelected; }

    // The faded picture behind the hull (an imported image): it covers the scene rectangle
    // `sceneRect` (x from left() to right(), y up from top() to bottom()). A null image removes it.
    void setUnderlay(const QImage& image, QRectF sceneRect);
    bool hasUnderlay() const { return !mUnderlay.isNull(); }
    QRectF underlayRect() const { return mUnderlayRect; }
    bool underlayShown() const { return mUnderlayShown && hasUnderlay(); }

    QSize sizeHint() const override { return {480, 480}; }

public slots:
    void setSnapToGrid(bool snap);
    void setShowGrid(bool show);
    // Frames the whole hull (or the unit square when empty) with a margin, and keeps it framed
    // while the widget is resized until the user zooms or pans.
    void fitToView();
    // Zooms by `factor`, keeping the scene point under `anchor` (widget pixels) in place.
    void zoomBy(double factor, QPointF anchor);
    void deleteSelectedVertex();
    // Closes an open hull or reopens a closed one.
    void toggleClosed();
    void setUnderlayShown(bool shown);

signals:
    // The scene position under the cursor, for the status bar.
    void cursorMoved(double x, double y);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    struct EdgeHit {
        int edge = 0;
        Vec2 point;
    };
    int vertexAt(QPointF pixel) const;
    // The vertex at exactly `point` (scene units, up to rounding), -1 when none.
    int vertexAtScene(Vec2 point) const;
    std::optional<EdgeHit> edgeAt(QPointF pixel) const;
    Vec2 snapped(Vec2 point) const;
    void paintUnderlay(QPainter& painter) const;
    void paintGrid(QPainter& painter) const;
    void paintHull(QPainter& painter) const;

    Document* mDocument;
    double mScale = 100.0;
    QPointF mOrigin{240.0, 240.0};
    bool mSnap = true;
    bool mShowGrid = true;
    bool mAutoFit = true; // refit on resize until the user zooms or pans
    int mSelected = -1;
    int mDragVertex = -1;
    int mDragNumber = 0;
    bool mPanning = false;
    QPointF mPanLast;
    std::optional<QPointF> mHover;
    QImage mUnderlay;
    QRectF mUnderlayRect;
    bool mUnderlayShown = true;
};

} // namespace meko::editor
