#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "meko/asset.hpp"
#include "meko/obstacle.hpp"
#include "meko/vec2.hpp"

namespace meko {

class TaskPool;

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

// Box2D-style collision filter bits: bodies A and B touch when
// (A.category & B.mask) != 0 and (B.category & A.mask) != 0.
constexpr std::uint32_t default_category = 1u;
constexpr std::uint32_t default_mask = 0xffffffffu;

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
    BodyModel model; // pressure and shape matching in use (the asset's, overridden by the BodyDef)
};

// Axis-aligned bounding box (m).
struct Box {
    Vec2 min; // lower-left corner
    Vec2 max; // upper-right corner
};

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

// A body whose largest stable step is shorter than the integrator step the world takes.
struct StabilityWarning {
    BodyId body;              // the body with the shortest stable step
    double stable_step = 0.0; // its largest stable step with the world's integrator (s)
    double step = 0.0;        // the integrator step taken: dt / substeps (s)
    int substeps_needed = 0;  // substeps per fixed step that would be stable
};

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

// Particles joined by damped springs, moving among static obstacle segments.
// Storage is structure-of-arrays; each body is a contiguous range of particles and springs.
// Memory is reserved when bodies are added: stepping never allocates.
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
    // Integrator steps per fixed step now (WorldDef::substeps, auto resolved for the bodies added).
    int substeps() const { return mSubsteps; }
    // A body's largest stable integrator step with the world's integrator (s; +infinity when any).
    double stable_step(BodyId body) const { return mBodyStableStep.at(body.index); }
    // The body least stable at the world's step, when some body's stable step is shorter than it:
    // the world as configured will blow up. Empty when every body is stable (always with auto).
    std::optional<StabilityWarning> stability_warning() const;
    // Fraction of a body's predicted stable step that auto substeps use at most.
    static constexpr double substep_margin = 0.8;
    // The most substeps auto picks; a body needing more gets a stability_warning().
    static constexpr int max_auto_substeps = 256;
    // Whether a body is asleep (not integrated until something wakes it), and waking it by hand.
    bool is_asleep(BodyId body) const { return mAsleep.at(body.index) != 0; }
    void wake(BodyId body);
    // Bodies asleep now.
    std::size_t sleeping_bodies() const;

    // Adds a body made from a validated asset; returns its id. Throws meko::Error on a bad definition.
    BodyId add_body(const Asset& asset, const BodyDef& def = default_body_def());
    // Adds a static obstacle polyline (>= 2 points, m); returns the index of its first segment.
    std::size_t add_obstacle(std::span<const Vec2> polyline);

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
    const WorldDef& def() const { return mDef; }
    // Simulated time (s) and integrator steps taken so far.
    double time() const { return mTime; }
    std::uint64_t step_count() const { return mStepCount; }
    // Particles reflected off an obstacle during the last integrator step.
    std::uint32_t last_contacts() const { return mLastContacts; }
    // Body-against-body contacts (a hull particle against another body's hull edge, or an obstacle
    // corner against a hull edge) resolved during the last integrator step.
    std::uint32_t last_body_contacts() const { return mLastBodyContacts; }
    // Time left in the fixed-step accumulator (s).
    double accumulator() const { return mAccumulator; }

    // Bodies in creation order.
    std::span<const Body> bodies() const { return mBodies; }
    const Body& body(BodyId id) const { return mBodies.at(id.index); }
    // Static obstacle segments.
    const Obstacles& obstacles() const { return mObstacles; }

    // Particle state, one entry per particle (m, m/s, 1/kg, kg). Forces (N) are the spring and
    // external forces of the last evaluation; gravity is applied as an acceleration, not stored.
    std::span<const double> positions_x() const { return mX; }
    std::span<const double> positions_y() const { return mY; }
    std::span<const double> velocities_x() const { return mVX; }
    std::span<const double> velocities_y() const { return mVY; }
    std::span<const double> inverse_masses() const { return mInvMass; }
    std::span<const double> masses() const { return mMass; }
    std::span<const double> forces_x() const { return mFX; }
    std::span<const double> forces_y() const { return mFY; }
    // Position and velocity of one particle.
    Vec2 position(std::uint32_t particle) const { return {mX[particle], mY[particle]}; }
    Vec2 velocity(std::uint32_t particle) const { return {mVX[particle], mVY[particle]}; }
    // Number of particles in the world.
    std::size_t particle_count() const { return mX.size(); }

    // Spring data, one entry per spring; i and j are world particle indices. Stiffness and damping
    // are the scaled values in use (N/m, N*s/m).
    std::span<const std::uint32_t> spring_i() const { return mSpringI; }
    std::span<const std::uint32_t> spring_j() const { return mSpringJ; }
    std::span<const double> spring_rest_lengths() const { return mRest; }
    std::span<const double> spring_stiffness() const { return mStiffness; }
    std::span<const double> spring_damping() const { return mDamping; }
    std::span<const SpringKind> spring_kinds() const { return mKind; }
    // Stretch coefficients of a body's springs (parallel to its spring range); empty without stretch limit.
    std::span<const double> stretch_stiffness(BodyId body) const;
    std::span<const double> stretch_damping(BodyId body) const;
    // Current length of a spring (m).
    double spring_length(std::uint32_t spring) const;
    // Number of springs in the world.
    std::size_t spring_count() const { return mSpringI.size(); }

    // A body's hull loop (world particle indices, counter-clockwise at rest).
    std::span<const std::uint32_t> hull(BodyId body) const;
    // For each hull edge hull[h] -> hull[h + 1] (closing the loop), the world index of the spring
    // joining those particles, or no_spring when the asset has none.
    std::span<const std::uint32_t> hull_springs(BodyId body) const;
    // Rest length of each hull edge (m), from its spring or the scaled rest positions.
    std::span<const double> hull_rest_lengths(BodyId body) const;
    // A body's fill triangles (world particle indices).
    std::span<const AssetTriangle> triangles(BodyId body) const;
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
    // Spring forces (spring_forces.cpp): a pass over springs writes each spring's force on its
    // particle i, then a pass over particles gathers them (no two threads write one particle).
    struct SpringRun { // consecutive springs computed the same way
        std::uint32_t begin = 0, end = 0;
        bool limited = false;            // a stretch-limited body (one body per run)
        std::uint32_t first_stretch = 0; // index of the run's first stretch coefficients
    };
    void evaluate(const double* x, const double* y, const double* vx, const double* vy);
    void compute_spring_forces(std::size_t begin, std::size_t end, const double* x, const double* y,
                               const double* vx, const double* vy);
    void gather_forces(std::size_t begin, std::size_t end, bool external);
    void add_spring_incidence(const Body& body);
    struct ForceBlock { // consecutive bodies whose spring forces are computed together
        std::uint32_t first_spring = 0, end_spring = 0, first_particle = 0, end_particle = 0;
        std::uint32_t first_body = 0, end_body = 0;
    };
    void integrate_step(double h);
    int variable_steps(double frame_seconds);
    int fixed_steps(double frame_seconds);
    // Stability (world_stability.cpp).
    double body_stable_step(const Asset& asset, const BodyDef& def, bool stretch_limit,
                            Integrator integrator) const;
    void choose_substeps();
    int stable_substeps(double step) const; // steps of at most `step` / n that keep every body stable
    std::vector<double> mBodyStableStep;    // per body (s)
    std::vector<double> mBodyAutoStep;      // per body: the step auto keeps below (s), see choose_substeps
    double mShortestStableStep = 0.0;       // over bodies (s), +infinity when none limits
    double mShortestAutoStep = 0.0;
    int mSubsteps = 1;
    // Sleeping (world_sleep.cpp).
    struct ParticleRange {
        std::uint32_t begin = 0, end = 0;
    };
    void update_sleep(double h);
    // Runs pass(begin, end) over the awake particles, chunk by chunk, over the workers.
    template <class Pass>
    void for_awake_particles(Pass& pass);
    void fall_asleep(std::uint32_t body, std::uint32_t island);
    void wake_island(std::uint32_t body);
    void wake_particle_body(std::uint32_t particle);
    void rebuild_awake_ranges();
    std::uint32_t island_root(std::uint32_t body);
    bool block_asleep(const ForceBlock& block) const;
    std::vector<std::uint8_t> mAsleep;       // per body
    std::vector<double> mSleepTimer;         // per body: how long it has been slow (s)
    std::vector<std::uint32_t> mIsland;      // per body: union-find parent this step, island id asleep
    std::vector<ParticleRange> mAwakeRanges; // awake particles, in chunks of at most a grain
    std::size_t mSleepingCount = 0;
    bool mAwakeRangesStale = true;
    void integrate(double h);
    void integrate_rk4(double h);
    // implicit-euler (integrator_implicit.cpp) and xpbd (integrator_xpbd.cpp), body by body.
    void integrate_implicit_euler(double h);
    void assemble_implicit(const Body& body, double h);
    void apply_implicit_matrix(const Body& body, std::size_t d, std::size_t out);
    void invert_implicit_diagonal(const Body& body);
    void solve_implicit_body(const Body& body);
    void integrate_xpbd(double h);
    void project_xpbd_springs(const Body& body, double h);
    // Gas pressure (body_pressure.cpp) on the bodies listed in mPressureBodies: a force pass after
    // the spring forces, an area projection in xpbd, a rank-one stiffness in implicit-euler.
    void add_pressure_forces(const double* x, const double* y);
    void add_body_pressure(const Body& body, const double* x, const double* y);
    void project_xpbd_pressure(const Body& body, double h);
    void assemble_implicit_pressure(std::uint32_t body, double h);
    void apply_implicit_pressure(std::uint32_t body, std::size_t d, std::size_t out);
    double gas_energy() const;
    std::vector<std::uint32_t> mPressureBodies;
    std::vector<double> mGasStiffness;          // per body: implicit-euler's h^2 dp/dA (0 without gas)
    std::vector<double> mAreaGradX, mAreaGradY; // per hull entry: dA/dx of its body's area (xpbd, implicit)
    // Shape matching (body_shape_matching.cpp), after the integrator and before contacts.
    struct ShapeMatch {
        std::uint32_t body = 0;
        std::uint32_t first_rest = 0; // the body's rest offsets in mShapeRestX/Y, one per particle
        double aqq_xx = 0.0, aqq_xy = 0.0, aqq_yy = 0.0; // (sum m q q^T)^-1, symmetric
    };
    void add_body_models(std::span<const Vec2> rest);
    void match_shapes(double h);
    void match_shape(const ShapeMatch& match, double h);
    std::vector<ShapeMatch> mShapeMatches;
    std::vector<double> mShapeRestX, mShapeRestY; // rest positions relative to the centre of mass (m)
    void resolve_obstacle_contacts();             // world_obstacle_contacts.cpp
    std::uint32_t resolve_body_obstacle_contacts(std::size_t body);
    bool still_clear(std::size_t body);
    void resolve_body_contacts(bool pairs); // world_body_contacts.cpp; pairs: sweep for body pairs
    void resize_scratch();
    void clear_external_forces();

    WorldDef mDef;
    Obstacles mObstacles;
    std::vector<Body> mBodies;

    std::vector<double> mX, mY, mVX, mVY, mInvMass, mMass, mFX, mFY;
    std::vector<double> mExtFX, mExtFY; // external forces for the next step
    // The particles given a force since the last step (each once, mForced marks them), so that
    // clearing costs what was applied, not a pass over every particle; none: no external forces.
    std::vector<std::uint32_t> mForcedParticles;
    std::vector<std::uint8_t> mForced;

    std::vector<std::uint32_t> mSpringI, mSpringJ;
    std::vector<double> mRest, mStiffness, mDamping;
    std::vector<SpringKind> mKind;
    std::vector<double> mStretchStiffness, mStretchDamping; // stretch-limited bodies only
    std::vector<SpringRun> mSpringRuns;
    std::vector<double> mSpringFX, mSpringFY; // force of each spring on its particle i (N)
    // Springs of each particle, compressed rows: as its i from mAsIStart[p], as its j from mAsJStart[p].
    std::vector<std::uint32_t> mAsIStart, mAsI, mAsJStart, mAsJ;
    std::vector<ForceBlock> mForceBlocks;
    bool mLargeBody = false; // a body has more springs than a block
    std::unique_ptr<TaskPool> mPool;

    std::vector<std::uint32_t> mHull, mHullSprings;
    std::vector<double> mHullRest;
    std::vector<AssetTriangle> mTriangles;

    // Integrator scratch, sized when bodies are added, only as many arrays as the integrator needs.
    std::vector<double> mX0, mY0;             // positions at the start of the step
    std::vector<double> mSX, mSY, mSVX, mSVY; // a stage's state (rk2, rk4)
    std::vector<double> mKX, mKY, mKVX, mKVY; // rk4 weighted sums
    std::vector<double> mAX, mAY;             // accelerations of the last evaluation
    // implicit-euler: velocity change of the last step (the next solve's first guess), conjugate
    // gradient vectors (6 per particle), inverse diagonal blocks (3 per particle), spring blocks (4).
    std::vector<double> mDVX, mDVY, mCG, mCGDiagonal, mSpringBlocks;

    double mTime = 0.0;
    double mAccumulator = 0.0;
    std::uint64_t mStepCount = 0;
    std::uint32_t mLastContacts = 0;
    std::uint32_t mLastBodyContacts = 0;
    bool mBodyContact = false; // body contact enabled and something can touch (set in add_body)

    // Body contact state (world_body_contacts.cpp), sized when bodies and obstacles are added.
    // One contact: a hull particle (or an obstacle corner) against a hull edge a -> b of a body.
    struct EdgeContact {
        std::uint32_t particle = 0; // world particle index, or no_particle for an obstacle corner
        std::uint32_t a = 0, b = 0; // the edge's particles, in the other body's hull order
        std::uint32_t particle_body = 0, edge_body = 0; // bodies of the particle and of the edge
        Vec2 corner;                                    // the obstacle corner (particle == no_particle)
        Vec2 normal;                                    // outward normal of the edge at the velocity solve
        double s = 0.0;                                 // where along the edge (0 at a, 1 at b)
        double budget = 0.0; // how far projection may still separate it this step (m)
        double mass = 0.0;   // effective mass of the contact along the normal (kg)
        double target = 0.0; // normal relative speed wanted after the solve (restitution)
        double normal_impulse = 0.0, tangent_impulse = 0.0; // accumulated (N s)
    };
    static constexpr std::uint32_t no_particle = 0xffffffffu;
    // A hull edge a -> b over this step (positions at its start and end, the body's inside on its
    // left: a mirrored hull's edges are reversed).
    struct HullEdge {
        Vec2 a0, a1, b0, b1;
        std::uint32_t a = 0, b = 0;
    };
    // The same edges' boxes and end positions as separate arrays, like mHull: the tests every
    // candidate edge gets run over them without branches.
    struct HullEdgeArrays {
        std::vector<double> min_x, min_y, max_x, max_y; // box of the edge's four positions
        std::vector<double> end_ax, end_ay, end_bx, end_by;
        void resize(std::size_t count);
    };
    void update_body_boxes(bool pairs);
    void update_body_box(std::uint32_t body, bool pairs);
    void update_body_turn(std::uint32_t body);
    void prepare_body_edges(std::uint32_t body);
    void sort_bodies_by_box();
    void find_body_pairs();
    bool sweep_looks_at(std::uint32_t a, std::uint32_t b) const;
    double room_margin() const; // world_bodies_apart.cpp
    void keep_bodies_apart();
    bool bodies_still_apart();
    bool body_in_room(std::uint32_t body);
    template <class Detect>
    void collect_contacts(std::size_t count, Detect&& detect);
    void detect_pair_contacts(std::uint32_t a, std::uint32_t b, std::vector<EdgeContact>& out) const;
    void detect_particle_contacts(std::uint32_t particle, std::uint32_t own, std::uint32_t other,
                                  std::vector<EdgeContact>& out) const;
    void detect_corner_contacts(std::uint32_t body, std::vector<EdgeContact>& out) const;
    void solve_edge_contact_positions();
    void correct_contact_position(EdgeContact& contact);
    void solve_edge_contact_velocities();
    void move_contact_particle(std::uint32_t particle, std::uint32_t body, Vec2 delta);
    struct ContactChunk { // where one chunk of detection left its contacts
        unsigned worker = 0;
        std::size_t begin = 0, end = 0;
    };
    std::vector<HullEdge> mHullEdges; // this step's hull edges, like mHull
    HullEdgeArrays mHullEdgeArrays;
    std::vector<std::uint8_t> mBodyNeedsEdges; // in a pair or near an obstacle corner this step
    struct ObstaclesAround {                   // the obstacle segments touching a box around a body
        static constexpr std::uint32_t capacity = 15, too_many = 0xffffffffu;
        Box box;
        std::uint32_t count = 0; // or too_many
        std::uint32_t segments[capacity];
    };
    bool move_is_clear(std::uint32_t particle, std::uint32_t body, Vec2 moved) const;
    std::vector<ObstaclesAround> mBodyObstacles;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> mBodyPairs; // boxes overlap this step
    std::vector<std::vector<EdgeContact>> mWorkerContacts;           // detection output per worker
    std::vector<ContactChunk> mContactChunks;
    std::vector<Box> mBodyBoxes;    // swept box of each body over the step, grown by the reach
    std::vector<Box> mBodyEndBoxes; // box of each body at the end of the step, grown by the reach
    // Each body's particle boxes (swept, end) as the obstacle pass found them, valid when
    // mBodyBoundsStep equals mStepCount (the pass moved nothing of the body this step).
    std::vector<Box> mBodySwept, mBodyEnd;
    std::vector<std::uint64_t> mBodyBoundsStep;
    // Far-field skipping (world_obstacle_contacts.cpp). mStepDrift: no awake particle moved more
    // than this (m) in x or in y during the integration of this step (+infinity when the integrator
    // gives no bound, or shape matching moves particles after it). mObstacleClearance: per body,
    // how much farther (m) its particles may drift before its swept box, grown by the contact reach,
    // can touch an obstacle segment's box (0 when unknown); mBodyClearStep: the step the obstacle
    // pass last skipped the body on that account.
    double mStepDrift = 0.0;
    std::vector<double> mObstacleClearance;
    std::vector<std::uint64_t> mBodyClearStep;
    std::size_t mClearBodies = 0;          // bodies the obstacle pass skipped so this step
    std::vector<std::int8_t> mBodyTurn;    // hull runs +1 counter-clockwise, -1 mirrored, 0 flat
    std::vector<Vec2> mBodyStartCentres;   // centre at the step's start, for bodies near obstacles
    std::vector<std::uint32_t> mBodyOrder; // bodies sorted by box min x, then index (sweep and prune)
    // Bodies apart (world_bodies_apart.cpp): while mBodiesApart, each body's boxes (grown by the
    // reach) stay inside its mBodyRoom, and no two rooms overlap. mBodyRoomSlack: how much farther
    // (m) its particles may drift in x or y and stay inside (0 when unknown). mApartRetryStep: the
    // first step to try again after bodies were found too close for rooms.
    bool mBodiesApart = false;
    std::vector<Box> mBodyRoom;
    std::vector<double> mBodyRoomSlack;
    std::uint64_t mApartRetryStep = 0;
    std::vector<EdgeContact> mEdgeContacts; // this step's contacts
    std::vector<std::uint8_t> mPinned;      // particle may not move for contact (an obstacle blocks it)
    std::vector<Vec2> mCorners;             // obstacle segment end points, sorted by x
    double mContactReach = 0.0;             // resting-contact distance of body contact (m)
};

} // namespace meko
