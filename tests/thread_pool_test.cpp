// The work pool covers every item once in chunks of the grain it is given,
// keeps a chunk on one thread, lets every thread (the caller's too) take
// part under its own index, shares out the rest when one item is slow,
// propagates errors from any thread, and can be used again and again.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>

#include "threads/thread_pool.h"

using namespace q3;

namespace {

// Only a guard so that a broken pool fails instead of hanging; a working
// pool never waits anywhere near this long, and no result depends on it.
constexpr std::chrono::seconds kHangGuard(30);

// Holds each arriving thread until `needed` threads are inside at once:
// true only if they all were, which a pool that runs the items one after
// another, or on fewer threads, never achieves.
class Rendezvous {
public:
    explicit Rendezvous(int needed) : needed_(needed) {}
    bool arriveAndWait() {
        std::unique_lock lock(mutex_);
        if (++arrived_ >= needed_) {
            cv_.notify_all();
            return !failed_;
        }
        if (!cv_.wait_for(lock, kHangGuard, [&] { return arrived_ >= needed_ || failed_; })) failed_ = true;
        cv_.notify_all();
        return !failed_;
    }

private:
    std::mutex mutex_;
    std::condition_variable cv_;
    int needed_, arrived_ = 0;
    bool failed_ = false;
};

// Waits until `counter` reaches `target`; false if it never does.
bool waitFor(const std::atomic<size_t>& counter, size_t target) {
    const auto until = std::chrono::steady_clock::now() + kHangGuard;
    while (counter.load() < target) {
        if (std::chrono::steady_clock::now() > until) return false;
        std::this_thread::yield();
    }
    return true;
}

using Chunk = std::pair<size_t, size_t>;

std::vector<Chunk> expectedChunks(size_t count, size_t grain) {
    std::vector<Chunk> out;
    for (size_t b = 0; b < count; b += grain) out.emplace_back(b, std::min(count, b + grain));
    return out;
}

}  // namespace

TEST(ThreadPool, EveryIndexExactlyOnce) {
    for (unsigned threads : {1u, 2u, 4u, 7u}) {
        ThreadPool pool(threads);
        EXPECT_EQ(pool.size(), threads);
        std::vector<std::atomic<int>> seen(100003);
        pool.parallelFor(seen.size(), 97, [&](size_t b, size_t e, unsigned t) {
            EXPECT_LT(t, threads);
            for (size_t i = b; i < e; ++i) seen[i].fetch_add(1);
        });
        for (size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i].load(), 1) << i;
    }
}

TEST(ThreadPool, ReusedManyTimes) {
    ThreadPool pool(3);
    std::atomic<size_t> total{0};
    for (int round = 0; round < 500; ++round)
        pool.forEach(size_t(round), [&](size_t i, unsigned) { total += i; }, 3);
    size_t want = 0;
    for (size_t r = 0; r < 500; ++r) want += r * (r == 0 ? 0 : r - 1) / 2;
    EXPECT_EQ(total.load(), want);
}

TEST(ThreadPool, ParallelForHandsOutExactlyTheGrainsChunks) {
    // (count, grain): many chunks with a short last one, one chunk exactly,
    // one item past a chunk, grain 0 taken as 1, and nothing to do. (A
    // pool of one thread passes the whole range in one call.)
    const std::vector<Chunk> cases = {{1000, 7}, {1000, 1000}, {1001, 1000}, {9, 0}, {0, 5}};
    for (unsigned threads : {2u, 3u}) {
        ThreadPool pool(threads);
        for (auto [count, grain] : cases) {
            std::mutex m;
            std::vector<Chunk> got;
            pool.parallelFor(count, grain, [&](size_t b, size_t e, unsigned) {
                std::lock_guard lock(m);
                got.emplace_back(b, e);
            });
            std::sort(got.begin(), got.end());
            EXPECT_EQ(got, expectedChunks(count, std::max<size_t>(1, grain)))
                << threads << " threads, count " << count << ", grain " << grain;
        }
    }
}

TEST(ThreadPool, AWorkSmallerThanOneChunkRunsOnTheCaller) {
    ThreadPool pool(4);
    std::vector<std::thread::id> ids;
    std::vector<unsigned> indices;
    pool.parallelFor(50, 64, [&](size_t b, size_t e, unsigned t) {
        EXPECT_EQ(b, 0u);
        EXPECT_EQ(e, 50u);
        ids.push_back(std::this_thread::get_id());
        indices.push_back(t);
    });
    ASSERT_EQ(ids.size(), 1u);
    EXPECT_EQ(ids[0], std::this_thread::get_id());
    EXPECT_EQ(indices[0], 0u);
}

TEST(ThreadPool, ForEachKeepsEachChunkOnOneThreadInOrder) {
    // Four chunks of five on four threads; the first item of each chunk
    // waits until all four chunks are under way, so each thread holds one.
    const unsigned threads = 4;
    const size_t grain = 5, count = threads * grain;
    ThreadPool pool(threads);
    Rendezvous heads{int(threads)};
    std::atomic<int> met{0};
    std::mutex m;
    std::map<unsigned, std::vector<size_t>> order;  // per thread index, the items in call order
    pool.forEach(
        count,
        [&](size_t i, unsigned t) {
            {
                std::lock_guard lock(m);
                order[t].push_back(i);
            }
            if (i % grain == 0 && heads.arriveAndWait()) ++met;
        },
        grain);
    EXPECT_EQ(met.load(), int(threads)) << "the four chunks did not run at once";
    ASSERT_EQ(order.size(), threads);
    for (const auto& [t, items] : order) {
        std::vector<size_t> want;
        for (size_t k = items.front(); k < items.front() + grain; ++k) want.push_back(k);
        EXPECT_EQ(items.front() % grain, 0u) << "thread " << t;
        EXPECT_EQ(items, want) << "thread " << t << " should run exactly one chunk, in order";
    }
}

TEST(ThreadPool, EveryThreadTakesPartUnderItsOwnIndexInEveryRound) {
    for (unsigned threads : {2u, 4u}) {
        ThreadPool pool(threads);
        std::map<unsigned, std::thread::id> owner;  // thread index -> the thread that used it first
        for (int round = 0; round < 20; ++round) {
            Rendezvous all{int(threads)};
            std::atomic<int> met{0};
            std::mutex m;
            std::map<unsigned, std::set<std::thread::id>> byIndex;
            pool.forEach(
                threads,
                [&](size_t, unsigned t) {
                    {
                        std::lock_guard lock(m);
                        byIndex[t].insert(std::this_thread::get_id());
                    }
                    if (all.arriveAndWait()) ++met;
                },
                1);
            ASSERT_EQ(met.load(), int(threads)) << threads << " threads, round " << round << ": not all took part";
            ASSERT_EQ(byIndex.size(), threads) << "the running items must have distinct thread indices";
            bool callerTookPart = false;
            for (const auto& [t, ids] : byIndex) {
                EXPECT_LT(t, threads);
                ASSERT_EQ(ids.size(), 1u) << "index " << t << " used by two threads at once";
                const std::thread::id id = *ids.begin();
                callerTookPart = callerTookPart || id == std::this_thread::get_id();
                auto [it, fresh] = owner.emplace(t, id);
                EXPECT_EQ(it->second, id) << "index " << t << " moved to another thread in round " << round;
            }
            EXPECT_TRUE(callerTookPart) << "round " << round;
        }
    }
}

TEST(ThreadPool, ASlowItemDoesNotHoldBackTheRest) {
    // Item 0 finishes only after every other item has: the other threads
    // must take all the remaining chunks between them, wherever they lie.
    for (size_t grain : {size_t(1), size_t(10)}) {
        ThreadPool pool(3);
        const size_t count = 300;
        std::atomic<size_t> finished{0};
        std::atomic<bool> waited{false};
        pool.parallelFor(count, grain, [&](size_t b, size_t e, unsigned) {
            for (size_t i = b; i < e; ++i) {
                if (i == 0) {
                    // Its own chunk's other items come after it on this thread.
                    waited = waitFor(finished, count - grain);
                    continue;
                }
                ++finished;
            }
        });
        EXPECT_TRUE(waited.load()) << "grain " << grain << ": the others did not finish while item 0 waited";
        EXPECT_EQ(finished.load(), count - 1);
    }
}

TEST(ThreadPool, AnExceptionOnAWorkerReachesTheCaller) {
    ThreadPool pool(2);
    const std::thread::id caller = std::this_thread::get_id();
    Rendezvous both(2);
    std::atomic<int> met{0};
    try {
        pool.forEach(
            2,
            [&](size_t, unsigned) {
                if (both.arriveAndWait()) ++met;
                if (std::this_thread::get_id() != caller) throw std::runtime_error("thrown on a worker");
            },
            1);
        ADD_FAILURE() << "the worker's exception was lost";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "thrown on a worker");
    }
    EXPECT_EQ(met.load(), 2) << "the two items did not run on two threads";
    std::atomic<int> n{0};
    pool.forEach(100, [&](size_t, unsigned) { ++n; }, 1);  // still usable
    EXPECT_EQ(n.load(), 100);
}

TEST(ThreadPool, FirstExceptionIsRethrown) {
    ThreadPool pool(2);
    EXPECT_THROW(pool.forEach(1000, [](size_t i, unsigned) {
        if (i == 777) throw std::runtime_error("item 777");
    }),
                 std::runtime_error);
    std::atomic<int> n{0};
    pool.forEach(10, [&](size_t, unsigned) { ++n; });  // still usable
    EXPECT_EQ(n.load(), 10);
}
