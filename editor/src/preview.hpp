#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include <memory>
#include <vector>

#include "meko/asset.hpp"
#include "meko/scene.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QToolButton;

namespace meko {
class World;
}

namespace meko::editor {

class PreviewScene;

// Live preview: drops each pane's body onto a ground line in the runtime World, side by side,
// with integrator, time step, stiffness and damping controls and play / pause / step / reset.
class Preview : public QWidget {
    Q_OBJECT

public:
    explicit Preview(QWidget* parent = nullptr);
    ~Preview() override;

    // The bodies to drop, left to right; rebuilds the world (a reset) with them.
    void setBodies(std::vector<Asset> assets);
    // The world being simulated; null when there are no bodies or the settings were rejected.
    const World* world() const { return mWorld.get(); }
    bool isPlaying() const { return mTimer.isActive(); }

    // Settings (also set by the controls).
    void setIntegrator(Integrator integrator);
    void setTimeStep(double seconds);
    void setStiffnessScale(double scale);
    void setDampingScale(double scale);

    // Height of the bodies' lowest rest point above the ground when dropped (m per body size).
    static constexpr double dropHeightFactor = 0.6;

public slots:
    void play();
    void pause();
    // Advances one fixed step and pauses.
    void stepOnce();
    // Puts every body back at its drop position.
    void reset();

signals:
    // The world advanced or was rebuilt.
    void worldChanged();

private:
    void tick();
    void readControls();

    std::vector<Asset> mAssets;
    std::unique_ptr<World> mWorld;
    Integrator mIntegrator = Integrator::symplectic_euler;
    double mDt = 1.0 / 240.0;
    double mStiffnessScale = 1.0;
    double mDampingScale = 1.0;
    QTimer mTimer;
    QElapsedTimer mFrameClock;

    QComboBox* mIntegratorBox = nullptr;
    QDoubleSpinBox* mDtBox = nullptr;
    QDoubleSpinBox* mStiffnessBox = nullptr;
    QDoubleSpinBox* mDampingBox = nullptr;
    QToolButton* mPlayButton = nullptr;
    QLabel* mStatus = nullptr;
    PreviewScene* mScene = nullptr;
};

} // namespace meko::editor
