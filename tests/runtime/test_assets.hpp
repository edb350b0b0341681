#pragma once

// Small assets built in code for the physics tests: a grid square (the shared grid body) and a lone
// spring.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "meko/asset.hpp"
#include "meko/fixtures/grid_body.hpp"
#include "meko/world.hpp"

namespace meko::test {

// Every integrator, for tests that must hold with each.
inline const std::span<const Integrator> every_integrator = all_integrators();

// A parameterised test's name for an integrator: its scene-file name with '_' for '-'.
inline std::string integrator_test_name(Integrator integrator)
{
    std::string name = to_string(integrator);
    for (char& c : name) c = c == '-' ? '_' : c;
    return name;
}

// World settings for a test: gravity, integrator, fixed step and substeps; the rest default.
inline WorldDef world_def(Vec2 gravity, Integrator integrator, double dt, int substeps = 1)
{
    WorldDef def = default_world_def();
    def.gravity = gravity;
    def.integrator = integrator;
    def.dt = dt;
    def.substeps = substeps;
    return def;
}

// A body placed at `position` moving at `velocity`; the rest default.
inline BodyDef body_at(Vec2 position, Vec2 velocity = {})
{
    BodyDef def = default_body_def();
    def.position = position;
    def.velocity = velocity;
    return def;
}

// A body definition with one field changed by `change`.
template <class Change>
BodyDef body_with(Change change)
{
    BodyDef def = default_body_def();
    change(def);
    return def;
}

// World settings with one field changed by `change`.
template <class Change>
WorldDef world_with(Change change)
{
    WorldDef def = default_world_def();
    change(def);
    return def;
}

using fixtures::add_spring;
using fixtures::centre_on_mass;
using fixtures::SpringCoefficients;

// A square of side `side` as an n x n particle grid (n >= 2): the grid body (fixtures/grid_body.hpp)
// with both diagonals of each cell, and the stretch limit on when `c` has stretch coefficients.
inline Asset grid_square(double side, int n, double particle_mass, const SpringCoefficients& c = {})
{
    fixtures::GridBody grid;
    grid.n = static_cast<std::uint32_t>(n);
    grid.side = side;
    grid.particle_mass = particle_mass;
    grid.springs = c;
    grid.stretch_limit = c.stretch_stiffness > 0.0;
    return fixtures::grid_body(grid);
}

// Two particles of masses m1, m2 joined by one spring of rest length `rest`, stretched to
// `length` along x, plus a third unconnected particle (assets need a hull loop of three).
inline Asset lone_spring(double m1, double m2, double rest, double length, const SpringCoefficients& c)
{
    Asset asset;
    asset.name = "lone-spring";
    asset.generator = "test";
    asset.positions = {{0.0, 0.0}, {length, 0.0}, {0.5 * length, 10.0 * rest}};
    asset.masses = {m1, m2, 1.0};
    add_spring(asset, 0, 1, SpringKind::hull, c);
    asset.springs[0].rest_length = rest;
    asset.hull = {0, 1, 2};
    asset.triangles = {{0, 1, 2}};
    if (c.stretch_stiffness > 0.0) asset.features = feature::stretch_limit;
    centre_on_mass(asset);
    return asset;
}

} // namespace meko::test
