#include "preview.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <span>

#include "flow_layout.hpp"
#include "meko/world.hpp"
#include "preview_scene.hpp"

namespace meko::editor {
namespace {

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
    auto* controls = new FlowLayout;
    mPlayButton = new QToolButton;
    mPlayButton->setText(tr("Play"));
    mPlayButton->setCheckable(true);
    mPlayButton->setObjectName("playButton");
    auto* stepButton = new QToolButton;
    stepButton->setText(tr("Step"));
    auto* resetButton = new QToolButton;
    resetButton->setText(tr("Reset"));
    auto* dropButton = new QToolButton;
    dropButton->setText(tr("Drop another"));
    dropButton->setObjectName("dropAnotherButton");
    dropButton->setToolTip(tr("Drop one more copy of each body onto the pile"));
    auto* takeButton = new QToolButton;
    takeButton->setText(tr("Take one out"));
    takeButton->setObjectName("takeOneOutButton");
    takeButton->setToolTip(tr("Remove the lowest copy of each body: the ones on it fall"));
    mCopiesBox = new QSpinBox;
    mCopiesBox->setObjectName("copiesBox");
    mCopiesBox->setRange(1, maxCopies);
    mCopiesBox->setValue(mCopies);
    mCopiesBox->setKeyboardTracking(false);
    mCopiesBox->setToolTip(tr("Copies of each body, stacked at the start"));
    mBodyContactBox = new QCheckBox(tr("body contact"));
    mBodyContactBox->setObjectName("bodyContactBox");
    mBodyContactBox->setChecked(mBodyContact);
    mBodyContactBox->setToolTip(tr("Bodies collide with each other"));
    mSpritesBox = new QCheckBox(tr("sprites"));
    mSpritesBox->setObjectName("spritesBox");
    mSpritesBox->setChecked(true);
    mSpritesBox->setToolTip(tr("Draw textured bodies with their picture (off: their mesh)"));
    mIntegratorBox = new QComboBox;
    for (Integrator i : all_integrators())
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
    // The controls flow onto more rows in a narrow dock; each caption flows with its field.
    controls->addWidget(FlowLayout::group({mPlayButton, stepButton, resetButton}));
    controls->addWidget(FlowLayout::group({dropButton, takeButton}));
    controls->addWidget(FlowLayout::group({new QLabel(tr("integrator")), mIntegratorBox}));
    controls->addWidget(FlowLayout::group({new QLabel(tr("dt")), mDtBox}));
    controls->addWidget(FlowLayout::group({new QLabel(tr("stiffness")), mStiffnessBox}));
    controls->addWidget(FlowLayout::group({new QLabel(tr("damping")), mDampingBox}));
    controls->addWidget(FlowLayout::group({new QLabel(tr("copies")), mCopiesBox}));
    controls->addWidget(mBodyContactBox);
    controls->addWidget(mSpritesBox);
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
    connect(dropButton, &QToolButton::clicked, this, &Preview::dropAnother);
    connect(takeButton, &QToolButton::clicked, this, &Preview::takeOneOut);
    connect(mCopiesBox, &QSpinBox::valueChanged, this, &Preview::readControls);
    connect(mBodyContactBox, &QCheckBox::toggled, this, &Preview::readControls);
    connect(mSpritesBox, &QCheckBox::toggled, mScene, &PreviewScene::setSpritesShown);
    connect(mScene, &PreviewScene::dragStarted, this, &Preview::startDrag);
    connect(mScene, &PreviewScene::dragMoved, this, &Preview::moveDrag);
    connect(mScene, &PreviewScene::dragEnded, this, &Preview::endDrag);
    connect(mScene, &PreviewScene::pinClicked, this, &Preview::togglePin);
    mScene->setHolds(&mHolds);
    connect(mIntegratorBox, &QComboBox::currentIndexChanged, this, &Preview::readControls);
    for (QDoubleSpinBox* box : {mDtBox, mStiffnessBox, mDampingBox})
        connect(box, &QDoubleSpinBox::valueChanged, this, &Preview::readControls);
    reset();
}

Preview::~Preview() = default;

void Preview::setBodies(std::vector<Asset> assets, std::vector<ShapeKeeping> keeping,
                        std::vector<QImage> pictures)
{
    mAssets = std::move(assets);
    mKeeping = std::move(keeping);
    mKeeping.resize(mAssets.size(), ShapeKeeping::none);
    mPictures = std::move(pictures);
    mPictures.resize(mAssets.size());
    reset();
}

void Preview::setSpritesShown(bool shown)
{
    mSpritesBox->setChecked(shown);
}

bool Preview::spritesShown() const
{
    return mSpritesBox->isChecked();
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

void Preview::setCopies(int copies)
{
    mCopiesBox->setValue(copies);
}

void Preview::setBodyContact(bool on)
{
    mBodyContactBox->setChecked(on);
}

void Preview::readControls()
{
    mIntegrator = static_cast<Integrator>(mIntegratorBox->currentData().toInt());
    mDt = mDtBox->value() / 1000.0;
    mStiffnessScale = mStiffnessBox->value();
    mDampingScale = mDampingBox->value();
    mCopies = mCopiesBox->value();
    mBodyContact = mBodyContactBox->isChecked();
    // World settings are fixed at creation: a new setting means a new world.
    reset();
}

void Preview::play()
{
    if (!mWorld) {
        // Nothing to run yet: the button must not stay pressed, or the next press would pause.
        const QSignalBlocker blocker(mPlayButton);
        mPlayButton->setChecked(false);
        mStatus->setText(tr("Nothing to play: no mesh yet (draw and close a valid hull)."));
        return;
    }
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
    followBodies(mWorld->def().dt);
    showTime(3);
    emit worldChanged();
}

void Preview::tick()
{
    // Real time, but a stalled frame (a breakpoint, a busy machine) must not become one huge step.
    const double frame = std::min(static_cast<double>(mFrameClock.restart()) / 1000.0, 0.05);
    mWorld->update(frame);
    followBodies(frame);
    showTime(2);
    emit worldChanged();
}

void Preview::followBodies(double seconds)
{
    // Scene y points up: the rectangle's top() is its lowest y, bottom() its highest.
    double left = mMinFrame.left(), right = mMinFrame.right();
    double low = mMinFrame.top(), high = mMinFrame.bottom();
    const World& world = *mWorld;
    const double margin = 0.2 * mSize;
    for (std::uint32_t b = 0; b < world.bodies().size(); ++b) {
        const Box box = world.bounding_box(world.bodies()[b].id);
        if (!std::isfinite(box.min.x) || !std::isfinite(box.min.y) || !std::isfinite(box.max.x) ||
            !std::isfinite(box.max.y))
            continue;
        left = std::min(left, box.min.x - margin);
        right = std::max(right, box.max.x + margin);
        low = std::min(low, box.min.y - margin);
        high = std::max(high, box.max.y + margin);
    }
    // Grows at once to keep every body in view; shrinks smoothly (time constant followSeconds) as
    // the pile settles, so the view never jumps.
    const double keep = std::exp(-seconds / followSeconds);
    auto follow = [keep](double now, double target, bool grows) {
        return grows ? target : target + (now - target) * keep;
    };
    const double newLeft = follow(mFrame.left(), left, left < mFrame.left());
    const double newRight = follow(mFrame.right(), right, right > mFrame.right());
    const double newLow = follow(mFrame.top(), low, low < mFrame.top());
    const double newHigh = follow(mFrame.bottom(), high, high > mFrame.bottom());
    mFrame = QRectF(newLeft, newLow, newRight - newLeft, newHigh - newLow);
    mScene->setWorld(mWorld.get(), mFrame, QString());
}

void Preview::showTime(int decimals)
{
    // Substeps are automatic (the world's default): show how many the bodies need.
    const QString time =
        tr("t = %1 s, %2 substeps").arg(mWorld->time(), 0, 'f', decimals).arg(mWorld->substeps());
    mStatus->setText(mWorld->def().contact.bodies
                         ? tr("%1, %2 body contacts").arg(time).arg(mWorld->last_body_contacts())
                         : time);
}

void Preview::reset()
{
    const bool playing = isPlaying();
    mTimer.stop();
    mHolds.clear(); // the drag and the pins go with the world
    mWorld.reset();
    mColumns.clear();
    mColumnKeeping.clear();
    mColumnX.clear();
    mColumnOfBody.clear();
    mFrame = QRectF();
    mMinFrame = QRectF();
    std::vector<Sprite> sprites;
    for (std::size_t k = 0; k < mAssets.size(); ++k)
        if (!mAssets[k].positions.empty()) {
            mColumns.push_back(&mAssets[k]);
            mColumnKeeping.push_back(mKeeping[k]);
            sprites.push_back(spriteOf(mAssets[k], mPictures[k]));
        }
    mScene->setSprites(std::move(sprites), &mColumnOfBody);
    if (mColumns.empty()) {
        mScene->setWorld(nullptr, {}, tr("Generate a mesh to preview it."));
        mStatus->clear();
        emit worldChanged();
        return;
    }
    mSize = 0.0;
    for (const Asset* a : mColumns) {
        const Extent e = extentOf(*a);
        mSize = std::max({mSize, e.high.x - e.low.x, e.high.y - e.low.y});
    }
    const double gap = 0.5 * mSize;
    const double drop = dropHeightFactor * mSize;
    try {
        WorldDef def = default_world_def();
        def.integrator = mIntegrator;
        def.dt = mDt;
        // The copies in a column land on each other: body contact is the point of the pile.
        def.contact.bodies = mBodyContact;
        mWorld = std::make_unique<World>(def);
        double x = 0.0;
        for (const Asset* a : mColumns) {
            const Extent e = extentOf(*a);
            // Rest positions are centred on the centre of mass: shift so the lowest point is at x.
            mColumnX.push_back(x - e.low.x);
            x += e.high.x - e.low.x + gap;
        }
        // Copy by copy, left to right.
        std::vector<double> bottom(mColumns.size(), drop);
        double top = 0.0;
        for (int copy = 0; copy < mCopies; ++copy) {
            for (std::size_t c = 0; c < mColumns.size(); ++c) {
                const double high = addCopy(c, bottom[c]);
                bottom[c] = high + stackGapFactor * mSize;
                top = std::max(top, high);
            }
        }
        const double width = x - gap;
        const Vec2 ground[] = {{-gap - 10.0 * mSize, 0.0}, {width + gap + 10.0 * mSize, 0.0}};
        mWorld->add_obstacle(ground);
        // The frame of one copy per column, and the frame of every copy at its drop position.
        double single = 0.0;
        for (const Asset* a : mColumns)
            single = std::max(single, drop + extentOf(*a).high.y - extentOf(*a).low.y);
        mMinFrame = QRectF(-gap, -0.1 * mSize, width + 2.0 * gap, single + 0.3 * mSize);
        mFrame = QRectF(-gap, -0.1 * mSize, width + 2.0 * gap, top + 0.3 * mSize);
        mScene->setWorld(mWorld.get(), mFrame, QString());
        mStatus->setText(tr("t = 0 s"));
    } catch (const std::exception& error) {
        mWorld.reset();
        mFrame = QRectF();
        mScene->setWorld(nullptr, {}, QString::fromStdString(error.what()));
        mStatus->clear();
    }
    emit worldChanged();
    if (playing) play();
}

double Preview::addCopy(std::size_t column, double bottom)
{
    const Asset& asset = *mColumns[column];
    const Extent e = extentOf(asset);
    BodyDef body = default_body_def();
    body.position = {mColumnX[column], bottom - e.low.y};
    body.stiffness_scale = mStiffnessScale;
    body.damping_scale = mDampingScale;
    body.shape_keeping = mColumnKeeping[column];
    mWorld->add_body(asset, body);
    mColumnOfBody.push_back(column);
    return bottom + e.high.y - e.low.y;
}

void Preview::dropAnother()
{
    if (!mWorld || mColumns.empty() || mCopies >= maxCopies) return;
    const std::size_t columns = mColumns.size();
    // The highest particle of each column now: the new copy starts a gap above it.
    std::vector<double> high(columns, 0.0);
    const World& world = *mWorld;
    for (std::uint32_t b = 0; b < world.bodies().size(); ++b) {
        const Body& body = world.bodies()[b];
        for (std::uint32_t p = body.first_particle; p < body.first_particle + body.particle_count; ++p)
            if (std::isfinite(world.positions_y()[p]))
                high[mColumnOfBody[b]] = std::max(high[mColumnOfBody[b]], world.positions_y()[p]);
    }
    try {
        for (std::size_t c = 0; c < columns; ++c) addCopy(c, std::max(high[c], 0.0) + stackGapFactor * mSize);
        followBodies(0.0); // the view grows at once to frame the new copies
    } catch (const std::exception& error) {
        mStatus->setText(QString::fromStdString(error.what()));
        return;
    }
    mCopies += 1;
    const QSignalBlocker blocker(mCopiesBox);
    mCopiesBox->setValue(mCopies);
    emit worldChanged();
}

void Preview::takeOneOut()
{
    if (!mWorld || mColumns.empty() || mCopies <= 1) return;
    // The lowest body of each column (by its bounding box), then out they go, last index first.
    std::vector<std::size_t> lowest(mColumns.size(), 0);
    std::vector<double> lowestY(mColumns.size(), std::numeric_limits<double>::infinity());
    const std::span<const Body> bodies = mWorld->bodies();
    for (std::size_t b = 0; b < bodies.size(); ++b) {
        const double y = mWorld->bounding_box(bodies[b].id).min.y;
        const std::size_t column = mColumnOfBody[b];
        if (y < lowestY[column]) {
            lowestY[column] = y;
            lowest[column] = b;
        }
    }
    std::sort(lowest.begin(), lowest.end());
    for (auto k = lowest.rbegin(); k != lowest.rend(); ++k) {
        mWorld->destroy_body(mWorld->bodies()[*k].id);
        mColumnOfBody.erase(mColumnOfBody.begin() + static_cast<std::ptrdiff_t>(*k));
    }
    mCopies -= 1;
    const QSignalBlocker blocker(mCopiesBox);
    mCopiesBox->setValue(mCopies);
    emit worldChanged();
}

void Preview::startDrag(Vec2 point)
{
    if (!mWorld) return;
    if (mHolds.startDrag(*mWorld, point)) mScene->update();
}

void Preview::moveDrag(Vec2 target)
{
    if (!mWorld) return;
    mHolds.moveDrag(*mWorld, target);
    mScene->update();
}

void Preview::endDrag()
{
    if (!mWorld) return;
    mHolds.endDrag(*mWorld);
    mScene->update();
}

void Preview::togglePin(Vec2 point)
{
    if (!mWorld) return;
    const double scale = mScene->pixelsPerMetre();
    mHolds.togglePin(*mWorld, point, scale > 0.0 ? pinPickPixels / scale : 0.0);
    mScene->update();
}

} // namespace meko::editor
