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

// Draws a runtime World through the runtime's render geometry, as a game would: the ground and
// obstacles, each body's fill triangles, its internal and external springs by kind, and its drawn
// outline (the hull, or its springs bent by the body's perimeter or area keeping); or, with sprites
// shown, each textured body's picture mapped triangle by triangle onto its moving mesh. The view frames
// the bodies' drop area so that it does not jump while they move.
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

    QSize sizeHint() const override { return {600, 260}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    void drawBodies(QPainter& painter, const std::function<QPointF(Vec2)>& map);
    // The sprite body `body` is drawn with; null when it is drawn as its mesh.
    const Sprite* spriteOfBody(std::size_t body) const;
    void drawSprite(QPainter& painter, const std::function<QPointF(Vec2)>& map, const BodyRenderRange& body,
                    const Sprite& sprite);

    const World* mWorld = nullptr;
    RenderGeometryBuilder mGeometry;
    QRectF mFrame;
    QString mMessage;
    std::vector<Sprite> mColumnSprites;
    const std::vector<std::size_t>* mColumnOfBody = nullptr;
    bool mSpritesShown = true;
};

} // namespace meko::editor
