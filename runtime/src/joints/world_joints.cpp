// The joints' part of adding and destroying bodies, and implicit-euler's groups of joined bodies.

#include <algorithm>
#include <numeric>

#include "world/capacity.hpp"
#include "world/world_state.hpp"

namespace meko {

// The body just added: listed if it tears or yields (plastic bodies keep their original rest).
void WorldState::add_body_joints()
{
    const auto index = static_cast<std::uint32_t>(mBodies.size() - 1);
    const Body& body = mBodies.back();
    if (body.tear_strain > 0.0) mJoints.tearing_bodies.push_back(index);
    const Plasticity& rule = body.plasticity;
    if (rule.creep > 0.0 && rule.limit > 0.0) {
        PlasticBody plastic;
        plastic.body = index;
        plastic.first_rest = static_cast<std::uint32_t>(mJoints.original_rest.size());
        plastic.first_shape = static_cast<std::uint32_t>(mJoints.shape_rest0_x.size());
        plastic.original_area = body.rest_area;
        mJoints.original_rest.insert(mJoints.original_rest.end(), mRest.begin() + body.first_spring,
                                     mRest.begin() + body.first_spring + body.spring_count);
        if (body.model.shape_stiffness > 0.0) {
            const ShapeMatch& match = mModels.shape_matches.back();
            const auto rest = [&](const std::vector<double>& v) {
                return std::span<const double>(v).subspan(match.first_rest, body.particle_count);
            };
            mJoints.shape_rest0_x.insert(mJoints.shape_rest0_x.end(), rest(mModels.shape_rest_x).begin(),
                                         rest(mModels.shape_rest_x).end());
            mJoints.shape_rest0_y.insert(mJoints.shape_rest0_y.end(), rest(mModels.shape_rest_y).begin(),
                                         rest(mModels.shape_rest_y).end());
        }
        mJoints.plastic_bodies.push_back(plastic);
    }
    // Tearing, breaking and regrouping in a step never allocate.
    reserve_room(mJoints.torn, mSpringI.size());
    reserve_room(mJoints.torn_scratch, body.spring_count);
    reserve_room(mJoints.hull_spring_scratch, body.spring_count);
    for (auto* v : {&mJoints.group_of, &mJoints.group_bodies, &mJoints.group_number, &mJoints.group_next})
        reserve_room(*v, mBodies.size() + 1);
    for (auto* v : {&mJoints.group_start, &mJoints.attachment_start}) reserve_room(*v, mBodies.size() + 1);
    mJoints.groups_stale = true;
    count_attachment_stiffness();
}

// A body about to be destroyed: its attachments and pins end with it (ids stale, nothing listed as
// broken), the rest move down with the particles and bodies.
void WorldState::erase_body_joints(std::uint32_t index, Removed particles, Removed springs)
{
    const Removed in_bodies{index, 1};
    const auto on_body = [&](const JointEnd& end) { return end.count > 0 && end.body == index; };
    for (std::size_t k = mJoints.attachments.size(); k-- > 0;) {
        const Attachment& a = mJoints.attachments[k];
        if (on_body(a.a) || on_body(a.b)) destroy_attachment(static_cast<std::uint32_t>(k));
    }
    for (std::size_t k = mJoints.pins.size(); k-- > 0;) {
        if (mJoints.pins[k].body == index) destroy_pin(static_cast<std::uint32_t>(k));
    }
    const auto move_end = [&](JointEnd& end) {
        if (end.count == 0) return;
        for (std::uint32_t k = 0; k < end.count; ++k) end.particle[k] = particles.moved(end.particle[k]);
        end.body = in_bodies.moved(end.body);
    };
    for (Attachment& a : mJoints.attachments) {
        move_end(a.a);
        move_end(a.b);
    }
    for (Pin& pin : mJoints.pins) {
        pin.particle = particles.moved(pin.particle);
        pin.body = in_bodies.moved(pin.body);
    }
    std::erase(mJoints.tearing_bodies, index);
    for (std::uint32_t& b : mJoints.tearing_bodies) b = in_bodies.moved(b);
    const auto plastic = std::find_if(mJoints.plastic_bodies.begin(), mJoints.plastic_bodies.end(),
                                      [&](const PlasticBody& p) { return p.body == index; });
    if (plastic != mJoints.plastic_bodies.end()) {
        const Removed rest{plastic->first_rest, springs.count};
        const bool matched = mBodies[index].model.shape_stiffness > 0.0;
        const Removed shape{plastic->first_shape, matched ? particles.count : 0};
        erase_entries(mJoints.original_rest, rest.first, rest.count);
        erase_entries(mJoints.shape_rest0_x, shape.first, shape.count);
        erase_entries(mJoints.shape_rest0_y, shape.first, shape.count);
        mJoints.plastic_bodies.erase(plastic);
        for (PlasticBody& p : mJoints.plastic_bodies) {
            p.first_rest = rest.moved(p.first_rest);
            p.first_shape = shape.moved(p.first_shape);
        }
    }
    for (PlasticBody& p : mJoints.plastic_bodies) p.body = in_bodies.moved(p.body);
    mJoints.groups_stale = true;
}

// Groups of bodies joined by attachments (union-find), each listed in body order, groups in the
// order of their first body, and each group's attachments in attachment order.
void WorldState::group_joined_bodies()
{
    JointState& j = mJoints;
    const auto n = static_cast<std::uint32_t>(mBodies.size());
    std::vector<std::uint32_t>& parent = j.group_of;
    parent.resize(n);
    std::iota(parent.begin(), parent.end(), 0u);
    const auto root = [&](std::uint32_t b) {
        while (parent[b] != b) b = parent[b] = parent[parent[b]];
        return b;
    };
    for (const Attachment& a : j.attachments) {
        if (a.a.count == 0 || a.b.count == 0) continue;
        const std::uint32_t ra = root(a.a.body), rb = root(a.b.body);
        if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    }
    // Group numbers in the order of each group's lowest body; then a counting sort by group.
    std::vector<std::uint32_t>& number = j.group_number;
    number.assign(n, 0xffffffffu);
    std::uint32_t groups = 0;
    for (std::uint32_t b = 0; b < n; ++b) {
        const std::uint32_t r = root(b);
        if (number[r] == 0xffffffffu) number[r] = groups++;
    }
    for (std::uint32_t b = 0; b < n; ++b) parent[b] = number[root(b)];
    const auto sort_by_group = [&](std::uint32_t count, auto group_of_item, std::vector<std::uint32_t>& items,
                                   std::vector<std::uint32_t>& start) {
        start.assign(groups + 1, 0);
        for (std::uint32_t k = 0; k < count; ++k) ++start[group_of_item(k) + 1];
        std::partial_sum(start.begin(), start.end(), start.begin());
        items.resize(count);
        std::vector<std::uint32_t>& next = j.group_next;
        next.assign(start.begin(), start.end() - 1);
        for (std::uint32_t k = 0; k < count; ++k) items[next[group_of_item(k)]++] = k;
    };
    sort_by_group(
        n, [&](std::uint32_t b) { return parent[b]; }, j.group_bodies, j.group_start);
    const auto attachment_group = [&](std::uint32_t k) {
        const Attachment& a = j.attachments[k];
        return parent[a.a.count > 0 ? a.a.body : a.b.body];
    };
    sort_by_group(static_cast<std::uint32_t>(j.attachments.size()), attachment_group, j.group_attachments,
                  j.attachment_start);
    j.groups_stale = false;
}

} // namespace meko
