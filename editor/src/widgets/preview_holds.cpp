#include "preview_holds.hpp"

#include <QPolygonF>

#include <algorithm>
#include <limits>
#include <span>

namespace meko::editor {

std::optional<BodyId> bodyAt(const World& world, Vec2 point)
{
    const std::span<const Body> bodies = world.bodies();
    for (auto body = bodies.rbegin(); body != bodies.rend(); ++body) {
        QPolygonF hull;
        for (std::uint32_t p : world.hull(body->id))
            hull << QPointF(world.position(p).x, world.position(p).y);
        if (hull.containsPoint(QPointF(point.x, point.y), Qt::OddEvenFill)) return body->id;
    }
    return std::nullopt;
}

std::uint32_t nearestParticle(const World& world, BodyId body, Vec2 point)
{
    const Body& b = world.body(body);
    std::uint32_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::uint32_t k = 0; k < b.particle_count; ++k) {
        const double d = length_squared(world.position(b.first_particle + k) - point);
        if (d < best) {
            best = d;
            nearest = k;
        }
    }
    return nearest;
}

bool PreviewHolds::startDrag(World& world, Vec2 point)
{
    endDrag(world);
    const std::optional<BodyId> body = bodyAt(world, point);
    if (!body) return false;
    mDrag = world.add_drag(*body, point);
    mTarget = point;
    return true;
}

void PreviewHolds::moveDrag(World& world, Vec2 target)
{
    const std::optional<AttachmentId> held = drag(world);
    if (!held) return;
    mTarget = target;
    world.move_drag(*held, target);
}

void PreviewHolds::endDrag(World& world)
{
    if (const std::optional<AttachmentId> held = drag(world)) world.end_drag(*held);
    mDrag.reset();
}

std::optional<AttachmentId> PreviewHolds::drag(const World& world) const
{
    if (!mDrag || !world.is_valid(*mDrag)) return std::nullopt; // its body may have been taken out
    return mDrag;
}

void PreviewHolds::togglePin(World& world, Vec2 point, double radius)
{
    forgetStalePins(world);
    if (const std::optional<std::size_t> pin = pinNear(world, point, radius)) {
        removePin(world, *pin);
        return;
    }
    const std::optional<BodyId> body = bodyAt(world, point);
    if (!body) return;
    const std::uint32_t particle = nearestParticle(world, *body, point);
    if (const std::optional<std::size_t> pin = pinOf(*body, particle)) {
        removePin(world, *pin);
        return;
    }
    mPins.push_back({world.add_pin(*body, particle), *body, particle});
}

void PreviewHolds::clear()
{
    mDrag.reset();
    mPins.clear();
}

void PreviewHolds::forgetStalePins(const World& world)
{
    std::erase_if(mPins, [&](const Pin& pin) { return !world.is_valid(pin.id); });
}

std::optional<std::size_t> PreviewHolds::pinNear(const World& world, Vec2 point, double radius) const
{
    std::optional<std::size_t> nearest;
    double best = radius;
    for (std::size_t k = 0; k < mPins.size(); ++k) {
        const double d = length(world.pin_target(mPins[k].id) - point);
        if (d <= best) {
            best = d;
            nearest = k;
        }
    }
    return nearest;
}

std::optional<std::size_t> PreviewHolds::pinOf(BodyId body, std::uint32_t particle) const
{
    for (std::size_t k = 0; k < mPins.size(); ++k)
        if (mPins[k].body == body && mPins[k].particle == particle) return k;
    return std::nullopt;
}

void PreviewHolds::removePin(World& world, std::size_t pin)
{
    world.destroy_pin(mPins[pin].id);
    mPins.erase(mPins.begin() + static_cast<std::ptrdiff_t>(pin));
}

} // namespace meko::editor
