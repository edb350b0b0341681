// The source paper's greedy max-min-angle spring mesh (its section 5, docs/paper.md).
//
// Candidates are the particle pairs whose spring crosses no existing spring, touches none except
// at its own end particles and passes through no other particle. They live in the faces of the
// planar subdivision of the convex hull by the springs: the polygon's interior (internal
// candidates) and the pockets between the polygon and its convex hull (external candidates).
// A candidate's minimum angle is the smallest angle, measured in the plane, between it and the
// springs at its two end particles. At a particle the candidate lies in one angular sector between
// two consecutive springs, and the nearest spring in either rotational direction bounds that
// sector, so the angle is measured inside the sector: at a hull particle an internal candidate is
// measured against the springs on the body's side (the hull springs and internal springs bounding
// the interior angle), an external candidate against those on the outside (bounding the exterior
// angle). The best candidate (largest minimum angle; among equal ones the paper's secondary goal,
// the smallest largest angle of the sectors it splits; then the smallest (i, j)) becomes a spring
// while its angle is at least the stop angle. Then, unless the finish is none, every interior face
// left with more than three particles is triangulated (by its CDT, or by this greedy with no stop
// angle), which makes the body rigid.
//
// Bookkeeping, instead of recomputing every candidate each step:
// - candidates are generated lazily, by frontiers: one per particle and face it lies on, bounding
//   (from above) the angle at that particle of every pair there not generated yet. A frontier that
//   reaches the top of the heap walks the face's triangulation from its particle (a strictly
//   convex face needs no walk: every vertex sees every other), measures the pairs it sees, turns
//   the best few by that angle into candidates and goes back with the best angle left. A pair's
//   minimum angle is at most the angle at either end, so the heap's top still bounds every pair,
//   generated or not, and the pairs of a face that are crossed before their frontier gets to them
//   are never stored: on a 1,000-particle circle about 150,000 candidates are made, not most of
//   its 499,500 visible pairs, and their number grows about as n^1.4 instead of n^2;
// - angles are ranked by pseudo_angle() (a division, strictly increasing in the angle) instead of
//   atan2, and with a stop angle (and no greedy finish) a pair below it is never kept, since angles
//   only shrink;
// - a new spring splits one face in two; only that face's candidates can cross it, and the ones
//   that do are exactly those with one end strictly on each side. Only the smaller side's
//   particles are visited (their candidates and frontiers either move to the new face or die), so
//   a particle is visited O(log n) times; the spring's two ends get a frontier in the new face;
// - only the candidates at the new spring's two particles change angle, and angles only ever
//   shrink. The max-heap therefore holds an upper bound of every live candidate's angle; a popped
//   candidate whose end particles got springs since its entry is re-measured and pushed back if
//   its angle dropped. The top is the true best once its entry is current (every other entry
//   bounds its candidate from above), so a candidate is re-measured only when it reaches the top,
//   not every time a spring lands at its particles, which keeps the heap small; entries of
//   crossed candidates are dropped in bulk.

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "greedy_geometry.hpp"
#include "greedy_pockets.hpp"
#include "greedy_spring_fan.hpp"
#include "greedy_visibility.hpp"
#include "meko/error.hpp"
#include "mesh_algorithms.hpp"
#include "spring_mesh.hpp"

namespace meko::meshgen {
namespace {

using greedy::SpringFans;

// A possible spring between particles i < j inside one face.
// Fields ordered for a 40-byte layout: a 1,000-particle circle has half a million candidates.
struct Candidate {
    double angle_i = 0.0; // smallest angle to the springs at i (pseudo_angle)
    double angle_j = 0.0; // smallest angle to the springs at j (pseudo_angle)
    std::uint32_t i = 0;
    std::uint32_t j = 0;
    std::uint32_t face = 0;
    std::uint32_t springs_i = 0; // springs at i when the angles at i were measured
    std::uint32_t springs_j = 0; // springs at j when the angles at j were measured
    SpringKind kind = SpringKind::internal;
    bool alive = true;

    double min_angle() const { return std::min(angle_i, angle_j); }
};

// A face of the subdivision: a counter-clockwise cycle of particles, inside the polygon or in a pocket.
struct Face {
    std::vector<std::uint32_t> cycle;
    bool interior = true;
};

// A heap entry: stale once its candidate died or its angles changed. The heap orders entries by
// angle alone: pop_best takes every entry tied at the top and breaks the tie itself.
struct Entry {
    double angle = 0.0;        // minimum angle (pseudo_angle), an upper bound of the candidate's current one
    std::uint32_t id = 0;      // a candidate, or a frontier (frontier_bit set)
    std::uint32_t version = 0; // a frontier's entries older than its current version are stale
};

// Heap ids with this bit name a frontier instead of a candidate.
constexpr std::uint32_t frontier_bit = 0x80000000u;

// The candidates of one particle in one face that are not generated yet: none of them has an
// angle at that particle above `bound`. Expanding it generates the next few in order of that angle.
struct Frontier {
    std::uint32_t particle = 0;
    std::uint32_t face = 0;
    double bound = 2.0; // pseudo_angle() never exceeds 2
    std::uint32_t version = 0;
    bool alive = true;
};

// Candidates a frontier generates at a time: fewer keeps memory low, more saves walks.
constexpr std::size_t frontier_batch = 64;

struct EntryLess {
    bool operator()(const Entry& a, const Entry& b) const { return a.angle < b.angle; }
};

// A candidate tied at the best minimum angle, with what breaks the tie.
struct Tied {
    double widest = 0.0; // largest angle (degrees), measured only when several tie
    std::uint32_t i = 0;
    std::uint32_t j = 0;
    std::uint32_t id = 0;
};

// The paper's criteria among equal minimum angles: (its secondary goal) the smaller largest angle
// first, then the smaller (i, j).
bool better(const Tied& a, const Tied& b)
{
    if (a.widest != b.widest) return a.widest < b.widest;
    if (a.i != b.i) return a.i < b.i;
    return a.j < b.j;
}

// One run of the greedy construction over a hull: faces, candidates, spring fans and the heap.
class GreedyMesher {
public:
    // Candidates whose first minimum angle is below `never_below` are left out.
    GreedyMesher(std::span<const Vec2> hull, double never_below)
        : mPositions(hull), mN(static_cast<std::uint32_t>(hull.size())), mFans(hull),
          mByParticle(hull.size()), mFrontiersAt(hull.size()), mDroppedAt(hull.size()), mMark(hull.size(), 0),
          mNeverBelow(never_below)
    {
        for (std::uint32_t k = 0; k < mN; ++k) mFans.add_spring(k, (k + 1) % mN);
        mFaces.push_back({{}, true});
        for (std::uint32_t k = 0; k < mN; ++k) mFaces[0].cycle.push_back(k);
        for (std::vector<std::uint32_t>& pocket : greedy::pockets(hull))
            mFaces.push_back({std::move(pocket), false});
        mVisibility.resize(mFaces.size());
        // The arrays at about the size they reach on smooth hulls, so that they do not grow step by
        // step (each step a fresh block the system maps page by page).
        mCandidates.reserve(std::size_t{mN} * 3 * frontier_batch);
        mHeap.reserve(std::size_t{mN} * frontier_batch);
        for (std::uint32_t face = 0; face < mFaces.size(); ++face)
            for (const std::uint32_t p : mFaces[face].cycle) add_frontier(p, face, 2.0);
    }

    // The paper's construction down to the stop angle (as pseudo_angle()), then the faces left
    // open finished.
    SpringMesh run(double stop, GreedyFinish finish)
    {
        SpringMesh mesh;
        mesh.positions.assign(mPositions.begin(), mPositions.end());
        mesh.hull_count = mN;
        for (std::uint32_t k = 0; k < mN; ++k) mesh.springs.push_back({k, (k + 1) % mN, SpringKind::hull});
        add_springs(stop, false, mesh);
        if (finish == GreedyFinish::greedy) add_springs(0.0, true, mesh);
        if (finish == GreedyFinish::cdt) finish_by_cdt(mesh);
        mesh.triangles = fill_triangles();
        return mesh;
    }

private:
    // Adds the best candidate while its minimum angle is at least `stop`; `interior_only` drops
    // the candidates in pockets (external springs) instead.
    void add_springs(double stop, bool interior_only, SpringMesh& mesh)
    {
        while (mLive > 0) {
            const std::optional<std::uint32_t> best = pop_best(interior_only);
            if (!best) return;
            const Candidate& c = mCandidates[*best];
            if (c.min_angle() < stop) {
                push(*best);
                return;
            }
            mesh.springs.push_back({c.i, c.j, c.kind});
            add_spring(*best);
        }
    }

    // Takes the best live candidate off the heap. Every entry whose key equals the top's minimum
    // angle is re-measured: a stale entry's minimum angle is an upper bound, so these are all the
    // candidates that can share the best minimum angle; their largest angles then break the tie.
    std::optional<std::uint32_t> pop_best(bool interior_only)
    {
        for (;;) {
            drop_dead_entries();
            if (mHeap.empty()) return std::nullopt;
            const double top = mHeap.front().angle;
            mTied.clear();
            while (!mHeap.empty() && mHeap.front().angle == top) {
                std::pop_heap(mHeap.begin(), mHeap.end(), EntryLess{});
                const Entry popped = mHeap.back();
                mHeap.pop_back();
                if ((popped.id & frontier_bit) != 0) {
                    expand(popped, interior_only);
                    continue;
                }
                const std::uint32_t id = popped.id;
                Candidate& c = mCandidates[id];
                if (!c.alive) continue;
                if (interior_only && c.kind == SpringKind::external) {
                    c.alive = false;
                    --mLive;
                    continue;
                }
                remeasure(c);
                if (c.min_angle() == top)
                    mTied.push_back({0.0, c.i, c.j, id});
                else
                    push(id);
            }
            if (mTied.empty()) continue;
            if (mTied.size() > 1)
                for (Tied& t : mTied) t.widest = max_angle(mCandidates[t.id]);
            const auto chosen = std::min_element(mTied.begin(), mTied.end(), better);
            for (auto it = mTied.begin(); it != mTied.end(); ++it)
                if (it != chosen) push(it->id);
            return chosen->id;
        }
    }

    // The paper's secondary criterion: the largest part of the sectors the candidate splits.
    double max_angle(const Candidate& c) const
    {
        return std::max(mFans.farther_part_deg(c.i, c.j), mFans.farther_part_deg(c.j, c.i));
    }

    // A heap entry with the candidate's minimum angle.
    Entry entry(std::uint32_t id) const { return {mCandidates[id].min_angle(), id, 0}; }

    void push(std::uint32_t id)
    {
        mHeap.push_back(entry(id));
        std::push_heap(mHeap.begin(), mHeap.end(), EntryLess{});
    }

    void measure_i(Candidate& c) const
    {
        c.angle_i = mFans.min_pseudo_angle(c.i, c.j);
        c.springs_i = static_cast<std::uint32_t>(mFans.spring_count(c.i));
    }

    void measure_j(Candidate& c) const
    {
        c.angle_j = mFans.min_pseudo_angle(c.j, c.i);
        c.springs_j = static_cast<std::uint32_t>(mFans.spring_count(c.j));
    }

    // Each interior face left with more than three particles gets its constrained Delaunay
    // triangulation's diagonals as internal springs.
    void finish_by_cdt(SpringMesh& mesh)
    {
        std::vector<Face> finished;
        std::vector<Vec2> corners;
        for (Face& face : mFaces) {
            if (!face.interior || face.cycle.size() == 3) continue;
            corners.clear();
            for (const std::uint32_t k : face.cycle) corners.push_back(mPositions[k]);
            const SpringMesh local = cdt_mesh(corners);
            for (const MeshSpring& s : local.springs)
                if (s.kind == SpringKind::internal)
                    mesh.springs.push_back({face.cycle[s.i], face.cycle[s.j], SpringKind::internal});
            for (const AssetTriangle& t : local.triangles)
                finished.push_back({{face.cycle[t.a], face.cycle[t.b], face.cycle[t.c]}, true});
            face.cycle.clear();
            face.interior = false;
        }
        for (Face& face : finished) mFaces.push_back(std::move(face));
    }

    bool hull_neighbours(std::uint32_t a, std::uint32_t b) const
    {
        const std::uint32_t d = a > b ? a - b : b - a;
        return d == 1 || d == mN - 1;
    }

    void add_frontier(std::uint32_t particle, std::uint32_t face, double bound)
    {
        const auto id = static_cast<std::uint32_t>(mFrontiers.size());
        mFrontiers.push_back({particle, face, bound, 0, true});
        mFrontiersAt[particle].push_back(id);
        ++mLive;
        mHeap.push_back({bound, id | frontier_bit, 0});
        std::push_heap(mHeap.begin(), mHeap.end(), EntryLess{});
    }

    void kill_frontier(Frontier& f)
    {
        f.alive = false;
        --mLive;
    }

    const greedy::FaceVisibility& visibility(std::uint32_t face)
    {
        if (!mVisibility[face])
            mVisibility[face] = std::make_unique<greedy::FaceVisibility>(mPositions, mFaces[face].cycle);
        return *mVisibility[face];
    }

    // Generates the next candidates of a frontier popped from the heap (angles only shrink, so its
    // stale bound is still a bound): the particles its particle sees in the face that are no
    // spring yet and not generated before, the best `frontier_batch` of them by the angle at its
    // particle; the frontier goes back with the best angle left, or dies when none is left.
    void expand(const Entry& popped, bool interior_only)
    {
        Frontier& f = mFrontiers[popped.id & ~frontier_bit];
        if (!f.alive || popped.version != f.version) return;
        if (interior_only && !mFaces[f.face].interior) {
            kill_frontier(f);
            return;
        }
        const std::uint32_t p = f.particle;
        visibility(f.face).seen_from(p, mSeen);
        // The particles p already has a candidate with, and those dropped for good.
        ++mStamp;
        for (const std::uint32_t cid : mByParticle[p])
            mMark[mCandidates[cid].i == p ? mCandidates[cid].j : mCandidates[cid].i] = mStamp;
        for (const std::uint32_t q : mDroppedAt[p]) mMark[q] = mStamp;
        mRanked.clear();
        const AngleAt angle_at(*this, p, f.face);
        for (const std::uint32_t q : mSeen) {
            if (mMark[q] == mStamp || angle_at.joined(q)) continue;
            const double angle = angle_at(q);
            if (angle >= mNeverBelow) mRanked.push_back({angle, q, 0});
        }
        const auto first = [](const Entry& a, const Entry& b) {
            return a.angle != b.angle ? a.angle > b.angle : a.id < b.id;
        };
        const std::size_t take = std::min(frontier_batch, mRanked.size());
        std::partial_sort(mRanked.begin(), mRanked.begin() + static_cast<std::ptrdiff_t>(take), mRanked.end(),
                          first);
        const SpringKind kind = mFaces[f.face].interior ? SpringKind::internal : SpringKind::external;
        for (std::size_t k = 0; k < take; ++k) generate(p, mRanked[k].id, f.face, kind);
        if (take == mRanked.size()) {
            kill_frontier(f);
            return;
        }
        const double next =
            std::max_element(mRanked.begin() + static_cast<std::ptrdiff_t>(take), mRanked.end(),
                             [](const Entry& a, const Entry& b) { return a.angle < b.angle; })
                ->angle;
        f.bound = next;
        mHeap.push_back({next, popped.id, ++f.version});
        std::push_heap(mHeap.begin(), mHeap.end(), EntryLess{});
    }

    // The angle at p of a candidate to q in `face`, as SpringFans::min_pseudo_angle: in an interior
    // face every edge is a spring, so the two springs around the direction are p's neighbours on
    // the face; a pocket's lid is no spring yet, so there the fan is searched.
    class AngleAt {
    public:
        AngleAt(const GreedyMesher& m, std::uint32_t p, std::uint32_t face) : mM(m), mP(p)
        {
            const std::vector<std::uint32_t>& cycle = m.mFaces[face].cycle;
            mInterior = m.mFaces[face].interior;
            const std::size_t at =
                static_cast<std::size_t>(std::find(cycle.begin(), cycle.end(), p) - cycle.begin());
            mNextId = cycle[(at + 1) % cycle.size()];
            mPrevId = cycle[(at + cycle.size() - 1) % cycle.size()];
            const Vec2 centre = m.mPositions[p];
            mNext = m.mPositions[mNextId] - centre;
            mPrev = m.mPositions[mPrevId] - centre;
        }

        // Whether q is joined to p already: in an interior face only p's neighbours on the face
        // are (every edge is a spring); a pocket's lid is an edge but no spring until chosen.
        bool joined(std::uint32_t q) const
        {
            if (mInterior) return q == mNextId || q == mPrevId;
            return mM.hull_neighbours(mP, q) || mM.mFans.joined(mP, q);
        }

        double operator()(std::uint32_t q) const
        {
            if (!mInterior) return mM.mFans.min_pseudo_angle(mP, q);
            const Vec2 direction = mM.mPositions[q] - mM.mPositions[mP];
            return std::min(greedy::pseudo_angle(direction, mPrev), greedy::pseudo_angle(direction, mNext));
        }

    private:
        const GreedyMesher& mM;
        std::uint32_t mP;
        bool mInterior = false;
        std::uint32_t mNextId = 0;
        std::uint32_t mPrevId = 0;
        Vec2 mNext;
        Vec2 mPrev;
    };

    // A new candidate {p, q} in `face`, measured and queued; one whose angle at q is already below
    // never_below can never be chosen (angles only shrink) and is only remembered as dropped.
    void generate(std::uint32_t p, std::uint32_t q, std::uint32_t face, SpringKind kind)
    {
        Candidate c;
        c.i = std::min(p, q);
        c.j = std::max(p, q);
        c.face = face;
        c.kind = kind;
        measure_i(c);
        measure_j(c);
        if (c.min_angle() < mNeverBelow) {
            mDroppedAt[p].push_back(q);
            mDroppedAt[q].push_back(p);
            return;
        }
        const auto id = static_cast<std::uint32_t>(mCandidates.size());
        mCandidates.push_back(c);
        mByParticle[c.i].push_back(id);
        mByParticle[c.j].push_back(id);
        ++mLive;
        push(id);
    }

    void add_spring(std::uint32_t id)
    {
        Candidate& chosen = mCandidates[id];
        chosen.alive = false;
        --mLive;
        split_face(chosen.face, chosen.i, chosen.j);
        mFans.add_spring(chosen.i, chosen.j);
    }

    // Every live candidate has exactly one heap entry. Once most entries belong to crossed
    // candidates, filtering and re-heapifying (linear) is cheaper than popping them one by one.
    void drop_dead_entries()
    {
        if (mHeap.size() < 2 * mLive + 1024) return;
        std::erase_if(mHeap, [this](const Entry& e) {
            if ((e.id & frontier_bit) == 0) return !mCandidates[e.id].alive;
            const Frontier& f = mFrontiers[e.id & ~frontier_bit];
            return !f.alive || e.version != f.version;
        });
        std::make_heap(mHeap.begin(), mHeap.end(), EntryLess{});
    }

    // Brings the candidate's angles up to date with the springs now at its particles. Taking the
    // minimum with the old value keeps the angle monotone even where rounding could disagree.
    void remeasure(Candidate& c) const
    {
        if (mFans.spring_count(c.i) != c.springs_i) {
            const double before = c.angle_i;
            measure_i(c);
            c.angle_i = std::min(c.angle_i, before);
        }
        if (mFans.spring_count(c.j) != c.springs_j) {
            const double before = c.angle_j;
            measure_j(c);
            c.angle_j = std::min(c.angle_j, before);
        }
    }

    // Splits the face by the new spring {i, j}: the smaller side becomes a new face.
    void split_face(std::uint32_t face_id, std::uint32_t i, std::uint32_t j)
    {
        std::vector<std::uint32_t> cycle = std::move(mFaces[face_id].cycle);
        const auto m = static_cast<std::uint32_t>(cycle.size());
        const auto pi = static_cast<std::uint32_t>(std::find(cycle.begin(), cycle.end(), i) - cycle.begin());
        const auto pj = static_cast<std::uint32_t>(std::find(cycle.begin(), cycle.end(), j) - cycle.begin());
        // A pocket's lid is a candidate on the face's boundary: it splits nothing and crosses nothing.
        if ((pi + 1) % m == pj || (pj + 1) % m == pi) {
            mFaces[face_id].cycle = std::move(cycle);
            return;
        }
        // Side from i to j and side from j to i along the cycle, both including i and j.
        const auto side = [&](std::uint32_t from, std::uint32_t to) {
            std::vector<std::uint32_t> part;
            for (std::uint32_t k = from;; k = (k + 1) % m) {
                part.push_back(cycle[k]);
                if (k == to) break;
            }
            return part;
        };
        std::vector<std::uint32_t> first = side(pi, pj);
        std::vector<std::uint32_t> second = side(pj, pi);
        if (first.size() > second.size()) std::swap(first, second);
        const auto small_id = static_cast<std::uint32_t>(mFaces.size());
        mFaces.push_back({first, mFaces[face_id].interior});
        mFaces[face_id].cycle = std::move(second);
        mVisibility[face_id].reset();
        mVisibility.emplace_back();
        ++mStamp;
        for (std::size_t k = 1; k + 1 < first.size(); ++k) mMark[first[k]] = mStamp;
        for (std::size_t k = 1; k + 1 < first.size(); ++k) {
            move_or_cut(first[k], face_id, small_id, i, j);
            for (const std::uint32_t fid : mFrontiersAt[first[k]])
                if (mFrontiers[fid].face == face_id) mFrontiers[fid].face = small_id;
        }
        // The spring's ends now lie on both faces: their frontier of the old face bounds both.
        for (const std::uint32_t end : {i, j}) {
            for (std::size_t k = 0; k < mFrontiersAt[end].size(); ++k) {
                const Frontier& f = mFrontiers[mFrontiersAt[end][k]];
                if (f.alive && f.face == face_id) {
                    add_frontier(end, small_id, f.bound);
                    break;
                }
            }
        }
    }

    // The candidates of `face` at particle v (strictly on the small side): the ones reaching the
    // other side strictly cross the new spring {i, j} and die, the others move to the small face.
    void move_or_cut(std::uint32_t v, std::uint32_t face, std::uint32_t small_face, std::uint32_t i,
                     std::uint32_t j)
    {
        auto& list = mByParticle[v];
        std::size_t kept = 0;
        for (const std::uint32_t cid : list) {
            Candidate& c = mCandidates[cid];
            if (!c.alive) continue;
            if (c.face == face) {
                const std::uint32_t other = c.i == v ? c.j : c.i;
                if (mMark[other] == mStamp || other == i || other == j) {
                    c.face = small_face;
                } else {
                    c.alive = false;
                    --mLive;
                    continue;
                }
            }
            list[kept++] = cid;
        }
        list.resize(kept);
    }

    // The interior faces as fill triangles; a face left with more than 3 particles gets its
    // constrained Delaunay triangulation. Ear clipping (as before) could end on three nearly
    // collinear particles of a resampled hull's straight run: a sliver that rounding turns flat or
    // clockwise, on which a particle's lumped mass is zero. The Delaunay criterion avoids such
    // slivers wherever the face allows another triangle.
    std::vector<AssetTriangle> fill_triangles() const
    {
        std::vector<AssetTriangle> triangles;
        std::vector<Vec2> corners;
        for (const Face& face : mFaces) {
            if (!face.interior) continue;
            if (face.cycle.size() == 3) {
                triangles.push_back({face.cycle[0], face.cycle[1], face.cycle[2]});
                continue;
            }
            corners.clear();
            for (const std::uint32_t k : face.cycle) corners.push_back(mPositions[k]);
            for (const AssetTriangle& t : cdt_mesh(corners).triangles)
                triangles.push_back({face.cycle[t.a], face.cycle[t.b], face.cycle[t.c]});
        }
        return triangles;
    }

    std::span<const Vec2> mPositions;
    std::uint32_t mN;
    SpringFans mFans;
    std::vector<Face> mFaces;
    std::vector<Candidate> mCandidates;
    std::vector<std::vector<std::uint32_t>> mByParticle; // candidate ids at each particle, lazily pruned
    std::vector<Frontier> mFrontiers;
    std::vector<std::vector<std::uint32_t>> mFrontiersAt;             // frontier ids at each particle
    std::vector<std::unique_ptr<greedy::FaceVisibility>> mVisibility; // per face, built when first needed
    std::vector<std::vector<std::uint32_t>> mDroppedAt; // partners generated below never_below, never kept
    std::vector<std::uint32_t> mSeen;                   // expand()'s visible particles
    std::vector<Entry> mRanked;                         // expand()'s angles, by particle
    std::vector<std::uint32_t>
        mMark; // == mStamp: strictly on the small side (split_face), or already paired (expand)
    std::uint32_t mStamp = 0;
    double mNeverBelow = 0.0; // candidates below this minimum angle are never kept
    std::size_t mLive = 0;    // candidates neither chosen nor crossed yet, and live frontiers
    std::vector<Entry> mHeap; // max-heap by EntryLess
    std::vector<Tied> mTied;  // pop_best's candidates tied at the top, kept to reuse its memory
};

} // namespace

SpringMesh greedy_mesh(std::span<const Vec2> ccw_hull, double min_angle_deg, GreedyFinish finish)
{
    if (ccw_hull.size() < 3)
        throw Error("greedy", "hull", "needs at least 3 particles, got " + std::to_string(ccw_hull.size()));
    if (!std::isfinite(min_angle_deg) || min_angle_deg < 0.0 || min_angle_deg > 180.0)
        throw Error("greedy", "min_angle_deg",
                    "must be between 0 and 180 degrees, got " + std::to_string(min_angle_deg));
    // Candidates are ranked by pseudo_angle(), which orders angles as degrees do. Finishing by
    // greedy goes on below the stop angle, so it needs every candidate.
    const double stop = greedy::pseudo_angle_of_deg(min_angle_deg);
    const double never_below = finish == GreedyFinish::greedy ? 0.0 : stop;
    return GreedyMesher(ccw_hull, never_below).run(stop, finish);
}

} // namespace meko::meshgen
