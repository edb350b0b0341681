#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include <optional>
#include <vector>

#include "meko/asset.hpp"

namespace meko::editor {

// Draws one baked mesh: fill triangles, springs coloured by kind (hull, internal, external) and
// particles; optionally animates a floppy mode (a zero-energy deformation) on top of the rest
// shape.
class MeshView : public QWidget {
    Q_OBJECT

public:
    explicit MeshView(QWidget* parent = nullptr);

    // Shows `asset`, or a message when there is none.
    void setAsset(std::optional<Asset> asset, const QString& message);
    // The floppy mode to animate: one velocity per particle (empty = nothing to animate).
    void setFloppyMode(std::vector<Vec2> mode);
    // Starts or stops the floppy-mode animation.
    void setAnimating(bool animate);
    bool isAnimating() const { return mTimer.isActive(); }
    const std::optional<Asset>& asset() const { return mAsset; }

    QSize sizeHint() const override { return {360, 300}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::vector<Vec2> displayedPositions() const;

    std::optional<Asset> mAsset;
    QString mMessage;
    std::vector<Vec2> mMode;
    QTimer mTimer;
    QElapsedTimer mClock;
};

} // namespace meko::editor
