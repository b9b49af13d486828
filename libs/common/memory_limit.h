// How much memory this process may use, and messages for running out.
// The limit is the smallest of physical memory, `ulimit -v` (RLIMIT_AS),
// `ulimit -d` (RLIMIT_DATA) and the cgroup's memory.max (a container's or a
// Slurm job's), so a stage can refuse a job it cannot finish before it
// allocates, instead of being killed part way through.
#pragma once

#include <cstdint>
#include <exception>
#include <string>

namespace q3 {

struct MemoryLimit {
    uint64_t bytes = UINT64_MAX;
    std::string source;  // "physical memory", "ulimit -v", "cgroup memory.max", ...
    // What the process uses of it now: its address space for `ulimit -v`,
    // its resident memory for the others.
    uint64_t used = 0;
    uint64_t available() const { return bytes > used ? bytes - used : 0; }
};

// The limit as the system sets it; `ownBytes` (0: none) is a limit of the
// caller's, counted against the process's resident memory.
MemoryLimit memoryLimit(uint64_t ownBytes = 0, const char* ownSource = "");

// "1.5 GiB", "640 MiB".
std::string byteText(uint64_t bytes);

// An exception's message for the user; an allocation that failed becomes
// a sentence saying so and what the limit was.
std::string errorMessage(const std::exception& e);

}  // namespace q3
