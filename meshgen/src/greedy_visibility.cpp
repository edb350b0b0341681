#include "greedy_visibility.hpp"

#include <algorithm>
#include <array>

#include "greedy_ear_clipping.hpp"
#include "greedy_geometry.hpp"

namespace meko::meshgen::greedy {
namespace {

constexpr std::uint32_t none = 0xFFFFFFFFu;

} // namespace

// A triangulated face in local vertex indices 0..m-1, with the triangle across each edge.
struct Triangulation {
    std::vector<std::array<std::uint32_t, 3>> corners;   // counter-clockwise
    std::vector<std::array<std::uint32_t, 3>> neighbour; // across edge (corners[e], corners[e+1]), or none
    std::vector<std::vector<std::uint32_t>> fan;         // triangles at each vertex
};

static Triangulation triangulate(std::span<const Vec2> points, std::span<const std::uint32_t> cycle)
{
    std::vector<std::uint32_t> local(points.size(), none);
    for (std::uint32_t k = 0; k < cycle.size(); ++k) local[cycle[k]] = k;
    Triangulation t;
    for (const AssetTriangle& tri : ear_clip(points, cycle))
        t.corners.push_back({local[tri.a], local[tri.b], local[tri.c]});
    const auto count = static_cast<std::uint32_t>(t.corners.size());
    const std::uint64_t m = cycle.size();
    t.neighbour.assign(count, {none, none, none});
    t.fan.resize(cycle.size());
    // Sort the directed edges by their undirected key: a diagonal is the one key seen twice.
    std::vector<std::pair<std::uint64_t, std::uint32_t>> edges;
    edges.reserve(count * 3u);
    for (std::uint32_t tri = 0; tri < count; ++tri) {
        for (std::uint32_t e = 0; e < 3; ++e) {
            const std::uint64_t u = t.corners[tri][e];
            const std::uint64_t v = t.corners[tri][(e + 1) % 3];
            edges.emplace_back(std::min(u, v) * m + std::max(u, v), tri * 3 + e);
            t.fan[t.corners[tri][e]].push_back(tri);
        }
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
        if (edges[k].first != edges[k + 1].first) continue;
        const std::uint32_t a = edges[k].second;
        const std::uint32_t b = edges[k + 1].second;
        t.neighbour[a / 3][a % 3] = b / 3;
        t.neighbour[b / 3][b % 3] = a / 3;
    }
    return t;
}

// A triangle to enter from the viewer, through the edge with corner index `entry`, seeing only the
// open wedge counter-clockwise from the ray to `right` to the ray to `left`.
struct Window {
    std::uint32_t triangle;
    std::uint32_t entry;
    std::uint32_t right;
    std::uint32_t left;
};

// Walks the triangulation from vertex `viewer`, appending every vertex it sees.
class VisibilityWalk {
public:
    VisibilityWalk(std::span<const Vec2> points, std::span<const std::uint32_t> cycle, const Triangulation& t)
        : mPoints(points), mCycle(cycle), mT(t), mSeenBy(cycle.size(), none)
    {
    }

    void run(std::uint32_t viewer, std::vector<std::uint32_t>& out)
    {
        mViewer = viewer;
        mSeenBy[viewer] = viewer;
        for (const std::uint32_t tri : mT.fan[viewer]) {
            const auto& c = mT.corners[tri];
            const std::uint32_t k = c[0] == viewer ? 0u : c[1] == viewer ? 1u : 2u;
            const std::uint32_t a = c[(k + 1) % 3];
            const std::uint32_t b = c[(k + 2) % 3];
            see(a, out);
            see(b, out);
            const std::uint32_t across = mT.neighbour[tri][(k + 1) % 3];
            if (across != none) mStack.push_back({across, entry_of(across, a, b), a, b});
        }
        while (!mStack.empty()) {
            const Window w = mStack.back();
            mStack.pop_back();
            step(w, out);
        }
    }

private:
    Vec2 at(std::uint32_t k) const { return mPoints[mCycle[k]]; }
    int turn(std::uint32_t p, std::uint32_t q) const { return orientation(at(mViewer), at(p), at(q)); }

    // Neighbouring triangles of the viewer's fan share a side, seen from both: each vertex once.
    void see(std::uint32_t k, std::vector<std::uint32_t>& out)
    {
        if (mSeenBy[k] == mViewer) return;
        mSeenBy[k] = mViewer;
        out.push_back(mCycle[k]);
    }

    // Corner index e of triangle tri whose edge (corners[e], corners[e+1]) is the edge {a, b}.
    std::uint32_t entry_of(std::uint32_t tri, std::uint32_t a, std::uint32_t b) const
    {
        const auto& c = mT.corners[tri];
        for (std::uint32_t e = 0; e < 3; ++e)
            if ((c[e] == a && c[(e + 1) % 3] == b) || (c[e] == b && c[(e + 1) % 3] == a)) return e;
        return 0;
    }

    void step(const Window& w, std::vector<std::uint32_t>& out)
    {
        // Entered across (a, b) with a on the right: the triangle is (b, a, c) counter-clockwise.
        const auto& corners = mT.corners[w.triangle];
        const std::uint32_t b = corners[w.entry];
        const std::uint32_t a = corners[(w.entry + 1) % 3];
        const std::uint32_t c = corners[(w.entry + 2) % 3];
        const bool right_of_left = turn(c, w.left) > 0;
        const bool left_of_right = turn(w.right, c) > 0;
        // Strictly inside the open wedge: on a wedge ray the segment would pass through the vertex
        // that bounds the wedge, which lies nearer.
        if (right_of_left && left_of_right) see(c, out);
        const std::uint32_t right_edge = mT.neighbour[w.triangle][(w.entry + 1) % 3]; // edge (a, c)
        if (right_edge != none && left_of_right) {
            const std::uint32_t left = right_of_left ? c : w.left;
            mStack.push_back({right_edge, entry_of(right_edge, a, c), w.right, left});
        }
        const std::uint32_t left_edge = mT.neighbour[w.triangle][(w.entry + 2) % 3]; // edge (c, b)
        if (left_edge != none && right_of_left) {
            const std::uint32_t right = left_of_right ? c : w.right;
            mStack.push_back({left_edge, entry_of(left_edge, c, b), right, w.left});
        }
    }

    std::span<const Vec2> mPoints;
    std::span<const std::uint32_t> mCycle;
    const Triangulation& mT;
    std::uint32_t mViewer = 0;
    std::vector<std::uint32_t> mSeenBy; // the last viewer that saw each vertex
    std::vector<Window> mStack;
};

namespace {

// Every turn strictly counter-clockwise: every vertex sees every other one.
bool strictly_convex(std::span<const Vec2> points, std::span<const std::uint32_t> cycle)
{
    const std::size_t m = cycle.size();
    for (std::size_t k = 0; k < m; ++k)
        if (orientation(points[cycle[k]], points[cycle[(k + 1) % m]], points[cycle[(k + 2) % m]]) <= 0)
            return false;
    return true;
}

} // namespace

FaceVisibility::FaceVisibility(std::span<const Vec2> points, std::vector<std::uint32_t> cycle)
    : mCycle(std::move(cycle))
{
    if (strictly_convex(points, mCycle)) return;
    mTriangulation = std::make_unique<Triangulation>(triangulate(points, mCycle));
    mWalk = std::make_unique<VisibilityWalk>(points, mCycle, *mTriangulation);
}

FaceVisibility::~FaceVisibility() = default;

void FaceVisibility::seen_from(std::uint32_t particle, std::vector<std::uint32_t>& out) const
{
    out.clear();
    if (!mWalk) {
        for (const std::uint32_t k : mCycle)
            if (k != particle) out.push_back(k);
        return;
    }
    const auto at =
        static_cast<std::uint32_t>(std::find(mCycle.begin(), mCycle.end(), particle) - mCycle.begin());
    mWalk->run(at, out);
}

} // namespace meko::meshgen::greedy
