// The step's task pool (a private part of the runtime): every item is visited exactly once, in
// ranges of whole chunks, whatever the worker count.
#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "world/task_pool.hpp"

namespace meko {
namespace {

TEST(TaskPool, VisitsEveryItemOnceInWholeChunks)
{
    for (const unsigned workers : {1u, 2u, 3u, 8u}) {
        TaskPool pool(workers);
        EXPECT_EQ(pool.workers(), workers);
        for (const std::size_t count : {0u, 1u, 63u, 64u, 65u, 1000u, 100000u}) {
            const std::size_t grain = 64;
            std::vector<std::atomic<int>> visits(count);
            std::atomic<bool> ranges_whole{true};
            std::atomic<bool> worker_known{true};
            pool.parallel_for(count, grain, [&](std::size_t begin, std::size_t end, unsigned worker) {
                if (begin % grain != 0 || (end % grain != 0 && end != count) || begin >= end)
                    ranges_whole = false;
                if (worker >= workers) worker_known = false;
                for (std::size_t k = begin; k < end; ++k) ++visits[k];
            });
            for (std::size_t k = 0; k < count; ++k) ASSERT_EQ(visits[k].load(), 1) << workers << " " << count;
            EXPECT_TRUE(ranges_whole.load());
            EXPECT_TRUE(worker_known.load());
        }
    }
}

TEST(TaskPool, SpreadsLargeJobsOverItsThreads)
{
    TaskPool pool(2);
    std::atomic<bool> second_worker{false};
    // Many small chunks: the helper thread wakes within the first few and takes some.
    for (int round = 0; round < 200 && !second_worker; ++round) {
        pool.parallel_for(1 << 16, 16, [&](std::size_t, std::size_t, unsigned worker) {
            if (worker == 1) second_worker = true;
        });
    }
    EXPECT_TRUE(second_worker.load());
}

} // namespace
} // namespace meko
