// Progress lines for long stages and a closing summary of a run.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "common/log.h"

namespace q3 {

// Reports "name: 42% (4200/10000, 3150/s)" at most once a second, and only
// once the stage has run for a second, so quick stages stay quiet.
class Progress {
public:
    Progress(Log& log, std::string name, uint64_t total);
    ~Progress();
    void advance(uint64_t n = 1);  // thread-safe
    // Prints the final line (when the stage was long enough to show progress).
    void finish();
    double seconds() const;

private:
    void maybePrint(uint64_t done);
    Log& log_;
    std::string name_;
    uint64_t total_;
    std::atomic<uint64_t> done_{0};
    std::chrono::steady_clock::time_point start_;
    std::atomic<int64_t> lastPrintMs_{0};
    std::mutex printMutex_;
    bool printed_ = false;
    bool finished_ = false;
};

// Time per stage and counters, printed at the end of a run.
class RunSummary {
public:
    void addStage(const std::string& name, double seconds);
    void addCount(const std::string& name, uint64_t value);
    // A counter's value (0 when it was never added).
    uint64_t count(const std::string& name) const;
    std::string text() const;

private:
    std::vector<std::pair<std::string, double>> stages_;
    std::vector<std::pair<std::string, uint64_t>> counts_;
};

// Measures a scope and records it in a RunSummary.
class StageTimer {
public:
    StageTimer(RunSummary& summary, std::string name)
        : summary_(summary), name_(std::move(name)), start_(std::chrono::steady_clock::now()) {}
    ~StageTimer() {
        summary_.addStage(name_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
    }

private:
    RunSummary& summary_;
    std::string name_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace q3
