// A fixed pool of std::threads for the heavy passes. Work is handed out in
// chunks from an atomic counter (no lock per item); callers write results
// by index and reduce in index order, so output never depends on how many
// threads ran or which thread took which chunk.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace q3 {

class ThreadPool {
public:
    // threads == 0: every hardware thread.
    explicit ThreadPool(unsigned threads = 0);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    unsigned size() const { return unsigned(workers_.size()) + 1; }  // workers plus the caller

    // Calls fn(begin, end, threadIndex) over [0, count) in chunks of `grain`
    // items. The calling thread takes part. The first exception thrown by fn
    // is rethrown here after every chunk has finished or been skipped.
    void parallelFor(size_t count, size_t grain,
                     const std::function<void(size_t begin, size_t end, unsigned thread)>& fn);

    // Per-item convenience: fn(index, threadIndex).
    void forEach(size_t count, const std::function<void(size_t index, unsigned thread)>& fn, size_t grain = 64);

private:
    struct Job {
        const std::function<void(size_t, size_t, unsigned)>* fn = nullptr;
        size_t count = 0, grain = 1;
        std::atomic<size_t> next{0};
        std::atomic<unsigned> active{0};
        std::exception_ptr error;
        std::mutex errorMutex;
    };
    void workerLoop(unsigned index);
    void runChunks(Job& job, unsigned thread);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    Job* job_ = nullptr;
    uint64_t generation_ = 0;
    bool stop_ = false;
};

}  // namespace q3
