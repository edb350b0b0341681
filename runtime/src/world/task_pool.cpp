#include "world/task_pool.hpp"

#include <algorithm>

namespace meko {
namespace {

// A helper spins this many rounds for the next job before sleeping: the step's parallel passes
// come microseconds apart, sooner than a sleeping thread wakes.
constexpr int spin_rounds = 20000;
constexpr std::uint64_t field_mask = (std::uint64_t{1} << 24) - 1;

void relax()
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#else
    std::this_thread::yield();
#endif
}

std::uint64_t job_of(std::uint64_t claim)
{
    return claim >> 48;
}

// The claim word: job number << 48 | back << 24 | front. Chunks [front, back) are not taken yet.
std::uint64_t front_of(std::uint64_t claim)
{
    return claim & field_mask;
}

std::uint64_t back_of(std::uint64_t claim)
{
    return (claim >> 24) & field_mask;
}

// The job has chunks nobody has taken yet.
bool has_chunks(std::uint64_t claim)
{
    return front_of(claim) < back_of(claim);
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
    }
    mWake.notify_all();
    for (std::thread& thread : mThreads) thread.join();
}

void TaskPool::dispatch(std::size_t count, std::size_t grain, Call call, void* context)
{
    // Chunks beyond the claim word's 24 bits are made larger (results then still do not depend on
    // the worker count, only on the count and grain).
    while ((count + grain - 1) / grain > field_mask) grain *= 2;
    const std::uint64_t chunks = (count + grain - 1) / grain;
    mCall.store(call);
    mContext.store(context);
    mCount.store(count);
    mGrain.store(grain);
    mDone.store(0);
    mJobNumber = (mJobNumber + 1) & 0xffff;
    const std::uint64_t job = mJobNumber;
    mClaim.store(job << 48 | chunks << 24);
    if (mSleepers.load() > 0) {
        std::lock_guard<std::mutex> lock(mMutex);
        mWake.notify_all();
    }
    while (run_one_chunk(0, job)) {
    }
    // Only chunks some helper has taken are left: wait for those alone.
    while (mDone.load() != chunks) relax();
}

// Takes the next chunk of `job` and runs it; false when the job has no chunk left (or is over).
// The calling thread takes chunks from the front, helpers from the back: each pass of a step then
// gives a thread about the same bodies and particles as the pass before, still in its core's cache.
bool TaskPool::run_one_chunk(unsigned worker, std::uint64_t job)
{
    constexpr std::uint64_t one_back = std::uint64_t{1} << 24;
    std::uint64_t claim = mClaim.load();
    do {
        if (job_of(claim) != job || !has_chunks(claim)) return false;
    } while (!mClaim.compare_exchange_weak(claim, worker == 0 ? claim + 1 : claim - one_back));
    // The job cannot end (nor its description change) before this chunk is done.
    const std::uint64_t chunk = worker == 0 ? front_of(claim) : back_of(claim) - 1;
    const std::size_t grain = mGrain.load();
    const std::size_t begin = static_cast<std::size_t>(chunk) * grain;
    const std::size_t end = std::min(begin + grain, mCount.load());
    mCall.load()(mContext.load(), begin, end, worker);
    mDone.fetch_add(1);
    return true;
}

void TaskPool::work(unsigned worker)
{
    std::uint64_t last_job = 0;
    for (;;) {
        const auto ready = [&] {
            const std::uint64_t claim = mClaim.load();
            return job_of(claim) != last_job && has_chunks(claim);
        };
        bool found = ready();
        for (int round = 0; !found && round < spin_rounds; ++round) {
            relax();
            found = ready();
        }
        if (!found) {
            std::unique_lock<std::mutex> lock(mMutex);
            ++mSleepers;
            mWake.wait(lock, [&] { return mStop.load() || ready(); });
            --mSleepers;
        }
        if (mStop.load()) return;
        const std::uint64_t job = job_of(mClaim.load());
        while (run_one_chunk(worker, job)) {
        }
        last_job = job;
    }
}

} // namespace meko
