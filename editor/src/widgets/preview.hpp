#pragma once

#include <QElapsedTimer>
#include <QImage>
#include <QRectF>
#include <QTimer>
#include <QWidget>

#include <memory>
#include <vector>

#include "meko/asset.hpp"
#include "meko/scene.hpp"
#include "preview_holds.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QToolButton;

namespace meko::editor {

class PreviewScene;

// Live preview: drops each pane's body onto a ground line in the runtime World, side by side, one
// column per pane with `copies` bodies stacked in it that land on each other (body contact on),
// with integrator, time step, stiffness, damping, copies and body-contact controls and
// play / pause / step / drop another / reset. In the scene the mouse drags bodies and Ctrl+click
// pins particles; a reset lets go of everything.
class Preview : public QWidget {
    Q_OBJECT

public:
    explicit Preview(QWidget* parent = nullptr);
    ~Preview() override;

    // The bodies to drop, left to right; rebuilds the world (a reset) with them.
    // `keeping[k]` is how body k's outline is drawn (none when missing), `pictures[k]` the picture
    // of a textured body (none when missing or null).
    void setBodies(std::vector<Asset> assets, std::vector<ShapeKeeping> keeping = {},
                   std::vector<QImage> pictures = {});
    // The world being simulated; null when there are no bodies or the settings were rejected.
    const World* world() const { return mWorld.get(); }
    bool isPlaying() const { return mTimer.isActive(); }

    // Settings (also set by the controls).
    void setIntegrator(Integrator integrator);
    void setTimeStep(double seconds);
    void setStiffnessScale(double scale);
    void setDampingScale(double scale);
    // Bodies stacked in each pane's column (>= 1); rebuilds the world (a reset).
    void setCopies(int copies);
    int copies() const { return mCopies; }
    // Bodies collide with each other (WorldDef contact.bodies); rebuilds the world.
    void setBodyContact(bool on);
    bool bodyContact() const { return mBodyContact; }
    // Textured bodies are drawn with their sprite (else every body as its mesh).
    void setSpritesShown(bool shown);
    bool spritesShown() const;
    // The scene rectangle the view frames (m): the ground, the drop positions and every body.
    QRectF frame() const { return mFrame; }
    // The drag and the pins the mouse holds in the world.
    const PreviewHolds& holds() const { return mHolds; }

    // Height of the bodies' lowest rest point above the ground when dropped (m per body size).
    static constexpr double dropHeightFactor = 0.6;
    // Vertical gap between stacked copies at their drop positions (m per body size).
    static constexpr double stackGapFactor = 0.25;
    static constexpr int maxCopies = 50;
    // Time constant (simulated s) of the view shrinking onto the bodies as they settle.
    static constexpr double followSeconds = 0.5;
    // How near a Ctrl+click must be to a pinned particle to remove its pin (pixels).
    static constexpr double pinPickPixels = 8.0;

public slots:
    void play();
    void pause();
    // Advances one fixed step and pauses.
    void stepOnce();
    // Puts every body back at its drop position.
    void reset();
    // Drops one more copy of each pane's body into the running world, above the highest particle of
    // its column so that it lands on the others; one more copy after a reset.
    void dropAnother();
    // Takes the lowest copy of each pane's body out of the running world (World::destroy_body), so
    // that the ones stacked on it fall; keeps at least one copy.
    void takeOneOut();
    // The mouse, in world coordinates (m): grabs the body under `point` (World::add_drag), pulls it
    // toward `target`, lets go.
    void startDrag(Vec2 point);
    void moveDrag(Vec2 target);
    void endDrag();
    // Pins the particle under `point` at its position, or removes its pin (PreviewHolds::togglePin).
    void togglePin(Vec2 point);

signals:
    // The world advanced or was rebuilt.
    void worldChanged();

private:
    void tick();
    void readControls();
    void showTime(int decimals);
    // Frames every body: grows at once, shrinks smoothly towards mMinFrame over `seconds`.
    void followBodies(double seconds);
    // Adds a copy of column `column`'s body with its lowest point at height `bottom` (m); returns the
    // height of its highest point.
    double addCopy(std::size_t column, double bottom);

    std::vector<Asset> mAssets;
    std::vector<ShapeKeeping> mKeeping; // per asset
    std::vector<QImage> mPictures;      // per asset
    std::unique_ptr<World> mWorld;
    PreviewHolds mHolds;
    Integrator mIntegrator = Integrator::symplectic_euler;
    double mDt = 1.0 / 240.0;
    double mStiffnessScale = 1.0;
    double mDampingScale = 1.0;
    int mCopies = 1;
    bool mBodyContact = true;
    // Per column (pane body): its asset, the x of its centre of mass, and its size.
    std::vector<const Asset*> mColumns;
    std::vector<ShapeKeeping> mColumnKeeping;
    std::vector<double> mColumnX;
    std::vector<std::size_t> mColumnOfBody; // per body, in World::bodies() order: its column
    double mSize = 0.0;
    QRectF mFrame;
    QRectF mMinFrame; // the ground and one copy per column at its drop position
    QTimer mTimer;
    QElapsedTimer mFrameClock;

    QComboBox* mIntegratorBox = nullptr;
    QDoubleSpinBox* mDtBox = nullptr;
    QDoubleSpinBox* mStiffnessBox = nullptr;
    QDoubleSpinBox* mDampingBox = nullptr;
    QSpinBox* mCopiesBox = nullptr;
    QCheckBox* mBodyContactBox = nullptr;
    QCheckBox* mSpritesBox = nullptr;
    QToolButton* mPlayButton = nullptr;
    QLabel* mStatus = nullptr;
    PreviewScene* mScene = nullptr;
};

} // namespace meko::editor
