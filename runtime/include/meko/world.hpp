#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "meko/asset.hpp"
#include "meko/body_id.hpp"
#include "meko/event.hpp"
#include "meko/joint.hpp"
#include "meko/obstacle.hpp"
#include "meko/query.hpp"
#include "meko/vec2.hpp"
#include "meko/world_def.hpp"

namespace meko {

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
    // Tearing: an internal (non-hull) spring whose strain (length - rest) / rest exceeds this is
    // removed, with the fill triangles on it, and listed in World::torn_springs(); 0: never tears.
    double tear_strain = 0.0;
    Plasticity plasticity;       // dents that stay (joint.hpp); off by default
    std::uint64_t user_data = 0; // the game's value, returned by queries and events
    bool contact_events = false; // report its contacts' begin and end (World::contact_begins)
    bool sensor = false;         // reports bodies entering its hull (World::sensor_enters), pushes no body
};

// A body's definition with every field at its default.
constexpr BodyDef default_body_def()
{
    return BodyDef{};
}

// A body as the world stores it: contiguous ranges into the world's particle, spring, hull and
// triangle arrays. Indices stored in those arrays are world (global) particle indices. They stay
// put until destroy_body(): that moves every later body's ranges down by what it removed.
struct Body {
    BodyId id;                        // the body's handle
    std::uint32_t first_particle = 0; // first particle in World particle arrays
    std::uint32_t particle_count = 0; // number of particles
    std::uint32_t first_spring = 0;   // first spring in World spring arrays
    std::uint32_t spring_count = 0;   // number of springs
    std::uint32_t first_stretch = 0;  // first entry in the stretch-limit arrays (stretch_limit only)
    std::uint32_t first_hull = 0;     // first entry in World::hull() / hull_springs()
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
    BodyModel model;          // pressure and shape matching in use (the asset's, overridden by the BodyDef)
    double tear_strain = 0.0; // see BodyDef
    Plasticity plasticity;
    std::uint64_t user_data = 0; // see BodyDef (World::set_user_data changes it)
    bool contact_events = false;
    bool sensor = false;
};

// Axis-aligned bounding box (m).
struct Box {
    Vec2 min; // lower-left corner
    Vec2 max; // upper-right corner
};

// A body whose largest stable step is shorter than the integrator step the world takes.
struct StabilityWarning {
    BodyId body;              // the body with the shortest stable step
    double stable_step = 0.0; // its largest stable step with the world's integrator (s)
    double step = 0.0;        // the integrator step taken: dt / substeps (s)
    int substeps_needed = 0;  // substeps per fixed step that would be stable
};

class WorldState; // what World keeps behind its pointer, defined in the runtime's sources

// Particles joined by damped springs, moving among static obstacle segments.
// Storage is structure-of-arrays; each body is a contiguous range of particles and springs.
// Memory is reserved when bodies are added: stepping never allocates, and neither does adding a body
// no larger than one destroyed before. Functions taking a BodyId throw meko::Error when the id is
// stale (its body was destroyed), foreign (from another world) or null. A moved-from World may only
// be assigned to or destroyed.
class World {
public:
    // An empty world; throws meko::Error on invalid settings (dt <= 0, substeps < 1, ...).
    explicit World(const WorldDef& def = default_world_def());
    ~World();
    World(World&&) noexcept;
    World& operator=(World&&) noexcept;
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // Threads sharing the step (WorldDef::workers, 0 resolved to the core count).
    unsigned workers() const;
    // Integrator steps per fixed step now (WorldDef::substeps, auto resolved for the bodies there).
    int substeps() const;
    // A body's largest stable integrator step with the world's integrator (s; +infinity when any).
    double stable_step(BodyId body) const;
    // The body least stable at the world's step, when some body's stable step is shorter than it:
    // the world as configured will blow up. Empty when every body is stable (always with auto).
    std::optional<StabilityWarning> stability_warning() const;
    // Fraction of a body's predicted stable step that auto substeps use at most.
    static constexpr double substep_margin = 0.8;
    // The most substeps auto picks; a body needing more gets a stability_warning().
    static constexpr int max_auto_substeps = 256;
    // Whether a body is asleep (not integrated until something wakes it), and waking it by hand.
    bool is_asleep(BodyId body) const;
    void wake(BodyId body);
    // Bodies asleep now.
    std::size_t sleeping_bodies() const;

    // Adds a body made from an asset; returns its id. Throws meko::Error on a bad definition, or an
    // asset that validate_asset would refuse for what the world reads (its text fields are not read).
    BodyId add_body(const Asset& asset, const BodyDef& def = default_body_def());
    // Removes a body: its particles, springs, hull and triangles leave the arrays, the bodies after it
    // move down (Body ranges, particle and spring indices, positions in bodies()), the bodies it
    // touched wake, and its slot is kept for the next add_body() with a new generation. Its
    // attachments, drags and pins go with it (their ids become stale; they are not listed as broken).
    void destroy_body(BodyId body);
    // Whether `body` names a body of this world now (not destroyed, not another world's, not null).
    bool is_valid(BodyId body) const;
    // Adds a static obstacle polyline (>= 2 points, m); returns the index of its first segment.
    std::size_t add_obstacle(std::span<const Vec2> polyline);
    // Adds a solid or sensor obstacle (obstacle.hpp); throws meko::Error on a bad definition.
    ObstacleId add_obstacle(const ObstacleDef& def);
    // Removes one: its segments leave obstacles() (the later ones move down); the bodies wake.
    void destroy_obstacle(ObstacleId obstacle);
    bool is_valid(ObstacleId obstacle) const;
    // Obstacles alive, in the order added (destroy_obstacle closes the gap): solid, sensor, kinematic.
    std::size_t obstacle_count() const;
    ObstacleId obstacle_id(std::size_t index) const; // throws meko::Error when index >= obstacle_count()
    std::uint64_t user_data(ObstacleId obstacle) const;
    // A kinematic obstacle's placement at the end of the next step (end points move linearly within
    // each substep), or its velocity, applied every step until changed; and its placement now.
    // Throw meko::Error for a static or sensor obstacle or a bad id (docs/runtime.md).
    void set_obstacle_transform(ObstacleId obstacle, Vec2 position, double angle);
    void set_obstacle_velocity(ObstacleId obstacle, Vec2 velocity, double angular_velocity);
    ObstaclePlacement obstacle_placement(ObstacleId obstacle) const;
    void set_user_data(BodyId body, std::uint64_t value);

    // Queries (query.hpp), between steps: exact geometry, read only, safe from several threads at
    // once. query_point and query_box write at most out.size() hits, in body order, and return how
    // many there are; docs/runtime.md gives the rules for points on edges and rays through corners.
    std::size_t query_point(Vec2 point, std::span<PointHit> out,
                            const QueryFilter& filter = default_query_filter()) const;
    std::size_t query_box(const Box& box, std::span<BodyHit> out,
                          const QueryFilter& filter = default_query_filter()) const;
    std::optional<RayHit> ray_cast(Vec2 from, Vec2 to,
                                   const QueryFilter& filter = default_query_filter()) const;
    // Every hit along the ray by fraction, into `out` (cleared first); returns their count.
    std::size_t ray_cast_all(Vec2 from, Vec2 to, std::vector<RayHit>& out,
                             const QueryFilter& filter = default_query_filter()) const;
    std::optional<ParticleHit> closest_particle(Vec2 point, double max_distance,
                                                const QueryFilter& filter = default_query_filter()) const;

    // Attachments (joint.hpp): adds one between two ends and returns its id. Throws meko::Error on a
    // bad definition (a stale body, a particle or triangle out of range, weights not summing to 1,
    // negative coefficients, two world points). The bodies it joins wake; the substeps are chosen
    // again, counting its stiffness.
    AttachmentId add_attachment(const AttachmentDef& def);
    void destroy_attachment(AttachmentId attachment);
    bool is_valid(AttachmentId attachment) const;
    // Its rest length (m), current length (m) and the magnitude of its force at the last evaluation (N).
    double attachment_rest_length(AttachmentId attachment) const;
    double attachment_length(AttachmentId attachment) const;
    double attachment_force(AttachmentId attachment) const;
    // Where an end is now (m).
    Vec2 attachment_point(AttachmentId attachment, int end) const; // end 0: a, 1: b
    std::size_t attachment_count() const;

    // Dragging: grabs the body at `point` (the fill triangle under it, else its nearest particle) with
    // a capped soft spring toward a target that starts at `point`; returns the drag's attachment id.
    AttachmentId add_drag(BodyId body, Vec2 point, const DragDef& def = default_drag_def());
    void move_drag(AttachmentId drag, Vec2 target);
    void end_drag(AttachmentId drag); // destroy_attachment

    // Pins: a particle (the body's own index) moved kinematically to a target. move_pin() sets the
    // target for the end of the next step (step(), advance(), or the first step update() takes); the
    // particle moves there in a straight line over its substeps, with that velocity, every
    // integrator treating it as infinitely heavy. Throws meko::Error on a particle already pinned.
    PinId add_pin(BodyId body, std::uint32_t particle);
    PinId add_pin(BodyId body, std::uint32_t particle, Vec2 target);
    void move_pin(PinId pin, Vec2 target);
    Vec2 pin_target(PinId pin) const;
    void destroy_pin(PinId pin);
    bool is_valid(PinId pin) const;
    std::size_t pin_count() const;

    // What the last step()/advance()/update() call broke or tore, and its events (event.hpp); each
    // list is cleared when the next call starts.
    std::span<const AttachmentBreak> broken_attachments() const;
    std::span<const TornSpring> torn_springs() const;
    std::span<const ContactEvent> contact_begins() const;
    std::span<const ContactEvent> contact_ends() const;
    std::span<const SensorEvent> sensor_enters() const;
    std::span<const SensorEvent> sensor_exits() const;
    std::span<const SleepEvent> sleep_events() const;
    // Counts changes of the bodies' springs and triangles (tearing): renderers rebuild what they keep.
    std::uint64_t topology_version() const;
    // Counts changes of rest lengths and rest areas (plasticity): renderers copy them again.
    std::uint64_t rest_version() const;

    // Advances by one fixed step: substeps() integrator steps of dt / substeps().
    void step();
    // Advances one integrator step of h seconds, whatever the stepping mode (h > 0).
    void advance(double h);
    // Advances by a frame of `frame_seconds`: in fixed mode through the accumulator (whole steps
    // only, at most max_steps_per_update), in variable mode the frame (at most max_frame_seconds) in
    // equal steps, as few as stability allows (one with a stable frame: the paper). Returns the
    // number of integrator steps taken; forces applied stay until a call takes a step.
    int update(double frame_seconds);

    // Adds a force (N) to one particle for the next step() / advance() / update() call that takes a
    // step; cleared after it.
    void apply_force(std::uint32_t particle, Vec2 force);
    // Adds a force (N) to a body, spread over its particles by mass (a uniform acceleration).
    void apply_body_force(BodyId body, Vec2 force);
    // Sets every particle of a body to the same velocity (m/s).
    void set_body_velocity(BodyId body, Vec2 velocity);

    // The settings the world was created with.
    const WorldDef& def() const;
    // Simulated time (s) and integrator steps taken so far.
    double time() const;
    std::uint64_t step_count() const;
    // Particles reflected off an obstacle during the last integrator step.
    std::uint32_t last_contacts() const;
    // Body-against-body contacts (a hull particle against another body's hull edge, or an obstacle
    // corner against a hull edge) resolved during the last integrator step.
    std::uint32_t last_body_contacts() const;
    // Time left in the fixed-step accumulator (s).
    double accumulator() const;

    // Bodies alive, in the order they were added (destroy_body closes the gap).
    std::span<const Body> bodies() const;
    const Body& body(BodyId id) const;
    // Position of a body in bodies() (changes when an earlier body is destroyed).
    std::size_t body_index(BodyId id) const;
    // Obstacle segments (kinematic ones where they are now).
    const Obstacles& obstacles() const;

    // Particle state, one entry per particle (m, m/s, 1/kg, kg). Forces (N) are the spring and
    // external forces of the last evaluation; gravity is applied as an acceleration, not stored.
    std::span<const double> positions_x() const;
    std::span<const double> positions_y() const;
    std::span<const double> velocities_x() const;
    std::span<const double> velocities_y() const;
    std::span<const double> inverse_masses() const;
    std::span<const double> masses() const;
    std::span<const double> forces_x() const;
    std::span<const double> forces_y() const;
    // Position and velocity of one particle.
    Vec2 position(std::uint32_t particle) const;
    Vec2 velocity(std::uint32_t particle) const;
    // Number of particles in the world.
    std::size_t particle_count() const;

    // Spring data, one entry per spring; i and j are world particle indices. Stiffness and damping
    // are the scaled values in use (N/m, N*s/m).
    std::span<const std::uint32_t> spring_i() const;
    std::span<const std::uint32_t> spring_j() const;
    std::span<const double> spring_rest_lengths() const;
    std::span<const double> spring_stiffness() const;
    std::span<const double> spring_damping() const;
    std::span<const SpringKind> spring_kinds() const;
    // Stretch coefficients of a body's springs (parallel to its spring range); empty without stretch limit.
    std::span<const double> stretch_stiffness(BodyId body) const;
    std::span<const double> stretch_damping(BodyId body) const;
    // Current length of a spring (m).
    double spring_length(std::uint32_t spring) const;
    // Number of springs in the world.
    std::size_t spring_count() const;

    // A body's hull loop (world particle indices, counter-clockwise at rest).
    std::span<const std::uint32_t> hull(BodyId body) const;
    // For each hull edge hull[h] -> hull[h + 1] (closing the loop), the world index of the spring
    // joining those particles, or no_spring when the asset has none.
    std::span<const std::uint32_t> hull_springs(BodyId body) const;
    // Rest length of each hull edge (m), from its spring or the scaled rest positions.
    std::span<const double> hull_rest_lengths(BodyId body) const;
    // A body's fill triangles (world particle indices).
    std::span<const AssetTriangle> triangles(BodyId body) const;
    // A body's picture and its particles' texture coordinates (metres_per_pixel and skirt scaled to the
    // body); nullptr when its asset has none. Valid until the body is destroyed.
    const AssetTexture* texture(BodyId body) const;
    // Marker in hull_springs() for a hull edge without a spring.
    static constexpr std::uint32_t no_spring = 0xffffffffu;

    // Mass-weighted centre of a body's particles (m).
    Vec2 center_of_mass(BodyId body) const;
    // Area centroid of the current hull polygon (m); the centre of mass if the area is zero.
    Vec2 centroid(BodyId body) const;
    // Signed area of the current hull polygon (m^2, positive counter-clockwise).
    double hull_area(BodyId body) const;
    // Length of the current hull polygon (m).
    double hull_perimeter(BodyId body) const;
    // Bounding box of a body's particles (m).
    Box bounding_box(BodyId body) const;

    // Kinetic energy sum(m v^2 / 2) of all particles (J).
    double kinetic_energy() const;
    // Gravitational (relative to the origin) plus elastic spring energy (J).
    double potential_energy() const;

private:
    std::unique_ptr<WorldState> mState;
};

} // namespace meko
