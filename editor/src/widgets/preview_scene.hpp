#pragma once

#include <QWidget>

#include <functional>
#include <vector>

#include "meko/render_geometry.hpp"
#include "sprite_drawing.hpp"

namespace meko {
class World;
}
class QPainter;

namespace meko::editor {

class PreviewHolds;

// Draws a runtime World through the runtime's render geometry, as a game would: the ground and
// obstacles, each body's fill triangles, its internal and external springs by kind, and its drawn
// outline (the hull, or its springs bent by the body's perimeter or area keeping); or, with sprites
// shown, each textured body's picture mapped triangle by triangle onto its moving mesh; over them, the
// pinned particles and the line of a drag. The view frames the bodies' drop area so that it does not
// jump while they move. The left mouse button drags, Ctrl+click pins: the scene reports where (m).
class PreviewScene : public QWidget {
    Q_OBJECT

public:
    explicit PreviewScene(QWidget* parent = nullptr);

    // The world to draw (not owned; null draws a message) and the scene rectangle to frame (m).
    void setWorld(const World* world, QRectF frame, const QString& message);

    // Each column's sprite (a null picture: none) and the column of each body in World::bodies()
    // order (not owned; it follows bodies dropped in and taken out).
    void setSprites(std::vector<Sprite> columnSprites, const std::vector<std::size_t>* columnOfBody);
    // Whether bodies with a sprite are drawn with it (else as their mesh).
    void setSpritesShown(bool shown);
    bool spritesShown() const { return mSpritesShown; }

    // The drag and pins to draw (not owned; null draws none).
    void setHolds(const PreviewHolds* holds);

    // The view transform: a world point (m) to the widget's pixels and back, and its scale.
    QPointF toPixel(Vec2 point) const;
    Vec2 toWorld(QPointF pixel) const;
    double pixelsPerMetre() const;

    QSize sizeHint() const override { return {600, 260}; }

signals:
    // The left button went down at `point` (m) without Ctrl, the mouse moved, the button came up.
    void dragStarted(Vec2 point);
    void dragMoved(Vec2 point);
    void dragEnded();
    // Ctrl + left click at `point` (m).
    void pinClicked(Vec2 point);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    void drawBodies(QPainter& painter, const std::function<QPointF(Vec2)>& map);
    // The sprite body `body` is drawn with; null when it is drawn as its mesh.
    const Sprite* spriteOfBody(std::size_t body) const;
    void drawSprite(QPainter& painter, const std::function<QPointF(Vec2)>& map, const BodyRenderRange& body,
                    const Sprite& sprite);
    void drawHolds(QPainter& painter);
    // Where the frame's corner (left, bottom in the scene) is drawn, in pixels.
    QPointF viewOffset() const;

    const World* mWorld = nullptr;
    RenderGeometryBuilder mGeometry;
    QRectF mFrame;
    QString mMessage;
    std::vector<Sprite> mColumnSprites;
    const std::vector<std::size_t>* mColumnOfBody = nullptr;
    bool mSpritesShown = true;
    const PreviewHolds* mHolds = nullptr;
};

} // namespace meko::editor
