#include "greedy_ear_clipping.hpp"

#include <stdexcept>

#include "greedy_geometry.hpp"

namespace meko::meshgen::greedy {
namespace {

// The polygon being clipped, as a doubly linked ring of local vertex indices.
class EarClipper {
public:
    EarClipper(std::span<const Vec2> points, std::span<const std::uint32_t> cycle)
        : mPoints(points), mCycle(cycle), mPrev(cycle.size()), mNext(cycle.size()), mAlive(cycle.size(), true)
    {
        const auto m = static_cast<std::uint32_t>(cycle.size());
        for (std::uint32_t k = 0; k < m; ++k) {
            mPrev[k] = (k + m - 1) % m;
            mNext[k] = (k + 1) % m;
        }
        // Only a vertex that is not strictly convex can lie in an ear's triangle if any vertex does
        // (take the vertex in the triangle farthest from the ear's diagonal), and clipping never
        // makes a convex vertex reflex, so this list only shrinks.
        for (std::uint32_t k = 0; k < m; ++k)
            if (!convex(k)) mReflex.push_back(k);
    }

    std::vector<AssetTriangle> run()
    {
        std::vector<AssetTriangle> triangles;
        auto remaining = static_cast<std::uint32_t>(mCycle.size());
        triangles.reserve(remaining - 2);
        std::uint32_t v = 0;
        std::uint32_t misses = 0;
        while (remaining > 3) {
            if (ear(v)) {
                triangles.push_back(triangle(v));
                const std::uint32_t back = mPrev[v];
                unlink(v);
                --remaining;
                misses = 0;
                v = back;
                continue;
            }
            v = mNext[v];
            // A simple polygon always has an ear; going round without finding one means bad input.
            if (++misses > remaining) throw std::logic_error("greedy ear_clip: polygon is not simple");
        }
        triangles.push_back(triangle(v));
        return triangles;
    }

private:
    Vec2 at(std::uint32_t k) const { return mPoints[mCycle[k]]; }

    bool convex(std::uint32_t k) const { return orientation(at(mPrev[k]), at(k), at(mNext[k])) > 0; }

    AssetTriangle triangle(std::uint32_t k) const { return {mCycle[mPrev[k]], mCycle[k], mCycle[mNext[k]]}; }

    bool ear(std::uint32_t k)
    {
        if (!convex(k)) return false;
        const std::uint32_t before = mPrev[k];
        const std::uint32_t after = mNext[k];
        const Vec2 a = at(before);
        const Vec2 b = at(k);
        const Vec2 c = at(after);
        std::size_t kept = 0;
        bool clear = true;
        for (const std::uint32_t r : mReflex) {
            if (!mAlive[r]) continue;
            if (r == before || r == after || r == k) {
                mReflex[kept++] = r;
                continue;
            }
            if (convex(r)) continue;
            mReflex[kept++] = r;
            const Vec2 p = at(r);
            if (clear && orientation(a, b, p) >= 0 && orientation(b, c, p) >= 0 && orientation(c, a, p) >= 0)
                clear = false;
        }
        mReflex.resize(kept);
        return clear;
    }

    void unlink(std::uint32_t k)
    {
        mAlive[k] = false;
        mNext[mPrev[k]] = mNext[k];
        mPrev[mNext[k]] = mPrev[k];
    }

    std::span<const Vec2> mPoints;
    std::span<const std::uint32_t> mCycle;
    std::vector<std::uint32_t> mPrev;
    std::vector<std::uint32_t> mNext;
    std::vector<bool> mAlive;
    std::vector<std::uint32_t> mReflex;
};

} // namespace

std::vector<AssetTriangle> ear_clip(std::span<const Vec2> points, std::span<const std::uint32_t> cycle)
{
    if (cycle.size() < 3) throw std::logic_error("greedy ear_clip: fewer than 3 vertices");
    return EarClipper(points, cycle).run();
}

} // namespace meko::meshgen::greedy
