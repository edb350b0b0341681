// Points, boxes and the nearest particle: the bodies near the query come from the index (a point
// looks in its one cell), the answer from the exact hull tests.

#include <algorithm>
#include <array>
#include <cmath>

#include "query/hull_tests.hpp"
#include "query/query_state.hpp"
#include "query/world_queries.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

// A box query over more cells than this scans every body's box in order instead.
constexpr std::size_t max_box_cells = 32;

bool finite(Vec2 p)
{
    return std::isfinite(p.x) && std::isfinite(p.y);
}

ParticlePositions positions_of(const WorldState& world)
{
    return {world.mX.data(), world.mY.data()};
}

PointHit point_hit(const WorldState& world, std::uint32_t body, Vec2 p)
{
    const Body& b = world.mBodies[body];
    PointHit hit;
    hit.body = b.id;
    hit.user_data = b.user_data;
    const ParticlePositions at = positions_of(world);
    const auto triangles = world.triangles(body);
    for (std::uint32_t t = 0; t < triangles.size(); ++t) {
        const AssetTriangle& tri = triangles[t];
        const TriangleWeights found = triangle_weights(at[tri.a], at[tri.b], at[tri.c], p);
        if (!found.inside) continue;
        hit.triangle = t;
        std::copy(std::begin(found.w), std::end(found.w), std::begin(hit.weights));
        break;
    }
    return hit;
}

// The bodies whose boxes meet `box`, in body order, into `found`; false when they do not fit (or
// the box covers many cells): then the caller scans every body.
template <std::size_t N>
bool near_bodies(const BodyIndex& index, const Box& box, std::array<std::uint32_t, N>& found,
                 std::size_t& count)
{
    count = 0;
    if (index.cells_over(box.min, box.max) > max_box_cells) return false;
    bool fits = true;
    index.visit_box(box.min, box.max, [&](std::uint32_t body) {
        if (count == N) return fits = false;
        found[count++] = body;
        return true;
    });
    std::sort(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(count));
    return fits;
}

double box_distance(const Box& box, Vec2 p)
{
    const double dx = std::max({box.min.x - p.x, 0.0, p.x - box.max.x});
    const double dy = std::max({box.min.y - p.y, 0.0, p.y - box.max.y});
    return std::sqrt(dx * dx + dy * dy);
}

} // namespace

std::size_t find_point_hits(const WorldState& world, Vec2 point, std::span<PointHit> out,
                            const QueryFilter& filter)
{
    if (!finite(point)) return 0;
    const BodyIndex& index = current_index(world);
    const ParticlePositions at = positions_of(world);
    std::size_t count = 0;
    // One cell: its bodies come in body order.
    index.visit_box(point, point, [&](std::uint32_t body) {
        if (!body_seen(world.mBodies[body], filter) || !hull_contains(at, world.hull(body), point))
            return true;
        if (count < out.size()) out[count] = point_hit(world, body, point);
        ++count;
        return true;
    });
    return count;
}

std::size_t find_box_hits(const WorldState& world, const Box& box, std::span<BodyHit> out,
                          const QueryFilter& filter)
{
    if (!finite(box.min) || !finite(box.max) || box.min.x > box.max.x || box.min.y > box.max.y) return 0;
    const BodyIndex& index = current_index(world);
    const ParticlePositions at = positions_of(world);
    std::size_t count = 0;
    const auto test = [&](std::uint32_t body) {
        const Body& b = world.mBodies[body];
        if (!body_seen(b, filter) || !hull_touches_box(at, world.hull(body), box)) return;
        if (count < out.size()) out[count] = {b.id, b.user_data};
        ++count;
    };
    std::array<std::uint32_t, 256> near{};
    std::size_t near_count = 0;
    if (near_bodies(index, box, near, near_count)) {
        for (std::size_t k = 0; k < near_count; ++k) test(near[k]);
    } else {
        for (std::uint32_t body = 0; body < world.mBodies.size(); ++body)
            if (index.indexed(body) && index.box_meets(body, box)) test(body);
    }
    return count;
}

std::optional<ParticleHit> nearest_particle(const WorldState& world, Vec2 point, double max_distance,
                                            const QueryFilter& filter)
{
    if (!finite(point) || !(max_distance >= 0.0)) return std::nullopt;
    const BodyIndex& index = current_index(world);
    std::optional<ParticleHit> best;
    double best_distance = max_distance;
    std::uint32_t best_particle = 0; // world index
    const Vec2 reach{max_distance, max_distance};
    index.visit_box(point - reach, point + reach, [&](std::uint32_t body) {
        const Body& b = world.mBodies[body];
        if (!body_seen(b, filter) || box_distance(index.boxes()[body], point) > best_distance) return true;
        for (std::uint32_t p = b.first_particle; p < b.first_particle + b.particle_count; ++p) {
            const Vec2 at = world.position(p);
            const double distance = length(at - point);
            if (distance > best_distance || (best && distance == best_distance && p > best_particle))
                continue;
            best = ParticleHit{b.id, p - b.first_particle, at, distance, b.user_data};
            best_distance = distance;
            best_particle = p;
        }
        return true;
    });
    return best;
}

} // namespace meko
