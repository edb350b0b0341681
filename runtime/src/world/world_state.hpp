#pragma once

// The World's state and solver (WorldState), behind the one pointer world.hpp declares. The world
// owns the bodies' particles, springs, hull loops and triangles; each stage owns what it keeps
// between steps, in a state of its own (sleep/, body_models/, contact/, integration/), and lists its
// per-body, per-particle and per-hull arrays once, for add_body and destroy_body to size and erase.
// One integrator step hands the stages a StepContext (world_step.cpp). The public World forwards to
// the functions here, with bodies named by their position in mBodies (body_ids.cpp resolves ids).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "body_models/body_model_state.hpp"
#include "contact/body_contact_state.hpp"
#include "contact/kinematic_state.hpp"
#include "contact/obstacle_contact_state.hpp"
#include "events/event_state.hpp"
#include "events/hull_proximity.hpp"
#include "integration/integrator_scratch.hpp"
#include "joints/joint_state.hpp"
#include "meko/asset.hpp"
#include "meko/obstacle.hpp"
#include "meko/vec2.hpp"
#include "meko/world.hpp"
#include "query/query_state.hpp"
#include "sleep/sleep_state.hpp"
#include "world/id_slots.hpp"
#include "world/obstacle_entries.hpp"
#include "world/stability_state.hpp"

namespace meko {

class TaskPool;

// What one integrator step's stages hand each other, in the open: the integrator's drift bound
// feeds far-field skipping and the bodies-apart test; the obstacle pass tells body contact how many
// bodies it found far from every obstacle.
struct StepContext {
    double h = 0.0; // the integrator step (s)
    // No awake particle moved more than this (m) in x or in y while integrating (+infinity when the
    // integrator gives no bound, or shape matching moved particles after it).
    double drift = 0.0;
    std::size_t clear_bodies = 0; // bodies the obstacle pass skipped as far from every obstacle
};

class WorldState {
public:
    explicit WorldState(const WorldDef& def, std::uint32_t world_number);
    ~WorldState();
    WorldState(const WorldState&) = delete;
    WorldState& operator=(const WorldState&) = delete;
    static constexpr std::uint32_t no_spring = World::no_spring;
    static constexpr std::uint32_t no_particle = EdgeContact::no_particle;
    static constexpr double substep_margin = World::substep_margin;
    static constexpr int max_auto_substeps = World::max_auto_substeps;

    // What World forwards to (world.hpp documents them); a body is its position in mBodies.
    unsigned workers() const;
    std::optional<StabilityWarning> stability_warning() const;
    void wake(std::uint32_t body);
    std::size_t sleeping_bodies() const;
    BodyId add_body(const Asset& asset, const BodyDef& def);
    void destroy_body(std::uint32_t body);
    std::size_t add_obstacle(std::span<const Vec2> polyline);
    void step();
    void advance(double h);
    int update(double frame_seconds);
    void apply_force(std::uint32_t particle, Vec2 force);
    void apply_body_force(std::uint32_t body, Vec2 force);
    void set_body_velocity(std::uint32_t body, Vec2 velocity);
    std::span<const double> stretch_stiffness(std::uint32_t body) const;
    std::span<const double> stretch_damping(std::uint32_t body) const;
    double spring_length(std::uint32_t spring) const;
    std::span<const std::uint32_t> hull(std::uint32_t body) const;
    std::span<const std::uint32_t> hull_springs(std::uint32_t body) const;
    std::span<const double> hull_rest_lengths(std::uint32_t body) const;
    std::span<const AssetTriangle> triangles(std::uint32_t body) const;
    const AssetTexture* texture(std::uint32_t body) const { return mTextures[body].get(); }
    Vec2 center_of_mass(std::uint32_t body) const;
    Vec2 centroid(std::uint32_t body) const;
    double hull_area(std::uint32_t body) const;
    double hull_perimeter(std::uint32_t body) const;
    Box bounding_box(std::uint32_t body) const;
    double kinetic_energy() const;
    double potential_energy() const;
    const Body& body(std::uint32_t body) const { return mBodies[body]; }
    Vec2 position(std::uint32_t particle) const { return {mX[particle], mY[particle]}; }
    Vec2 velocity(std::uint32_t particle) const { return {mVX[particle], mVY[particle]}; }

    // Body ids (body_ids.cpp): slot -> position in mBodies and the slot's generation (id_slots.hpp).
    std::uint32_t index_of(BodyId id) const; // throws meko::Error on a stale, foreign or null id
    bool is_valid(BodyId id) const;
    BodyId new_body_id(std::uint32_t index);
    std::uint32_t mWorldNumber = 0;
    IdSlots mBodySlots; // per slot: the body's position in mBodies and its generation

    // Obstacles by id (world_obstacles.cpp): solid ones in mObstacles, sensors in mObstacleEntries.
    ObstacleId add_obstacle(const ObstacleDef& def);
    void destroy_obstacle(std::uint32_t entry);
    std::uint32_t obstacle_entry(ObstacleId id) const; // throws meko::Error on a bad id
    bool is_valid(ObstacleId id) const;
    ObstacleId new_obstacle_id(std::uint32_t entry);
    void add_corners(std::span<const Vec2> polyline);
    void rebuild_corners();
    // Kinematic obstacles (world_kinematic.cpp): each substep's moving segments, particles against
    // them (after the static pass), sleepers near a moving one woken.
    std::size_t kinematic_index(ObstacleId id) const; // throws meko::Error for a static or sensor one
    void add_kinematic(const ObstacleDef& def);
    static void place_kinematic(const KinematicPolyline& k, const ObstaclePlacement& at,
                                std::vector<Segment>& segments);
    void begin_kinematic_substep(double travel, double h);
    std::size_t resolve_kinematic_contacts(double drift);
    std::uint32_t resolve_body_kinematic_contacts(std::size_t body);
    bool kinematic_move_is_clear(std::uint32_t particle, std::uint32_t body, Vec2 moved) const;
    KinematicState mKinematic;
    IdSlots mObstacleSlots; // per slot: the obstacle's position in mObstacleEntries.entries
    ObstacleEntries mObstacleEntries;
    // Counts changes of the bodies and obstacles there are (not of their motion): what queries and
    // events keep about them is rebuilt when it changes.
    std::uint64_t mLayoutVersion = 0;

    // Adding and removing (world.cpp, destroy_body.cpp). Removed: a range a body held in one kind
    // of array.
    struct Removed {
        std::uint32_t first = 0, count = 0;
        std::uint32_t end() const { return first + count; }
        // Where an index from outside the range is once the range is gone.
        std::uint32_t moved(std::uint32_t index) const { return index >= end() ? index - count : index; }
    };
    void size_stage_arrays();
    void drop_external_forces(Removed particles);
    void erase_particles(Removed particles, Removed springs);
    void erase_springs(Removed springs, Removed stretch, Removed particles);
    void erase_hull(Removed hull, Removed springs, Removed particles);
    void erase_body_models(std::uint32_t index, Removed particles);
    void erase_stage_arrays(Removed body, Removed particles, Removed hull);
    void rebuild_spring_incidence();
    // add_body's scratch, kept so that adding a body no larger than one before allocates nothing.
    using SpringPair = std::pair<std::uint64_t, std::uint32_t>; // particle pair key, spring
    std::vector<Vec2> mRestScratch;
    std::vector<SpringPair> mSpringPairScratch;
    std::vector<std::uint32_t> mIncidenceScratch;
    std::vector<std::uint8_t> mHullSeenScratch; // validation's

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
    void add_spring_incidence(const Body& body, std::uint32_t index);
    struct ForceBlock { // consecutive bodies whose spring forces are computed together
        std::uint32_t first_spring = 0, end_spring = 0, first_particle = 0, end_particle = 0;
        std::uint32_t first_body = 0, end_body = 0;
    };

    // Attachments, drags and pins (joints/world_attachments.cpp, joints/world_pins.cpp), applied in
    // evaluate() and held after each integrator step (joints/attachment_forces.cpp); tearing and
    // plasticity after each step (joints/tearing.cpp, joints/plasticity.cpp).
    AttachmentId add_attachment(const AttachmentDef& def);
    void destroy_attachment(std::uint32_t index);
    std::uint32_t attachment_index(AttachmentId id) const; // throws meko::Error on a bad id
    bool is_valid(AttachmentId id) const;
    AttachmentId add_drag(std::uint32_t body, Vec2 point, const DragDef& def);
    void move_drag(std::uint32_t attachment, Vec2 target);
    PinId add_pin(std::uint32_t body, std::uint32_t particle, std::optional<Vec2> target);
    void move_pin(std::uint32_t pin, Vec2 target);
    void destroy_pin(std::uint32_t index);
    std::uint32_t pin_index(PinId id) const; // throws meko::Error on a bad id
    bool is_valid(PinId id) const;
    JointEnd joint_end(const AttachmentPoint& point, const char* name) const;
    Vec2 end_position(const JointEnd& end) const;
    double attachment_force_now(const Attachment& attachment) const;
    void add_body_joints();
    void add_attachment_forces(const double* x, const double* y, const double* vx, const double* vy);
    void begin_pin_substep(double travel, double h);
    void hold_pins();
    void after_joint_step(double h);
    void break_attachments();
    void wake_attached_bodies();
    void tear_body(std::uint32_t body);
    void remove_springs(std::uint32_t body, std::span<const std::uint32_t> springs);
    void yield_body(const PlasticBody& plastic, double h);
    void yield_shape(const PlasticBody& plastic, double h);
    void erase_body_joints(std::uint32_t index, Removed particles, Removed springs);
    void project_xpbd_attachments(double h);
    void group_joined_bodies();
    JointState mJoints;

    // Events (events/world_events.cpp): what touches and what is inside sensors at each frame's end.
    void refresh_events();
    void begin_frame();
    void end_frame();
    void finish_step_call();
    void clear_events();
    HullView hull_view(std::uint32_t body) const;
    Vec2 start_velocity(std::uint32_t body, std::uint32_t edge, double s) const;
    ContactEvent contact_begin(const EventPair& pair, const Proximity& near) const;
    void touch(const EventPair& pair, const Proximity& near);
    void find_body_touches(std::uint32_t a, std::uint32_t b);
    void find_obstacle_touches(std::uint32_t body);
    void find_touching();
    void find_sensor_visits();
    void sort_frame_events(std::size_t begins, std::size_t ends, std::size_t enters, std::size_t exits);
    void record_sleep(std::uint32_t body, bool asleep);
    EventState mEvents;

    // Stepping (world_step.cpp).
    void integrate_step(double h, double pin_travel = 1.0);
    int variable_steps(double frame_seconds);
    int fixed_steps(double frame_seconds);
    void clear_external_forces();
    void begin_step_call(); // forgets the last call's breaks and tears

    // Stability (world_stability.cpp).
    struct LimitingMode {
        double omega2 = 0.0, damping = 0.0;
    };
    LimitingMode body_mode(const Asset& asset, const BodyDef& def, bool stretch_limit) const;
    void set_stable_steps(std::uint32_t body);
    void count_attachment_stiffness();
    void choose_substeps();
    int stable_substeps(double step) const; // steps of at most `step` / n that keep every body stable
    StabilityState mStability;
    int mSubsteps = 1;

    // Sleeping (world_sleep.cpp).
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
    SleepState mSleep;

    // Integration (integrators.cpp; implicit-euler in integrator_implicit.cpp, xpbd in
    // integrator_xpbd.cpp, body by body). integrate returns the drift bound (StepContext::drift).
    double integrate(double h);
    void integrate_rk4(double h);
    void integrate_implicit_euler(double h);
    // A group of bodies solved together: bodies joined by attachments (just one body without them).
    struct ImplicitGroup {
        std::span<const std::uint32_t> bodies;
        std::span<const std::uint32_t> attachments;
    };
    void assemble_implicit(const Body& body, double h);
    void assemble_implicit_attachments(ImplicitGroup group, double h);
    void apply_implicit_matrix(ImplicitGroup group, std::size_t d, std::size_t out);
    void invert_implicit_diagonal(ImplicitGroup group);
    void solve_implicit_group(ImplicitGroup group);
    void keep_momentum(ImplicitGroup group);
    void integrate_implicit_group(ImplicitGroup group, double h);
    void apply_implicit_body(const Body& body, std::size_t d, std::size_t out);
    void integrate_xpbd(double h);
    void predict_xpbd(const Body& body, double h);
    void project_xpbd_body(const Body& body, double h);
    void finish_xpbd(const Body& body, double h);
    template <class Pass>
    void for_awake_bodies(Pass&& pass);
    void project_xpbd_springs(const Body& body, double h);
    void resize_scratch();
    IntegratorScratch mScratch;

    // Gas pressure (body_pressure.cpp) on the bodies listed in mModels.pressure_bodies: a force pass
    // after the spring forces, an area projection in xpbd, a rank-one stiffness in implicit-euler.
    void add_pressure_forces(const double* x, const double* y);
    void add_body_pressure(const Body& body, const double* x, const double* y);
    void project_xpbd_pressure(const Body& body, double h);
    void assemble_implicit_pressure(std::uint32_t body, double h);
    void apply_implicit_pressure(std::uint32_t body, std::size_t d, std::size_t out);
    double gas_energy() const;
    // Shape matching (body_shape_matching.cpp), after the integrator and before contacts.
    void add_body_models(std::span<const Vec2> rest);
    void match_shapes(double h);
    void match_shape(const ShapeMatch& match, double h);
    void set_shape_moments(ShapeMatch& match);
    BodyModelState mModels;

    // Obstacle contact (world_obstacle_contacts.cpp): returns the bodies it skipped as clear.
    std::size_t resolve_obstacle_contacts(double drift);
    std::uint32_t resolve_body_obstacle_contacts(std::size_t body, double drift);
    bool still_clear(std::size_t body, double drift);
    ObstacleContactState mObstacleContact;

    // Body contact (world_body_contacts.cpp; world_bodies_apart.cpp). pairs: sweep for body pairs.
    void resolve_body_contacts(bool pairs);
    void update_body_boxes(bool pairs);
    void update_body_box(std::uint32_t body, bool pairs);
    void update_body_turn(std::uint32_t body);
    void prepare_body_edges(std::uint32_t body);
    void sort_bodies_by_box();
    void find_body_pairs();
    bool sweep_looks_at(std::uint32_t a, std::uint32_t b) const;
    double room_margin() const;
    void keep_bodies_apart();
    bool bodies_still_apart(double drift);
    bool body_in_room(std::uint32_t body, double drift);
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
    bool move_is_clear(std::uint32_t particle, std::uint32_t body, Vec2 moved) const;
    BodyContactState mContacts;
    bool mBodyContact = false; // body contact enabled and something can touch (set in add_body)

    // Queries (query/): the bodies' broad phase, built by the first query after the world changed.
    mutable QueryState mQuery;

    WorldDef mDef;
    Obstacles mObstacles;
    std::vector<Body> mBodies;

    // Particles, springs, hull loops and triangles: each body a contiguous range of each.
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
    // Per body: its picture, sizes scaled to the body (null when untextured; read by renderers only).
    std::vector<std::shared_ptr<const AssetTexture>> mTextures;

    double mTime = 0.0;
    double mAccumulator = 0.0;
    std::uint64_t mStepCount = 0;
    std::uint32_t mLastContacts = 0;
    std::uint32_t mLastBodyContacts = 0;
};

} // namespace meko
