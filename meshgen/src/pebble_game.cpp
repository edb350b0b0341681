// The (2,3) pebble game: every particle holds two pebbles; an independent spring is covered by a
// pebble of one of its particles and directed away from it. A spring is independent exactly when
// four pebbles can be gathered on its two particles (l + 1 with l = 3 rigid motions), moving
// pebbles by reversing directed paths. Each particle covers at most two springs, so the directed
// graph has out-degree at most two and a search visits O(particles) springs.

#include "pebble_game.hpp"

#include <array>
#include <vector>

namespace meko::meshgen {
namespace {

class PebbleGame {
public:
    explicit PebbleGame(std::size_t particles)
        : mOut(particles), mOutCount(particles, 0), mSeen(particles, 0), mFrom(particles, 0)
    {
    }

    bool insert(std::uint32_t u, std::uint32_t v)
    {
        if (u == v) return false;
        while (mOutCount[u] > 0 && fetch_pebble(u, v)) {
        }
        while (mOutCount[v] > 0 && fetch_pebble(v, u)) {
        }
        if (mOutCount[u] > 0 || mOutCount[v] > 0) return false;
        mOut[u][mOutCount[u]++] = v;
        return true;
    }

private:
    // Moves a free pebble to `to` along a directed path that avoids `keep`; false when none is
    // reachable. A particle has a free pebble when it covers fewer than two springs.
    bool fetch_pebble(std::uint32_t to, std::uint32_t keep)
    {
        ++mStamp;
        mSeen[to] = mStamp;
        mSeen[keep] = mStamp;
        mStack.clear();
        mStack.push_back(to);
        while (!mStack.empty()) {
            const std::uint32_t x = mStack.back();
            mStack.pop_back();
            for (std::uint8_t e = 0; e < mOutCount[x]; ++e) {
                const std::uint32_t y = mOut[x][e];
                if (mSeen[y] == mStamp) continue;
                mSeen[y] = mStamp;
                mFrom[y] = x;
                if (mOutCount[y] < 2) {
                    reverse_path(to, y);
                    return true;
                }
                mStack.push_back(y);
            }
        }
        return false;
    }

    // Reverses every spring on the search path from `to` to `end`: `end` covers one spring more,
    // `to` one fewer.
    void reverse_path(std::uint32_t to, std::uint32_t end)
    {
        for (std::uint32_t y = end; y != to;) {
            const std::uint32_t x = mFrom[y];
            remove_out(x, y);
            mOut[y][mOutCount[y]++] = x;
            y = x;
        }
    }

    void remove_out(std::uint32_t x, std::uint32_t y)
    {
        auto& out = mOut[x];
        const std::uint8_t last = --mOutCount[x];
        if (out[0] == y) out[0] = out[last];
        // Otherwise y was out[1], the last one, and is simply dropped.
    }

    std::vector<std::array<std::uint32_t, 2>> mOut;
    std::vector<std::uint8_t> mOutCount;
    std::vector<std::uint32_t> mSeen;
    std::vector<std::uint32_t> mFrom;
    std::vector<std::uint32_t> mStack;
    std::uint32_t mStamp = 0;
};

} // namespace

std::size_t independent_springs(std::size_t particles,
                                std::span<const std::pair<std::uint32_t, std::uint32_t>> springs)
{
    PebbleGame game(particles);
    std::size_t independent = 0;
    for (const auto& [i, j] : springs)
        if (game.insert(i, j)) ++independent;
    return independent;
}

} // namespace meko::meshgen
