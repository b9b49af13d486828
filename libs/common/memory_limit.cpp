#include "common/memory_limit.h"

#include <cstdio>
#include <fstream>
#include <new>
#include <sys/resource.h>
#include <unistd.h>

namespace q3 {

namespace {

// cgroup v2: the process's group from /proc/self/cgroup, its memory.max.
uint64_t cgroupLimit() {
    std::ifstream groups("/proc/self/cgroup");
    std::string line, path;
    while (std::getline(groups, line))
        if (line.rfind("0::", 0) == 0) path = line.substr(3);
    if (path.empty()) return UINT64_MAX;
    std::ifstream max("/sys/fs/cgroup" + path + "/memory.max");
    std::string value;
    if (!(max >> value) || value == "max") return UINT64_MAX;
    try {
        return std::stoull(value);
    } catch (...) {
        return UINT64_MAX;
    }
}

// A "VmSize:" or "VmRSS:" line of /proc/self/status, in bytes.
uint64_t statusBytes(const char* key) {
    std::ifstream status("/proc/self/status");
    std::string name;
    uint64_t kib = 0;
    while (status >> name) {
        if (name == key && status >> kib) return kib * 1024;
        status.ignore(4096, '\n');
    }
    return 0;
}

}  // namespace

MemoryLimit memoryLimit(uint64_t ownBytes, const char* ownSource) {
    // Each limit with what the process uses of it (its address space for
    // ulimit -v, its resident memory for the others); the one that leaves
    // the least is the limit.
    const uint64_t virtualSize = statusBytes("VmSize:"), resident = statusBytes("VmRSS:");
    MemoryLimit m;
    auto consider = [&](uint64_t bytes, const char* source, uint64_t used) {
        const uint64_t left = bytes > used ? bytes - used : 0;
        if (bytes != UINT64_MAX && (m.bytes == UINT64_MAX || left < m.available())) m = {bytes, source, used};
    };
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    if (pages > 0 && page > 0) consider(uint64_t(pages) * uint64_t(page), "physical memory", resident);
    rlimit r{};
    if (getrlimit(RLIMIT_AS, &r) == 0 && r.rlim_cur != RLIM_INFINITY) consider(uint64_t(r.rlim_cur), "ulimit -v", virtualSize);
    if (getrlimit(RLIMIT_DATA, &r) == 0 && r.rlim_cur != RLIM_INFINITY) consider(uint64_t(r.rlim_cur), "ulimit -d", resident);
    consider(cgroupLimit(), "cgroup memory.max", resident);
    if (ownBytes > 0) consider(ownBytes, ownSource, resident);
    return m;
}

std::string byteText(uint64_t bytes) {
    char buf[64];
    const double b = double(bytes);
    if (b >= 1024.0 * 1024 * 1024)
        std::snprintf(buf, sizeof buf, "%.1f GiB", b / (1024.0 * 1024 * 1024));
    else
        std::snprintf(buf, sizeof buf, "%.0f MiB", b / (1024.0 * 1024));
    return buf;
}

std::string errorMessage(const std::exception& e) {
    if (dynamic_cast<const std::bad_alloc*>(&e)) {
        const MemoryLimit m = memoryLimit();
        return "out of memory: an allocation was refused (this process may use " + byteText(m.bytes) + ", the " +
               m.source + "); nothing was written";
    }
    return e.what();
}

}  // namespace q3
