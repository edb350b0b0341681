// Obstacles by id: solid polylines go to Obstacles (and their corners to body contact), sensors stay
// in mObstacleEntries for the sensor pass. Ids have generations, like bodies' (id_slots.hpp).

#include <algorithm>
#include <cmath>
#include <string>

#include "meko/error.hpp"
#include "world/capacity.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

std::string id_text(ObstacleId id)
{
    return "obstacle id (slot " + std::to_string(id.slot) + ", generation " + std::to_string(id.generation) +
           ", world " + std::to_string(id.world) + ")";
}

Box box_of(std::span<const Vec2> points)
{
    Box box{points[0], points[0]};
    for (const Vec2 p : points) {
        box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y)};
        box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y)};
    }
    return box;
}

void check_points(std::span<const Vec2> points)
{
    if (points.size() < 2) throw Error("obstacle", "points", "a polyline needs at least 2 points");
    for (std::size_t k = 0; k < points.size(); ++k) {
        if (!std::isfinite(points[k].x) || !std::isfinite(points[k].y))
            throw Error("obstacle", "points[" + std::to_string(k) + "]", "coordinate is not finite");
    }
}

} // namespace

bool WorldState::is_valid(ObstacleId id) const
{
    return id.world == mWorldNumber && mObstacleSlots.holds(id.slot, id.generation);
}

std::uint32_t WorldState::obstacle_entry(ObstacleId id) const
{
    if (is_valid(id)) return mObstacleSlots.index[id.slot];
    const char* problem = "is not an obstacle of this world";
    if (id.generation == 0)
        problem = "is null (no obstacle)";
    else if (id.world != mWorldNumber)
        problem = "belongs to another world";
    else if (id.slot < mObstacleSlots.index.size())
        problem = "names a destroyed obstacle";
    throw Error("world", id_text(id), problem);
}

ObstacleId WorldState::new_obstacle_id(std::uint32_t entry)
{
    const auto [slot, generation] = mObstacleSlots.take(entry);
    return ObstacleId{slot, generation, mWorldNumber};
}

std::size_t WorldState::add_obstacle(std::span<const Vec2> polyline)
{
    const std::size_t first = mObstacles.size();
    ObstacleDef def;
    def.points = polyline;
    add_obstacle(def);
    return first;
}

ObstacleId WorldState::add_obstacle(const ObstacleDef& def)
{
    check_points(def.points);
    if (def.kinematic && def.sensor) throw Error("obstacle", "kinematic", "a sensor cannot be kinematic");
    if (def.kinematic && !(std::isfinite(def.position.x) && std::isfinite(def.position.y)))
        throw Error("obstacle", "position", "coordinate is not finite");
    if (def.kinematic && !std::isfinite(def.angle)) throw Error("obstacle", "angle", "is not finite");
    const auto entry = static_cast<std::uint32_t>(mObstacleEntries.entries.size());
    reserve_room(mObstacleEntries.entries, entry + 1);
    if (def.sensor) {
        const bool closed = def.points.size() >= 4 && def.points.front() == def.points.back();
        mObstacleEntries.sensors.push_back(
            {{}, std::vector<Vec2>(def.points.begin(), def.points.end()), closed, box_of(def.points)});
    } else if (def.kinematic) {
        add_kinematic(def); // its corners move: mKinematic has them
    } else {
        mObstacles.add_polyline(def.points);
        add_corners(def.points);
        // The clearances of far-field skipping were measured without it.
        std::fill(mObstacleContact.clearance.begin(), mObstacleContact.clearance.end(), 0.0);
    }
    const ObstacleId id = new_obstacle_id(entry);
    mObstacleEntries.entries.push_back({id, def.sensor, def.category, def.mask, def.user_data});
    if (def.sensor)
        mObstacleEntries.sensors.back().id = id;
    else
        mObstacleEntries.solid.push_back(id);
    if (def.kinematic) mKinematic.polylines.back().id = id;
    ++mLayoutVersion;
    refresh_events();
    return id;
}

void WorldState::destroy_obstacle(std::uint32_t entry)
{
    const ObstacleEntry gone = mObstacleEntries.entries[entry];
    if (gone.sensor) {
        std::erase_if(mObstacleEntries.sensors, [&gone](const SensorObstacle& s) { return s.id == gone.id; });
    } else {
        auto& solid = mObstacleEntries.solid;
        const auto polyline =
            static_cast<std::size_t>(std::find(solid.begin(), solid.end(), gone.id) - solid.begin());
        // What rested on it falls: every sleeping body wakes (removing an obstacle is rare).
        for (std::uint32_t body = 0; body < mBodies.size(); ++body) wake(body);
        if (mObstacles.is_moving(polyline))
            std::erase_if(mKinematic.polylines,
                          [&gone](const KinematicPolyline& k) { return k.id == gone.id; });
        for (KinematicPolyline& k : mKinematic.polylines) k.polyline -= k.polyline > polyline ? 1 : 0;
        mObstacles.remove_polyline(polyline);
        solid.erase(solid.begin() + static_cast<std::ptrdiff_t>(polyline));
        rebuild_corners();
        std::fill(mObstacleContact.clearance.begin(), mObstacleContact.clearance.end(), 0.0);
    }
    mObstacleSlots.remove(mObstacleEntries.entries, entry);
    ++mLayoutVersion;
    refresh_events();
}

// Corners that can poke into a body between its particles: every end point, except joints where the
// polyline goes straight on (within a nanometre: a straight floor cut into pieces at rounded
// coordinates has thousands of such joints, and none can poke into anything).
void WorldState::add_corners(std::span<const Vec2> polyline)
{
    constexpr double straight_tolerance = 1e-9; // m
    for (std::size_t k = 0; k < polyline.size(); ++k) {
        if (k > 0 && k + 1 < polyline.size()) {
            const Vec2 chord = polyline[k + 1] - polyline[k - 1];
            const double off_chord = std::abs(cross(chord, polyline[k] - polyline[k - 1])) / length(chord);
            if (dot(polyline[k] - polyline[k - 1], polyline[k + 1] - polyline[k]) > 0.0 &&
                off_chord <= straight_tolerance)
                continue;
        }
        mContacts.corners.push_back(polyline[k]);
    }
    std::sort(mContacts.corners.begin(), mContacts.corners.end(),
              [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    mContacts.corners.erase(std::unique(mContacts.corners.begin(), mContacts.corners.end()),
                            mContacts.corners.end());
}

// The corners of the solid polylines left, from their segments (a polyline's points without the
// repeated ones add_polyline dropped, which were no corners either).
void WorldState::rebuild_corners()
{
    mContacts.corners.clear();
    const auto segments = mObstacles.segments();
    const auto polylines = mObstacles.segment_polylines();
    std::vector<Vec2> points;
    for (std::size_t k = 0; k < segments.size(); ++k) {
        if (mObstacles.is_moving(polylines[k])) continue;
        if (k == 0 || polylines[k] != polylines[k - 1]) points.assign({segments[k].a});
        points.push_back(segments[k].b);
        if (k + 1 == segments.size() || polylines[k + 1] != polylines[k]) add_corners(points);
    }
}

// Kinematic obstacles: their points in their own frame, their segments in Obstacles where they are.
void WorldState::add_kinematic(const ObstacleDef& def)
{
    KinematicPolyline k;
    for (const Vec2 p : def.points)
        if (k.local.empty() || k.local.back() != p) k.local.push_back(p);
    for (std::uint32_t i = 0; i < k.local.size(); ++i) {
        if (i > 0 && i + 1 < k.local.size()) { // the rule of add_corners
            const Vec2 chord = k.local[i + 1] - k.local[i - 1];
            const double off_chord = std::abs(cross(chord, k.local[i] - k.local[i - 1])) / length(chord);
            if (dot(k.local[i] - k.local[i - 1], k.local[i + 1] - k.local[i]) > 0.0 && off_chord <= 1e-9)
                continue;
        }
        k.corners.push_back(i);
    }
    k.placement = k.from = k.to = {def.position, def.angle};
    k.polyline = static_cast<std::uint32_t>(mObstacles.polyline_count());
    place_kinematic(k, k.placement, mKinematic.end);
    mObstacles.add_moving_polyline(mKinematic.end);
    mKinematic.polylines.push_back(std::move(k));
}

std::size_t WorldState::kinematic_index(ObstacleId id) const
{
    const std::uint32_t entry = obstacle_entry(id); // throws for a bad id
    for (std::size_t k = 0; k < mKinematic.polylines.size(); ++k)
        if (mKinematic.polylines[k].id == id) return k;
    throw Error("world", id_text(id),
                mObstacleEntries.entries[entry].sensor ? "is a sensor, not a kinematic obstacle"
                                                       : "is a static obstacle, not a kinematic one");
}

void World::set_obstacle_transform(ObstacleId obstacle, Vec2 position, double angle)
{
    KinematicPolyline& k = mState->mKinematic.polylines[mState->kinematic_index(obstacle)];
    if (!std::isfinite(position.x) || !std::isfinite(position.y))
        throw Error("world", "set_obstacle_transform", "position is not finite");
    if (!std::isfinite(angle)) throw Error("world", "set_obstacle_transform", "angle is not finite");
    k.from = k.placement;
    k.to = {position, angle};
    k.pending = true;
    k.velocity = {};
    k.angular_velocity = 0.0;
}

void World::set_obstacle_velocity(ObstacleId obstacle, Vec2 velocity, double angular_velocity)
{
    KinematicPolyline& k = mState->mKinematic.polylines[mState->kinematic_index(obstacle)];
    if (!std::isfinite(velocity.x) || !std::isfinite(velocity.y))
        throw Error("world", "set_obstacle_velocity", "velocity is not finite");
    if (!std::isfinite(angular_velocity))
        throw Error("world", "set_obstacle_velocity", "angular velocity is not finite");
    k.pending = false;
    k.velocity = velocity;
    k.angular_velocity = angular_velocity;
}

ObstaclePlacement World::obstacle_placement(ObstacleId obstacle) const
{
    return mState->mKinematic.polylines[mState->kinematic_index(obstacle)].placement;
}

std::uint64_t World::user_data(ObstacleId obstacle) const
{
    return mState->mObstacleEntries.entries[mState->obstacle_entry(obstacle)].user_data;
}

} // namespace meko
