#pragma once

#include <cstdint>
#include <optional>

#include "meko/asset.hpp"
#include "meko/scene.hpp"
#include "meko/vec2.hpp"

namespace meko {

// Handle of a body inside a World: its index in creation order.
struct BodyId {
    std::uint32_t index = 0; // position in World::bodies()
    friend constexpr bool operator==(BodyId, BodyId) = default;
};

// How to place a baked asset in a world (Box2D-style definition with defaults).
struct BodyDef {
    Vec2 position;                                   // where the asset's centre of mass goes (m)
    Vec2 velocity;                                   // initial velocity of every particle (m/s)
    double rotation = 0.0;                           // radians, counter-clockwise, about the centre of mass
    double scale = 1.0;                              // uniform scale of rest positions and lengths, > 0
    ShapeKeeping shape_keeping = ShapeKeeping::none; // how the drawn outline is kept (cosmetic)
    std::optional<bool> stretch_limit;               // overrides the asset's stretch_limit feature flag
    double stiffness_scale = 1.0;                    // multiplies every spring stiffness, > 0
    double damping_scale = 1.0;                      // multiplies every spring damping, >= 0
    std::uint32_t category = default_category;       // collision filter bits: what this body is
    std::uint32_t mask = default_mask;               // collision filter bits: what it touches
    // Override the asset's BodyModel (asset.hpp): gas pressure (N/m, >= 0), shape matching stiffness
    // and linear fraction (each in [0, 1]).
    std::optional<double> pressure;
    std::optional<double> shape_stiffness;
    std::optional<double> shape_linear;
};

// A body's definition with every field at its default.
constexpr BodyDef default_body_def()
{
    return BodyDef{};
}

// A body as the world stores it: contiguous ranges into the world's particle, spring, hull and
// triangle arrays. Indices stored in those arrays are world (global) particle indices.
struct Body {
    std::uint32_t first_particle = 0; // first particle in World particle arrays
    std::uint32_t particle_count = 0; // number of particles
    std::uint32_t first_spring = 0;   // first spring in World spring arrays
    std::uint32_t spring_count = 0;   // number of springs
    std::uint32_t first_stretch = 0;  // first entry in the stretch-limit arrays (stretch_limit only)
    std::uint32_t first_hull = 0;     // first entry in World::hull_particles() / hull_springs()
    std::uint32_t hull_count = 0;     // number of hull particles (= hull springs, the loop is closed)
    std::uint32_t first_triangle = 0; // first entry in World::triangles()
    std::uint32_t triangle_count = 0; // number of fill triangles
    bool stretch_limit = false;       // springs use stretch coefficients while longer than rest length
    ShapeKeeping shape_keeping = ShapeKeeping::none; // drawn-outline setting, read by renderers
    double mass = 0.0;                               // total mass (kg)
    double rest_area = 0.0;                          // hull polygon area at rest, after scaling (m^2)
    double rest_perimeter = 0.0;                     // hull polygon perimeter at rest, after scaling (m)
    std::uint32_t category = default_category;       // collision filter bits (see BodyDef)
    std::uint32_t mask = default_mask;
    BodyModel model; // pressure and shape matching in use (the asset's, overridden by the BodyDef)
};

// Axis-aligned bounding box (m).
struct Box {
    Vec2 min; // lower-left corner
    Vec2 max; // upper-right corner
};

} // namespace meko
