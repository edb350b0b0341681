// The public World: each call resolves its BodyIds and forwards to WorldState.

#include <atomic>
#include <string>

#include "meko/error.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

// Worlds are numbered from 1 in creation order, so a BodyId names its world.
std::uint32_t next_world_number()
{
    static std::atomic<std::uint32_t> last{0};
    std::uint32_t number = ++last;
    while (number == 0) number = ++last; // after wrapping around: 0 means no world
    return number;
}

} // namespace

World::World(const WorldDef& def) : mState(std::make_unique<WorldState>(def, next_world_number())) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

unsigned World::workers() const
{
    return mState->workers();
}
int World::substeps() const
{
    return mState->mSubsteps;
}
double World::stable_step(BodyId body) const
{
    return mState->mStability.stable_step[mState->index_of(body)];
}
std::optional<StabilityWarning> World::stability_warning() const
{
    return mState->stability_warning();
}
bool World::is_asleep(BodyId body) const
{
    return mState->mSleep.asleep[mState->index_of(body)] != 0;
}
void World::wake(BodyId body)
{
    mState->wake(mState->index_of(body));
}
std::size_t World::sleeping_bodies() const
{
    return mState->sleeping_bodies();
}

BodyId World::add_body(const Asset& asset, const BodyDef& def)
{
    return mState->add_body(asset, def);
}
void World::destroy_body(BodyId body)
{
    mState->destroy_body(mState->index_of(body));
}
bool World::is_valid(BodyId body) const
{
    return mState->is_valid(body);
}
std::size_t World::add_obstacle(std::span<const Vec2> polyline)
{
    return mState->add_obstacle(polyline);
}
ObstacleId World::add_obstacle(const ObstacleDef& def)
{
    return mState->add_obstacle(def);
}
void World::destroy_obstacle(ObstacleId obstacle)
{
    mState->destroy_obstacle(mState->obstacle_entry(obstacle));
}
bool World::is_valid(ObstacleId obstacle) const
{
    return mState->is_valid(obstacle);
}
std::size_t World::obstacle_count() const
{
    return mState->mObstacleEntries.entries.size();
}
ObstacleId World::obstacle_id(std::size_t index) const
{
    const auto& entries = mState->mObstacleEntries.entries;
    if (index >= entries.size())
        throw Error("world", "obstacle_id",
                    std::to_string(index) + " is out of range (the world has " +
                        std::to_string(entries.size()) + " obstacles)");
    return entries[index].id;
}
void World::set_user_data(BodyId body, std::uint64_t value)
{
    mState->mBodies[mState->index_of(body)].user_data = value;
}

void World::step()
{
    mState->step();
}
void World::advance(double h)
{
    mState->advance(h);
}
int World::update(double frame_seconds)
{
    return mState->update(frame_seconds);
}

void World::apply_force(std::uint32_t particle, Vec2 force)
{
    mState->apply_force(particle, force);
}
void World::apply_body_force(BodyId body, Vec2 force)
{
    mState->apply_body_force(mState->index_of(body), force);
}
void World::set_body_velocity(BodyId body, Vec2 velocity)
{
    mState->set_body_velocity(mState->index_of(body), velocity);
}

const WorldDef& World::def() const
{
    return mState->mDef;
}
double World::time() const
{
    return mState->mTime;
}
std::uint64_t World::step_count() const
{
    return mState->mStepCount;
}
std::uint32_t World::last_contacts() const
{
    return mState->mLastContacts;
}
std::uint32_t World::last_body_contacts() const
{
    return mState->mLastBodyContacts;
}
double World::accumulator() const
{
    return mState->mAccumulator;
}

std::span<const Body> World::bodies() const
{
    return mState->mBodies;
}
const Body& World::body(BodyId id) const
{
    return mState->mBodies[mState->index_of(id)];
}
std::size_t World::body_index(BodyId id) const
{
    return mState->index_of(id);
}
const Obstacles& World::obstacles() const
{
    return mState->mObstacles;
}

std::span<const double> World::positions_x() const
{
    return mState->mX;
}
std::span<const double> World::positions_y() const
{
    return mState->mY;
}
std::span<const double> World::velocities_x() const
{
    return mState->mVX;
}
std::span<const double> World::velocities_y() const
{
    return mState->mVY;
}
std::span<const double> World::inverse_masses() const
{
    return mState->mInvMass;
}
std::span<const double> World::masses() const
{
    return mState->mMass;
}
std::span<const double> World::forces_x() const
{
    return mState->mFX;
}
std::span<const double> World::forces_y() const
{
    return mState->mFY;
}
Vec2 World::position(std::uint32_t particle) const
{
    return {mState->mX[particle], mState->mY[particle]};
}
Vec2 World::velocity(std::uint32_t particle) const
{
    return {mState->mVX[particle], mState->mVY[particle]};
}
std::size_t World::particle_count() const
{
    return mState->mX.size();
}

std::span<const std::uint32_t> World::spring_i() const
{
    return mState->mSpringI;
}
std::span<const std::uint32_t> World::spring_j() const
{
    return mState->mSpringJ;
}
std::span<const double> World::spring_rest_lengths() const
{
    return mState->mRest;
}
std::span<const double> World::spring_stiffness() const
{
    return mState->mStiffness;
}
std::span<const double> World::spring_damping() const
{
    return mState->mDamping;
}
std::span<const SpringKind> World::spring_kinds() const
{
    return mState->mKind;
}
std::span<const double> World::stretch_stiffness(BodyId body) const
{
    return mState->stretch_stiffness(mState->index_of(body));
}
std::span<const double> World::stretch_damping(BodyId body) const
{
    return mState->stretch_damping(mState->index_of(body));
}
double World::spring_length(std::uint32_t spring) const
{
    return mState->spring_length(spring);
}
std::size_t World::spring_count() const
{
    return mState->mSpringI.size();
}

std::span<const std::uint32_t> World::hull(BodyId body) const
{
    return mState->hull(mState->index_of(body));
}
std::span<const std::uint32_t> World::hull_springs(BodyId body) const
{
    return mState->hull_springs(mState->index_of(body));
}
std::span<const double> World::hull_rest_lengths(BodyId body) const
{
    return mState->hull_rest_lengths(mState->index_of(body));
}
std::span<const AssetTriangle> World::triangles(BodyId body) const
{
    return mState->triangles(mState->index_of(body));
}
const AssetTexture* World::texture(BodyId body) const
{
    return mState->texture(mState->index_of(body));
}

Vec2 World::center_of_mass(BodyId body) const
{
    return mState->center_of_mass(mState->index_of(body));
}
Vec2 World::centroid(BodyId body) const
{
    return mState->centroid(mState->index_of(body));
}
double World::hull_area(BodyId body) const
{
    return mState->hull_area(mState->index_of(body));
}
double World::hull_perimeter(BodyId body) const
{
    return mState->hull_perimeter(mState->index_of(body));
}
Box World::bounding_box(BodyId body) const
{
    return mState->bounding_box(mState->index_of(body));
}

double World::kinetic_energy() const
{
    return mState->kinetic_energy();
}
double World::potential_energy() const
{
    return mState->potential_energy();
}

} // namespace meko
