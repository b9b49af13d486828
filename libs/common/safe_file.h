// Writing output without ever damaging what is already there: data goes to a
// temporary file in the destination's directory, is flushed to disk, and
// only then renamed over the destination. A failure at any point leaves the
// old file untouched and removes the temporary.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace q3 {

class WriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Faults an in-process test passes in explicitly (the product passes none):
// fail as if the disk filled after `failAfterBytes` bytes of a file, or sleep
// between chunks so a test can kill the process mid-write.
struct WriteFaults {
    int64_t failAfterBytes = -1;
    int delayPerChunkMs = 0;
};

// Checks, before any work is done, that `dest` can be written the way
// AtomicFileSet writes it: its folder (the nearest existing one, for a file
// in a folder still to be made) takes new files, and an existing file is not
// read-only unless `replaceReadOnly`. Symbolic links are followed. Throws
// WriteError naming the file and the reason.
void checkWritable(const std::filesystem::path& dest, bool replaceReadOnly = false);

void writeFileAtomic(const std::filesystem::path& dest, const std::vector<uint8_t>& bytes,
                     const WriteFaults& faults = {});

// Several files that must change together (a BSP and its sidecars): each is
// written to a temporary, and only when all succeeded are they renamed in
// turn. When any write fails, no destination is touched. A destination that
// is a symbolic link is written through it (the link stays, its target is
// replaced), and a replaced file keeps its permission bits and, where the
// process may set them, its owner and group. Missing folders are made.
class AtomicFileSet {
public:
    explicit AtomicFileSet(WriteFaults faults = {}) : faults_(faults) {}
    ~AtomicFileSet();
    void add(const std::filesystem::path& dest, const std::vector<uint8_t>& bytes);
    void commit();

private:
    struct Pending {
        std::filesystem::path dest, temp;
    };
    std::vector<Pending> pending_;
    WriteFaults faults_;
    bool committed_ = false;
};

}  // namespace q3
