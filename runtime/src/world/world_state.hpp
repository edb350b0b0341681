#pragma once

// The World's state and solver (WorldState), behind the one pointer world.hpp declares. Each stage reads and
// writes these arrays; the public World forwards to the functions here, with bodies named by their
// position in mBodies (World resolves BodyIds to it, body_ids.cpp).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "meko/asset.hpp"
#include "meko/obstacle.hpp"
#include "meko/vec2.hpp"
#include "meko/world.hpp"

namespace meko {

class TaskPool;

class WorldState {
public:
    explicit WorldState(const WorldDef& def, std::uint32_t world_number);
    static constexpr std::uint32_t no_spring = World::no_spring;
    static constexpr double substep_margin = World::substep_margin;
    static constexpr int max_auto_substeps = World::max_auto_substeps;
    ~WorldState();
    WorldState(const WorldState&) = delete;
    WorldState& operator=(const WorldState&) = delete;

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

    // Body ids (body_ids.cpp): slot -> position in mBodies and the slot's generation.
    std::uint32_t index_of(BodyId id) const; // throws meko::Error on a stale, foreign or null id
    bool is_valid(BodyId id) const;
    BodyId new_body_id(std::uint32_t index);
    void free_body_id(BodyId id);
    std::uint32_t mWorldNumber = 0;
    std::vector<std::uint32_t> mSlotIndex;      // per slot: the body's position in mBodies
    std::vector<std::uint32_t> mSlotGeneration; // per slot: its body's generation, or the next one while free
    std::vector<std::uint32_t> mFreeSlots;      // slots of destroyed bodies, reused last in first out

    // Removal (destroy_body.cpp): a range a body held in one kind of array.
    struct Removed {
        std::uint32_t first = 0, count = 0;
        std::uint32_t end() const { return first + count; }
        // Where an index from outside the range is once the range is gone.
        std::uint32_t moved(std::uint32_t index) const { return index >= end() ? index - count : index; }
    };
    void drop_external_forces(Removed particles);
    void erase_particles(Removed particles);
    void erase_springs(Removed springs, Removed stretch, Removed particles);
    void erase_hull(Removed hull, Removed springs, Removed particles);
    void erase_body_models(std::uint32_t index, Removed particles);
    void erase_per_body(std::uint32_t index);
    void rebuild_spring_incidence();
    // add_body's scratch, kept so that adding a body no larger than one before allocates nothing.
    using SpringPair = std::pair<std::uint64_t, std::uint32_t>; // particle pair key, spring
    std::vector<Vec2> mRestScratch;
    std::vector<SpringPair> mSpringPairScratch;
    std::vector<std::uint32_t> mIncidenceScratch;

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
