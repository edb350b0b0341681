// Events: at the end of each frame (one fixed step, or what advance() or a variable update()
// takes), which pairs touch and which bodies are inside which sensors, compared with the last
// frame's; the differences are this call's begin, end, enter and exit events. The pass runs only
// while some body reports contacts or some sensor exists; sleep events are recorded as bodies fall
// asleep and wake.

#include <algorithm>
#include <tuple>

#include "events/hull_proximity.hpp"
#include "world/capacity.hpp"
#include "world/particle_bounds.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

auto pair_key(const EventPair& p)
{
    return std::tuple{p.body.slot, p.obstacle.generation != 0, p.other.slot, p.obstacle.slot};
}

bool pair_less(const EventPair& a, const EventPair& b)
{
    return pair_key(a) < pair_key(b);
}

bool contains(const std::vector<EventPair>& sorted, const EventPair& p)
{
    return std::binary_search(sorted.begin(), sorted.end(), p, pair_less);
}

bool boxes_meet(const Box& a, const Box& b)
{
    return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}

// A pair touching stays so until it is farther apart than this share of the smaller one's size
// (its box's longer side): a soft body settling on the floor hops by fractions of a millimetre,
// and each hop would otherwise end and begin its contact again.
constexpr double release_share = 0.01;

double size_of(const Box& box)
{
    return std::max(box.max.x - box.min.x, box.max.y - box.min.y);
}

bool filters_meet(std::uint32_t category_a, std::uint32_t mask_a, std::uint32_t category_b,
                  std::uint32_t mask_b)
{
    return (category_a & mask_b) != 0 && (category_b & mask_a) != 0;
}

} // namespace

// Called when bodies or obstacles come and go (where allocating is allowed).
void WorldState::refresh_events()
{
    mEvents.layout_version = mLayoutVersion;
    mEvents.active = !mObstacleEntries.sensors.empty() ||
                     std::any_of(mBodies.begin(), mBodies.end(),
                                 [](const Body& b) { return b.contact_events || b.sensor; });
    // Pairs whose body or obstacle is gone end without an event.
    const auto gone = [this](const EventPair& p) {
        return !is_valid(p.body) || (p.other.generation != 0 && !is_valid(p.other)) ||
               (p.obstacle.generation != 0 && !is_valid(p.obstacle));
    };
    std::erase_if(mEvents.touching, gone);
    std::erase_if(mEvents.inside, gone);
    const std::size_t n = mBodies.size();
    reserve_room(mEvents.sleep, 2 * n);
    reserve_room(mEvents.sleep_next, 2 * n);
    if (!mEvents.active) return;
    for (auto* pairs : {&mEvents.touching, &mEvents.touching_next, &mEvents.inside, &mEvents.inside_next})
        reserve_room(*pairs, 4 * n);
    reserve_room(mEvents.begins, 2 * n);
    reserve_room(mEvents.ends, 2 * n);
    reserve_room(mEvents.enters, n);
    reserve_room(mEvents.exits, n);
    mEvents.boxes.resize(n);
    mEvents.sizes.resize(n);
    mEvents.order.resize(n);
    mEvents.start_vx.resize(mX.size());
    mEvents.start_vy.resize(mX.size());
}

void WorldState::begin_frame()
{
    if (mLayoutVersion != mEvents.layout_version) refresh_events();
    if (!mEvents.active) return;
    std::copy(mVX.begin(), mVX.end(), mEvents.start_vx.begin());
    std::copy(mVY.begin(), mVY.end(), mEvents.start_vy.begin());
}

void WorldState::end_frame()
{
    if (!mEvents.active) return;
    // Each box grown by as much as a contact of the body may still hold at: the sweep finds every
    // pair that might touch.
    for (std::uint32_t k = 0; k < mBodies.size(); ++k) {
        const Box box = bounding_box(k);
        mEvents.sizes[k] = size_of(box);
        mEvents.boxes[k] = grown(box, std::max(mContacts.reach, release_share * mEvents.sizes[k]));
    }
    const std::size_t begins = mEvents.begins.size(), ends = mEvents.ends.size();
    const std::size_t enters = mEvents.enters.size(), exits = mEvents.exits.size();
    find_touching();
    find_sensor_visits();
    sort_frame_events(begins, ends, enters, exits);
}

HullView WorldState::hull_view(std::uint32_t body) const
{
    return {mX.data(), mY.data(), hull(body)};
}

// A point's velocity at the frame's start: a particle, or a point along a hull edge of a body.
Vec2 WorldState::start_velocity(std::uint32_t body, std::uint32_t edge, double s) const
{
    const auto loop = hull(body);
    const std::uint32_t a = loop[edge];
    const std::uint32_t b = loop[edge + 1 == loop.size() ? 0 : edge + 1];
    return Vec2{mEvents.start_vx[a], mEvents.start_vy[a]} * (1.0 - s) +
           Vec2{mEvents.start_vx[b], mEvents.start_vy[b]} * s;
}

// A begin event from where the pair came nearest (`other` a body, or an obstacle at rest).
ContactEvent WorldState::contact_begin(const EventPair& pair, const Proximity& near) const
{
    const std::uint32_t a = index_of(pair.body);
    ContactEvent event;
    event.body = pair.body;
    event.other = pair.other;
    event.obstacle = pair.obstacle;
    event.point = (near.point_a + near.point_b) * 0.5;
    const bool body_pair = pair.other.generation != 0;
    const Vec2 other_centre = body_pair ? center_of_mass(index_of(pair.other)) : near.point_b;
    Vec2 n = near.point_a - near.point_b;
    if (!(length(n) > 0.0)) n = center_of_mass(a) - other_centre; // sharing a point: centre to centre
    event.normal = length(n) > 0.0 ? n / length(n) : Vec2{0.0, 1.0};
    Vec2 relative = start_velocity(a, near.edge_a, near.s_a);
    if (body_pair) relative -= start_velocity(index_of(pair.other), near.edge_b, near.s_b);
    event.approach_speed = std::max(0.0, -dot(relative, event.normal));
    event.user_data = mBodies[a].user_data;
    event.other_user_data = body_pair ? mBodies[index_of(pair.other)].user_data
                                      : mObstacleEntries.entries[obstacle_entry(pair.obstacle)].user_data;
    return event;
}

// A pair touching now: kept, and a begin event when it did not touch at the last frame's end.
void WorldState::touch(const EventPair& pair, const Proximity& near)
{
    mEvents.touching_next.push_back(pair);
    if (!contains(mEvents.touching, pair)) mEvents.begins.push_back(contact_begin(pair, near));
}

void WorldState::find_body_touches(std::uint32_t a, std::uint32_t b)
{
    const Body& p = mBodies[a];
    const Body& q = mBodies[b];
    if (!(p.contact_events || q.contact_events) || p.sensor || q.sensor ||
        !filters_meet(p.category, p.mask, q.category, q.mask) ||
        !boxes_meet(mEvents.boxes[a], mEvents.boxes[b]))
        return;
    const auto [first, second] = std::minmax(a, b);
    const EventPair pair{mBodies[first].id, mBodies[second].id, {}};
    if (mSleep.asleep[a] && mSleep.asleep[b]) { // nothing moved: as it was
        if (contains(mEvents.touching, pair)) mEvents.touching_next.push_back(pair);
        return;
    }
    const double size = std::min(mEvents.sizes[a], mEvents.sizes[b]);
    const double reach =
        contains(mEvents.touching, pair) ? std::max(mContacts.reach, release_share * size) : mContacts.reach;
    const Proximity near = hull_near_hull(hull_view(first), mEvents.boxes[first], hull_view(second),
                                          mEvents.boxes[second], reach);
    if (near.shared || near.distance <= reach) touch(pair, near);
}

void WorldState::find_obstacle_touches(std::uint32_t body)
{
    const Body& b = mBodies[body];
    if (!b.contact_events) return;
    if (mSleep.asleep[body]) { // nothing moved: as it was
        const EventPair first{b.id, {}, ObstacleId{0, 1, 0}};
        for (auto it = std::lower_bound(mEvents.touching.begin(), mEvents.touching.end(), first, pair_less);
             it != mEvents.touching.end() && it->body == b.id; ++it)
            mEvents.touching_next.push_back(*it);
        return;
    }
    const double reach = mDef.contact.resting_distance;
    const double release = std::max(reach, release_share * mEvents.sizes[body]);
    const Box& box = mEvents.boxes[body];
    auto& near = mEvents.near_segments;
    near.clear();
    mObstacles.visit_near(box.min, box.max, [&near](std::uint32_t k) {
        near.push_back(k);
        return true;
    });
    const auto boxes = mObstacles.boxes();
    mObstacles.visit_moving([&](std::uint32_t k) { // kinematic segments are in no grid
        const double* s = &boxes[4 * static_cast<std::size_t>(k)];
        if (s[0] <= box.max.x && s[2] >= box.min.x && s[1] <= box.max.y && s[3] >= box.min.y)
            near.push_back(k);
    });
    std::sort(near.begin(), near.end());
    const auto segments = mObstacles.segments();
    const auto polylines = mObstacles.segment_polylines();
    std::uint32_t done = IdSlots::free_slot; // the polyline found touching last
    for (const std::uint32_t k : near) {
        if (polylines[k] == done) continue;
        const EventPair pair{b.id, {}, mObstacleEntries.solid[polylines[k]]};
        const double within = contains(mEvents.touching, pair) ? release : reach;
        const Proximity touching =
            hull_near_segment(hull_view(body), box, segments[k].a, segments[k].b, within);
        if (!touching.shared && !(touching.distance <= within)) continue;
        done = polylines[k];
        touch(pair, touching);
    }
}

void WorldState::find_touching()
{
    mEvents.touching_next.clear();
    if (mDef.contact.bodies) {
        // Sweep and prune on x over the boxes.
        auto& order = mEvents.order;
        for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
        std::sort(order.begin(), order.end(), [this](std::uint32_t a, std::uint32_t b) {
            return std::pair{mEvents.boxes[a].min.x, a} < std::pair{mEvents.boxes[b].min.x, b};
        });
        for (std::size_t i = 0; i < order.size(); ++i) {
            for (std::size_t j = i + 1;
                 j < order.size() && mEvents.boxes[order[j]].min.x <= mEvents.boxes[order[i]].max.x; ++j)
                find_body_touches(order[i], order[j]);
        }
    }
    for (std::uint32_t k = 0; k < mBodies.size(); ++k) find_obstacle_touches(k);
    std::sort(mEvents.touching_next.begin(), mEvents.touching_next.end(), pair_less);
    for (const EventPair& was : mEvents.touching) {
        if (contains(mEvents.touching_next, was)) continue;
        ContactEvent end;
        end.body = was.body;
        end.other = was.other;
        end.obstacle = was.obstacle;
        end.user_data = mBodies[index_of(was.body)].user_data;
        end.other_user_data = was.other.generation != 0
                                  ? mBodies[index_of(was.other)].user_data
                                  : mObstacleEntries.entries[obstacle_entry(was.obstacle)].user_data;
        mEvents.ends.push_back(end);
    }
    mEvents.touching.swap(mEvents.touching_next);
}

// Whether body `visitor` is inside sensor body `sensor` or sensor obstacle `sensor_obstacle`.
void WorldState::find_sensor_visits()
{
    mEvents.inside_next.clear();
    for (std::uint32_t v = 0; v < mBodies.size(); ++v) {
        const Body& visitor = mBodies[v];
        if (visitor.sensor) continue; // sensors do not see sensors
        for (std::uint32_t s = 0; s < mBodies.size(); ++s) {
            const Body& sensor = mBodies[s];
            if (!sensor.sensor ||
                !filters_meet(sensor.category, sensor.mask, visitor.category, visitor.mask) ||
                !boxes_meet(mEvents.boxes[s], mEvents.boxes[v]))
                continue;
            if (hull_near_hull(hull_view(v), mEvents.boxes[v], hull_view(s), mEvents.boxes[s], 0.0).shared)
                mEvents.inside_next.push_back({visitor.id, sensor.id, {}});
        }
        for (const SensorObstacle& sensor : mObstacleEntries.sensors) {
            const ObstacleEntry& entry = mObstacleEntries.entries[obstacle_entry(sensor.id)];
            if (!filters_meet(entry.category, entry.mask, visitor.category, visitor.mask) ||
                !boxes_meet(sensor.box, mEvents.boxes[v]))
                continue;
            if (hull_meets_polyline(hull_view(v), mEvents.boxes[v], sensor.points, sensor.closed))
                mEvents.inside_next.push_back({visitor.id, {}, sensor.id});
        }
    }
    std::sort(mEvents.inside_next.begin(), mEvents.inside_next.end(), pair_less);
    const auto sensor_event = [this](const EventPair& p) {
        SensorEvent event;
        event.sensor_body = p.other;
        event.sensor_obstacle = p.obstacle;
        event.visitor = p.body;
        event.sensor_user_data = p.other.generation != 0
                                     ? mBodies[index_of(p.other)].user_data
                                     : mObstacleEntries.entries[obstacle_entry(p.obstacle)].user_data;
        event.visitor_user_data = mBodies[index_of(p.body)].user_data;
        return event;
    };
    for (const EventPair& now : mEvents.inside_next)
        if (!contains(mEvents.inside, now)) mEvents.enters.push_back(sensor_event(now));
    for (const EventPair& was : mEvents.inside)
        if (!contains(mEvents.inside_next, was)) mEvents.exits.push_back(sensor_event(was));
    mEvents.inside.swap(mEvents.inside_next);
}

void WorldState::record_sleep(std::uint32_t body, bool asleep)
{
    mEvents.sleep_next.push_back({mBodies[body].id, asleep, mBodies[body].user_data});
}

// A frame's events in their documented order (after the earlier frames' of the call): by the
// body's position in bodies(), bodies before obstacles, then the other's position; sensor events by
// the sensor (bodies before obstacles), then the visitor. No two events of a frame share a key.
void WorldState::sort_frame_events(std::size_t begins, std::size_t ends, std::size_t enters,
                                   std::size_t exits)
{
    const auto place = [this](BodyId body, BodyId other, ObstacleId obstacle) {
        return std::tuple{index_of(body), other.generation == 0,
                          other.generation != 0 ? index_of(other) : obstacle_entry(obstacle)};
    };
    const auto by_contact = [&place](const ContactEvent& a, const ContactEvent& b) {
        return place(a.body, a.other, a.obstacle) < place(b.body, b.other, b.obstacle);
    };
    const auto sensor_key = [this](const SensorEvent& e) {
        return std::tuple{e.sensor_body.generation == 0,
                          e.sensor_body.generation != 0 ? index_of(e.sensor_body)
                                                        : obstacle_entry(e.sensor_obstacle),
                          index_of(e.visitor)};
    };
    const auto by_sensor = [&sensor_key](const SensorEvent& a, const SensorEvent& b) {
        return sensor_key(a) < sensor_key(b);
    };
    const auto from = [](auto& list, std::size_t first) {
        return list.begin() + static_cast<std::ptrdiff_t>(first);
    };
    std::sort(from(mEvents.begins, begins), mEvents.begins.end(), by_contact);
    std::sort(from(mEvents.ends, ends), mEvents.ends.end(), by_contact);
    std::sort(from(mEvents.enters, enters), mEvents.enters.end(), by_sensor);
    std::sort(from(mEvents.exits, exits), mEvents.exits.end(), by_sensor);
}

// Sleep events: since the last call ended (a wake() between calls is the next call's).
void WorldState::finish_step_call()
{
    mEvents.sleep.swap(mEvents.sleep_next);
    mEvents.sleep_next.clear();
}

void WorldState::clear_events()
{
    mEvents.begins.clear();
    mEvents.ends.clear();
    mEvents.enters.clear();
    mEvents.exits.clear();
}

std::span<const ContactEvent> World::contact_begins() const
{
    return mState->mEvents.begins;
}
std::span<const ContactEvent> World::contact_ends() const
{
    return mState->mEvents.ends;
}
std::span<const SensorEvent> World::sensor_enters() const
{
    return mState->mEvents.enters;
}
std::span<const SensorEvent> World::sensor_exits() const
{
    return mState->mEvents.exits;
}
std::span<const SleepEvent> World::sleep_events() const
{
    return mState->mEvents.sleep;
}

} // namespace meko
