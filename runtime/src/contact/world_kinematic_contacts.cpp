// Kinematic obstacles in the step: each substep moves every kinematic polyline from where it is to
// where the game wants it by the substep's end (its end points linearly), and particles meet those
// moving segments after the static pass (meko/internal/moving_collision.hpp). A world without
// kinematic obstacles never comes here.

#include <algorithm>
#include <atomic>
#include <cmath>

#include "meko/internal/collision.hpp"
#include "world/particle_bounds.hpp"
#include "world/task_pool.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

constexpr std::size_t body_grain = 16; // bodies per chunk, as the static pass

bool boxes_touch(const double* a, const Box& b)
{
    return a[0] <= b.max.x && a[2] >= b.min.x && a[1] <= b.max.y && a[3] >= b.min.y;
}

ObstaclePlacement between(const ObstaclePlacement& a, const ObstaclePlacement& b, double travel)
{
    return {a.position + (b.position - a.position) * travel, a.angle + (b.angle - a.angle) * travel};
}

} // namespace

void WorldState::place_kinematic(const KinematicPolyline& k, const ObstaclePlacement& at,
                                 std::vector<Segment>& segments)
{
    segments.clear();
    const double c = std::cos(at.angle), s = std::sin(at.angle);
    const auto place = [&](Vec2 p) { return at.position + Vec2{c * p.x - s * p.y, s * p.x + c * p.y}; };
    for (std::size_t i = 0; i + 1 < k.local.size(); ++i)
        segments.push_back({place(k.local[i]), place(k.local[i + 1])});
}

// travel: how far through a set_obstacle_transform's motion this substep ends, as for pins.
void WorldState::begin_kinematic_substep(double travel, double h)
{
    MovingObstacles& moving = mKinematic.moving;
    moving.clear();
    moving.duration = h;
    mKinematic.corner_start.clear();
    mKinematic.corner_end.clear();
    for (KinematicPolyline& k : mKinematic.polylines) {
        const ObstaclePlacement start = k.placement;
        ObstaclePlacement end;
        if (k.pending) {
            end = travel >= 1.0 ? k.to : between(k.from, k.to, travel);
            k.pending = travel < 1.0;
        } else {
            end = {start.position + k.velocity * h, start.angle + k.angular_velocity * h};
        }
        place_kinematic(k, start, mKinematic.start);
        place_kinematic(k, end, mKinematic.end);
        const double turn = end.angle - start.angle;
        moving.motions.push_back({start.position, end.position, std::cos(turn), std::sin(turn)});
        const std::size_t first = moving.segments.size();
        for (std::size_t i = 0; i < mKinematic.start.size(); ++i)
            moving.add({mKinematic.start[i], mKinematic.end[i]});
        mObstacles.place_moving_polyline(k.polyline, mKinematic.end);
        for (const std::uint32_t i : k.corners) { // the segments' own end points
            const bool last = i + 1 == k.local.size();
            if (mKinematic.start.empty()) break;
            mKinematic.corner_start.push_back(last ? mKinematic.start[i - 1].b : mKinematic.start[i].a);
            mKinematic.corner_end.push_back(last ? mKinematic.end[i - 1].b : mKinematic.end[i].a);
        }
        k.placement = end;
        const bool moved = end.position != start.position || end.angle != start.angle;
        if (!moved || mSleep.sleeping == 0) continue;
        // What sleeps near it wakes: the box of its motion grown by the contact reach.
        Box swept{{INFINITY, INFINITY}, {-INFINITY, -INFINITY}};
        for (std::size_t i = first; i < moving.segments.size(); ++i) {
            const double* b = &moving.boxes[4 * i];
            swept = {{std::min(swept.min.x, b[0]), std::min(swept.min.y, b[1])},
                     {std::max(swept.max.x, b[2]), std::max(swept.max.y, b[3])}};
        }
        const double around[4] = {swept.min.x - mContacts.reach, swept.min.y - mContacts.reach,
                                  swept.max.x + mContacts.reach, swept.max.y + mContacts.reach};
        for (std::uint32_t body = 0; body < mBodies.size(); ++body) {
            if (!mSleep.asleep[body]) continue;
            const Body& b = mBodies[body];
            const ParticleBounds bounds =
                particle_bounds(&mX[b.first_particle], &mY[b.first_particle], &mX[b.first_particle],
                                &mY[b.first_particle], b.particle_count);
            if (boxes_touch(around, bounds.end)) wake(body);
        }
    }
}

// The static pass, then the moving segments, body by body.
std::size_t WorldState::resolve_kinematic_contacts(double drift)
{
    std::atomic<std::uint32_t> contacts{0};
    std::atomic<std::size_t> clear{0};
    mPool->parallel_for(mBodies.size(), mPool->grain_for(mBodies.size(), body_grain),
                        [&](std::size_t begin, std::size_t end, unsigned) {
                            std::uint32_t found = 0;
                            std::size_t skipped = 0;
                            for (std::size_t index = begin; index < end; ++index) {
                                found += resolve_body_obstacle_contacts(index, drift);
                                found += resolve_body_kinematic_contacts(index);
                                skipped += mObstacleContact.clear_step[index] == mStepCount;
                            }
                            contacts.fetch_add(found);
                            clear.fetch_add(skipped);
                        });
    mLastContacts = contacts.load();
    return clear.load();
}

std::uint32_t WorldState::resolve_body_kinematic_contacts(std::size_t index)
{
    const MovingObstacles& moving = mKinematic.moving;
    if (mSleep.asleep[index] || moving.empty()) return 0;
    const Body& body = mBodies[index];
    const std::uint32_t first = body.first_particle;
    const std::uint32_t end = first + body.particle_count;
    const double reach = std::max(mDef.contact.resting_distance, mContacts.reach);
    const ParticleBounds bounds = particle_bounds(&mScratch.x0[first], &mScratch.y0[first], &mX[first],
                                                  &mY[first], body.particle_count);
    const bool finite = all_finite(&mX[first], &mY[first], &mVX[first], &mVY[first], body.particle_count);
    const Box around = grown(bounds.swept, reach);
    bool near = !finite, near_moved = false;
    for (std::size_t k = 0; k < moving.segments.size(); ++k) {
        if (!boxes_touch(&moving.boxes[4 * k], around)) continue;
        near = true;
        const MovingSegment& s = moving.segments[k];
        near_moved = near_moved || s.from.a != s.to.a || s.from.b != s.to.b;
    }
    if (!near) return 0;
    // Riding an obstacle that moves, however slowly, is not rest: no sleep (it would zero the
    // velocity the ride gave, and the next substep's wake-up would start the ride over).
    if (near_moved) mSleep.timer[index] = 0.0;
    Vec2 weighted;
    double mass = 0.0;
    for (std::uint32_t p = first; p < end; ++p) {
        weighted += Vec2{mScratch.x0[p], mScratch.y0[p]} * mMass[p];
        mass += mMass[p];
    }
    const Vec2 reference = mass > 0.0 ? weighted / mass : Vec2{mScratch.x0[first], mScratch.y0[first]};
    mObstacleContact.start_centres[index] = reference;
    const double resting = mDef.contact.resting_distance;
    std::uint32_t contacts = 0;
    bool changed = false;
    for (std::uint32_t p = first; p < end; ++p) {
        const Vec2 from{mScratch.x0[p], mScratch.y0[p]};
        const Vec2 to{mX[p], mY[p]};
        const Box path = grown({{std::min(from.x, to.x), std::min(from.y, to.y)},
                                {std::max(from.x, to.x), std::max(from.y, to.y)}},
                               resting);
        bool touches = !finite;
        for (std::size_t k = 0; k < moving.segments.size() && !touches; ++k)
            touches = boxes_touch(&moving.boxes[4 * k], path);
        if (!touches) continue;
        const Vec2 velocity{mVX[p], mVY[p]};
        MovingMove move = resolve_moving_contact(moving, mDef.contact, from, to, velocity, reference);
        if (move.position != to && !mObstacles.empty() &&
            !path_is_clear(mObstacles, from, move.position, reference)) {
            // Pushed into a static segment: the static response from there, if the moving segments
            // allow it; otherwise the moving obstacle wins (a particle crushed between the two).
            const ParticleMove again = resolve_particle_move(mObstacles, mDef.contact, from, move.position,
                                                             move.velocity, reference);
            if (moving_path_is_clear(moving, from, again.position, reference)) {
                move.position = again.position;
                move.velocity = again.velocity;
            }
        }
        if (move.bounces > 0) ++contacts;
        if (move.position == to && move.velocity == velocity) continue;
        changed = true;
        mX[p] = move.position.x;
        mY[p] = move.position.y;
        mVX[p] = move.velocity.x;
        mVY[p] = move.velocity.y;
    }
    if (changed) {
        // Moved past the integrator's drift: no far-field skipping, no box reuse this step.
        mObstacleContact.clearance[index] = 0.0;
        mObstacleContact.clear_step[index] = ~std::uint64_t{0};
        mObstacleContact.bounds_step[index] = ~std::uint64_t{0};
    }
    return contacts;
}

bool WorldState::kinematic_move_is_clear(std::uint32_t particle, std::uint32_t body, Vec2 moved) const
{
    const Vec2 from{mScratch.x0[particle], mScratch.y0[particle]};
    return moving_path_is_clear(mKinematic.moving, from, moved, mObstacleContact.start_centres[body]);
}

} // namespace meko
