#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

// A small fork-join pool for the world's step (standard library only). The thread that calls
// parallel_for works too, and never waits for a helper thread that has not started: a helper that
// wakes late (a loaded machine) finds the chunks taken and goes back to sleep, so a pool costs
// little more than one thread even when its helpers get no core. A pool of one worker starts no
// thread at all. Work is cut into chunks of a fixed size, whatever the worker count, and a chunk
// always covers the same items: a pass that writes only its own items (or per-chunk results
// merged in chunk order) gives bit-identical results for any number of workers.

namespace meko {

class TaskPool {
public:
    // `workers` >= 1 threads in total, the caller included.
    explicit TaskPool(unsigned workers);
    ~TaskPool();
    TaskPool(const TaskPool&) = delete;
    TaskPool& operator=(const TaskPool&) = delete;

    unsigned workers() const { return mWorkers; }

    // A chunk size for `count` items of which no chunk should have fewer than `minimum`: about
    // four chunks per worker, since every chunk handed out costs a contended atomic operation.
    // Only for passes whose result does not depend on where chunks are cut (each item's own
    // output, or outputs joined in item order).
    std::size_t grain_for(std::size_t count, std::size_t minimum) const
    {
        const std::size_t share = (count + 4 * mWorkers - 1) / (4 * mWorkers);
        return share > minimum ? share : minimum;
    }

    // Calls run(begin, end, worker) on ranges of whole chunks [k * grain, (k + 1) * grain) (the
    // last one cut at count) that together cover [0, count) once, spread over the workers
    // (`worker` < workers(), for per-worker scratch memory). Returns when all are done. Allocates
    // nothing.
    template <class Run>
    void parallel_for(std::size_t count, std::size_t grain, Run&& run)
    {
        if (count == 0) return;
        if (mWorkers == 1 || count <= grain) {
            run(std::size_t{0}, count, 0u);
            return;
        }
        const auto call = [](void* context, std::size_t begin, std::size_t end, unsigned worker) {
            (*static_cast<std::remove_reference_t<Run>*>(context))(begin, end, worker);
        };
        dispatch(count, grain, call, &run);
    }

private:
    using Call = void (*)(void* context, std::size_t begin, std::size_t end, unsigned worker);
    void dispatch(std::size_t count, std::size_t grain, Call call, void* context);
    void work(unsigned worker);
    bool run_one_chunk(unsigned worker, std::uint64_t job);

    unsigned mWorkers = 1;
    std::vector<std::thread> mThreads;

    // The job in progress: its description, then one word that both names the job and hands out
    // its chunks (job number << 48 | back << 24 | front: chunks [front, back) are left; the calling
    // thread takes the front one, helpers the back one), so that a late helper can never take a
    // chunk of one job with another job's description.
    std::atomic<Call> mCall{nullptr};
    std::atomic<void*> mContext{nullptr};
    std::atomic<std::size_t> mCount{0};
    std::atomic<std::size_t> mGrain{1};
    std::atomic<std::uint64_t> mClaim{0};
    std::atomic<std::size_t> mDone{0}; // chunks of the job finished
    std::uint64_t mJobNumber = 0;

    std::mutex mMutex;
    std::condition_variable mWake;
    std::atomic<unsigned> mSleepers{0};
    std::atomic<bool> mStop{false};
};

} // namespace meko
