#include "common/progress.h"

#include "common/strings.h"

namespace q3 {

Progress::Progress(Log& log, std::string name, uint64_t total)
    : log_(log), name_(std::move(name)), total_(total), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

double Progress::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::advance(uint64_t n) {
    uint64_t done = done_.fetch_add(n, std::memory_order_relaxed) + n;
    maybePrint(done);
}

void Progress::maybePrint(uint64_t done) {
    auto now = std::chrono::steady_clock::now();
    int64_t ms = std::chrono::duration_cast<std::chrono::milliseconds>(now - start_).count();
    if (ms < 1000) return;
    int64_t last = lastPrintMs_.load(std::memory_order_relaxed);
    if (ms - last < 1000) return;
    if (!lastPrintMs_.compare_exchange_strong(last, ms)) return;
    std::lock_guard lock(printMutex_);
    double rate = double(done) / (double(ms) / 1000.0);
    double pct = total_ ? 100.0 * double(done) / double(total_) : 100.0;
    // The time left at the rate so far.
    std::string left;
    if (rate > 0 && done < total_) {
        const double s = double(total_ - done) / rate;
        left = s < 60 ? format(", %.0f s left", s) : format(", %d min %02d s left", int(s) / 60, int(s) % 60);
    }
    log_.info(format("  %s: %5.1f%% (%llu/%llu, %.0f/s%s)", name_.c_str(), pct,
                     (unsigned long long)done, (unsigned long long)total_, rate, left.c_str()));
    printed_ = true;
}

void Progress::finish() {
    if (finished_) return;
    finished_ = true;
    std::lock_guard lock(printMutex_);
    if (!printed_) return;
    double s = seconds();
    uint64_t done = done_.load();
    log_.info(format("  %s: done, %llu in %.1f s (%.0f/s)", name_.c_str(), (unsigned long long)done, s,
                     s > 0 ? double(done) / s : 0.0));
}

void RunSummary::addStage(const std::string& name, double seconds) { stages_.emplace_back(name, seconds); }

uint64_t RunSummary::count(const std::string& name) const {
    for (const auto& c : counts_)
        if (c.first == name) return c.second;
    return 0;
}

void RunSummary::addCount(const std::string& name, uint64_t value) {
    for (auto& c : counts_)
        if (c.first == name) {
            c.second += value;
            return;
        }
    counts_.emplace_back(name, value);
}

std::string RunSummary::text() const {
    std::string s = "Summary:\n";
    double total = 0;
    for (const auto& st : stages_) {
        s += format("  %-28s %9.3f s\n", st.first.c_str(), st.second);
        total += st.second;
    }
    s += format("  %-28s %9.3f s\n", "total", total);
    for (const auto& c : counts_) s += format("  %-28s %12llu\n", c.first.c_str(), (unsigned long long)c.second);
    return s;
}

}  // namespace q3
