#include "task_pool.hpp"

#include <algorithm>

namespace meko {
namespace {

// Spins this many rounds for the next job before sleeping: the step's parallel passes come
// microseconds apart, far sooner than a sleeping thread wakes.
constexpr int spin_rounds = 20000;

void relax()
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#else
    std::this_thread::yield();
#endif
}

} // namespace

TaskPool::TaskPool(unsigned workers) : mWorkers(std::max(workers, 1u))
{
    mThreads.reserve(mWorkers - 1);
    for (unsigned w = 1; w < mWorkers; ++w) mThreads.emplace_back([this, w] { work(w); });
}

TaskPool::~TaskPool()
{
    {
        std::lock_guard<std::mutex> lock(mMutex);
        mStop = true;
        mGeneration.fetch_add(1);
    }
    mWake.notify_all();
    for (std::thread& thread : mThreads) thread.join();
}

void TaskPool::dispatch(std::size_t count, std::size_t grain, Call call, void* context)
{
    mCall = call;
    mContext = context;
    mCount = count;
    mGrain = grain;
    mNextChunk.store(0);
    mBusy.store(static_cast<unsigned>(mThreads.size()));
    {
        std::lock_guard<std::mutex> lock(mMutex);
        mGeneration.fetch_add(1);
    }
    mWake.notify_all();
    run_chunks(0);
    for (int round = 0; mBusy.load() != 0; ++round) {
        if (round < spin_rounds) {
            relax();
        } else {
            std::this_thread::yield();
        }
    }
}

void TaskPool::run_chunks(unsigned worker)
{
    const std::size_t chunks = (mCount + mGrain - 1) / mGrain;
    for (;;) {
        const std::size_t k = mNextChunk.fetch_add(1);
        if (k >= chunks) return;
        const std::size_t begin = k * mGrain;
        mCall(mContext, begin, std::min(begin + mGrain, mCount), worker);
    }
}

void TaskPool::work(unsigned worker)
{
    std::uint64_t seen = 0;
    for (;;) {
        std::uint64_t now = mGeneration.load();
        for (int round = 0; now == seen && round < spin_rounds; ++round) {
            relax();
            now = mGeneration.load();
        }
        if (now == seen) {
            std::unique_lock<std::mutex> lock(mMutex);
            mWake.wait(lock, [&] { return mGeneration.load() != seen; });
            now = mGeneration.load();
        }
        seen = now;
        if (mStop.load()) return;
        run_chunks(worker);
        mBusy.fetch_sub(1);
    }
}

} // namespace meko
