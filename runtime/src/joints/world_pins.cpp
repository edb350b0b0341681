// Pins: a particle moved kinematically along a straight line to its target over each step. While
// pinned its inverse mass is 0, so every integrator treats it as infinitely heavy: springs, the gas,
// contacts and attachments do not move it, and it gets no gravity (joint.hpp).

#include <cmath>
#include <string>

#include "meko/error.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

void check_target(Vec2 target)
{
    if (!std::isfinite(target.x) || !std::isfinite(target.y))
        throw Error("world", "pin.target", "must be finite");
}

} // namespace

PinId WorldState::add_pin(std::uint32_t index, std::uint32_t particle, std::optional<Vec2> target)
{
    const Body& body = mBodies[index];
    if (particle >= body.particle_count)
        throw Error("world", "pin.particle",
                    std::to_string(particle) + " is out of range (the body has " +
                        std::to_string(body.particle_count) + " particles)");
    Pin pin;
    pin.particle = body.first_particle + particle;
    pin.body = index;
    for (const Pin& other : mJoints.pins) {
        if (other.particle == pin.particle)
            throw Error("world", "pin.particle", std::to_string(particle) + " is pinned already");
    }
    pin.from = pin.to = pin.target = position(pin.particle);
    if (target) {
        check_target(*target);
        pin.to = *target;
    }
    const auto [slot, generation] = mJoints.pin_slots.take(static_cast<std::uint32_t>(mJoints.pins.size()));
    pin.id = PinId{slot, generation, mWorldNumber};
    mJoints.pins.push_back(pin);
    mInvMass[pin.particle] = 0.0;
    wake_island(index);
    return pin.id;
}

void WorldState::move_pin(std::uint32_t index, Vec2 target)
{
    check_target(target);
    Pin& pin = mJoints.pins[index];
    if (target == pin.to) return;
    pin.to = target;
    wake_island(pin.body);
    mSleep.timer[pin.body] = 0.0;
}

void WorldState::destroy_pin(std::uint32_t index)
{
    const Pin gone = mJoints.pins[index];
    mInvMass[gone.particle] = 1.0 / mMass[gone.particle];
    mJoints.pin_slots.remove(mJoints.pins, index);
    wake_island(gone.body);
}

bool WorldState::is_valid(PinId id) const
{
    return id.world == mWorldNumber && mJoints.pin_slots.holds(id.slot, id.generation);
}

std::uint32_t WorldState::pin_index(PinId id) const
{
    if (is_valid(id)) return mJoints.pin_slots.index[id.slot];
    const char* problem = id.generation == 0         ? "is null (no pin)"
                          : id.world != mWorldNumber ? "belongs to another world"
                                                     : "names a destroyed pin";
    throw Error("world",
                "pin id (slot " + std::to_string(id.slot) + ", generation " + std::to_string(id.generation) +
                    ")",
                problem);
}

// Before an integrator step of h that ends `travel` (in (0, 1]) of the way through this step's pin
// motion: each awake pinned particle gets the velocity that takes it to its target.
void WorldState::begin_pin_substep(double travel, double h)
{
    for (Pin& pin : mJoints.pins) {
        if (mSleep.asleep[pin.body]) continue;
        pin.target = travel >= 1.0 ? pin.to : pin.from + (pin.to - pin.from) * travel;
        pin.velocity = (pin.target - position(pin.particle)) * (1.0 / h);
        mVX[pin.particle] = pin.velocity.x;
        mVY[pin.particle] = pin.velocity.y;
        if (!mScratch.dvx.empty())
            mScratch.dvx[pin.particle] = mScratch.dvy[pin.particle] = 0.0; // implicit-euler
        if (travel >= 1.0) pin.from = pin.to;
    }
}

// After the step (contacts included): each pinned particle exactly at its target, at its velocity.
void WorldState::hold_pins()
{
    for (const Pin& pin : mJoints.pins) {
        if (mSleep.asleep[pin.body]) continue;
        mX[pin.particle] = pin.target.x;
        mY[pin.particle] = pin.target.y;
        mVX[pin.particle] = pin.velocity.x;
        mVY[pin.particle] = pin.velocity.y;
    }
}

} // namespace meko
