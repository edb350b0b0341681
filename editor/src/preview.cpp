#include "preview.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <exception>

#include "meko/world.hpp"
#include "preview_scene.hpp"

namespace meko::editor {
namespace {

constexpr Integrator integrators[] = {
    Integrator::paper_euler, Integrator::euler, Integrator::symplectic_euler,
    Integrator::verlet,      Integrator::rk2,   Integrator::rk4};

QDoubleSpinBox* scaleBox(double value)
{
    auto* box = new QDoubleSpinBox;
    box->setRange(0.01, 100.0);
    box->setDecimals(2);
    box->setSingleStep(0.1);
    box->setValue(value);
    box->setPrefix(QStringLiteral("×"));
    box->setKeyboardTracking(false);
    return box;
}

struct Extent {
    Vec2 low;
    Vec2 high;
};

Extent extentOf(const Asset& asset)
{
    Extent e{asset.positions.front(), asset.positions.front()};
    for (Vec2 p : asset.positions) {
        e.low = {std::min(e.low.x, p.x), std::min(e.low.y, p.y)};
        e.high = {std::max(e.high.x, p.x), std::max(e.high.y, p.y)};
    }
    return e;
}

} // namespace

Preview::Preview(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* controls = new QHBoxLayout;
    mPlayButton = new QToolButton;
    mPlayButton->setText(tr("Play"));
    mPlayButton->setCheckable(true);
    auto* stepButton = new QToolButton;
    stepButton->setText(tr("Step"));
    auto* resetButton = new QToolButton;
    resetButton->setText(tr("Reset"));
    mIntegratorBox = new QComboBox;
    for (Integrator i : integrators)
        mIntegratorBox->addItem(QString::fromUtf8(to_string(i)), static_cast<int>(i));
    mIntegratorBox->setCurrentIndex(mIntegratorBox->findData(static_cast<int>(mIntegrator)));
    mDtBox = new QDoubleSpinBox;
    mDtBox->setRange(0.05, 100.0);
    mDtBox->setDecimals(3);
    mDtBox->setSuffix(tr(" ms"));
    mDtBox->setValue(mDt * 1000.0);
    mDtBox->setKeyboardTracking(false);
    mStiffnessBox = scaleBox(mStiffnessScale);
    mDampingBox = scaleBox(mDampingScale);
    for (QWidget* w : std::initializer_list<QWidget*>{mPlayButton, stepButton, resetButton})
        controls->addWidget(w);
    controls->addSpacing(12);
    controls->addWidget(new QLabel(tr("integrator")));
    controls->addWidget(mIntegratorBox);
    controls->addWidget(new QLabel(tr("dt")));
    controls->addWidget(mDtBox);
    controls->addWidget(new QLabel(tr("stiffness")));
    controls->addWidget(mStiffnessBox);
    controls->addWidget(new QLabel(tr("damping")));
    controls->addWidget(mDampingBox);
    controls->addStretch(1);
    mStatus = new QLabel;
    controls->addWidget(mStatus);
    layout->addLayout(controls);
    mScene = new PreviewScene;
    layout->addWidget(mScene, 1);

    mTimer.setInterval(16);
    connect(&mTimer, &QTimer::timeout, this, &Preview::tick);
    connect(mPlayButton, &QToolButton::toggled, this, [this](bool on) { on ? play() : pause(); });
    connect(stepButton, &QToolButton::clicked, this, &Preview::stepOnce);
    connect(resetButton, &QToolButton::clicked, this, &Preview::reset);
    connect(mIntegratorBox, &QComboBox::currentIndexChanged, this, &Preview::readControls);
    for (QDoubleSpinBox* box : {mDtBox, mStiffnessBox, mDampingBox})
        connect(box, &QDoubleSpinBox::valueChanged, this, &Preview::readControls);
    reset();
}

Preview::~Preview() = default;

void Preview::setBodies(std::vector<Asset> assets)
{
    mAssets = std::move(assets);
    reset();
}

void Preview::setIntegrator(Integrator integrator)
{
    mIntegratorBox->setCurrentIndex(mIntegratorBox->findData(static_cast<int>(integrator)));
}

void Preview::setTimeStep(double seconds)
{
    mDtBox->setValue(seconds * 1000.0);
}

void Preview::setStiffnessScale(double scale)
{
    mStiffnessBox->setValue(scale);
}

void Preview::setDampingScale(double scale)
{
    mDampingBox->setValue(scale);
}

void Preview::readControls()
{
    mIntegrator = static_cast<Integrator>(mIntegratorBox->currentData().toInt());
    mDt = mDtBox->value() / 1000.0;
    mStiffnessScale = mStiffnessBox->value();
    mDampingScale = mDampingBox->value();
    // World settings are fixed at creation: a new setting means a new world.
    reset();
}

void Preview::play()
{
    if (!mWorld) return;
    mFrameClock.start();
    mTimer.start();
    const QSignalBlocker blocker(mPlayButton);
    mPlayButton->setChecked(true);
}

void Preview::pause()
{
    mTimer.stop();
    const QSignalBlocker blocker(mPlayButton);
    mPlayButton->setChecked(false);
}

void Preview::stepOnce()
{
    pause();
    if (!mWorld) return;
    mWorld->step();
    mScene->update();
    mStatus->setText(tr("t = %1 s").arg(mWorld->time(), 0, 'f', 3));
    emit worldChanged();
}

void Preview::tick()
{
    // Real time, but a stalled frame (a breakpoint, a busy machine) must not become one huge step.
    const double frame = std::min(static_cast<double>(mFrameClock.restart()) / 1000.0, 0.05);
    mWorld->update(frame);
    mScene->update();
    mStatus->setText(tr("t = %1 s").arg(mWorld->time(), 0, 'f', 2));
    emit worldChanged();
}

void Preview::reset()
{
    const bool playing = isPlaying();
    mTimer.stop();
    mWorld.reset();
    std::vector<const Asset*> bodies;
    for (const Asset& a : mAssets)
        if (!a.positions.empty()) bodies.push_back(&a);
    if (bodies.empty()) {
        mScene->setWorld(nullptr, {}, tr("Generate a mesh to preview it."));
        mStatus->clear();
        emit worldChanged();
        return;
    }
    double size = 0.0;
    for (const Asset* a : bodies) {
        const Extent e = extentOf(*a);
        size = std::max({size, e.high.x - e.low.x, e.high.y - e.low.y});
    }
    const double gap = 0.5 * size;
    const double drop = dropHeightFactor * size;
    try {
        WorldDef def = default_world_def();
        def.integrator = mIntegrator;
        def.dt = mDt;
        mWorld = std::make_unique<World>(def);
        double x = 0.0;
        double top = 0.0;
        for (const Asset* a : bodies) {
            const Extent e = extentOf(*a);
            BodyDef body = default_body_def();
            // Rest positions are centred on the centre of mass: shift so the lowest point is at `drop`.
            body.position = {x - e.low.x, drop - e.low.y};
            body.stiffness_scale = mStiffnessScale;
            body.damping_scale = mDampingScale;
            mWorld->add_body(*a, body);
            top = std::max(top, drop + e.high.y - e.low.y);
            x += e.high.x - e.low.x + gap;
        }
        const double width = x - gap;
        const Vec2 ground[] = {{-gap - 10.0 * size, 0.0}, {width + gap + 10.0 * size, 0.0}};
        mWorld->add_obstacle(ground);
        const QRectF frame(-gap, -0.1 * size, width + 2.0 * gap, top + 0.3 * size);
        mScene->setWorld(mWorld.get(), frame, QString());
        mStatus->setText(tr("t = 0 s"));
    } catch (const std::exception& error) {
        mWorld.reset();
        mScene->setWorld(nullptr, {}, QString::fromStdString(error.what()));
        mStatus->clear();
    }
    emit worldChanged();
    if (playing) play();
}

} // namespace meko::editor
