// Diagnostics sink passed explicitly to every stage (no global logger).
#pragma once

#include <array>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace q3 {

enum class LogLevel { Verbose, Info, Warning, Error };

// A place in the map a message is about, for an editor to show: a point, a
// polygon, a path (a leak), or an entity and brush to select.
struct LogGeometry {
    enum class Kind { Point, Winding, Path, Select } kind = Kind::Point;
    std::vector<std::array<float, 3>> points;
    int entity = -1, brush = -1;
};

class Log {
public:
    explicit Log(bool verbose = false, std::FILE* out = stdout, std::FILE* err = stderr)
        : verbose_(verbose), out_(out), err_(err) {}
    virtual ~Log() = default;

    void verbose(std::string_view msg) { write(LogLevel::Verbose, msg); }
    void info(std::string_view msg) { write(LogLevel::Info, msg); }
    void warning(std::string_view msg) { write(LogLevel::Warning, msg); }
    void error(std::string_view msg) { write(LogLevel::Error, msg); }

    bool isVerbose() const { return verbose_; }
    void setVerbose(bool v) { verbose_ = v; }
    size_t warningCount() const { return warnings_; }

    // Prints a warning only the first time `key` is seen, so repeated problems
    // (one missing texture used by 500 surfaces) are reported once.
    void warningOnce(const std::string& key, std::string_view msg);

    // For progress lines that overwrite themselves on a terminal.
    std::FILE* stream() const { return out_; }

    // Every message that reaches the console is also handed to `f` (an
    // editor's compile monitor, say), with its level and console text.
    using Forward = std::function<void(LogLevel, std::string_view)>;
    void setForward(Forward f) {
        std::lock_guard lock(mutex_);
        forward_ = std::move(f);
    }
    // Geometry for the editor: the console gets `msg` (at `level`), the
    // forward receiver also the geometry.
    using GeometryForward = std::function<void(LogLevel, std::string_view, const LogGeometry&)>;
    void setGeometryForward(GeometryForward f) {
        std::lock_guard lock(mutex_);
        geometryForward_ = std::move(f);
    }
    void geometry(LogLevel level, std::string_view msg, const LogGeometry& g);

protected:
    virtual void write(LogLevel level, std::string_view msg);

private:
    bool verbose_;
    std::FILE* out_;
    std::FILE* err_;
    size_t warnings_ = 0;
    std::mutex mutex_;
    std::vector<std::string> onceKeys_;
    Forward forward_;
    GeometryForward geometryForward_;
};

// A log that keeps every message, for tests.
class CaptureLog : public Log {
public:
    CaptureLog() : Log(true, nullptr, nullptr) {}
    struct Entry {
        LogLevel level;
        std::string text;
    };
    std::vector<Entry> entries;
    size_t count(LogLevel level) const;
    bool contains(std::string_view needle) const;

protected:
    void write(LogLevel level, std::string_view msg) override;
};

}  // namespace q3
