// Tearing: a body pulled apart by moving pins loses exactly the internal springs whose strain
// passed its tear strain (checked step by step against an independent strain computation), with
// the fill triangles on their edges; hull springs never tear.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "../test_assets.hpp"
#include "meko/world.hpp"

namespace meko::test {
namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>; // the body's own particle indices, i < j

Edge edge(std::uint32_t i, std::uint32_t j)
{
    return {std::min(i, j), std::max(i, j)};
}

struct Spring {
    Edge ends;
    double rest = 0.0;
    bool hull = false;
};

// The body's springs as the world holds them now.
std::vector<Spring> springs_of(const World& world, BodyId id)
{
    const Body& body = world.body(id);
    std::set<std::uint32_t> hull(world.hull_springs(id).begin(), world.hull_springs(id).end());
    std::vector<Spring> out;
    for (std::uint32_t s = body.first_spring; s < body.first_spring + body.spring_count; ++s) {
        out.push_back(
            {edge(world.spring_i()[s] - body.first_particle, world.spring_j()[s] - body.first_particle),
             world.spring_rest_lengths()[s], hull.count(s) > 0});
    }
    return out;
}

TEST(Tearing, LosesExactlyTheInternalSpringsStrainedPastTheLimit)
{
    WorldDef def = world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 2000.0, 1);
    def.sleeping = false;
    World world(def);
    SpringCoefficients c;
    c.stiffness = 400.0;
    c.damping = 0.5;
    const double tear = 0.25;
    const BodyId body =
        world.add_body(grid_square(0.5, 5, 0.05, c), body_with([&](BodyDef& d) { d.tear_strain = tear; }));
    // The left column pulled left and the right column right, 0.5 m/s each.
    std::vector<std::pair<PinId, Vec2>> pins;
    for (std::uint32_t row = 0; row < 5; ++row) {
        for (const std::uint32_t col : {0u, 4u}) {
            const std::uint32_t p = row * 5 + col;
            pins.push_back({world.add_pin(body, p), world.position(world.body(body).first_particle + p)});
        }
    }
    const std::uint64_t version = world.topology_version();
    const std::size_t hull_springs = world.body(body).hull_count;
    std::size_t torn_total = 0;
    for (int k = 1; k <= 2000; ++k) {
        const std::vector<Spring> before = springs_of(world, body);
        const std::vector<AssetTriangle> triangles_before(world.triangles(body).begin(),
                                                          world.triangles(body).end());
        for (std::size_t n = 0; n < pins.size(); ++n) {
            const double side = n % 2 == 0 ? -1.0 : 1.0;
            world.move_pin(pins[n].first, pins[n].second + Vec2{side * 0.5 * k * def.dt, 0.0});
        }
        world.step();
        // The oracle: strains from the positions after the step, of the springs there before it.
        std::set<Edge> expected;
        const Body& b = world.body(body);
        for (const Spring& s : before) {
            const double len = length(world.position(b.first_particle + s.ends.first) -
                                      world.position(b.first_particle + s.ends.second));
            if (!s.hull && (len - s.rest) / s.rest > tear) expected.insert(s.ends);
        }
        std::set<Edge> reported;
        for (const TornSpring& t : world.torn_springs()) {
            EXPECT_EQ(t.body, body);
            EXPECT_GT(t.strain, tear);
            reported.insert(edge(t.i, t.j));
        }
        ASSERT_EQ(reported, expected) << "step " << k;
        // Every spring left is one that was there and was not torn; triangles on torn edges are gone.
        const std::vector<Spring> after = springs_of(world, body);
        ASSERT_EQ(after.size() + reported.size(), before.size());
        const auto on_torn_edge = [&](const AssetTriangle& t) {
            const std::uint32_t f = b.first_particle;
            for (const Edge& e : {edge(t.a - f, t.b - f), edge(t.b - f, t.c - f), edge(t.c - f, t.a - f)})
                if (reported.count(e) > 0) return true;
            return false;
        };
        std::vector<AssetTriangle> kept;
        for (const AssetTriangle& t : triangles_before)
            if (!on_torn_edge(t)) kept.push_back(t);
        const std::span<const AssetTriangle> now = world.triangles(body);
        ASSERT_EQ(now.size(), kept.size()) << "step " << k;
        for (std::size_t t = 0; t < kept.size(); ++t)
            ASSERT_TRUE(now[t].a == kept[t].a && now[t].b == kept[t].b && now[t].c == kept[t].c);
        torn_total += reported.size();
    }
    EXPECT_GT(torn_total, 10u) << "the body did not tear";
    EXPECT_GT(world.topology_version(), version);
    std::size_t hull_left = 0;
    for (const Spring& s : springs_of(world, body)) hull_left += s.hull ? 1 : 0;
    EXPECT_EQ(hull_left, hull_springs); // the hull holds it together
}

} // namespace
} // namespace meko::test
