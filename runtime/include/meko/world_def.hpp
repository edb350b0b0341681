#pragma once

// The settings a World is created with (WorldDef, ContactModel) and the names they use: integrators,
// time stepping, shape keeping. world.hpp includes it; scene files and the command line spell these
// names as to_string() gives them.

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "meko/vec2.hpp"

namespace meko {

// How a body's drawn outline is kept (the source paper's sections 6-7, docs/paper.md); cosmetic, never
// changes physics.
enum class ShapeKeeping : std::uint8_t { none, perimeter, area };

// Time integrators, by the names used in scene files and on the command line. The explicit ones
// (paper_euler to rk4) have a largest stable step; implicit_euler (backward Euler, one Newton step)
// and xpbd (extended position-based dynamics) are stable at any step.
enum class Integrator : std::uint8_t {
    paper_euler,
    euler,
    symplectic_euler,
    verlet,
    rk2,
    rk4,
    implicit_euler,
    xpbd
};

// WorldDef::substeps ("auto" in scene files): the world picks the fewest substeps that keep every
// body stable.
inline constexpr int auto_substeps = 0;

// Fixed steps through an accumulator (default), or the paper's dt = last frame's duration.
enum class TimeStepping : std::uint8_t { fixed, variable };

// Scene-file names: "none", "perimeter", "area"; "paper-euler", "euler", "symplectic-euler",
// "verlet", "rk2", "rk4", "implicit-euler", "xpbd"; "fixed", "variable".
const char* to_string(ShapeKeeping value);
const char* to_string(Integrator value);
const char* to_string(TimeStepping value);
// Parses a scene-file name; std::nullopt when unknown.
std::optional<ShapeKeeping> parse_shape_keeping(std::string_view name);
std::optional<Integrator> parse_integrator(std::string_view name);
std::optional<TimeStepping> parse_time_stepping(std::string_view name);
// Every integrator, in declaration order: what a tool lists, a test loops over.
std::span<const Integrator> all_integrators();

// Box2D-style collision filter bits: bodies A and B touch when
// (A.category & B.mask) != 0 and (B.category & A.mask) != 0.
constexpr std::uint32_t default_category = 1u;
constexpr std::uint32_t default_mask = 0xffffffffu;

// Contact response: against static obstacle segments (the source paper's section 2, docs/paper.md,
// plus restitution, friction and the robustness margins) and between bodies.
struct ContactModel {
    // Normal velocity kept after a bounce, in [0, 1]; 1 = the paper's elastic bounce, for hits faster
    // than restitution_threshold (slower ones do not bounce, so resting contact stays at rest).
    double restitution = 0.0;
    // Coulomb-like tangential velocity loss on contact, in [0, 1].
    double friction = 0.5;
    // Bodies collide with each other (hull particles against hull edges).
    bool bodies = true;
    // A body's hull particles also collide with its own hull edges.
    bool self = false;
    // Normal speeds below this (m/s) do not bounce, so resting contact does not jitter.
    double restitution_threshold = 0.25;
    // How far a reflected particle is kept off the segment (m).
    double offset = 1e-7;
    // A particle this close to a segment (m) moving into it gets the bounce response, so resting
    // contact holds with every integrator.
    double resting_distance = 1e-5;
    // Bound on the paper's recursion at corners.
    int max_bounces = 16;
};

// The largest stable step (s) of `integrator` on one damped mode x'' = -omega2 x - damping x'
// (omega2 in 1/s^2, damping in 1/s): +infinity for the unconditionally stable integrators and for a
// mode with neither. A body's limiting mode is QualityMetrics::critical_omega2 / critical_damping.
double stable_step(Integrator integrator, double omega2, double damping);
// implicit_euler and xpbd: stable at any step.
bool is_unconditionally_stable(Integrator integrator);

// Settings of a world, fixed at creation (Box2D-style definition with defaults).
struct WorldDef {
    Vec2 gravity{0.0, -9.81};                             // acceleration of every particle (m/s^2)
    Integrator integrator = Integrator::symplectic_euler; // one integrator for the whole world
    TimeStepping stepping = TimeStepping::fixed; // accumulator + fixed steps, or the paper's variable dt
    double dt = 1.0 / 120.0;                     // fixed step (s), > 0
    // Integrator steps per fixed step, >= 1, or auto_substeps: the fewest that keep every body's
    // largest stable step (after its scales) above the step with a safety margin (substep_margin).
    // implicit_euler takes 1; xpbd, stable at any step but soft at large ones (one iteration per
    // substep), takes as many as symplectic Euler would need.
    int substeps = auto_substeps;
    int max_steps_per_update = 8; // fixed steps one update() may take; the rest is dropped
    // Variable stepping: a longer frame counts as this long (a hitch does not explode the scene); the
    // frame is split into as many steps as stability asks for.
    double max_frame_seconds = 0.1;
    ContactModel contact; // contact response against obstacles
    // Threads that share each step, the calling thread included: 1 = no extra thread, 0 = one per
    // core. Results are bit-identical for any count.
    int workers = 1;
    // Bodies (with everything they touch) slower than sleep_speed everywhere for sleep_time stop
    // being integrated until a contact, a force or a velocity change wakes them (Box2D's rule).
    bool sleeping = true;
    double sleep_speed = 0.05; // m/s, every particle of the body
    double sleep_time = 0.5;   // s
};

// A world's definition with every field at its default.
inline WorldDef default_world_def()
{
    return WorldDef{};
}

} // namespace meko
