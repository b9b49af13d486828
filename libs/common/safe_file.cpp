#include "common/safe_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "common/strings.h"

namespace fs = std::filesystem;

namespace q3 {

namespace {

fs::path tempPathFor(const fs::path& dest) {
    return dest.parent_path() / (dest.filename().string() + format(".%d.tmp", int(getpid())));
}

void writeTemp(const fs::path& temp, const fs::path& dest, const std::vector<uint8_t>& bytes,
               const WriteFaults& faults) {
    int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        throw WriteError(format("%s: cannot create temporary file %s: %s", dest.string().c_str(),
                                temp.string().c_str(), std::strerror(errno)));
    const size_t chunk = 1 << 16;
    size_t done = 0;
    auto fail = [&](const char* what, int err) {
        ::close(fd);
        ::unlink(temp.c_str());
        throw WriteError(format("%s: %s failed after %zu of %zu bytes: %s (the existing file is "
                                "unchanged)",
                                dest.string().c_str(), what, done, bytes.size(), std::strerror(err)));
    };
    while (done < bytes.size()) {
        size_t n = std::min(chunk, bytes.size() - done);
        if (faults.failAfterBytes >= 0 && int64_t(done + n) > faults.failAfterBytes) fail("write", ENOSPC);
        ssize_t w = ::write(fd, bytes.data() + done, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            fail("write", errno);
        }
        done += size_t(w);
        if (faults.delayPerChunkMs > 0)
            std::this_thread::sleep_for(std::chrono::milliseconds(faults.delayPerChunkMs));
    }
    if (::fsync(fd) != 0) fail("fsync", errno);
    if (::close(fd) != 0) {
        ::unlink(temp.c_str());
        throw WriteError(format("%s: closing the temporary file failed: %s", dest.string().c_str(),
                                std::strerror(errno)));
    }
}

}  // namespace

WriteFaults WriteFaults::fromEnvironment() {
    WriteFaults f;
    if (const char* v = std::getenv("Q3MAP2_TEST_FAIL_WRITE_AFTER")) f.failAfterBytes = std::atoll(v);
    if (const char* v = std::getenv("Q3MAP2_TEST_WRITE_DELAY_MS")) f.delayPerChunkMs = std::atoi(v);
    return f;
}

void writeFileAtomic(const fs::path& dest, const std::vector<uint8_t>& bytes, const WriteFaults& faults) {
    AtomicFileSet set(faults);
    set.add(dest, bytes);
    set.commit();
}

AtomicFileSet::~AtomicFileSet() {
    if (!committed_)
        for (const Pending& p : pending_) ::unlink(p.temp.c_str());
}

void AtomicFileSet::add(const fs::path& dest, const std::vector<uint8_t>& bytes) {
    fs::path temp = tempPathFor(dest);
    writeTemp(temp, dest, bytes, faults_);
    pending_.push_back({dest, temp});
}

void AtomicFileSet::commit() {
    for (const Pending& p : pending_) {
        if (::rename(p.temp.c_str(), p.dest.c_str()) != 0)
            throw WriteError(format("%s: renaming %s into place failed: %s", p.dest.string().c_str(),
                                    p.temp.string().c_str(), std::strerror(errno)));
    }
    // Make the renames durable.
    if (!pending_.empty()) {
        fs::path dir = pending_.front().dest.parent_path();
        int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd >= 0) {
            ::fsync(fd);
            ::close(fd);
        }
    }
    committed_ = true;
}

}  // namespace q3
