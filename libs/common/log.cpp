#include "common/log.h"

#include <algorithm>

namespace q3 {

void Log::write(LogLevel level, std::string_view msg) {
    std::lock_guard lock(mutex_);
    if (forward_) {
        if (level == LogLevel::Warning) forward_(level, "WARNING: " + std::string(msg));
        else if (level == LogLevel::Error) forward_(level, "ERROR: " + std::string(msg));
        else if (level == LogLevel::Info || verbose_) forward_(level, msg);
    }
    switch (level) {
    case LogLevel::Verbose:
        // Flushed per line: a build window reading a pipe shows progress as it comes.
        if (verbose_ && out_) std::fprintf(out_, "%.*s\n", int(msg.size()), msg.data()), std::fflush(out_);
        break;
    case LogLevel::Info:
        if (out_) std::fprintf(out_, "%.*s\n", int(msg.size()), msg.data()), std::fflush(out_);
        break;
    case LogLevel::Warning:
        ++warnings_;
        if (out_) std::fflush(out_);
        if (err_) std::fprintf(err_, "WARNING: %.*s\n", int(msg.size()), msg.data());
        break;
    case LogLevel::Error:
        if (out_) std::fflush(out_);
        if (err_) std::fprintf(err_, "ERROR: %.*s\n", int(msg.size()), msg.data());
        break;
    }
}

void Log::geometry(LogLevel level, std::string_view msg, const LogGeometry& g) {
    write(level, msg);
    std::lock_guard lock(mutex_);
    if (geometryForward_) geometryForward_(level, msg, g);
}

void Log::warningOnce(const std::string& key, std::string_view msg) {
    {
        std::lock_guard lock(mutex_);
        if (std::find(onceKeys_.begin(), onceKeys_.end(), key) != onceKeys_.end()) return;
        onceKeys_.push_back(key);
    }
    warning(msg);
}

void CaptureLog::write(LogLevel level, std::string_view msg) {
    entries.push_back({level, std::string(msg)});
}

size_t CaptureLog::count(LogLevel level) const {
    return size_t(std::count_if(entries.begin(), entries.end(),
                                [&](const Entry& e) { return e.level == level; }));
}

bool CaptureLog::contains(std::string_view needle) const {
    return std::any_of(entries.begin(), entries.end(),
                       [&](const Entry& e) { return e.text.find(needle) != std::string::npos; });
}

}  // namespace q3
