#include "threads/thread_pool.h"

#include <algorithm>

namespace q3 {

ThreadPool::ThreadPool(unsigned threads) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this, i] { workerLoop(i); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void ThreadPool::runChunks(Job& job, unsigned thread) {
    for (;;) {
        size_t begin = job.next.fetch_add(job.grain, std::memory_order_relaxed);
        if (begin >= job.count) return;
        size_t end = std::min(job.count, begin + job.grain);
        {
            std::lock_guard lock(job.errorMutex);
            if (job.error) continue;  // drain remaining chunks quickly after a failure
        }
        try {
            (*job.fn)(begin, end, thread);
        } catch (...) {
            std::lock_guard lock(job.errorMutex);
            if (!job.error) job.error = std::current_exception();
        }
    }
}

void ThreadPool::workerLoop(unsigned index) {
    uint64_t seen = 0;
    for (;;) {
        Job* job;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || (job_ && generation_ != seen); });
            if (stop_) return;
            seen = generation_;
            job = job_;
            job->active.fetch_add(1);
        }
        runChunks(*job, index);
        {
            std::lock_guard lock(mutex_);
            if (job->active.fetch_sub(1) == 1) done_.notify_all();
        }
    }
}

void ThreadPool::parallelFor(size_t count, size_t grain,
                             const std::function<void(size_t, size_t, unsigned)>& fn) {
    if (count == 0) return;
    grain = std::max<size_t>(1, grain);
    if (workers_.empty() || count <= grain) {
        fn(0, count, 0);
        return;
    }
    Job job;
    job.fn = &fn;
    job.count = count;
    job.grain = grain;
    {
        std::lock_guard lock(mutex_);
        job_ = &job;
        ++generation_;
    }
    wake_.notify_all();
    runChunks(job, 0);
    {
        std::unique_lock lock(mutex_);
        job_ = nullptr;  // late workers will not pick this job up
        done_.wait(lock, [&] { return job.active.load() == 0; });
    }
    if (job.error) std::rethrow_exception(job.error);
}

void ThreadPool::forEach(size_t count, const std::function<void(size_t, unsigned)>& fn, size_t grain) {
    parallelFor(count, grain, [&](size_t b, size_t e, unsigned t) {
        for (size_t i = b; i < e; ++i) fn(i, t);
    });
}

}  // namespace q3
