#include <algorithm>
#include <cmath>
#include <string>
#include <thread>
#include <utility>

#include "asset/asset_validate.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "world/capacity.hpp"
#include "world/task_pool.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

constexpr int max_workers = 256;

void check_world_def(const WorldDef& def)
{
    const char* source = "world";
    if (!std::isfinite(def.gravity.x) || !std::isfinite(def.gravity.y))
        throw Error(source, "gravity", "must be finite");
    if (!(def.dt > 0.0) || !std::isfinite(def.dt)) throw Error(source, "dt", "must be a finite number > 0");
    if (def.substeps < 0) throw Error(source, "substeps", "must be >= 1, or auto_substeps (0)");
    if (!(def.max_frame_seconds > 0.0) || !std::isfinite(def.max_frame_seconds))
        throw Error(source, "max_frame_seconds", "must be a finite number > 0");
    if (def.max_steps_per_update < 1) throw Error(source, "max_steps_per_update", "must be >= 1");
    const ContactModel& c = def.contact;
    if (!(c.restitution >= 0.0 && c.restitution <= 1.0))
        throw Error(source, "contact.restitution", "must be in [0, 1]");
    if (!(c.friction >= 0.0 && c.friction <= 1.0))
        throw Error(source, "contact.friction", "must be in [0, 1]");
    if (!(c.restitution_threshold >= 0.0))
        throw Error(source, "contact.restitution_threshold", "must be >= 0");
    if (!(c.offset > 0.0) || !std::isfinite(c.offset)) throw Error(source, "contact.offset", "must be > 0");
    if (!(c.resting_distance >= 0.0)) throw Error(source, "contact.resting_distance", "must be >= 0");
    if (c.max_bounces < 1) throw Error(source, "contact.max_bounces", "must be >= 1");
    if (!(def.sleep_speed >= 0.0) || !std::isfinite(def.sleep_speed))
        throw Error(source, "sleep_speed", "must be a finite number >= 0");
    if (!(def.sleep_time > 0.0)) throw Error(source, "sleep_time", "must be > 0");
    if (def.workers < 0 || def.workers > max_workers)
        throw Error(source, "workers",
                    "must be in [0, " + std::to_string(max_workers) + "] (0 = one per core)");
}

unsigned resolve_workers(int workers)
{
    if (workers > 0) return static_cast<unsigned>(workers);
    return std::clamp(std::thread::hardware_concurrency(), 1u, static_cast<unsigned>(max_workers));
}

void check_body_def(const BodyDef& def, std::string_view source)
{
    if (!std::isfinite(def.position.x) || !std::isfinite(def.position.y))
        throw Error(std::string(source), "position", "must be finite");
    if (!std::isfinite(def.velocity.x) || !std::isfinite(def.velocity.y))
        throw Error(std::string(source), "velocity", "must be finite");
    if (!std::isfinite(def.rotation)) throw Error(std::string(source), "rotation", "must be finite");
    if (!(def.scale > 0.0) || !std::isfinite(def.scale))
        throw Error(std::string(source), "scale", "must be a finite number > 0");
    if (!(def.stiffness_scale > 0.0) || !std::isfinite(def.stiffness_scale))
        throw Error(std::string(source), "stiffness_scale", "must be a finite number > 0");
    if (!(def.damping_scale >= 0.0) || !std::isfinite(def.damping_scale))
        throw Error(std::string(source), "damping_scale", "must be a finite number >= 0");
    if (def.pressure && (!(*def.pressure >= 0.0) || !std::isfinite(*def.pressure)))
        throw Error(std::string(source), "pressure", "must be a finite number >= 0");
    if (def.shape_stiffness && !(*def.shape_stiffness >= 0.0 && *def.shape_stiffness <= 1.0))
        throw Error(std::string(source), "shape_stiffness", "must be in [0, 1]");
    if (def.shape_linear && !(*def.shape_linear >= 0.0 && *def.shape_linear <= 1.0))
        throw Error(std::string(source), "shape_linear", "must be in [0, 1]");
    if (!(def.tear_strain >= 0.0) || !std::isfinite(def.tear_strain))
        throw Error(std::string(source), "tear_strain", "must be a finite number >= 0");
    const Plasticity& plastic = def.plasticity;
    for (const auto& [name, value] :
         {std::pair{"plasticity.yield_strain", plastic.yield_strain},
          std::pair{"plasticity.creep", plastic.creep}, std::pair{"plasticity.limit", plastic.limit}}) {
        if (!(value >= 0.0) || !std::isfinite(value))
            throw Error(std::string(source), name, "must be a finite number >= 0");
    }
}

// The asset's body model with the definition's overrides.
BodyModel body_model(const Asset& asset, const BodyDef& def)
{
    BodyModel model = asset.model;
    model.pressure = def.pressure.value_or(model.pressure);
    model.shape_stiffness = def.shape_stiffness.value_or(model.shape_stiffness);
    model.shape_linear = def.shape_linear.value_or(model.shape_linear);
    return model;
}

std::uint64_t pair_key(std::uint32_t a, std::uint32_t b)
{
    if (a > b) std::swap(a, b);
    return (std::uint64_t{a} << 32) | b;
}

Vec2 center_of_mass_of(const Asset& asset)
{
    Vec2 sum;
    double mass = 0.0;
    for (std::size_t k = 0; k < asset.positions.size(); ++k) {
        sum += asset.positions[k] * asset.masses[k];
        mass += asset.masses[k];
    }
    return sum / mass;
}

// A body's picture with its sizes scaled to the body; null for an untextured asset.
std::shared_ptr<const AssetTexture> scaled_texture(const AssetTexture& texture, double scale)
{
    if (!texture.textured()) return nullptr;
    auto scaled = std::make_shared<AssetTexture>(texture);
    scaled->metres_per_pixel *= scale;
    scaled->skirt *= scale;
    return scaled;
}

} // namespace

WorldState::WorldState(const WorldDef& def, std::uint32_t world_number)
    : mWorldNumber(world_number), mDef(def)
{
    check_world_def(def);
    choose_substeps();
    mPool = std::make_unique<TaskPool>(resolve_workers(def.workers));
    // Body contact keeps resting particles within this distance; never below its projection skin.
    mContacts.reach = std::max(def.contact.resting_distance, 1e-6);
}

WorldState::~WorldState() = default;

unsigned WorldState::workers() const
{
    return mPool->workers();
}

BodyId WorldState::add_body(const Asset& asset, const BodyDef& def)
{
    const std::string_view source =
        asset.name.empty() ? std::string_view("asset") : std::string_view(asset.name);
    detail::validate_asset_for_world(asset, source, mHullSeenScratch);
    check_body_def(def, source);

    Body body;
    body.first_particle = static_cast<std::uint32_t>(mX.size());
    body.particle_count = static_cast<std::uint32_t>(asset.positions.size());
    body.first_spring = static_cast<std::uint32_t>(mSpringI.size());
    body.spring_count = static_cast<std::uint32_t>(asset.springs.size());
    body.first_stretch = static_cast<std::uint32_t>(mStretchStiffness.size());
    body.first_hull = static_cast<std::uint32_t>(mHull.size());
    body.hull_count = static_cast<std::uint32_t>(asset.hull.size());
    body.first_triangle = static_cast<std::uint32_t>(mTriangles.size());
    body.triangle_count = static_cast<std::uint32_t>(asset.triangles.size());
    body.stretch_limit = def.stretch_limit.value_or((asset.features & feature::stretch_limit) != 0);
    body.shape_keeping = def.shape_keeping;
    body.model = body_model(asset, def);
    body.category = def.category;
    body.mask = def.mask;
    body.tear_strain = def.tear_strain;
    body.plasticity = def.plasticity;
    body.user_data = def.user_data;
    body.contact_events = def.contact_events;
    body.sensor = def.sensor;

    // Rest positions relative to the centre of mass, scaled, rotated, then placed.
    const Vec2 com = center_of_mass_of(asset);
    const double c = std::cos(def.rotation);
    const double s = std::sin(def.rotation);
    std::vector<Vec2>& rest = mRestScratch;
    rest.resize(asset.positions.size());
    for (std::size_t k = 0; k < asset.positions.size(); ++k) {
        const Vec2 local = (asset.positions[k] - com) * def.scale;
        rest[k] = local;
        mX.push_back(def.position.x + (c * local.x - s * local.y));
        mY.push_back(def.position.y + (s * local.x + c * local.y));
        mVX.push_back(def.velocity.x);
        mVY.push_back(def.velocity.y);
        mMass.push_back(asset.masses[k]);
        mInvMass.push_back(1.0 / asset.masses[k]);
        body.mass += asset.masses[k];
    }

    std::vector<SpringPair>& spring_of_pair = mSpringPairScratch;
    spring_of_pair.clear();
    for (std::size_t k = 0; k < asset.springs.size(); ++k) {
        const AssetSpring& spring = asset.springs[k];
        mSpringI.push_back(body.first_particle + spring.i);
        mSpringJ.push_back(body.first_particle + spring.j);
        mRest.push_back(spring.rest_length * def.scale);
        mStiffness.push_back(spring.stiffness * def.stiffness_scale);
        mDamping.push_back(spring.damping * def.damping_scale);
        mKind.push_back(spring.kind);
        if (body.stretch_limit) {
            // A stretch limit stiffens a stretched spring; coefficients below the base ones (an
            // asset baked without the feature has zeros) would let it go slack: the base ones hold.
            mStretchStiffness.push_back(std::max(spring.stretch_stiffness, spring.stiffness) *
                                        def.stiffness_scale);
            mStretchDamping.push_back(std::max(spring.stretch_damping, spring.damping) * def.damping_scale);
        }
        spring_of_pair.push_back(
            {pair_key(spring.i, spring.j), body.first_spring + static_cast<std::uint32_t>(k)});
    }
    std::sort(spring_of_pair.begin(), spring_of_pair.end()); // by pair, then spring: the first one wins

    for (std::size_t h = 0; h < asset.hull.size(); ++h) {
        const std::uint32_t a = asset.hull[h];
        const std::uint32_t b = asset.hull[(h + 1) % asset.hull.size()];
        mHull.push_back(body.first_particle + a);
        const std::uint64_t key = pair_key(a, b);
        const auto found = std::lower_bound(spring_of_pair.begin(), spring_of_pair.end(), SpringPair{key, 0});
        const std::uint32_t spring =
            found == spring_of_pair.end() || found->first != key ? no_spring : found->second;
        mHullSprings.push_back(spring);
        mHullRest.push_back(spring == no_spring ? length(rest[b] - rest[a]) : mRest[spring]);
        body.rest_perimeter += length(rest[b] - rest[a]);
        body.rest_area += 0.5 * cross(rest[a], rest[b]);
    }
    for (const AssetTriangle& t : asset.triangles) {
        mTriangles.push_back(
            {body.first_particle + t.a, body.first_particle + t.b, body.first_particle + t.c});
    }

    add_spring_incidence(body, static_cast<std::uint32_t>(mBodies.size()));
    body.id = new_body_id(static_cast<std::uint32_t>(mBodies.size()));
    mBodies.push_back(body);
    mTextures.push_back(scaled_texture(asset.texture, def.scale));
    add_body_models(rest);
    size_stage_arrays();
    const LimitingMode mode = body_mode(asset, def, body.stretch_limit);
    mStability.omega2.back() = mode.omega2;
    mStability.damping.back() = mode.damping;
    set_stable_steps(static_cast<std::uint32_t>(mBodies.size() - 1));
    add_body_joints();
    choose_substeps();
    mContacts.apart = false; // the new body has no room
    mContacts.order.push_back(static_cast<std::uint32_t>(mBodies.size() - 1));
    const ContactModel& contact = mDef.contact;
    mBodyContact = contact.bodies && (mBodies.size() >= 2 || contact.self);
    resize_scratch();
    ++mLayoutVersion;
    refresh_events();
    return body.id;
}

void WorldState::resize_scratch()
{
    const std::size_t n = mX.size();
    for (auto* v : {&mFX, &mFY, &mExtFX, &mExtFY}) v->resize(n, 0.0);
    mForced.resize(n, 0);
    reserve_room(mForcedParticles, n); // apply_force never allocates
    mScratch.resize(mDef.integrator, n, mSpringI.size());
}

void WorldState::apply_force(std::uint32_t particle, Vec2 force)
{
    wake_particle_body(particle);
    mExtFX.at(particle) += force.x;
    mExtFY.at(particle) += force.y;
    if (mForced[particle]) return;
    mForced[particle] = 1;
    mForcedParticles.push_back(particle);
}

void WorldState::apply_body_force(std::uint32_t id, Vec2 force)
{
    const Body& b = body(id);
    for (std::uint32_t p = b.first_particle; p < b.first_particle + b.particle_count; ++p) {
        apply_force(p, force * (mMass[p] / b.mass));
    }
}

void WorldState::set_body_velocity(std::uint32_t id, Vec2 velocity)
{
    const Body& b = body(id);
    wake_island(id);
    for (std::uint32_t p = b.first_particle; p < b.first_particle + b.particle_count; ++p) {
        mVX[p] = velocity.x;
        mVY[p] = velocity.y;
    }
}

std::span<const double> WorldState::stretch_stiffness(std::uint32_t id) const
{
    const Body& b = body(id);
    if (!b.stretch_limit) return {};
    return std::span<const double>(mStretchStiffness).subspan(b.first_stretch, b.spring_count);
}

std::span<const double> WorldState::stretch_damping(std::uint32_t id) const
{
    const Body& b = body(id);
    if (!b.stretch_limit) return {};
    return std::span<const double>(mStretchDamping).subspan(b.first_stretch, b.spring_count);
}

double WorldState::spring_length(std::uint32_t spring) const
{
    const std::uint32_t i = mSpringI.at(spring);
    const std::uint32_t j = mSpringJ.at(spring);
    return std::sqrt((mX[i] - mX[j]) * (mX[i] - mX[j]) + (mY[i] - mY[j]) * (mY[i] - mY[j]));
}

std::span<const std::uint32_t> WorldState::hull(std::uint32_t id) const
{
    const Body& b = body(id);
    return std::span<const std::uint32_t>(mHull).subspan(b.first_hull, b.hull_count);
}

std::span<const std::uint32_t> WorldState::hull_springs(std::uint32_t id) const
{
    const Body& b = body(id);
    return std::span<const std::uint32_t>(mHullSprings).subspan(b.first_hull, b.hull_count);
}

std::span<const double> WorldState::hull_rest_lengths(std::uint32_t id) const
{
    const Body& b = body(id);
    return std::span<const double>(mHullRest).subspan(b.first_hull, b.hull_count);
}

std::span<const AssetTriangle> WorldState::triangles(std::uint32_t id) const
{
    const Body& b = body(id);
    return std::span<const AssetTriangle>(mTriangles).subspan(b.first_triangle, b.triangle_count);
}

} // namespace meko
