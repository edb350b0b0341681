#pragma once

// Shared by the pressure and shape-matching tests: a ring of particles, a soft square dropped on
// the ground, and ways to crush a body with forces (the world has no position setter).

#include <cmath>
#include <numbers>
#include <vector>

#include "meko/world.hpp"
#include "test_assets.hpp"

namespace meko::test {

// A regular n-gon of radius r: n particles of mass m joined round the hull by springs of
// stiffness k (0: the gas alone holds it), no interior.
inline Asset ring(int n, double r, double m, double k)
{
    Asset asset;
    asset.name = "ring";
    asset.generator = "test";
    for (int i = 0; i < n; ++i) {
        const double angle = 2.0 * std::numbers::pi * i / n;
        asset.positions.push_back({r * std::cos(angle), r * std::sin(angle)});
        asset.masses.push_back(m);
        asset.hull.push_back(static_cast<std::uint32_t>(i));
    }
    SpringCoefficients c;
    c.stiffness = k;
    c.damping = 0.0;
    for (int i = 0; i < n; ++i)
        add_spring(asset, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>((i + 1) % n),
                   SpringKind::hull, c);
    return asset;
}

// A soft 1 m square (4 x 4 particles, 0.8 kg): at 12 N/m it sags under its own weight by more
// than 5% of its area.
inline Asset soft_square(double stiffness = 60.0)
{
    SpringCoefficients soft;
    soft.stiffness = stiffness;
    soft.damping = 0.5;
    return grid_square(1.0, 4, 0.05, soft);
}

inline bool all_finite(const World& world)
{
    for (std::size_t p = 0; p < world.particle_count(); ++p) {
        if (!std::isfinite(world.positions_x()[p]) || !std::isfinite(world.positions_y()[p]) ||
            !std::isfinite(world.velocities_x()[p]) || !std::isfinite(world.velocities_y()[p]))
            return false;
    }
    return true;
}

// Pushes every particle of `body` with force(p) for `steps` steps.
template <class Force>
void push_for(World& world, BodyId body, int steps, Force force)
{
    const Body& b = world.body(body);
    for (int s = 0; s < steps; ++s) {
        for (std::uint32_t p = b.first_particle; p < b.first_particle + b.particle_count; ++p)
            world.apply_force(p, force(p));
        world.step();
    }
}

// Presses a body resting on the ground at y = 0 flat: a downward force of `weights` times its
// weight on every particle for `steps` steps.
inline void crush_flat(World& world, BodyId body, double weights, int steps)
{
    const double g = std::fabs(world.def().gravity.y);
    push_for(world, body, steps, [&](std::uint32_t p) {
        return Vec2{0.0, -weights * g * world.masses()[p]};
    });
}

// Pulls every particle of a body towards its centre of mass as a spring of `omega2` (1/s^2) per
// kg would: the body shrinks through a point and turns inside out, smoothly (a force of constant
// magnitude towards the centre would be infinitely stiff there and pump energy into any
// explicit integrator).
inline void collapse(World& world, BodyId body, double omega2, int steps)
{
    push_for(world, body, steps, [&](std::uint32_t p) {
        return (world.center_of_mass(body) - world.position(p)) * (omega2 * world.masses()[p]);
    });
}

// Largest distance (m) between two particles of a body: its size.
inline double body_size(const World& world, BodyId body)
{
    const Box box = world.bounding_box(body);
    return length(box.max - box.min);
}

} // namespace meko::test
