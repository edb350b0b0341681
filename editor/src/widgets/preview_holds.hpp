#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "meko/world.hpp"

namespace meko::editor {

// What the mouse holds in the preview's world (docs/editor.md, "Dragging and pinning"): at most one
// drag pulling a body toward the cursor (World::add_drag), and particles pinned where they were
// (World::add_pin). Ids whose body was taken out of the world are stale and ignored.
class PreviewHolds {
public:
    struct Pin {
        PinId id;
        BodyId body;
        std::uint32_t particle = 0; // the body's own index
    };

    // Grabs the body under `point` (m) with a drag whose target starts there; false when no body's
    // hull contains the point. Ends a drag already held.
    bool startDrag(World& world, Vec2 point);
    // Moves the drag's target (m); nothing without a drag.
    void moveDrag(World& world, Vec2 target);
    void endDrag(World& world);
    // Removes the pin of the particle under `point` (a pin within `radius` m of it, or the pinned
    // particle nearest to it in the body under it); otherwise pins the particle of the body under it
    // nearest to it, at its current position. Nothing when there is neither.
    void togglePin(World& world, Vec2 point, double radius);
    // Forgets every hold, for a world that is gone (a reset).
    void clear();

    // The drag held now, valid in `world`.
    std::optional<AttachmentId> drag(const World& world) const;
    // Where the drag pulls (m).
    Vec2 target() const { return mTarget; }
    const std::vector<Pin>& pins() const { return mPins; }

private:
    void forgetStalePins(const World& world);
    // The pin nearest to `point` within `radius` (m), as an index into mPins.
    std::optional<std::size_t> pinNear(const World& world, Vec2 point, double radius) const;
    // The pin of a body's particle, as an index into mPins.
    std::optional<std::size_t> pinOf(BodyId body, std::uint32_t particle) const;
    void removePin(World& world, std::size_t pin);

    std::optional<AttachmentId> mDrag;
    Vec2 mTarget;
    std::vector<Pin> mPins;
};

// The body whose current hull contains `point` (m), the last of World::bodies() (drawn on top) when
// several do.
std::optional<BodyId> bodyAt(const World& world, Vec2 point);
// The particle of `body` nearest to `point` (the body's own index).
std::uint32_t nearestParticle(const World& world, BodyId body, Vec2 point);

} // namespace meko::editor
