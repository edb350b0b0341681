#pragma once

#include <QWidget>

#include <functional>

#include "meko/render_geometry.hpp"

namespace meko {
class World;
}
class QPainter;

namespace meko::editor {

// Draws a runtime World through the runtime's render geometry, as a game would: the ground and
// obstacles, each body's fill triangles, its internal and external springs by kind, and its drawn
// outline (the hull, or its springs bent by the body's perimeter or area keeping). The view frames
// the bodies' drop area so that it does not jump while they move.
class PreviewScene : public QWidget {
    Q_OBJECT

public:
    explicit PreviewScene(QWidget* parent = nullptr);

    // The world to draw (not owned; null draws a message) and the scene rectangle to frame (m).
    void setWorld(const World* world, QRectF frame, const QString& message);

    QSize sizeHint() const override { return {600, 260}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    void drawBodies(QPainter& painter, const std::function<QPointF(Vec2)>& map);

    const World* mWorld = nullptr;
    RenderGeometryBuilder mGeometry;
    QRectF mFrame;
    QString mMessage;
};

} // namespace meko::editor
