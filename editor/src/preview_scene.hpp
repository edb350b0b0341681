#pragma once

#include <QWidget>

namespace meko {
class World;
}

namespace meko::editor {

// Draws a runtime World: the ground and obstacles, each body's fill triangles, springs by kind and
// particles. The view frames the bodies' drop area so that it does not jump while they move.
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
    const World* mWorld = nullptr;
    QRectF mFrame;
    QString mMessage;
};

} // namespace meko::editor
