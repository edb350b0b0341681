#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

// A small fork-join pool for the world's step (standard library only). The thread that calls
// parallel_for works too, so a pool of one worker starts no thread at all. Work is cut into chunks
// of a fixed size, whatever the worker count, and a chunk always covers the same items: a pass
// that writes only its own items (or per-chunk results merged in chunk order) gives bit-identical
// results for any number of workers.

namespace meko {

class TaskPool {
public:
    // `workers` >= 1 threads in total, the caller included.
    explicit TaskPool(unsigned workers);
    ~TaskPool();
    TaskPool(const TaskPool&) = delete;
    TaskPool& operator=(const TaskPool&) = delete;

    unsigned workers() const { return mWorkers; }

    // Calls run(begin, end, worker) for the chunks [k * grain, min((k + 1) * grain, count)) of
    // [0, count), spread over the workers (`worker` < workers(), for per-worker scratch memory).
    // Returns when every chunk is done. Allocates nothing.
    template <class Run>
    void parallel_for(std::size_t count, std::size_t grain, Run&& run)
    {
        if (count == 0) return;
        if (mWorkers == 1 || count <= grain) {
            run(std::size_t{0}, count, 0u);
            return;
        }
        const auto call = [](void* context, std::size_t begin, std::size_t end, unsigned worker) {
            (*static_cast<Run*>(context))(begin, end, worker);
        };
        dispatch(count, grain, call, &run);
    }

private:
    using Call = void (*)(void* context, std::size_t begin, std::size_t end, unsigned worker);
    void dispatch(std::size_t count, std::size_t grain, Call call, void* context);
    void work(unsigned worker);
    void run_chunks(unsigned worker);

    unsigned mWorkers = 1;
    std::vector<std::thread> mThreads;

    // The job in progress (valid while mBusy > 0).
    Call mCall = nullptr;
    void* mContext = nullptr;
    std::size_t mCount = 0;
    std::size_t mGrain = 1;
    std::atomic<std::size_t> mNextChunk{0};
    std::atomic<unsigned> mBusy{0}; // helper threads still working on the job

    std::mutex mMutex;
    std::condition_variable mWake;
    std::atomic<std::uint64_t> mGeneration{0}; // bumped for each job
    std::atomic<bool> mStop{false};
};

} // namespace meko
