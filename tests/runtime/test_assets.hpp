#pragma once

// Small assets built in code for the physics tests: a grid square and a lone spring.

#include <cstdint>
#include <string>
#include <vector>

#include "meko/asset.hpp"
#include "meko/world.hpp"

namespace meko::test {

// Every integrator, for tests that must hold with each.
inline constexpr Integrator every_integrator[] = {
    Integrator::paper_euler, Integrator::euler, Integrator::symplectic_euler, Integrator::verlet,
    Integrator::rk2,         Integrator::rk4,   Integrator::implicit_euler,   Integrator::xpbd};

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

// Coefficients for every spring of a test asset.
struct SpringCoefficients {
    double stiffness = 1000.0;      // N/m
    double damping = 1.0;           // N*s/m
    double stretch_stiffness = 0.0; // N/m
    double stretch_damping = 0.0;   // N*s/m
};

// Moves rest positions so the centre of mass is at the origin, as baked assets are.
inline void centre_on_mass(Asset& asset)
{
    Vec2 sum;
    double mass = 0.0;
    for (std::size_t k = 0; k < asset.positions.size(); ++k) {
        sum += asset.positions[k] * asset.masses[k];
        mass += asset.masses[k];
    }
    for (Vec2& p : asset.positions) p -= sum / mass;
}

inline void add_spring(Asset& asset, std::uint32_t i, std::uint32_t j, SpringKind kind,
                       const SpringCoefficients& c)
{
    AssetSpring s;
    s.i = i;
    s.j = j;
    s.rest_length = length(asset.positions[i] - asset.positions[j]);
    s.stiffness = c.stiffness;
    s.damping = c.damping;
    s.stretch_stiffness = c.stretch_stiffness;
    s.stretch_damping = c.stretch_damping;
    s.kind = kind;
    asset.springs.push_back(s);
}

// A square of side `side` as an n x n particle grid (n >= 2): hull springs round the border,
// internal springs along inner grid lines and both diagonals of each cell, two fill triangles per cell.
inline Asset grid_square(double side, int n, double particle_mass, const SpringCoefficients& c = {})
{
    Asset asset;
    asset.name = "grid-square";
    asset.generator = "test";
    const auto id = [n](int row, int col) { return static_cast<std::uint32_t>(row * n + col); };
    for (int row = 0; row < n; ++row) {
        for (int col = 0; col < n; ++col) {
            asset.positions.push_back({side * col / (n - 1), side * row / (n - 1)});
            asset.masses.push_back(particle_mass);
        }
    }
    for (int row = 0; row < n; ++row) {
        for (int col = 0; col < n; ++col) {
            if (col + 1 < n) {
                const bool hull = (row == 0 || row == n - 1);
                add_spring(asset, id(row, col), id(row, col + 1),
                           hull ? SpringKind::hull : SpringKind::internal, c);
            }
            if (row + 1 < n) {
                const bool hull = (col == 0 || col == n - 1);
                add_spring(asset, id(row, col), id(row + 1, col),
                           hull ? SpringKind::hull : SpringKind::internal, c);
            }
            if (row + 1 < n && col + 1 < n) {
                add_spring(asset, id(row, col), id(row + 1, col + 1), SpringKind::internal, c);
                add_spring(asset, id(row, col + 1), id(row + 1, col), SpringKind::internal, c);
                asset.triangles.push_back({id(row, col), id(row, col + 1), id(row + 1, col + 1)});
                asset.triangles.push_back({id(row, col), id(row + 1, col + 1), id(row + 1, col)});
            }
        }
    }
    // Counter-clockwise border: bottom left to right, right side up, top right to left, left side down.
    for (int col = 0; col < n - 1; ++col) asset.hull.push_back(id(0, col));
    for (int row = 0; row < n - 1; ++row) asset.hull.push_back(id(row, n - 1));
    for (int col = n - 1; col > 0; --col) asset.hull.push_back(id(n - 1, col));
    for (int row = n - 1; row > 0; --row) asset.hull.push_back(id(row, 0));
    if (c.stretch_stiffness > 0.0) asset.features = feature::stretch_limit;
    centre_on_mass(asset);
    return asset;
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
