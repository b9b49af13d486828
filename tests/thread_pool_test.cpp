// The work pool covers every item once, propagates errors, and its results
// do not depend on the thread count.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "threads/thread_pool.h"

using namespace q3;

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

TEST(ThreadPool, ResultsByIndexAreIdenticalForAnyThreadCount) {
    auto run = [](unsigned threads) {
        ThreadPool pool(threads);
        std::vector<double> out(50000);
        pool.forEach(out.size(), [&](size_t i, unsigned) { out[i] = std::sin(double(i)) * std::sqrt(double(i)); });
        double sum = 0;
        for (double v : out) sum += v;  // fixed-order reduction
        return sum;
    };
    EXPECT_EQ(run(1), run(2));
    EXPECT_EQ(run(1), run(5));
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
